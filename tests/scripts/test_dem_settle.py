#!/usr/bin/python3
# ctest-label: physics
"""examples/dem/in.settle: 600 rods from spherocyl/create fall into a box of fix
wall/spherocyl walls (floor and four sides), and into a z cylinder, and come to rest: no NaN;
the kinetic energy at the end is below 1e-4 of its peak; while falling no rod sinks into the
floor deeper than the elastic estimate v sqrt(m/k_n) of the fastest drop; at rest no rod
surface is more than 0.1 mm (2.5 % of r) beyond any wall (the sphere walls of LAMMPS let
84-99 % of the rods sink by more than 1 mm, the deepest by l/2); the floor carries the weight
to 5 % (the rest hangs on the side walls by friction); no two rods overlap by more than 5 % of
r; the rods lie mostly flat (Q_zz < -0.2); tools/dem_profile.py gives a packing fraction
between 0.45 and 0.65 in the lowest slabs."""
import os
import subprocess
import sys

import numpy as np

try:  # the profile plot needs matplotlib; the sid CI root has none
    import matplotlib  # noqa: F401
    HAVE_MPL = True
except ImportError:
    HAVE_MPL = False

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import spherocyl_testlib as tl  # noqa: E402
from hcs.datafile import quat_to_axis, segment_distance  # noqa: E402

EXAMPLE = os.path.join(tl.ROOT, "examples", "dem", "in.settle")
PROFILE = os.path.join(tl.ROOT, "tools", "dem_profile.py")
D, L, RHO, KN, G = 0.008, 0.016, 2600.0, 1.0e4, 9.81


def thermo(out):
    block = tl.lammpslog.parse_thermo(out.splitlines())[0]
    return list(block), np.stack(list(block.values()), axis=1)


def check_case(args, c, container):
    name = f"in.settle.{container}"
    out = tl.run_script(args, open(EXAMPLE).read(), name,
                        variables={"container": container, "prefix": f"settle_{container}"}).out
    cols, t = thermo(out)
    col = lambda k: t[:, cols.index(k)]
    c.check(bool(np.all(np.isfinite(t))), f"{container}: thermo output finite")
    ke = col("KinEng")
    c.check(ke[-1] < 1e-4 * ke.max(),
            f"{container}: kinetic energy at the end {ke[-1]:.2e} J < 1e-4 of its peak "
            f"{ke.max():.3f} J")
    m = RHO * (np.pi * (D / 2) ** 2 * L + 4.0 / 3.0 * np.pi * (D / 2) ** 3)
    vmax = np.sqrt(2 * G * col("c_ztop")[0])
    bound = vmax * np.sqrt(m / KN)
    deepest = -col("c_zlow").min()
    c.check(deepest < bound, f"{container}: deepest sinking into the floor while falling "
                             f"{deepest * 1e3:.3f} mm (every 1000 steps) < v sqrt(m/k_n) = "
                             f"{bound * 1e3:.3f} mm at v = {vmax:.2f} m/s")
    wz, weight = col("v_wz")[-1], col("v_weight")[-1]
    c.check(abs(wz / weight - 1.0) < 0.05,
            f"{container}: the floor carries {wz:.3f} N of the weight {weight:.3f} N")
    qzz = float(out.split("Q_zz")[1].split()[0])
    c.check(qzz < -0.2, f"{container}: rods lie mostly flat: Q_zz = {qzz:.3f} (all flat: -0.5)")

    d = tl.lammpsdump.read_last(os.path.join(args.workdir, f"settle_{container}.final")).columns()
    x = np.stack([d["x"], d["y"], d["z"]], axis=1)
    a = quat_to_axis(np.stack([d["quatw"], d["quati"], d["quatj"], d["quatk"]], axis=1))
    seg = d["length"][:, None] * a
    r = d["radius"]
    ends = np.concatenate([x - 0.5 * seg, x + 0.5 * seg])
    rr = np.concatenate([r, r])
    beyond = -(ends[:, 2] - rr)                                  # below the floor
    if container == "box":
        beyond = np.maximum(beyond, np.abs(ends[:, 0]) + rr - 0.1)
        beyond = np.maximum(beyond, np.abs(ends[:, 1]) + rr - 0.1)
    else:
        beyond = np.maximum(beyond, np.hypot(ends[:, 0], ends[:, 1]) + rr - 0.1)
    worst = float(beyond.max())
    sunk = float(np.mean((-(np.minimum(ends[:len(r), 2], ends[len(r):, 2]) - r)) > 1e-3))
    c.check(worst < 1e-4, f"{container}: at rest no rod surface beyond a wall by more than "
                          f"0.1 mm (largest {worst * 1e3:.4f} mm); rods sunk > 1 mm: "
                          f"{100 * sunk:.0f} %")
    gap_min = 0.0
    for i in range(len(r)):
        n = len(r)
        dist = segment_distance(np.repeat((x[i] - 0.5 * seg[i])[None, :], n, 0),
                                np.repeat(seg[i][None, :], n, 0), x - 0.5 * seg, seg)
        gap = dist - (r[i] + r)
        gap[i] = 1.0
        gap_min = min(gap_min, float(gap.min()))
    c.check(gap_min > -0.05 * D / 2, f"{container}: deepest overlap between rods at rest "
                                     f"{-gap_min:.2e} m (< 5 % of r)")

    prof = [f"settle_{container}.final"]
    if container == "cylinder":
        prof += ["--container", "cylinder", "--radius", "0.1"]
    p = subprocess.run([sys.executable, PROFILE] + prof + ["-o", f"profile_{container}.png"],
                       cwd=args.workdir, capture_output=True, text=True)
    rows = [l.split() for l in p.stdout.splitlines()[1:] if l and l[0].isdigit()]
    phi = [float(w[1]) for w in rows[:2]]
    png = os.path.join(args.workdir, f"profile_{container}.png")
    c.check(p.returncode == 0 and all(0.45 < v < 0.65 for v in phi) and
            (os.path.exists(png) or not HAVE_MPL),
            f"{container}: dem_profile.py: packing fraction of the two lowest slabs "
            f"{', '.join(f'{v:.3f}' for v in phi)}")
    print(p.stdout)


def main():
    args = tl.parse_args()
    c = tl.Checks()
    for container in ("box", "cylinder"):
        check_case(args, c, container)
    c.exit()


if __name__ == "__main__":
    main()
