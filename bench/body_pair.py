"""Two-rod collisions with LAMMPS BODY rounded/polyhedron rods (xi = 3, the benchmark's
contact mapping): a crossed (side-on-side) collision, whose closest points lie inside both
edges, and a T-shaped (end-on-side) collision, whose closest point is a rod end.
Used by run_bench.py to document what the BODY peer does; prints one line per case."""

import os
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import gas  # noqa: E402  (also puts tools/ on the path)
from hcs import lammpslog  # noqa: E402

INPUT = """units si
boundary p p p
comm_modify vel yes
atom_style body rounded/polyhedron 1 2
atom_modify map array
read_data {data}
pair_style body/rounded/polyhedron {cn} 0.0 0.0 1.0 0.0
pair_coeff * * {kn} 0.0
fix 1 all nve/body
neighbor 0.003 bin
timestep {dt}
variable vz1 equal vz[1]
variable vz2 equal vz[2]
variable dz equal z[2]-z[1]
thermo_style custom step ke v_vz1 v_vz2 v_dz
thermo {steps}
run {steps}
"""


def write_pair(path, axis2, z2, vrel=1.0):
    r, l = gas.rod_geometry(3.0)
    ip, ia = gas.rod_inertia(r, l)
    with open(path, "w") as f:
        f.write("two BODY rods (bench/body_pair.py)\n\n2 atoms\n2 bodies\n1 atom types\n\n"
                "-0.5 0.5 xlo xhi\n-0.5 0.5 ylo yhi\n-0.5 0.5 zlo zhi\n\nAtoms\n\n")
        f.write(f"1 1 1 {gas.MASS!r} 0 0 0\n2 1 1 {gas.MASS!r} 0 0 {z2!r}\n\nBodies\n\n")
        for i, u in ((1, np.array([1.0, 0, 0])), (2, np.array(axis2, dtype=float))):
            it = ip * np.eye(3) + (ia - ip) * np.outer(u, u)
            h = l / 2 * u
            f.write(f"{i} 3 13\n2 1 0\n{it[0, 0]!r} {it[1, 1]!r} {it[2, 2]!r} {it[0, 1]!r} "
                    f"{it[0, 2]!r} {it[1, 2]!r}\n{-h[0]!r} {-h[1]!r} {-h[2]!r}\n"
                    f"{h[0]!r} {h[1]!r} {h[2]!r}\n{2 * r!r}\n")
        f.write(f"\nVelocities\n\n1 0 0 {vrel / 2!r} 0 0 0\n2 0 0 {-vrel / 2!r} 0 0 0\n")


def run(lmp, workdir, name, axis2, z2, steps):
    data = os.path.join(workdir, f"body_pair_{name}.data")
    inp = os.path.join(workdir, f"in.body_pair_{name}")
    write_pair(data, axis2, z2)
    with open(inp, "w") as f:
        f.write(INPUT.format(data=data, cn=repr(gas.gamma_n_kg_per_s()), kn=gas.KN,
                             dt=repr(gas.DT), steps=steps))
    out = subprocess.run([lmp, "-in", inp, "-log", "none", "-echo", "none"],
                         capture_output=True, text=True, cwd=workdir).stdout
    th = lammpslog.parse_thermo(out.splitlines())[-1]
    v1, v2, dz = th["v_vz1"], th["v_vz2"], th["v_dz"]
    return (v2[-1] - v1[-1]) / (v1[0] - v2[0]), dz[0], dz[-1]


def checks(lmp, workdir):
    """[(description, result)] for the crossed and the T-shaped collision."""
    r, l = gas.rod_geometry(3.0)
    out = []
    # crossed rods: 2 mm surface gap, 1 m/s approach, 2000 steps = 9 mm of travel
    e, dz0, dz1 = run(lmp, workdir, "crossed", (0, 1, 0), 2 * r + 0.002, 2000)
    out.append(("crossed rods (side on side), e_n = 0.88",
                f"restitution {e:.4f}, centre distance {dz0 * 1e3:.2f} -> {dz1 * 1e3:.2f} mm"))
    # T: rod 2 along z, its lower cap 2 mm above rod 1's side; 6000 steps = 27 mm of travel
    z2 = l / 2 + 2 * r + 0.002
    e, dz0, dz1 = run(lmp, workdir, "tee", (0, 0, 1), z2, 6000)
    out.append(("T-shaped (rod end on side), e_n = 0.88",
                f"restitution {e:.4f}, centre distance {dz0 * 1e3:.2f} -> {dz1 * 1e3:.2f} mm "
                f"(contact at {(l / 2 + 2 * r) * 1e3:.2f} mm)"
                + ("; no contact force: the rods passed through each other" if e < 0 else "")))
    return out


if __name__ == "__main__":
    import tempfile
    lmp = sys.argv[1] if len(sys.argv) > 1 else "build/lmp"
    with tempfile.TemporaryDirectory() as d:
        for what, res in checks(os.path.abspath(lmp), d):
            print(f"{what}: {res}")
