"""Shared helpers of the HCS script tests: argument parsing, paths, LAMMPS runs."""
import argparse
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "tools"))

SKIP = 77


def args():
    p = argparse.ArgumentParser()
    p.add_argument("--lmp", default=os.path.join(ROOT, "build", "lmp"))
    p.add_argument("--mpirun", default="/usr/bin/mpirun")
    p.add_argument("--workdir", default=os.path.join(ROOT, "build", "tests", "scripts_work"))
    a = p.parse_args()
    os.makedirs(a.workdir, exist_ok=True)
    return a


def has_style(lmp, kind, name):
    """True if the LAMMPS executable lists the style (lmp -h)."""
    out = subprocess.run([lmp, "-h"], capture_output=True, text=True).stdout
    m = re.search(rf"^\* {kind} styles:?\s*$(.*?)^\* ", out, re.I | re.M | re.S)
    return bool(m) and name in m.group(1).split()


def run_lammps(lmp, infile, workdir, variables, log, np_=1, mpirun=None):
    cmd = [lmp, "-in", infile, "-log", log, "-screen", "none"]
    if np_ > 1:
        cmd = [mpirun, "--allow-run-as-root", "--oversubscribe", "-np", str(np_)] + cmd
    for k, v in variables.items():
        cmd += ["-var", k, str(v)]
    r = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True)
    if r.returncode != 0:
        tail = open(log).read()[-3000:] if os.path.exists(log) else r.stdout[-3000:]
        raise RuntimeError(f"LAMMPS failed ({' '.join(cmd)}):\n{tail}\n{r.stderr[-2000:]}")


class Checks:
    def __init__(self):
        self.failed = 0

    def check(self, ok, what):
        print(("PASS " if ok else "FAIL ") + what)
        if not ok:
            self.failed += 1

    def exit(self):
        print(f"{self.failed} check(s) failed" if self.failed else "all checks passed")
        sys.exit(1 if self.failed else 0)
