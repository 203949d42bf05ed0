#!/usr/bin/python3
# ctest-label: input
"""tools/run_hcs_study.py end to end on a tiny grid (N = 60, xi = 2 and 3, a short cooling):
with --mps --jobs 2 the two cases run inside one MPS daemon's block (a stand-in
nvidia-cuda-mps-control that logs how it is called: started once with -d, told to quit once,
every LAMMPS run started while it ran), and the report has the figures; --report-only of runs
copied back as result.json alone (no series file) writes the report's tables without figures
and names the runs that lack their series. Without matplotlib (CI's stage-2 root) the study
must say that it wrote no report, and the report checks are left out."""
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import spherocyl_testlib as tl  # noqa: E402
from hcs import mps  # noqa: E402

# a stand-in lmp: notes whether an MPS pipe was set for it, then runs the real one
WRAP = """#!/bin/sh
echo "lmp pipe=$CUDA_MPS_PIPE_DIRECTORY" >> "$STUB_LOG"
exec {lmp} "$@"
"""

a = tl.parse_args()
c = tl.Checks()
study = os.path.join(tl.ROOT, "tools", "run_hcs_study.py")
bindir = os.path.join(a.workdir, "bin")
shutil.rmtree(a.workdir, ignore_errors=True)
os.makedirs(bindir)
tl.write_executable(os.path.join(bindir, mps.CONTROL), tl.MPS_CONTROL_STUB)
tl.write_executable(os.path.join(bindir, "lmp"), WRAP.format(lmp=a.lmp))
log = os.path.join(a.workdir, "stub.log")
env = dict(os.environ, STUB_LOG=log, PATH=bindir + os.pathsep + os.environ["PATH"])
for k in mps.ENV:
    env.pop(k, None)
runs, doc, doc2 = (os.path.join(a.workdir, d) for d in ("runs", "doc", "doc2"))
grid = ["--n", "60", "--xi", "2", "3", "--en", "0.88", "--no-validation", "--no-spheres",
        "--tstop", "0.5", "--modes", "0", "--runs", runs]
r = subprocess.run([sys.executable, study, "--lmp", os.path.join(bindir, "lmp"), "--mps",
                    "--jobs", "2", "--doc", doc] + grid, env=env, capture_output=True, text=True,
                   timeout=900)
calls = open(log).read().splitlines() if os.path.exists(log) else []
c.check(r.returncode == 0, f"the study ran (rc {r.returncode}) {r.stderr[-800:]}")
starts = [x for x in calls if x.startswith("args=-d")]
pipe = starts[0].split("pipe=")[1] if starts else None
c.check(len(starts) == 1 and calls.count("stdin=quit") == 1 and calls[-1] == "stdin=quit",
        f"one daemon, started with -d and told to quit at the end: {calls}")
lmps = [x for x in calls if x.startswith("lmp ")]
c.check(len(lmps) == 2 and all(x == f"lmp pipe={pipe}" for x in lmps)
        and calls.index(lmps[0]) > calls.index(starts[0]),
        f"both LAMMPS runs started inside the daemon's block with its pipe: {lmps}")
try:    # the report needs matplotlib (CI's stage-2 root has none: the study then says so)
    import matplotlib  # noqa: F401
except ImportError:
    c.check("no figures or report" in r.stdout,
            f"without matplotlib the study says it wrote no report: {r.stdout[-300:]}")
    print("matplotlib missing: the report checks are left out")
    c.exit()
report = os.path.join(doc, "report.rst")
text = open(report).read() if os.path.exists(report) else ""
c.check(".. image:: fig2_cooling.png" in text and "under CUDA MPS" in text
        and os.path.exists(os.path.join(doc, "fig2_cooling.png")),
        "the report has the figures and says the runs shared the GPU under MPS")

# the runs as they come back from a GPU machine: result.json without the series
for case in os.listdir(runs):
    os.remove(os.path.join(runs, case, "hcs.temps"))
r = subprocess.run([sys.executable, study, "--report-only", "--doc", doc2] + grid, env=env,
                   capture_output=True, text=True, timeout=300)
text = open(os.path.join(doc2, "report.rst")).read() if r.returncode == 0 else ""
c.check(r.returncode == 0 and "rods_xi3_en0.88_N60_s1" in r.stdout and ".. image::" not in text
        and "No figures" in text and "* - rods" in text,
        f"--report-only without the series: the tables, no figures (rc {r.returncode}) "
        f"{r.stdout[-300:]}{r.stderr[-500:]}")
c.exit()
