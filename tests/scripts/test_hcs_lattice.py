#!/usr/bin/python3
# ctest-label: physics
"""examples/hcs/in.hcs without a data file (start = lattice): 512 rods of xi = 4 on a lattice
with parallel axes start without overlaps, the elastic stage randomises the orientations and
equilibrates T_tr and T_rot at m vth^2, and an elastic (e_n = 1) continuation conserves the
kinetic energy."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import spherocyl_testlib as tl  # noqa: E402
from hcs import analysis, lammpslog  # noqa: E402

a = tl.parse_args()
tl.skip_unless_styles(a.lmp, ("pair", "spherocyl/hooke"), ("fix", "nve/fincham"))
inp = os.path.join(tl.ROOT, "examples", "hcs", "in.hcs")
log = os.path.join(a.workdir, "log.lattice")
prefix = os.path.join(a.workdir, "lat")
tl.run_lmp(a.lmp, inp, a.workdir, log=log,
           variables=dict(start="lattice", n=8, xi=4, en=1.0, tcool=0.3, nsnap=2, ndump=0,
                          modes=0, prefix=prefix, seed=99))
c = tl.Checks()
info = lammpslog.cooling_info(log)
blocks = lammpslog.read_thermo(log)
first = blocks[0]
m, vth = info["mass"], 5.0
c.check(info["N"] == 512 and abs(info["xi"] - 4.0) < 1e-9 and abs(info["nu"] - 0.045) < 1e-9,
        f"512 rods, xi = {info['xi']}, packing fraction {info['nu']:.6f}")
s = lammpslog.read_series(prefix + ".temps")
T = m * vth**2
c.check(abs(s["Ttr"][0] / T - 1) < 0.1 and abs(s["Trot"][0] / T - 1) < 0.1,
        f"after the elastic stage T_tr = {s['Ttr'][0] / T:.3f} T, T_rot = {s['Trot'][0] / T:.3f} T")
drift = abs(s["Ttot"][-1] / s["Ttot"][0] - 1)
c.check(drift < 0.02, f"elastic continuation: T_tot changes by {100 * drift:.2f} % (< 2 %)")
snaps = lammpslog.velocity_snapshots(prefix)
cols = snaps[0][1]
q = np.stack([cols["quatw"], cols["quati"], cols["quatj"], cols["quatk"]], axis=1)
u = analysis.quat_to_matrix(q / np.linalg.norm(q, axis=1)[:, None])[:, :, 2]
p2 = np.mean((u @ (np.ones(3) / np.sqrt(3))) ** 2)
c.check(abs(p2 - 1 / 3) < 0.06, f"orientations randomised by the elastic stage: "
        f"<(u.d)^2> = {p2:.3f} (1 at the start, 1/3 isotropic)")
c.exit()
