#!/usr/bin/python3
# ctest-label: mpi
"""atom_style spherocyl on 1, 2 and 4 MPI ranks: after atoms migrate between subdomains
(translation with core fix nve, periodic box), per-atom data (position, velocity, angular
velocity, quaternion, radius, length, mass) is the same; write_data from 4 ranks reads back
identically on 1 rank."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import spherocyl_testlib as tl  # noqa: E402

# The random start is made once on one rank (atom-style random variables depend on ranks).
MAKE = """
units si
atom_style spherocyl
boundary p p p
region box block 0 1 0 1 0 1
create_box 2 box
create_atoms 1 random 200 12345 NULL
create_atoms 2 random 100 54321 NULL
group t1 type 1
group t2 type 2
spherocyl/set t1 diameter 0.02 length 0.05 density 2600 quat/random 4321
spherocyl/set t2 diameter 0.03 length 0.0 density 1000
variable vx atom normal(0,0.5,444)
variable vy atom normal(0,0.5,555)
variable vz atom normal(0,0.5,666)
velocity all set v_vx v_vy v_vz
variable wx atom normal(0,3,111)
variable wy atom normal(0,3,222)
variable wz atom normal(0,3,333)
set group all omega v_wx v_wy v_wz
write_data data.start
"""

SCRIPT = """
units si
atom_style spherocyl
atom_modify map array sort 50 0.0
boundary p p p
read_data data.start
compute p all property/atom quatw quati quatj quatk length density radius mass
compute dsp all displace/atom
compute dmax all reduce max c_dsp[4]
fix 1 all nve
timestep 0.002
thermo_style custom step c_dmax
thermo 1000
run 1000
print "MAXDISP $(c_dmax)"
dump d all custom 1 dump.${tag} id x y z vx vy vz omegax omegay omegaz &
     c_p[1] c_p[2] c_p[3] c_p[4] c_p[5] c_p[6] c_p[7] c_p[8]
dump_modify d format float %20.15g sort id
run 0
write_data data.${tag}
"""

READBACK = """
units si
atom_style spherocyl
atom_modify map array
read_data data.4
compute p all property/atom quatw quati quatj quatk length density radius mass
dump d all custom 1 dump.readback id x y z vx vy vz omegax omegay omegaz &
     c_p[1] c_p[2] c_p[3] c_p[4] c_p[5] c_p[6] c_p[7] c_p[8]
dump_modify d format float %20.15g sort id
run 0
"""


def read(args, name):
    return tl.lammpsdump.read_last(os.path.join(args.workdir, name)).columns()


def main():
    args = tl.parse_args()
    c = tl.Checks()
    dumps = {}
    tl.run_script(args, MAKE, "in.make")
    for n in (1, 2, 4):
        out = tl.run_script(args, SCRIPT.replace("${tag}", str(n)), f"in.mpi{n}", nprocs=n).out
        dumps[n] = read(args, f"dump.{n}")
        c.check(len(dumps[n]["id"]) == 300, f"{n} ranks keep all 300 atoms")
        disp = float(out.split("MAXDISP")[1].split()[0])
        c.check(disp > 0.5, f"{n} ranks: atoms moved up to {disp:.2f} box lengths (migration)")
    for n in (2, 4):
        d = tl.max_rel_diff(dumps[1], dumps[n])
        c.check(d < 1e-12, f"1 vs {n} ranks per-atom data agree (max rel diff {d:.2e})")
    tl.run_script(args, READBACK, "in.readback")
    back = read(args, "dump.readback")
    d = tl.max_rel_diff(dumps[4], back)
    c.check(d < 1e-14, f"write_data on 4 ranks -> read_data on 1 rank identical (max rel diff {d:.2e})")
    c.exit()


if __name__ == "__main__":
    main()
