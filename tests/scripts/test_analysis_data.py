#!/usr/bin/python3
# ctest-label: unit
"""Initial configurations and readers: segment distances against brute-force sampling, no
overlaps for long rods, zero momentum, exact T_tr and T_rot, angular velocities perpendicular
to the axis, quaternions mapping body z onto the axis, data files that read back the same
state, the same translational state for every xi, and the log / series / dump readers
(tools/hcs lammpslog, lammpsdump)."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import spherocyl_testlib as tl  # noqa: E402
from hcs import analysis, datafile, lammpsdump, lammpslog, params  # noqa: E402

a = tl.parse_args(need_lmp=False)
c = tl.Checks()
rng = np.random.default_rng(7)

# segment distance: brute force over 400 x 400 samples of each segment
n = 60
p1, p2 = rng.normal(size=(n, 3)), rng.normal(size=(n, 3))
d1, d2 = rng.normal(size=(n, 3)), rng.normal(size=(n, 3))
d2[:10] = 0.7 * d1[:10]          # parallel pairs
d1[10:15] = 0.0                  # a point against a segment
d1[15:20] = d2[15:20] = 0.0      # two points
exact = datafile.segment_distance(p1, d1, p2, d2)
s = np.linspace(0, 1, 401)
worst = 0.0
for k in range(n):
    a1 = p1[k] + s[:, None] * d1[k]
    a2 = p2[k] + s[:, None] * d2[k]
    brute = np.min(np.linalg.norm(a1[:, None, :] - a2[None, :, :], axis=2))
    worst = max(worst, exact[k] - brute)
    if exact[k] > brute + 1e-12:
        break
c.check(worst <= 1e-12, "segment distance never above the sampled minimum")
lo_err = max(np.min(np.linalg.norm((p1[k] + s[:, None] * d1[k])[:, None] -
                                   (p2[k] + s[:, None] * d2[k])[None], axis=2)) - exact[k]
             for k in range(n))
c.check(lo_err < 1e-2, f"segment distance within the sampling resolution ({lo_err:.2e})")

T = 0.7
for xi in (1.0, 2.5, 4.0):
    conf = datafile.make(343, xi, T, seed=11)
    g = conf.gas
    c.check(conf.min_gap() > 0.0, f"xi={xi}: no overlapping pair (min gap {conf.min_gap():.3e} m)")
    c.check(np.max(np.abs(conf.v.sum(axis=0))) < 1e-12, f"xi={xi}: zero total momentum")
    c.check(abs(conf.tr_temperature() / T - 1) < 1e-12 and abs(conf.rot_temperature() / T - 1)
            < 1e-12, f"xi={xi}: T_tr = T_rot = T")
    c.check(np.max(np.abs(np.sum(conf.omega * conf.u, axis=1))) < 1e-9 * np.max(np.abs(conf.omega)),
            f"xi={xi}: angular velocity perpendicular to the axis (no axial spin)")
    c.check(np.max(np.abs(datafile.quat_to_axis(conf.quat) - conf.u)) < 1e-12,
            f"xi={xi}: quaternions rotate body z onto the axis")
    c.check(abs(g.box - (343 * params.VP / params.ETA) ** (1 / 3)) < 1e-15,
            f"xi={xi}: box gives eta = 0.045")
c.check(np.array_equal(datafile.make(100, 1.0, T, seed=5).v, datafile.make(100, 3.5, T, seed=5).v)
        and np.array_equal(datafile.make(100, 1.0, T, seed=5).x, datafile.make(100, 3.5, T, seed=5).x),
        "same seed: the same positions and velocities for spheres and rods")
axes = datafile.make(4000, 3.0, T, seed=3).u
c.check(np.max(np.abs(axes.mean(axis=0))) < 0.05 and abs(np.mean(axes[:, 2] ** 2) - 1 / 3) < 0.02,
        "orientations uniform on the sphere")

# data files: parse back what was written
conf = datafile.make(64, 3.0, T, seed=2)
path = os.path.join(a.workdir, "data.test")
conf.write_spherocyl(path)
txt = open(path).read().split("\n")
k = txt.index("Atoms # spherocyl")
row = [float(w) for w in txt[k + 2].split()]
c.check(row[0] == 1 and abs(row[2] - 2 * conf.gas.r) < 1e-12 and abs(row[3] - conf.gas.l) < 1e-12
        and np.allclose(row[5:8], conf.x[0]) and np.allclose(row[8:12], conf.quat[0]),
        "spherocyl data line: id type diameter length density x y z quat")
kv = txt.index("Velocities")
vrow = [float(w) for w in txt[kv + 2].split()]
c.check(np.allclose(vrow[1:4], conf.v[0], rtol=1e-11) and np.allclose(vrow[4:7], conf.omega[0],
                                                                        rtol=1e-11),
        "velocities line: id vx vy vz wx wy wz")
conf.write_sphere(path + ".sph")
txt = open(path + ".sph").read().split("\n")
row = [float(w) for w in txt[txt.index("Atoms # sphere") + 2].split()]
c.check(len(row) == 7 and abs(np.pi / 6 * row[2] ** 3 / params.VP - 1) < 1e-10,
        "sphere data line: id type diameter density x y z, same volume")

# readers
log = os.path.join(a.workdir, "log.test")
with open(log, "w") as f:
    f.write("LAMMPS (4 Feb 2025)\n   Step Time v_Ttr\n 0 0 1.5\n 10 0.1 1.25\nLoop time of 0.1\n"
            "HCS_INFO stage=cooling N=10 en=0.9 xi=2 mass=0.5 sigma=0.1 volume=8 nu=0.01 "
            "dt=0.01\n   Step Time v_Ttr\n 0 0 1.0\nWARNING: something\n 5 0.05 0.9\n")
blocks = lammpslog.read_thermo(log)
c.check(len(blocks) == 2 and list(blocks[1]["v_Ttr"]) == [1.0, 0.9], "thermo blocks read")
info = lammpslog.cooling_info(log)
c.check(info["N"] == 10 and info["en"] == 0.9 and info["stage"] == "cooling", "HCS_INFO parsed")
ser = os.path.join(a.workdir, "x.temps")
with open(ser, "w") as f:
    f.write("# Time-averaged data for fix series\n# TimeStep v_t v_Ttr c_modes[2]\n0 0 1 1\n10 0.1 0.5 2\n")
sr = lammpslog.read_series(ser)
c.check(list(sr["Ttr"]) == [1.0, 0.5] and list(sr["modes2"]) == [1.0, 2.0], "series columns")
# dump reader: two snapshots, unsorted ids, box bounds; truncated and non-dump files refused
dump = os.path.join(a.workdir, "dump.test")
with open(dump, "w") as f:
    f.write("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS pp pp pp\n"
            "-1 1\n0 2\n0.5 3.5\nITEM: ATOMS id vx quatw\n3 0.3 1\n1 0.1 0.5\n2 0.2 -1\n"
            "ITEM: TIMESTEP\n10\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp pp\n"
            "-1 1\n0 2\n0.5 3.5\nITEM: ATOMS id vx quatw\n2 2.5 0\n1 1.5 0\n")
snaps = lammpsdump.read_snapshots(dump)
last = lammpsdump.read_last(dump)
first = lammpsdump.read_first(dump, sort_by_id=False)
c.check([s.step for s in snaps] == [0, 10] and len(snaps[0]) == 3 and len(last) == 2
        and list(snaps[0]["id"]) == [1, 2, 3] and list(snaps[0]["vx"]) == [0.1, 0.2, 0.3]
        and list(last.columns()["vx"]) == [1.5, 2.5] and list(first["id"]) == [3, 1, 2]
        and list(last.box) == [2.0, 2.0, 3.0] and list(last.lo) == [-1.0, 0.0, 0.5],
        "dump reader: snapshots, steps, columns sorted by id (or in file order), box")
with open(dump + ".cut", "w") as f:
    f.write(open(dump).read()[:-8])
for bad, what in ((dump + ".cut", "truncated"), (log, "a log file")):
    try:
        lammpsdump.read_snapshots(bad)
        refused = False
    except ValueError as e:
        refused = bad in str(e)
    c.check(refused, f"dump reader refuses {what}, naming the file")
screen = ["LAMMPS (4 Jul 2026)", "   Step   KinEng  v_x", "     0   1.5   2", "   100   1.25   3",
          "Loop time of 0.5 on 2 procs for 100 steps with 8 atoms", ""]
th = lammpslog.parse_thermo(screen)
lt = lammpslog.loop_times("\n".join(screen))
c.check(len(th) == 1 and list(th[0]["KinEng"]) == [1.5, 1.25]
        and lt == [{"time": 0.5, "procs": 2, "steps": 100, "atoms": 8}],
        "screen output: thermo block and loop time")
# body-frame angular velocity: a rod along z spinning about x stays (w, 0, 0) in its frame
q = datafile.axis_to_quat(np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0]]), np.array([0.0, 0.0]))
cols = {"omegax": np.array([2.0, 0.0]), "omegay": np.array([0.0, 0.0]),
        "omegaz": np.array([0.0, 3.0]), "quatw": q[:, 0], "quati": q[:, 1], "quatj": q[:, 2],
        "quatk": q[:, 3]}
wb = analysis.body_omega(cols)
c.check(np.allclose(wb[0], [2, 0, 0]) and abs(wb[1][2]) < 1e-12
        and abs(np.linalg.norm(wb[1]) - 3) < 1e-12,
        "body-frame omega: rod along x spinning about space z tumbles (no axial part)")
c.exit()
