#!/usr/bin/python3
# ctest-label: mpi
"""spherocyl/create, compute spherocyl/order and fix spherocyl/shape on 1, 2 and 4 MPI ranks:
the created rods (IDs, positions, orientations, shape, mass) are identical bit for bit, S and
the director agree to rounding (1e-12; sums over ranks), the too-dense error names the same count, fix pour + fix
spherocyl/shape give the same rods on 1 and 2 ranks; spherocyl/create time grows about linearly
with N (binning), not as N^2."""
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import spherocyl_testlib as tl  # noqa: E402

# atoms already there: a data file written once on one rank
MAKE = """
units si
atom_style spherocyl
boundary p p f
region box block 0 0.4 0 0.4 0 0.6
create_box 2 box
create_atoms 2 random 200 99 NULL
group sph type 2
spherocyl/set sph diameter 0.03 length 0 density 1000
write_data data.start
"""

CREATE = """
units si
atom_style spherocyl
atom_modify map array
boundary p p f
read_data data.start
region lower block INF INF INF INF 0 0.3
spherocyl/create 800 type 1 region lower seed 4711 diameter 0.017 length 0.035 density 2600
spherocyl/create 500 type 1 region NULL seed 4713 diameter 0.01 length 0.05 density 2600 &
    orient axis 0.3 0 1
compute q all property/atom quatw quati quatj quatk length
compute o all spherocyl/order
thermo_style custom step atoms c_o[1] c_o[2] c_o[3] c_o[4] c_o[5] c_o[6] c_o[7] c_o[8] c_o[11]
thermo_modify format float %.17g
dump d all custom 1 dump.create.${n} id type x y z c_q[1] c_q[2] c_q[3] c_q[4] c_q[5] radius mass
dump_modify d format float %.17g sort id
run 0
"""

DENSE = """
units si
atom_style spherocyl
boundary p p p
region box block 0 0.1 0 0.1 0 0.1
create_box 1 box
spherocyl/create 2000 type 1 region NULL seed 1 diameter 0.01 length 0.03 density 2600 maxtries 50
"""

POUR = """
units si
atom_style spherocyl
atom_modify map array
comm_modify vel yes
boundary p p f
region box block 0 0.3 0 0.3 0 0.6
create_box 2 box
lattice sc 0.02
region floor block INF INF INF INF 0 0.005 units box
create_atoms 2 region floor
group floor type 2
spherocyl/set floor diameter 0.02 length 0 density 2600
region low block 0.05 0.25 0.05 0.25 0.03 0.1 units box
region ins block 0.03 0.27 0.03 0.27 0.40 0.55 units box
spherocyl/create 1 type 1 region low seed 5 diameter 0.017 length 0.035 density 2600
group rods type 1
pair_style spherocyl/hooke
pair_coeff * * kn 2.8e6 en 0.88
fix g rods gravity 9.81 vector 0 0 -1
fix pour rods pour 60 1 4711 region ins diam one 0.052 vol 0.3 100
fix shape rods spherocyl/shape type 1 diameter 0.017 length 0.035 density 2600 seed 99
fix 1 rods nve
timestep 2e-5
compute q all property/atom quatw quati quatj quatk length
thermo_style custom step atoms f_shape
run 8800
dump d all custom 1 dump.pour.${n} id type x y z c_q[1] c_q[2] c_q[3] c_q[4] c_q[5] radius mass
dump_modify d format float %.17g sort id
run 0 post no
"""

SCALING = """
units si
atom_style spherocyl
boundary p p p
region box block 0 ${box} 0 ${box} 0 ${box}
create_box 1 box
spherocyl/create ${nrods} type 1 region NULL seed 7 diameter 0.01 length 0.03 density 2600
"""


def thermo_row(out):
    """The first thermo row of a run's screen output."""
    blocks = tl.lammpslog.parse_thermo(out.splitlines())
    if not blocks:
        raise RuntimeError("no thermo output")
    return [float(col[0]) for col in blocks[0].values()]


