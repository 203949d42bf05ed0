#!/usr/bin/python3
"""The HCS study grid (paper Figs. 2-6): rods with xi in 1 1.5 2 2.5 3 3.5 4 and e_n in 0.88
0.90 0.96, plus LAMMPS granular spheres for each e_n (the Enskog reference) and the breakdown
validation of compute hcs/modes (a dense, strongly dissipative gas that forms vortices and
clusters, and a weakly dissipative control). Resumable: finished cases (RUNS/<case>/result.json)
are not run again. Writes the figures and report.rst into --doc.

  tools/run_hcs_study.py --lmp build/lmp --n 500                       # the default grid
  tools/run_hcs_study.py --n 32768 --np 16 --runs out/study-32k       # the paper's size
  tools/run_hcs_study.py --xi 1 3 --en 0.88 --n 300                    # a reduced grid
  tools/run_hcs_study.py --report-only                                 # figures from done runs
  tools/run_hcs_study.py --lmp build-gpu/lmp --kokkos --mps --jobs 5 --n 32768 \
      --xi 1.5 2 3 4 --en 0.88 0.96 --no-validation --runs out/study-32k-gpu   # on one GPU

--kokkos runs the /kk styles on one GPU (runner.KOKKOS_GPU_ARGS) and the sphere references with
gran/hooke/history/kk (contacts sampled every 100 steps); --jobs runs several cases at once.
Several cases on one GPU need --mps (a CUDA MPS daemon for the grid, tools/hcs/mps.py):
without it processes on one GPU share it by time slices, and two N = 32768 cases at once each
ran about 10 times slower per step than one alone; under MPS four at once each took 1.1 times
as long as one alone (an H100, 2026-12-25, doc/howto_hcs.rst section 6).

Each run: elastic stage of 5 collisions per particle, then dissipation until
T_tr/T_tr(0) < --tstop (default 0.04, i.e. tau ~ 4 for spheres).
"""
import argparse
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from hcs import analysis, mps, runner  # noqa: E402

try:    # a GPU machine may lack matplotlib: run there, draw here with --report-only
    from hcs import report  # noqa: E402
except ImportError as e:
    report, NO_REPORT = None, str(e)

XI = [1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0]
EN = [0.88, 0.90, 0.96]


