#!/usr/bin/python3
# ctest-label: mpi
"""fix nve/fincham on 1, 2 and 4 MPI ranks, and across write_restart / read_restart.

A: a rotation-only gas (no pair style: ballistic translation, free precession of every rod)
   on 1, 2, 4 ranks: the same trajectory to 1e-8 over 1000 steps while atoms migrate between
   subdomains (the fix's staggered body-frame omega travels with them).
B: the same with pair_style spherocyl/hooke (elastic contacts, torques), if it is built.
C: 1000 steps on 2 ranks against 500 steps + write_restart, then read_restart in a new
   process (2 ranks, and 4 ranks) + 500 steps: equal per atom to 1e-10 (same ranks) and to
   1e-8 (4 ranks). Not bit for bit: the restarted run builds its neighbor lists at step 500,
   so the contact forces are summed in another order, and this colliding gas amplifies that
   roundoff (measured 5e-14 and 2e-12 after 500 steps with two roundings of the moments of
   inertia).
D: ranks that start empty: 8 rods in the first quarter of the box, moving in +x, on 4 ranks
   in a 4 x 1 x 1 grid; the ranks they reach take up their leap-frog state: the same
   trajectory as on 1 rank to 1e-8.
Exit 0 pass, 1 fail, 77 skip (no mpirun).
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import spherocyl_testlib as tl  # noqa: E402

NSIDE = 6                 # 216 rods
BOX = 0.40                # m, lattice spacing 6.7 cm > rod length 5.2 cm
DIAM, LEN, RHO = 1.737526e-2, 3.475052e-2, 2600.0
DT = 2.243721e-4 / 50.0   # the paper's t_c / 50
COLS = "id xu yu zu vx vy vz omegax omegay omegaz c_q[1] c_q[2] c_q[3] c_q[4]"


def write_rods(path, title, rods):
    """a data file of rods (x, quaternion, v, omega) in the cubic box of edge BOX"""
    lines = [title, "", f"{len(rods)} atoms", "1 atom types", "",
             f"0 {BOX} xlo xhi", f"0 {BOX} ylo yhi", f"0 {BOX} zlo zhi", "", "Atoms # spherocyl", ""]
    vel = ["", "Velocities", ""]
    for n, (x, q, v, w) in enumerate(rods, start=1):
        lines.append(f"{n} 1 {DIAM!r} {LEN!r} {RHO!r} {x[0]!r} {x[1]!r} {x[2]!r} "
                     + " ".join(repr(float(c)) for c in q))
        vel.append(f"{n} " + " ".join(repr(float(c)) for c in np.concatenate([v, w])))
    with open(path, "w") as f:
        f.write("\n".join(lines + vel) + "\n")


def unit_quaternion(rng):
    q = rng.normal(size=4)
    return q / np.linalg.norm(q)


def write_data(path, rng):
    a = BOX / NSIDE
    rods = []
    for i in range(NSIDE):
        for j in range(NSIDE):
            for k in range(NSIDE):
                q = unit_quaternion(rng)
                x = ((i + 0.5) * a, (j + 0.5) * a, (k + 0.5) * a)
                v = rng.normal(0.0, 10.0, 3)       # m/s: atoms cross subdomains in 1000 steps
                w = rng.normal(0.0, 600.0, 3)      # rad/s, about equipartition with v
                rods.append((x, q, v, w))
    write_rods(path, "fix nve/fincham MPI test", rods)


def write_data_corner(path, rng):
    """8 rods in x < BOX / 4 moving in +x at about 30 m/s: on 4 ranks of a 4 x 1 x 1 grid,
    ranks 1 to 3 have no atoms at the start and receive them during the run"""
    rods = []
    for n in range(1, 9):
        q = unit_quaternion(rng)
        x = (0.04 + 0.004 * n, 0.05 * n - 0.025, 0.2)
        v = (30.0 + 2.0 * n, 0.0, 0.0)
        w = rng.normal(0.0, 600.0, 3)
        rods.append((x, q, v, w))
    write_rods(path, "fix nve/fincham MPI test, empty ranks", rods)


def header(data, pair):
    s = ["units si", "atom_style spherocyl", "atom_modify map array", "comm_modify vel yes",
         f"read_data {data}"]
    s += pair_lines(pair)
    return s


def pair_lines(pair):
    if pair:
        return ["pair_style spherocyl/hooke", "pair_coeff * * kn 2.8e6 en 1.0",
                "neighbor 0.005 bin", "neigh_modify every 1 delay 0 check yes"]
    return ["neighbor 0.005 bin", "neigh_modify every 1 delay 0 check yes",
            "comm_modify cutoff 0.06"]


def body(steps, dump):
    return ["fix integ all nve/fincham", f"timestep {DT!r}",
            "compute q all property/atom quatw quati quatj quatk",
            f"dump d all custom {steps} {dump} {COLS} proc",
            "dump_modify d sort id format float %20.15g", "thermo 100", f"run {steps}"]


def run(args, workdir, name, lines, np_):
    inp = os.path.join(workdir, f"in.{name}")
    with open(inp, "w") as f:
        f.write("\n".join(lines) + "\n")
    tl.run_lmp(args.lmp, inp, workdir, log=os.path.join(workdir, f"log.{name}"), nprocs=np_,
               mpirun=args.mpirun, always_mpirun=True, timeout=300)


def snapshots(path):
    """every snapshot as an array sorted by id: the COLS columns, then proc"""
    return [s.data for s in tl.lammpsdump.read_snapshots(path)]


def max_diff(a, b):
    assert a.shape == b.shape
    assert np.array_equal(a[:, 0], b[:, 0])
    scale = np.array([1.0] + [1.0] * 3 + [10.0] * 3 + [600.0] * 3 + [1.0] * 4)
    return float(np.max(np.abs(a[:, :14] - b[:, :14]) / scale))


def main():
    args = tl.parse_args()
    tl.require_mpirun(args)
    wd = args.workdir
    data = os.path.join(wd, "gas.data")
    write_data(data, np.random.default_rng(20161))
    failures = []

    cases = [("rot", False)]
    if tl.has_style(args.lmp, "pair", "spherocyl/hooke"):
        cases.append(("pair", True))
    else:
        print("B skipped: pair_style spherocyl/hooke is not built")

    finals = {}
    for tag, pair in cases:
        ref = None
        for nproc in (1, 2, 4):
            name = f"{tag}.np{nproc}"
            run(args, wd, name, header(data, pair) + body(1000, f"dump.{name}"), nproc)
            snaps = snapshots(os.path.join(wd, f"dump.{name}"))
            start, end = snaps[0], snaps[-1]
            if nproc == 4:
                moved = int(np.sum(start[:, 14] != end[:, 14]))
                print(f"{tag}: {moved} of {len(end)} atoms changed rank on 4 ranks")
                if moved < 10:
                    failures.append(f"{tag}: only {moved} atoms migrated")
            if ref is None:
                ref = end
                finals[tag] = end
                # the run must have done something: rods rotated and moved
                dq = float(np.max(np.abs(end[:, 10:14] - start[:, 10:14])))
                if dq < 0.1:
                    failures.append(f"{tag}: quaternions barely changed ({dq})")
                continue
            d = max_diff(ref, end)
            print(f"{tag}: 1 vs {nproc} ranks, max scaled difference after 1000 steps {d:.3e}")
            if not d <= 1e-8:
                failures.append(f"{tag}: 1 vs {nproc} ranks differ by {d:.3e}")

    if "pair" in finals:
        d = max_diff(finals["rot"], finals["pair"])
        print(f"contacts changed the trajectory by {d:.3e} (scaled)")
        if d < 1e-3:
            failures.append("the pair case had no collisions")

    # C: restart continuity
    tag, pair = cases[-1]
    run(args, wd, "full", header(data, pair) + body(1000, "dump.full"), 2)
    restart = os.path.join(wd, "half.restart")
    run(args, wd, "half", header(data, pair) + body(500, "dump.half")
        + [f"write_restart {restart}"], 2)
    full = snapshots(os.path.join(wd, "dump.full"))[-1]
    for nproc, tol in ((2, 1e-10), (4, 1e-8)):
        name = f"cont.np{nproc}"
        lines = [f"read_restart {restart}", "comm_modify vel yes"] + pair_lines(pair)
        lines += body(500, f"dump.{name}")
        run(args, wd, name, lines, nproc)
        cont = snapshots(os.path.join(wd, f"dump.{name}"))[-1]
        d = max_diff(full, cont)
        print(f"restart ({tag}): 1000 steps vs 500 + restart + 500 on {nproc} ranks: {d:.3e}")
        if not d <= tol:
            failures.append(f"restart on {nproc} ranks differs by {d:.3e} > {tol}")

    # D: ranks without atoms at the start
    corner = os.path.join(wd, "corner.data")
    write_data_corner(corner, np.random.default_rng(20162))
    ends = {}
    for nproc in (1, 4):
        name = f"empty.np{nproc}"
        lines = [f"processors {nproc} 1 1"] + header(corner, False) + body(1000, f"dump.{name}")
        run(args, wd, name, lines, nproc)
        snaps = snapshots(os.path.join(wd, f"dump.{name}"))
        ends[nproc] = snaps[-1]
        if nproc == 4:
            ranks = sorted(set(int(p) for p in snaps[-1][:, 14]))
            print(f"empty ranks: the rods end on ranks {ranks} (all on rank 0 at the start)")
            if not (set(int(p) for p in snaps[0][:, 14]) == {0} and max(ranks) >= 2):
                failures.append(f"empty ranks: the rods did not reach the empty ranks ({ranks})")
    d = max_diff(ends[1], ends[4])
    print(f"empty ranks: 1 vs 4 ranks, max scaled difference after 1000 steps {d:.3e}")
    if not d <= 1e-8:
        failures.append(f"empty ranks: 1 vs 4 ranks differ by {d:.3e}")

    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
