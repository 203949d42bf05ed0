#!/usr/bin/python3
# ctest-label: physics
"""Rods, the paper's qualitative results (N = 500, cooling to T_tr/T_tr(0) = 0.1):
short rods (xi = 1.25) keep T_tr/T_rot < 1, and it moves towards 1 as e_n -> 1
(0.88 -> 0.96); long rods (xi = 3) have T_tr/T_rot close to 1, Haff's law in
tau = alpha* D_c G_sph t holds with |Delta(tau)| < 10 %, no breakdown is flagged, and they
collide more efficiently than spheres of the same volume (Fig. 3 D_c > 1), and the velocity
and tumbling angular velocity distributions stay Gaussian (kurtosis)."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import spherocyl_testlib as tl  # noqa: E402
from hcs import runner  # noqa: E402

a = tl.parse_args()
tl.skip_unless_styles(a.lmp, ("pair", "spherocyl/hooke"), ("fix", "nve/fincham"),
                      ("compute", "erotate/spherocyl"))
c = tl.Checks()
kw = dict(seed=5, vth=5.0, elastic=5.0, tstop=0.1, modes=16, nsnap=2)
res = {}
for xi, en in ((1.25, 0.88), (1.25, 0.96), (3.0, 0.88)):
    r = runner.run_case(runner.Case("rods", 500, xi, en, **kw), a.lmp, a.workdir, force=True)
    res[(xi, en)] = r
    print(f"xi={xi} e_n={en}: T_tr/T_rot = {r['ratio_tr_rot']:.4f} +- {r['ratio_tr_rot_err']:.4f},"
          f" D_c = {r['Dc']:.4f}, Fig. 3 D_c = {r['Dc_tr']:.4f}, max|Delta| = "
          f"{r['delta_max_abs']:.4f} (tau up to {r['tau_end']:.2f}), "
          f"{r['collisions_per_particle']:.0f} collisions, wall {r['wall_s']:.0f} s")
s88, s96, l88 = res[(1.25, 0.88)], res[(1.25, 0.96)], res[(3.0, 0.88)]
c.check(s88["ratio_tr_rot"] < 0.9, "xi = 1.25, e_n = 0.88: T_tr/T_rot < 0.9")
c.check(s96["ratio_tr_rot"] < 1.0, "xi = 1.25, e_n = 0.96: T_tr/T_rot < 1")
c.check(s96["ratio_tr_rot"] - s88["ratio_tr_rot"] >
        3 * (s96["ratio_tr_rot_err"] ** 2 + s88["ratio_tr_rot_err"] ** 2) ** 0.5,
        "xi = 1.25: T_tr/T_rot moves towards 1 as e_n -> 1 (by > 3 standard errors)")
c.check(abs(l88["ratio_tr_rot"] - 1.0) < 0.15, "xi = 3: T_tr/T_rot within 15 % of 1")
c.check(l88["delta_max_abs"] < 0.10, "xi = 3: |Delta(tau)| < 10 % over the run")
c.check(l88["tau_end"] > 1.5, "xi = 3: the run reaches tau > 1.5")
c.check(l88["breakdown"]["end"] is None, "xi = 3: no vortex or cluster flagged")
c.check(l88["Dc_tr"] > 1.2, "xi = 3: rods cool faster than spheres of equal volume (D_c > 1.2)")
last = l88["snapshots"][-1]
c.check(2.5 < last["kurtosis_v"] < 3.5 and 2.5 < last["kurtosis_w"] < 3.5,
        f"xi = 3: Gaussian velocities and tumbling angular velocities at the end (kurtosis "
        f"{last['kurtosis_v']:.2f}, {last['kurtosis_w']:.2f}; 3 +- 0.5 is 4 standard errors)")
sp = max(max(s["axial_spin_fraction"] for s in r["snapshots"]) for r in res.values())
c.check(sp < 1e-10, f"no spin about the rod axes (axial energy fraction {sp:.1e})")
c.exit()
