#!/usr/bin/python3
# ctest-label: unit
"""tools/hcs/mps.py against a stand-in nvidia-cuda-mps-control (a script that logs how it is
called): the daemon starts in a pipe directory of its own, the processes started inside the
block see that directory, the daemon is told to quit when the block ends (also when it ends in
an error), the caller's environment comes back unchanged, a daemon already running is used
instead of a second one, enabled=False does nothing, and a missing control program is a clear
error."""
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import spherocyl_testlib as tl  # noqa: E402
from hcs import mps  # noqa: E402

a = tl.parse_args(need_lmp=False)
c = tl.Checks()
bindir = os.path.join(a.workdir, "bin")
os.makedirs(bindir, exist_ok=True)
tl.write_executable(os.path.join(bindir, mps.CONTROL), tl.MPS_CONTROL_STUB)
log = os.path.join(a.workdir, "stub.log")
os.environ["STUB_LOG"] = log
os.environ["PATH"] = bindir + os.pathsep + os.environ["PATH"]
for k in mps.ENV:
    os.environ.pop(k, None)


def calls():
    return open(log).read().splitlines() if os.path.exists(log) else []


if os.path.exists(log):
    os.remove(log)
with mps.daemon() as pipe:
    seen = subprocess.run(["sh", "-c", "echo $CUDA_MPS_PIPE_DIRECTORY"], capture_output=True,
                          text=True).stdout.strip()
    c.check(seen == pipe and os.path.exists(os.path.join(pipe, "control")),
            f"a process started inside the block sees the daemon's pipe directory ({seen})")
    c.check(calls() == [f"args=-d pipe={pipe}"], f"the daemon was started once with -d: {calls()}")
    with mps.daemon() as inner:
        c.check(inner == pipe and len(calls()) == 1,
                "inside a running daemon, daemon() starts no second one")
c.check(calls()[1:] == [f"args= pipe={pipe}", "stdin=quit"],
        f"the daemon is told to quit at the end of the block: {calls()[1:]}")
c.check(all(k not in os.environ for k in mps.ENV) and not os.path.exists(pipe),
        "the environment is restored and the pipe directory removed")

os.remove(log)
with mps.daemon(enabled=False) as off:
    c.check(off is None and not calls() and mps.ENV[0] not in os.environ,
            "enabled=False (no --mps): no daemon, no pipe directory")
try:
    with mps.daemon() as pipe:
        raise ValueError("a failed run")
except ValueError:
    pass
c.check(calls()[-1:] == ["stdin=quit"] and not os.path.exists(pipe),
        f"the daemon also quits when the block ends in an error: {calls()}")

os.environ["PATH"] = os.pathsep.join(p for p in os.environ["PATH"].split(os.pathsep)
                                     if p != bindir and not os.path.exists(
                                         os.path.join(p, mps.CONTROL)))
try:
    with mps.daemon():
        pass
    c.check(False, "a missing control program is an error")
except RuntimeError as e:
    c.check(mps.CONTROL in str(e) and "--jobs 1" in str(e), f"a missing control program: {e}")
c.exit()
