#!/usr/bin/env python3
# ctest-label: mpi
"""pair spherocyl/hooke on 1, 2 and 4 MPI ranks.

A: forces, torques and energy of a periodic box of overlapping rods (friction, damping
   effective, random velocities) with `run 0` agree between rank counts to roundoff.
B: a short frictional run of the same box (core fix nve) agrees between rank counts.
C: a sphere sliding on a long rod across subdomain boundaries (processors N 1 1): its
   tangential spring history must follow the contact when the atoms migrate, so the 1-rank
   and N-rank trajectories agree.
Exit 0 pass, 1 fail, 77 skip (no mpirun).
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import spherocyl_testlib as tl  # noqa: E402


def quat_from_axis(a):
    a = np.asarray(a, float)
    a = a / np.linalg.norm(a)
    if a[2] < -1 + 1e-12:
        return np.array([0.0, 1.0, 0.0, 0.0])
    q = np.array([1.0 + a[2], -a[1], a[0], 0.0])
    return q / np.linalg.norm(q)


def segment_distance(x1, a1, h1, x2, a2, h2, samples=41):
    """Coarse distance of two segments by sampling (only used to limit initial overlaps)."""
    s = np.linspace(-h1, h1, samples)[:, None] * a1 + x1
    t = np.linspace(-h2, h2, samples)[:, None] * a2 + x2
    return np.min(np.linalg.norm(s[:, None, :] - t[None, :, :], axis=2))


def write_data(path, rods, lo, hi):
    with open(path, "w") as f:
        f.write("pair mpi test\n\n%d atoms\n1 atom types\n\n" % len(rods))
        for d in "xyz":
            f.write("%.17g %.17g %slo %shi\n" % (lo, hi, d, d))
        f.write("\nAtoms # spherocyl\n\n")
        for n, r in enumerate(rods, 1):
            q = quat_from_axis(r["axis"])
            f.write("%d 1 %.17g %.17g 2600 %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n"
                    % (n, r["d"], r["l"], *r["x"], *q))
        f.write("\nVelocities\n\n")
        for n, r in enumerate(rods, 1):
            f.write("%d %.17g %.17g %.17g %.17g %.17g %.17g\n" % (n, *r["v"], *r["w"]))


def run_lammps(args, workdir, name, script, nprocs):
    inp = os.path.join(workdir, "in.%s.%d" % (name, nprocs))
    with open(inp, "w") as f:
        f.write(script)
    tl.run_lmp(args.lmp, inp, workdir, log=os.path.join(workdir, "log.%s.%d" % (name, nprocs)),
               nprocs=nprocs, mpirun=args.mpirun, always_mpirun=True, timeout=300)


def box_script(data, steps, dumpfile, newton="on", trim="auto"):
    return f"""units si
newton {newton}
atom_style spherocyl
atom_modify map array
boundary p p p
comm_modify vel yes
read_data {data}
pair_style spherocyl/hooke damping effective neigh_trim {trim}
pair_coeff * * kn 2.8e6 en 0.9 kt 8e5 gammat 5 mu 0.3
neighbor 0.002 bin
neigh_modify delay 0 every 1 check yes
fix 1 all nve
timestep 1e-6
compute cc all contacts/spherocyl
thermo_style custom step pe ke c_cc[2]
thermo_modify format float %.17g
run {steps}
variable pe equal pe
variable onsets equal c_cc[2]
print "PE ${{pe}}"
print "ONSETS ${{onsets}}"
write_dump all custom {dumpfile} id x y z vx vy vz fx fy fz tqx tqy tqz modify sort id format float %.17g
"""


def slide_script(data, dumpfile, procs_line):
    return f"""units si