def cases(a):
    grid = [runner.Case("rods", a.n, xi, en, seed=a.seed, vth=a.vth, tstop=a.tstop,
                        modes=a.modes, damping=a.damping)
            for en in a.en for xi in a.xi]
    sph = dict(pair="gran/hooke/history", cevery=100) if a.kokkos else {}
    refs = [runner.Case("granular-spheres", a.n, 1.0, en, seed=a.seed, vth=a.vth, tstop=a.tstop,
                        modes=a.modes, **sph) for en in a.en] if not a.no_spheres else []
    val = []
    if not a.no_validation:
        val = [runner.Case("granular-spheres", a.validation_n, 1.0, 0.5, seed=3, vth=5.0,
                           tstop=0, tcool=25.0, modes=16, eta=0.2, nsnap=2, tag="clustering",
                           **sph),
               runner.Case("granular-spheres", a.validation_n, 1.0, 0.96, seed=3, vth=5.0,
                           tstop=0, tcool=0.4, modes=16, eta=0.2, nsnap=2, tag="control", **sph)]
    return grid, refs, val


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--lmp", default=os.path.join(runner.ROOT, "build", "lmp"))
    p.add_argument("--n", type=int, default=500, help="particles per run (default 500)")
    p.add_argument("--xi", type=float, nargs="+", default=XI)
    p.add_argument("--en", type=float, nargs="+", default=EN)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--vth", type=float, default=5.0, help="initial sqrt(T/m), m/s")
    p.add_argument("--tstop", type=float, default=0.04)
    p.add_argument("--modes", type=int, default=16, help="compute hcs/modes grid (0: off)")
    p.add_argument("--damping", default="reduced", choices=["reduced", "effective"])
    p.add_argument("--np", type=int, default=1, help="MPI ranks per run")
    p.add_argument("--mpirun", default="/usr/bin/mpirun")
    p.add_argument("--jobs", type=int, default=1, help="cases run at the same time")
    p.add_argument("--kokkos", action="store_true",
                   help="the /kk styles on one GPU: " + " ".join(runner.KOKKOS_GPU_ARGS))
    p.add_argument("--mps", action="store_true",
                   help="run the cases under a CUDA MPS daemon of their own (with --kokkos "
                        "and --jobs > 1 on one GPU: side by side instead of time slices)")
    p.add_argument("--lmp-args", default="",
                   help="other LAMMPS command-line arguments (replace those of --kokkos)")
    p.add_argument("--runs", default=os.path.join(runner.ROOT, "out", "study"))
    p.add_argument("--doc", default=os.path.join(runner.ROOT, "doc", "validation"))
    p.add_argument("--no-spheres", action="store_true", help="skip the granular sphere runs")
    p.add_argument("--no-validation", action="store_true", help="skip the breakdown runs")
    p.add_argument("--validation-n", type=int, default=8000)
    p.add_argument("--force", action="store_true", help="rerun finished cases")
    p.add_argument("--report-only", action="store_true", help="no runs; report finished ones")
    a = p.parse_args(argv)
    lmp_args = a.lmp_args.split() or (runner.KOKKOS_GPU_ARGS if a.kokkos else [])
    grid, refs, val = cases(a)
    allc = grid + refs + val
    t0 = time.time()
    if a.report_only:
        done = [c for c in allc if os.path.exists(os.path.join(a.runs, c.name, "result.json"))]
        res = {c.name: analysis.load(os.path.join(a.runs, c.name, "result.json")) for c in done}
    else:
        if a.jobs > 1 and "-k" in lmp_args and not a.mps:
            print(f"note: --jobs {a.jobs} with Kokkos: the runs share a GPU by time slices "
                  "unless each sees its own (CUDA_VISIBLE_DEVICES); on one GPU add --mps or "
                  "keep --jobs 1", flush=True)
        print(f"{len(allc)} cases in {a.runs} ({len(grid)} rods, {len(refs)} sphere references, "
              f"{len(val)} breakdown runs)", flush=True)
        with mps.daemon(enabled=a.mps):
            results = runner.run_grid(allc, a.lmp, a.runs, a.np, a.mpirun, a.force, a.jobs,
                                      lmp_args)
        res = {c.name: r for c, r in zip(allc, results)}
    if report is None:
        print(f"no figures or report ({NO_REPORT}): the results are in {a.runs}; run this again "
              "with --report-only where matplotlib is")
        return 0
    grid_res = [res[c.name] for c in grid + refs if c.name in res]
    extra = {}
    sph = [res[c.name] for c in refs if c.name in res and c.en == a.en[0]]
    rods_same = [res[c.name] for c in grid if c.name in res and c.en == a.en[0]
                 and c.xi in (1.0, 2.0, 4.0)]
    if sph or rods_same:
        extra["spheres"] = [("LAMMPS granular spheres", r) for r in sph] + \
            [(f"spherocyl xi={r['xi']:g}", r) for r in rods_same]
    if all(c.name in res for c in val) and val:
        extra["modes"] = [("e=0.5 eta=0.2 (clusters)", res[val[0].name]),
                          ("e=0.96 eta=0.2 (control)", res[val[1].name])]
    # the figures read each run's series (PREFIX.temps); a run copied back as result.json
    # alone still has its numbers, so the report then has the tables without figures
    no_series = [r["name"] for r in res.values() if not os.path.exists(r["prefix"] + ".temps")]
    if no_series:
        print(f"no figures: {len(no_series)} runs lack their series file (PREFIX.temps): "
              + ", ".join(no_series), flush=True)
        made = []
        os.makedirs(a.doc, exist_ok=True)
    else:
        made = report.figures(grid_res, a.doc, extra)
    wall = sum(r.get("wall_s", 0) for r in res.values())
    head = (f"Grid: xi = {' '.join(f'{x:g}' for x in a.xi)}; e_n = "
            f"{' '.join(f'{e:g}' for e in a.en)}; N = {a.n}; v_th = {a.vth} m/s; stop at "
            f"T_tr/T_tr(0) < {a.tstop}; damping {a.damping}; {a.np} MPI rank(s)"
            + (f", LAMMPS arguments {' '.join(lmp_args)}" if lmp_args else "")
            + (f", {a.jobs} runs at a time" if a.jobs > 1 or lmp_args else "")
            + (" under CUDA MPS" if a.mps else "") +
            f". LAMMPS wall time of the runs: {wall / 60:.1f} min."
            + (f" No figures: the series files (PREFIX.temps) of {len(no_series)} runs are "
               "missing." if no_series else ""))
    extra_text = ""
    if "modes" in extra:
        rc, rn = extra["modes"][0][1], extra["modes"][1][1]
        extra_text = (
            "\nBreakdown validation (compute hcs/modes)\n----------------------------------------\n\n"
            f"Clustering run (LAMMPS granular spheres, N = {rc['N']}, eta = 0.2, e_n = 0.5, "
            f"{rc['collisions_per_particle']:.0f} collisions per particle): max V_perp = "
            f"{rc['breakdown']['max_Vperp']:.3g}, max S = {rc['breakdown']['max_S']:.3g}, vortex "
            f"onset t = {rc['breakdown']['vortex_onset']}, cluster onset t = "
            f"{rc['breakdown']['cluster_onset']} s, up to {100 * rc['breakdown']['max_flow_fraction']:.1f}"
            f" % of the kinetic energy in the k_min shear flow.\n\nControl (e_n = 0.96, "
            f"{rn['collisions_per_particle']:.0f} collisions per particle): max V_perp = "
            f"{rn['breakdown']['max_Vperp']:.3g}, max S = {rn['breakdown']['max_S']:.3g}, flags: "
            f"vortex {rn['breakdown']['vortex_onset']}, cluster {rn['breakdown']['cluster_onset']}.\n")
    path = report.write(grid_res, a.doc, head, made, report.checks_text(grid_res) + extra_text)
    print(f"report: {path}; figures: {', '.join(made)}; total {(time.time() - t0) / 60:.1f} min")
    return 0


if __name__ == "__main__":
    sys.exit(main())
