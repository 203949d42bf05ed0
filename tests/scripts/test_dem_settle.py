#!/usr/bin/python3
# ctest-label: physics
"""examples/dem/in.settle: 600 rods from spherocyl/create fall on a floor of frozen spheres
and come to rest: no NaN, the kinetic energy at the end is below 2 % of its peak, the pile's
centre of mass is within two rod diameters of the floor, no two rods overlap by more than 5 %
of the rod radius (segment distance of the dumped state), the rods lie mostly flat (Q_zz < -0.15)."""
import os
import sys

import numpy as np

from spherocyl_testlib import Checker, parse_args, read_dump, run_lammps

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "tools"))
from hcs.datafile import quat_to_axis, segment_distance  # noqa: E402

EXAMPLE = os.path.join(ROOT, "examples", "dem", "in.settle")

DUMP = """
compute q all property/atom quatw quati quatj quatk length
dump d all custom 1 dump.settle id type x y z c_q[1] c_q[2] c_q[3] c_q[4] c_q[5] radius
dump_modify d format float %.17g sort id
run 0 post no
"""


def thermo(out):
    lines = out.splitlines()
    start = next(k for k, l in enumerate(lines) if l.split()[:1] == ["Step"])
    cols = lines[start].split()
    rows = []
    for l in lines[start + 1:]:
        w = l.split()
        if not w or not w[0].isdigit():
            break
        rows.append([float(x) for x in w])
    return cols, np.array(rows)


def main():
    args = parse_args()
    c = Checker()
    with open(EXAMPLE) as f:
        script = f.read()
    out = run_lammps(args, script + DUMP, name="in.settle")
    cols, t = thermo(out)
    ke = t[:, cols.index("KinEng")]
    c.check(bool(np.all(np.isfinite(t))), "thermo output finite")
    c.check(ke[-1] < 0.02 * ke.max(),
            f"kinetic energy at the end {ke[-1]:.4f} J < 2 % of its peak {ke.max():.3f} J")
    zcm = t[-1, cols.index("v_zcm")]
    c.check(zcm < 0.005 + 2 * 0.008, f"centre of mass of the pile z = {zcm:.4f} m (floor top 0.005)")
    qzz = float(out.split("Q_zz")[1].split()[0])
    c.check(qzz < -0.15, f"rods lie mostly flat: Q_zz = {qzz:.3f} (all flat: -0.5)")

    d = read_dump(os.path.join(args.workdir, "dump.settle"))
    x = np.stack([d["x"], d["y"], d["z"]], axis=1)
    a = quat_to_axis(np.stack([d["c_q[1]"], d["c_q[2]"], d["c_q[3]"], d["c_q[4]"]], axis=1))
    seg = d["c_q[5]"][:, None] * a          # axis segment, from x - seg/2 to x + seg/2
    r = d["radius"]
    rod = d["type"] == 1
    box = np.array([0.2, 0.2])
    worst = 0.0
    for i in np.where(rod)[0]:             # pairs with at least one rod
        dx = x - x[i]
        dx[:, :2] -= box * np.round(dx[:, :2] / box)
        xj = x[i] + dx
        n = len(x)
        dist = segment_distance(np.repeat((x[i] - 0.5 * seg[i])[None, :], n, 0),
                                np.repeat(seg[i][None, :], n, 0), xj - 0.5 * seg, seg)
        gap = dist - (r[i] + r)
        gap[i] = 1.0
        worst = min(worst, float(gap.min()))
    # rods still move (KE ~1 % of the peak): impacts at v ~ 0.3 m/s give v sqrt(m/k_n) ~ 1e-4 m
    c.check(worst > -0.05 * 0.004, f"deepest overlap after settling {-worst:.2e} m (< 5 % of r)")
    c.finish()


if __name__ == "__main__":
    sys.exit(main())