atom_style spherocyl
atom_modify map array
boundary f f f
comm_modify vel yes
{procs_line}
read_data {data}
pair_style spherocyl/hooke
pair_coeff * * kn 2.8e6 en 0.5 kt 8e5 mu 0.2
neighbor 0.005 bin
neigh_modify delay 0 every 1 check yes
group ball id 2
fix 1 ball nve
fix 2 ball addforce 0 0 -5
timestep 1e-6
compute pl all pair/local p5
compute ft all reduce max c_pl inputs local
thermo_style custom step ke pe c_ft
thermo 1000
variable xb equal x[2]
fix track all print 500 "XB ${{xb}}" file {dumpfile}.track screen no
run 20000
write_dump all custom {dumpfile} id x y z vx vy vz fx fy fz modify sort id format float %.17g
"""


def random_rods(rng, L, n, d, l, vscale, wscale):
    """n rods in a periodic cube of edge L, overlapping by at most 0.1 d, with Gaussian
    velocities and angular velocities of the given scales"""
    rods = []
    while len(rods) < n:
        x = rng.uniform(-L / 2, L / 2, 3)
        a = rng.normal(size=3)
        a /= np.linalg.norm(a)
        ok = True
        for r in rods:
            dx = x - r["x"]
            dx -= L * np.round(dx / L)
            if np.linalg.norm(dx) > l + d + 1e-3:
                continue
            if segment_distance(r["x"] + dx, a, l / 2, r["x"], r["axis"], l / 2) < 0.9 * d:
                ok = False
                break
        if ok:
            rods.append({"x": x, "axis": a, "d": d, "l": l,
                         "v": rng.normal(scale=vscale, size=3),
                         "w": rng.normal(scale=wscale, size=3)})
    return rods


def main():
    args = tl.parse_args()
    tl.require_mpirun(args)
    failures = []

    # --- A and B: a periodic box of rods with limited initial overlaps
    rng = np.random.default_rng(4)
    L, n, d, l = 0.12, 80, 0.012, 0.03
    rods = random_rods(rng, L, n, d, l, 0.5, 30)
    box = os.path.join(args.workdir, "box.data")
    write_data(box, rods, -L / 2, L / 2)

    for steps, label, ftol, xtol in ((0, "A", 1e-11, 0.0), (3000, "B", 1e-7, 1e-10)):
        dumps, pes = {}, {}
        for npr, newton in ((1, "on"), (2, "on"), (4, "on"), (4, "off")):
            key = "%d%s" % (npr, newton)
            dump = os.path.join(args.workdir, "box%s.%s.dump" % (label, key))
            run_lammps(args, args.workdir, "box" + label + newton,
                       box_script(box, steps, dump, newton), npr)
            dumps[key] = tl.lammpsdump.read_last(dump).data
            with open(os.path.join(args.workdir, "log.box%s%s.%d" % (label, newton, npr))) as f:
                pes[key] = float([l for l in f if l.startswith("PE ")][-1].split()[1])
        ref = dumps["1on"]
        fscale = np.max(np.abs(ref[:, 7:10]))
        tscale = np.max(np.abs(ref[:, 10:13]))
        if steps == 0 and fscale < 1.0:
            failures.append("%s: no contacts (max |f| = %g)" % (label, fscale))
        for key in ("2on", "4on", "4off"):
            df = np.max(np.abs(dumps[key][:, 7:10] - ref[:, 7:10])) / fscale
            dt = np.max(np.abs(dumps[key][:, 10:13] - ref[:, 10:13])) / tscale
            dx = np.max(np.abs(dumps[key][:, 1:4] - ref[:, 1:4]))
            dpe = abs(pes[key] - pes["1on"]) / max(abs(pes["1on"]), 1e-300)
            print("%s: %s vs 1 rank: max rel force diff %.3g, torque %.3g, position %.3g m, "
                  "pe %.3g" % (label, key.replace("on", " ranks newton on").replace(
                      "off", " ranks newton off"), df, dt, dx, dpe))
            if df > ftol or dt > ftol or dpe > ftol:
                failures.append("%s: forces/energy differ for %s (%g, %g, %g)"
                                % (label, key, df, dt, dpe))
            if steps > 0 and dx > xtol:
                failures.append("%s: positions differ for %s (%g m)" % (label, key, dx))
        if steps == 0 and not pes["1on"] > 0:
            failures.append("%s: no contact energy" % label)

    # --- D: a sparser box (about two listed pairs per rod), centres slow and rods tumbling
    # fast (ends at about 15 m/s): the trimmed list re-checks all its pairs whenever the
    # common bound of all displacements reaches half the skin; 1, 2 and 4 ranks and the
    # untrimmed list give the same trajectory
    Ls = 0.16
    sbox = os.path.join(args.workdir, "sparse.data")
    write_data(sbox, random_rods(rng, Ls, n, d, l, 0.3, 600), -Ls / 2, Ls / 2)
    dumps, onsets = {}, {}
    for npr, trim in ((1, "yes"), (1, "no"), (2, "yes"), (4, "yes")):
        key = "%d%s" % (npr, trim)
        dump = os.path.join(args.workdir, "sparse.%s.dump" % key)
        run_lammps(args, args.workdir, "sparse" + trim, box_script(sbox, 10000, dump, "on", trim),
                   npr)
        dumps[key] = tl.lammpsdump.read_last(dump).data
        with open(os.path.join(args.workdir, "log.sparse%s.%d" % (trim, npr))) as f:
            onsets[key] = float([x for x in f if x.startswith("ONSETS ")][-1].split()[1])
    ref = dumps["1yes"]
    for key in ("1no", "2yes", "4yes"):
        dx = np.max(np.abs(dumps[key][:, 1:4] - ref[:, 1:4]))
        dv = np.max(np.abs(dumps[key][:, 4:7] - ref[:, 4:7]))
        print("D: %s vs 1 rank trimmed: position diff %.3g m, velocity diff %.3g m/s"
              % (key, dx, dv))
        if dx > 1e-10 or dv > 1e-7:
            failures.append("D: trajectory differs for %s (%g m, %g m/s)" % (key, dx, dv))
    print("D: collisions (contact onsets) %s" % sorted(set(onsets.values())))
    if len(set(onsets.values())) != 1 or min(onsets.values()) < 20:
        failures.append("D: collision counts differ or too few: %s" % onsets)

    # --- C: friction history through migration
    fn, kn = 5.0, 2.8e6
    slide = [
        {"x": np.array([0.0, 0.0, 0.0]), "axis": [1, 0, 0], "d": 0.02, "l": 0.08,
         "v": [0, 0, 0], "w": [0, 0, 0]},
        {"x": np.array([-0.012, 0.0, 0.02 - fn / kn]), "axis": [0, 0, 1], "d": 0.02, "l": 0.0,
         "v": [1.6, 0.0, 0], "w": [0, 0, 0]},
    ]
    sdata = os.path.join(args.workdir, "slide.data")
    write_data(sdata, slide, -0.05, 0.05)
    res = {}
    for npr in (1, 2, 4):
        dump = os.path.join(args.workdir, "slide.%d.dump" % npr)
        procs = "processors %d 1 1" % npr
        run_lammps(args, args.workdir, "slide", slide_script(sdata, dump, procs), npr)
        res[npr] = tl.lammpsdump.read_last(dump).data
    with open(os.path.join(args.workdir, "slide.1.dump.track")) as f:
        xs = [float(l.split()[1]) for l in f if l.startswith("XB")]
    crossed = min(xs) < 0.0 < max(xs)
    print("C: sphere x from %.4f to %.4f m (subdomain boundary at 0 for 2 and 4 ranks)"
          % (min(xs), max(xs)))
    if not crossed:
        failures.append("C: the sphere did not cross a subdomain boundary")
    # the sphere must have stopped by friction (Coulomb deceleration mu F_n / m)
    ball = res[1][1]
    if np.linalg.norm(ball[4:7]) > 1e-3:
        failures.append("C: sphere still moving (%s)" % ball[4:7])
    for npr in (2, 4):
        dx = np.max(np.abs(res[npr][:, 1:4] - res[1][:, 1:4]))
        dv = np.max(np.abs(res[npr][:, 4:7] - res[1][:, 4:7]))
        print("C: %d ranks vs 1: position diff %.3g m, velocity diff %.3g m/s" % (npr, dx, dv))
        if dx > 1e-12 or dv > 1e-10:
            failures.append("C: sliding trajectory differs on %d ranks (%g, %g)" % (npr, dx, dv))

    if failures:
        print("FAIL:\n  " + "\n  ".join(failures))
        return 1
    print("PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main())
