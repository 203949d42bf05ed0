#!/usr/bin/python3
# ctest-label: mpi
"""fix wall/spherocyl on 1, 2 and 4 MPI ranks (processors 1 1 1, 2 1 1, 2 2 1).

A: 40 rods that do not touch each other (no pair style) fall onto a floor, slide and roll on
   it with friction and bounce off side walls, crossing the subdomain boundaries: the tangential
   springs (per-atom data of the fix) must migrate with the rods. Planes, the z cylinder and a
   region wall (sphere, inside): the final dump (%.17g) is identical, character for character,
   on 1, 2 and 4 ranks; the total force on the walls (f_ID[1..3], summed over ranks) agrees to
   rounding.
B: the same rods with pair spherocyl/hooke (friction) and plane walls: per-atom agreement to
   1e-9 (forces between rods add up in another order on other rank counts).
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import spherocyl_testlib as tl  # noqa: E402


def read_dump(path):
    return tl.lammpsdump.read_last(path).columns()


SCRIPT = """
units si
atom_style spherocyl
atom_modify map array
comm_modify vel yes
boundary f f f
processors {grid}
region b block -0.05 0.05 -0.05 0.05 0 0.1
create_box 1 b
region fill sphere 0 0 0.045 0.04
spherocyl/create 40 type 1 region fill seed 5 diameter 0.008 length 0.016 density 2600
# velocities from the atom ID: the same on any number of ranks
variable vx atom 0.4*sin(1.7*id)
variable vy atom 0.4*cos(2.3*id)
variable wz atom 30*sin(0.9*id)
velocity all set v_vx v_vy -0.2
set group all omega 0 0 v_wz
{pair}
neighbor 0.002 bin
fix grav all gravity 9.81 vector 0 0 -1
fix integ all nve/fincham
{walls}
timestep 2e-5
thermo_style custom step ke {forces}
thermo_modify format float %.17g lost error
thermo 1000
write_dump all custom start.{name}.{n} id x y z modify sort id
run {steps}
compute q all property/atom quatw quati quatj quatk
dump d all custom 1 dump.{name}.{n} id x y z vx vy vz omegax omegay omegaz c_q[1] c_q[2] c_q[3] c_q[4]
dump_modify d format float %.17g sort id
run 0 post no
"""

COEF = "kn 1e4 en 0.5 kt 3e3 mu 0.4"
WALLS = {
    "planes": (["fix w all wall/spherocyl %s zplane 0 NULL" % COEF,
                "fix wx all wall/spherocyl %s xplane -0.05 0.05" % COEF,
                "fix wy all wall/spherocyl %s yplane -0.05 0.05" % COEF], ["w", "wx", "wy"]),
    "zcylinder": (["fix w all wall/spherocyl %s zplane 0 NULL" % COEF,
                   "fix wc all wall/spherocyl %s zcylinder 0.05" % COEF], ["w", "wc"]),
    "region": (["region bowl sphere 0 0 0.05 0.05",
                "fix w all wall/spherocyl %s region bowl" % COEF], ["w"]),
}
GRIDS = {1: "1 1 1", 2: "2 1 1", 4: "2 2 1"}


def run_case(args, name, walls, ids, n, pair, steps):
    forces = " ".join("f_%s[%d]" % (i, k) for i in ids for k in (1, 2, 3, 4))
    pair_text = ("pair_style spherocyl/hooke\npair_coeff * * " + COEF) if pair else "pair_style none"
    script = SCRIPT.format(grid=GRIDS[n], pair=pair_text, walls="\n".join(walls),
                           forces=forces, steps=steps, name=name, n=n)
    out = tl.run_script(args, script, "in.%s.%d" % (name, n), nprocs=n).out
    with open(os.path.join(args.workdir, "dump.%s.%d" % (name, n))) as f:
        text = f.read()
    rows = [l.split() for l in out.splitlines()]
    thermo = [r for r in rows if len(r) == 2 + 4 * len(ids) and r[0] == str(steps)]
    return text, [float(w) for w in thermo[-1]]


def main():
    args = tl.parse_args()
    c = tl.Checks()
    for name, (walls, ids) in WALLS.items():
        text, thermo = {}, {}
        for n in (1, 2, 4):
            text[n], thermo[n] = run_case(args, name, walls, ids, n, False, 15000)
        nc = sum(thermo[1][2 + 4 * k + 3] for k in range(len(ids)))
        c.check(nc >= 20, f"{name}: {nc:.0f} rod-wall contacts at the end (rods on the walls)")
        # rods that moved to another subdomain of the 2 x 2 grid (quadrant of x, y)
        a = read_dump(os.path.join(args.workdir, "start.%s.4" % name))
        b = read_dump(os.path.join(args.workdir, "dump.%s.4" % name))
        moved = int(np.sum((np.sign(a["x"]) != np.sign(b["x"])) | (np.sign(a["y"]) != np.sign(b["y"]))))
        c.check(moved >= 5, f"{name}: {moved} of 40 rods changed subdomain on 4 ranks")
        for n in (2, 4):
            c.check(text[n] == text[1], f"{name}: final dump on {n} ranks identical to 1 rank")
            force_cols = [2 + 4 * k + m for k in range(len(ids)) for m in range(3)]
            f1 = np.array([thermo[1][j] for j in force_cols])
            fn = np.array([thermo[n][j] for j in force_cols])
            scale = np.abs(f1).max()
            d = np.abs(fn - f1).max() / scale
            c.check(d < 1e-12, f"{name}: forces on the walls on {n} ranks agree to {d:.1e} "
                               f"(largest component {scale:.3g} N)")

    # interacting rods: the pair forces add up in another order on other rank counts
    dumps = {}
    for n in (1, 2, 4):
        run_case(args, "pile", *WALLS["planes"], n, True, 3000)
        dumps[n] = read_dump(os.path.join(args.workdir, "dump.pile.%d" % n))
    for n in (2, 4):
        dx = max(np.abs(dumps[n][k] - dumps[1][k]).max() for k in ("x", "y", "z")) / 0.1
        vmax = max(np.abs(dumps[1][k]).max() for k in ("vx", "vy", "vz"))
        dv = max(np.abs(dumps[n][k] - dumps[1][k]).max() for k in ("vx", "vy", "vz")) / vmax
        c.check(dx < 1e-9 and dv < 1e-7, f"pile with pair spherocyl/hooke on {n} ranks: "
                                         f"positions to {dx:.1e} of the box, velocities to {dv:.1e}")
    c.exit()


if __name__ == "__main__":
    main()
