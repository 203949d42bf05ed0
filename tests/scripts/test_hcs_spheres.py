#!/usr/bin/python3
# ctest-label: physics
"""Spheres (l = 0): the Haff cooling time of our styles (atom_style spherocyl, pair_style
spherocyl/hooke, fix nve/fincham) agrees with LAMMPS's granular spheres (atom_style sphere,
pair_style granular hooke + coeff_restitution, fix nve/sphere) from the same start within 2 %,
and both agree with Enskog's t0 = 6/((1 - e^2) omega_0) within 5 %. The collisions our pair
style counts (compute contacts/spherocyl: contact onsets) agree with Enskog's collision
frequency integrated over the measured T_tr(t) within 4 %; LAMMPS's spheres have no onset
count, only the contact-duration estimate of the input (printed, within 6 %).
N = 1000, e_n = 0.88, 5 elastic collisions per particle, cooling to T_tr/T_tr(0) = 0.06."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import spherocyl_testlib as tl  # noqa: E402
from hcs import runner  # noqa: E402

a = tl.parse_args()
tl.skip_unless_styles(a.lmp, ("pair", "spherocyl/hooke"), ("fix", "nve/fincham"),
                      ("pair", "granular"))
c = tl.Checks()
kw = dict(seed=21, vth=5.0, elastic=5.0, tstop=0.06, modes=0, nsnap=1)
ours = runner.run_case(runner.Case("rods", 1000, 1.0, 0.88, **kw), a.lmp, a.workdir, force=True)
gran = runner.run_case(runner.Case("granular-spheres", 1000, 1.0, 0.88, **kw), a.lmp, a.workdir,
                       force=True)
print(f"t0: spherocyl l=0 {ours['t0_fit_tr']:.5f} s, granular {gran['t0_fit_tr']:.5f} s, "
      f"Enskog {gran['t0_enskog']:.5f} s; T_tr(0) {ours['Ttr0']:.6f} / {gran['Ttr0']:.6f} J; "
      f"{ours['collisions_per_particle']:.0f} / {gran['collisions_per_particle']:.0f} collisions "
      f"per particle; wall {ours['wall_s']:.0f} / {gran['wall_s']:.0f} s")
c.check(ours["T_final_over_T0"] < 0.07 and gran["T_final_over_T0"] < 0.07,
        "both runs cooled to T_tr/T_tr(0) < 0.07 (the fit spans a 15-fold drop)")
c.check(ours["haff_rms_tr"] < 0.03 and gran["haff_rms_tr"] < 0.03,
        f"Haff's law fits both (rms {ours['haff_rms_tr']:.4f}, {gran['haff_rms_tr']:.4f})")
d = ours["t0_fit_tr"] / gran["t0_fit_tr"] - 1
c.check(abs(d) < 0.02, f"spherocyl l=0 vs LAMMPS granular spheres: t0 differs by {100 * d:+.2f} %")
for lab, r in (("spherocyl l=0", ours), ("granular", gran)):
    e = r["t0_ratio_enskog"] - 1
    c.check(abs(e) < 0.05, f"{lab} vs Enskog: t0 differs by {100 * e:+.2f} %")
ce, cg = ours["collision_ratio_enskog"] - 1, gran["collision_ratio_enskog"] - 1
c.check(abs(ce) < 0.04, f"spherocyl l=0: counted collisions vs Enskog {100 * ce:+.2f} % "
        f"({ours['collisions_per_particle']:.2f} / {ours['collisions_enskog_sphere']:.2f})")
c.check(abs(cg) < 0.06, f"granular: contact-duration estimate vs Enskog {100 * cg:+.2f} %")
c.exit()
