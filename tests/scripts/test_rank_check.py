#!/usr/bin/python3
# ctest-label: mpi
"""The test library's rank check (spherocyl_testlib.check_ranks, called by run_lmp for every
run on several ranks): a LAMMPS built without MPI under mpirun runs N identical serial copies,
whose results agree with a 1-rank run whatever the code does, so every comparison of ranks
would pass. A real 2-rank run must be accepted; the log of a real 1-rank run, presented as a
2-rank run, must be refused."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import spherocyl_testlib as tl  # noqa: E402

INPUT = """units si
atom_style atomic
region box block 0 1 0 1 0 1
create_box 1 box
create_atoms 1 random 20 4711 NULL
mass 1 1.0
pair_style zero 0.1
pair_coeff * *
velocity all create 1.0 4711 loop geom
fix 1 all nve
run 10
"""

a = tl.parse_args()
tl.require_mpirun(a)
c = tl.Checks()
with open(os.path.join(a.workdir, "in.ranks"), "w") as f:
    f.write(INPUT)
tl.run_lmp(a.lmp, "in.ranks", a.workdir, log="log.np1")
try:
    tl.run_lmp(a.lmp, "in.ranks", a.workdir, log="log.np2", nprocs=2, mpirun=a.mpirun)
    c.check(True, "a 2-rank run of an MPI build passes the rank check")
except RuntimeError as e:
    c.check(False, f"a 2-rank run of an MPI build passes the rank check: {e}")


def refused(log, nprocs, says):
    try:
        tl.check_ranks("", os.path.join(a.workdir, log), nprocs)
    except RuntimeError as e:
        return f"reports [{says}]" in str(e)
    return False


# each real log is read: taken for the other rank count, it is refused
c.check(refused("log.np1", 2, 1), "the 1-rank log, taken for a 2-rank run, is refused")
c.check(refused("log.np2", 1, 2), "the 2-rank log, taken for a 1-rank run, is refused")
c.exit()
