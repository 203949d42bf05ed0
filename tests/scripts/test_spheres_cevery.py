#!/usr/bin/python3
# ctest-label: physics
"""examples/spheres-vs-rods/in.granular-spheres with the settings of the GPU main job
(pair gran/hooke/history, contact count sampled every cevery = 100 steps): every stage and
output interval is a multiple of cevery (f_pairs exists only there; LAMMPS stops with
'Fix in variable not computed at a compatible time' otherwise), and the collision estimate
agrees with the one sampled every 10 steps and with Enskog. N = 2000, e_n = 0.88, cooled to
T_tr/T_tr(0) = 0.3."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import spherocyl_testlib as tl  # noqa: E402
from hcs import lammpslog, runner  # noqa: E402

a = tl.parse_args()
tl.skip_unless_styles(a.lmp, ("pair", "gran/hooke/history"), ("fix", "nve/sphere"))
c = tl.Checks()
kw = dict(seed=5, vth=5.0, elastic=5.0, tstop=0.3, modes=0, nsnap=1, pair="gran/hooke/history")
res = {}
for ce in (10, 100):
    case = runner.Case("granular-spheres", 2000, 1.0, 0.88, cevery=ce, tag=f"c{ce}", **kw)
    res[ce] = runner.run_case(case, a.lmp, a.workdir, force=True)
    log = os.path.join(a.workdir, case.name, "log.lammps")
    blocks = lammpslog.read_thermo(log)
    steps = [int(s) for b in blocks for s in b["Step"]]
    ok = all(s % ce == 0 for s in steps)
    c.check(ok, f"cevery {ce}: all {len(steps)} thermo steps (last {steps[-1]}) are multiples "
            f"of {ce}")
    e = res[ce]["collision_ratio_enskog"] - 1
    c.check(abs(e) < 0.08, f"cevery {ce}: contact-duration estimate vs Enskog {100 * e:+.2f} % "
            f"({res[ce]['collisions_per_particle']:.2f} collisions per particle)")
d = res[100]["collisions_per_particle"] / res[10]["collisions_per_particle"] - 1
c.check(abs(d) < 0.05, f"collisions per particle, cevery 100 vs 10: {100 * d:+.2f} %")
c.exit()
