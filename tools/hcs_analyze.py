#!/usr/bin/python3
"""Analyse one HCS run of examples/hcs/in.hcs or examples/spheres-vs-rods/in.granular-spheres:
Haff fit, Enskog comparison, D_c, Delta(tau), T_tr/T_rot, kurtosis, breakdown flags.

  tools/hcs_analyze.py --prefix hcs --log log.lammps --plot hcs.png --json hcs.json
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from hcs import analysis, plots  # noqa: E402


def summary(r):
    lines = [f"{r['style']}: N={r['N']} xi={r['xi']:g} e_n={r['en']} T_tr(0)={r['Ttr0']:.5g} J"]
    if "t0_fit_tr" in r:
        lines.append(f"  Haff fit of T_tr: t0 = {r['t0_fit_tr']:.5g} s (free T0: "
                     f"{r['t0_fit_tr_free']:.5g}); Enskog sphere t0 = {r['t0_enskog']:.5g} s; "
                     f"ratio {r['t0_ratio_enskog']:.4f}")
    if "Dc" in r:
        lines.append(f"  D_c = {r['Dc']:.4f} (tau = alpha* D_c G_sph t), alpha D_c = "
                     f"{r['alpha_Dc']:.5f}, Fig. 3 D_c = {r['Dc_tr']:.4f}, max |Delta| = "
                     f"{r['delta_max_abs']:.4f} up to tau = {r['tau_end']:.3f}")
    if "ratio_tr_rot" in r:
        lines.append(f"  T_tr/T_rot (late) = {r['ratio_tr_rot']:.4f} +- {r['ratio_tr_rot_err']:.4f}")
    b = r["breakdown"]
    if b["modes"]:
        lines.append(f"  modes: max S = {b['max_S']:.3g}, max V_perp = {b['max_Vperp']:.3g}, "
                     f"vortex onset {b['vortex_onset']}, cluster onset {b['cluster_onset']}")
    if r["snapshots"]:
        s = r["snapshots"][-1]
        lines.append(f"  last snapshot (t = {s['time']:.4g} s): kurtosis v {s['kurtosis_v']:.3f},"
                     f" w {s['kurtosis_w']:.3f}")
    lines.append(f"  collisions per particle in the dissipative stage: "
                 f"{r['collisions_per_particle']:.1f}")
    return "\n".join(lines)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--prefix", required=True, help="output prefix of the run (PREFIX.temps)")
    p.add_argument("--log", required=True, help="LAMMPS log file of the run")
    p.add_argument("--plot", help="write a 4-panel figure of the run")
    p.add_argument("--json", help="write all numbers as JSON")
    p.add_argument("--distributions", help="write the velocity / angular velocity histograms "
                   "(paper Fig. 6) of the snapshots PREFIX.vel.*")
    p.add_argument("--times", type=float, nargs="+",
                   help="with --distributions: use the snapshots nearest to these times (s)")
    a = p.parse_args(argv)
    r = analysis.analyze(a.prefix, a.log)
    print(summary(r))
    if a.json:
        analysis.save(r, a.json)
    if a.plot:
        plots.fig_run(r, a.plot)
    if a.distributions:
        plots.fig6_distributions(r, a.distributions, a.times)
    return 0


if __name__ == "__main__":
    sys.exit(main())
