#!/usr/bin/python3
# ctest-label: mpi
"""compute hcs/modes gives the same vector and array on 1, 2 and 4 MPI ranks (the grid is
reduced over ranks before the transform)."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import spherocyl_testlib as tl  # noqa: E402

a = tl.parse_args()
script = """units lj
atom_style atomic
boundary p p p
region box block 0 10 0 10 0 10
create_box 1 box
create_atoms 1 random 3000 4711 NULL
mass 1 1.0
velocity all create 1.0 8273 dist gaussian loop geom
variable vx atom vx+0.7*sin(2.0*PI*y/ly)
velocity all set v_vx NULL NULL
compute modes all hcs/modes 12
fix out all ave/time 1 1 1 c_modes[*] mode vector file {out} format " %.15g"
thermo_style custom step c_modes[1] c_modes[2] c_modes[3] c_modes[4]
thermo_modify format float %.15g
run 0
"""
vals = {}
for n in (1, 2, 4):
    out = os.path.join(a.workdir, f"arr.{n}")
    r = tl.run_script(a, script.format(out=out), f"in.modes.{n}", nprocs=n, check=False)
    if "requires FFTW3" in r.out:
        tl.skip("compute hcs/modes built without FFTW3")
    if r.rc != 0:
        print(r.out[-4000:])
        sys.exit(1)
    first_row = [float(col[0]) for col in tl.lammpslog.parse_thermo(r.out.splitlines())[0].values()]
    vec = first_row[1:]
    arr = [float(x) for ln in open(out) if not ln.startswith("#") for x in ln.split()[1:]
           if len(ln.split()) > 2]
    vals[n] = (vec, arr)
c = tl.Checks()
v1, a1 = vals[1]
print("1 rank:", v1)
c.check(v1[1] > 50 and 0.06 < v1[3] < 0.09, "the shear wave is seen (V_perp >> 1, ~7.6 % of the energy)")
for n in (2, 4):
    vn, an = vals[n]
    dv = max(abs(x - y) / max(abs(y), 1e-300) for x, y in zip(vn, v1))
    da = max(abs(x - y) / max(abs(y), 1e-12) for x, y in zip(an, a1))
    c.check(len(an) == len(a1) and dv < 1e-9 and da < 1e-9,
            f"{n} ranks: vector and array equal to 1 rank (rel. diff {dv:.1e}, {da:.1e})")
c.exit()
