#!/usr/bin/python3
# ctest-label: physics
"""examples/dem/in.settle: 600 rods from spherocyl/create fall on a floor of frozen spheres
and come to rest: no NaN, the kinetic energy at the end is below 2 % of its peak, the pile's
centre of mass is within two rod diameters of the floor, no two rods overlap by more than 5 %
of the rod radius (segment distance of the dumped state), the rods lie mostly flat (Q_zz < -0.15)."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import spherocyl_testlib as tl  # noqa: E402
from hcs.datafile import quat_to_axis, segment_distance  # noqa: E402

EXAMPLE = os.path.join(tl.ROOT, "examples", "dem", "in.settle")

DUMP = """
compute q all property/atom quatw quati quatj quatk length
dump d all custom 1 dump.settle id type x y z c_q[1] c_q[2] c_q[3] c_q[4] c_q[5] radius
dump_modify d format float %.17g sort id
run 0 post no
"""


def thermo(out):
    lines = out.splitlines()
    block = tl.lammpslog.parse_thermo(lines)[0]
    return list(block), np.stack(list(block.values()), axis=1)


def main():
    args = tl.parse_args()
    c = tl.Checks()
    with open(EXAMPLE) as f:
        script = f.read()
    out = tl.run_script(args, script + DUMP, "in.settle").out
    cols, t = thermo(out)
    ke = t[:, cols.index("KinEng")]
    c.check(bool(np.all(np.isfinite(t))), "thermo output finite")
    c.check(ke[-1] < 0.02 * ke.max(),
            f"kinetic energy at the end {ke[-1]:.4f} J < 2 % of its peak {ke.max():.3f} J")
    zcm = t[-1, cols.index("v_zcm")]
    c.check(zcm < 0.005 + 2 * 0.008, f"centre of mass of the pile z = {zcm:.4f} m (floor top 0.005)")
    qzz = float(out.split("Q_zz")[1].split()[0])
    c.check(qzz < -0.15, f"rods lie mostly flat: Q_zz = {qzz:.3f} (all flat: -0.5)")

    d = tl.lammpsdump.read_last(os.path.join(args.workdir, "dump.settle")).columns()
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
    c.exit()


if __name__ == "__main__":
    sys.exit(main())
