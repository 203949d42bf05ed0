#!/usr/bin/python3
# ctest-label: physics
"""compute hcs/modes flags the breakdown of homogeneous cooling: a dense (eta = 0.2), strongly
dissipative (e_n = 0.5) gas of LAMMPS granular spheres develops vortices and then clusters
within ~25 collisions per particle; the same gas at e_n = 0.96 over ~25 collisions stays
homogeneous. The vortex shows up as transverse-momentum energy at k_min = 2 pi/L far above its
uncorrelated value and as a large fraction of the kinetic energy in that shear flow."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import spherocyl_testlib as tl  # noqa: E402
from hcs import runner  # noqa: E402

a = tl.parse_args()
if not tl.has_style(a.lmp, "pair", "granular"):
    tl.skip("LAMMPS was built without GRANULAR")
out = tl.run_script(a, "region b block 0 1 0 1 0 1\ncreate_box 1 b\ncompute m all hcs/modes 8\n",
                    "in.probe", check=False)
if "requires FFTW3" in out.out:
    tl.skip("compute hcs/modes built without FFTW3")
c = tl.Checks()
kw = dict(seed=3, vth=5.0, elastic=5.0, tstop=0, modes=16, eta=0.2, nsnap=1)
clu = runner.run_case(runner.Case("granular-spheres", 4000, 1.0, 0.5, tcool=25.0, **kw), a.lmp,
                      a.workdir, force=True)
ctl = runner.run_case(runner.Case("granular-spheres", 4000, 1.0, 0.96, tcool=0.4, **kw), a.lmp,
                      a.workdir, force=True)
for lab, r in (("e=0.5", clu), ("e=0.96", ctl)):
    b = r["breakdown"]
    print(f"{lab}: {r['collisions_per_particle']:.0f} collisions, max V_perp {b['max_Vperp']:.3g},"
          f" max S {b['max_S']:.3g}, flow fraction {b['max_flow_fraction']:.3g}, vortex onset "
          f"{b['vortex_onset']}, cluster onset {b['cluster_onset']}, wall {r['wall_s']:.0f} s")
bc, bn = clu["breakdown"], ctl["breakdown"]
c.check(clu["collisions_per_particle"] > 15 and ctl["collisions_per_particle"] > 15,
        "both runs last more than 15 collisions per particle")
c.check(bc["vortex_onset"] is not None and bc["max_Vperp"] > 30,
        "e = 0.5: vortices flagged (V_perp(k_min) > 30 x its uncorrelated value)")
c.check(bc["max_flow_fraction"] > 0.02, "e = 0.5: > 2 % of the kinetic energy in the k_min shear")
c.check(bn["end"] is None and bn["max_Vperp"] < 5 and bn["max_S"] < 5,
        "e = 0.96: no vortex or cluster flagged")
c.check(bn["max_flow_fraction"] < 0.005, "e = 0.96: k_min shear flow holds < 0.5 % of the energy")
# the flag marks the end of the Haff regime: afterwards the gas cools more slowly
print(f"T_tr above the Haff law of the homogeneous window at the end: e=0.5 "
      f"{100 * clu['haff_excess_final']:+.1f} %, e=0.96 {100 * ctl['haff_excess_final']:+.1f} %")
c.check(clu["haff_excess_final"] > 0.3, "e = 0.5: T_tr ends > 30 % above the Haff law of the "
        "window before the flag (inhomogeneous cooling is slower)")
c.check(abs(ctl["haff_excess_final"]) < 0.03, "e = 0.96: T_tr stays on its Haff law (< 3 %)")
c.exit()