def create_time(args, nrods, box, reps=3):
    best = None
    for r in range(reps):
        out = tl.run_script(args, SCALING, "in.scaling",
                            variables={"nrods": nrods, "box": box}).out
        t = float(re.search(r"spherocyl/create CPU = ([0-9.]+) seconds", out).group(1))
        best = t if best is None else min(best, t)
    return best


def main():
    args = tl.parse_args()
    c = tl.Checks()
    tl.run_script(args, MAKE, "in.make")

    text, rows = {}, {}
    for n in (1, 2, 4):
        out = tl.run_script(args, CREATE.replace("${n}", str(n)), f"in.create{n}", nprocs=n).out
        with open(os.path.join(args.workdir, f"dump.create.{n}")) as f:
            text[n] = f.read()
        rows[n] = thermo_row(out)
        c.check(int(rows[n][1]) == 1500, f"{n} ranks: 200 + 800 + 500 atoms")
    for n in (2, 4):
        c.check(text[n] == text[1], f"spherocyl/create on {n} ranks: the dump (%.17g) is "
                                    f"identical to 1 rank")
        # the sums over ranks add in another order: agreement to rounding, not bits
        d = max(abs(a - b) for a, b in zip(rows[1][2:], rows[n][2:]))
        c.check(d < 1e-12, f"compute spherocyl/order on {n} ranks: S, director, Q agree with "
                           f"1 rank (max diff {d:.1e}); S = {rows[n][2]:.6f}")

    placed = {}
    for n in (1, 2):
        out = tl.run_script(args, DENSE, f"in.dense{n}", nprocs=n, check=False).out
        m = re.search(r"placed only ([0-9]+) of 2000 rods", out)
        placed[n] = int(m.group(1)) if m else None
    c.check(placed[1] is not None and placed[1] == placed[2],
            f"too dense: 1 and 2 ranks stop with the same count (placed only {placed[1]} / "
            f"{placed[2]} of 2000)")

    pour = {}
    for n in (1, 2):
        tl.run_script(args, POUR.replace("${n}", str(n)), f"in.pour{n}", nprocs=n)
        pour[n] = tl.lammpsdump.read_last(os.path.join(args.workdir, f"dump.pour.{n}")).columns()
        new = pour[n]["id"] > 226
        c.check(int(new.sum()) == 60 and all(pour[n]["c_q[5]"][new] == 0.035),
                f"fix pour + spherocyl/shape on {n} ranks: 60 rods of length 0.035")
    same = {k: pour[2][k] for k in ("c_q[1]", "c_q[2]", "c_q[3]", "c_q[4]", "c_q[5]", "radius",
                                    "mass")}
    ref = {k: pour[1][k] for k in same}
    d = tl.max_rel_diff(ref, same, floor=1e-300)
    c.check(d == 0.0, f"poured rods: shape, mass, orientation on 2 ranks identical to 1 rank "
                      f"(max rel diff {d:.1e})")
    dx = tl.max_rel_diff({k: pour[1][k] for k in ("x", "y", "z")},
                      {k: pour[2][k] for k in ("x", "y", "z")})
    c.check(dx < 1e-10, f"poured rods: positions on 2 ranks agree with 1 rank ({dx:.1e})")

    # same packing fraction 0.12, N and 8 N rods (box edges 0.39 and 0.78): linear cost is 8x, N^2 would be 64x
    t1 = create_time(args, 2500, 0.39)
    t8 = create_time(args, 20000, 0.78)
    c.check(t8 < 25.0 * max(t1, 0.01),
            f"spherocyl/create: 2500 rods {t1:.3f} s, 20000 rods {t8:.3f} s (ratio "
            f"{t8 / max(t1, 1e-9):.1f}; linear 8, quadratic 64)")
    c.exit()


if __name__ == "__main__":
    main()
