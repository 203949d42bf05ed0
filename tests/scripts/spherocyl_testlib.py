"""Helpers for script tests: run build/lmp (optionally under mpirun) and read dumps."""
import argparse
import os
import subprocess
import sys

import numpy as np

SKIP = 77


def parse_args():
    p = argparse.ArgumentParser()
    p.add_argument("--lmp", required=True)
    p.add_argument("--mpirun", default="")
    p.add_argument("--workdir", required=True)
    a = p.parse_args()
    a.lmp = os.path.abspath(a.lmp)
    os.makedirs(a.workdir, exist_ok=True)
    return a


def run_lammps(args, script, nprocs=1, name="in.test", variables=None, expect_fail=False):
    """Writes `script` to workdir/name and runs it on nprocs ranks; returns the output."""
    path = os.path.join(args.workdir, name)
    with open(path, "w") as f:
        f.write(script)
    cmd = [args.lmp, "-nocite", "-log", "none", "-in", name]
    for k, v in (variables or {}).items():
        cmd += ["-var", k, str(v)]
    if nprocs > 1:
        if not args.mpirun:
            print("SKIP: no mpirun found")
            sys.exit(SKIP)
        cmd = [args.mpirun, "--allow-run-as-root", "--oversubscribe", "-np", str(nprocs)] + cmd
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1")
    r = subprocess.run(cmd, cwd=args.workdir, capture_output=True, text=True, env=env)
    out = r.stdout + r.stderr
    if expect_fail:
        return out
    if r.returncode != 0:
        print(out[-4000:])
        raise RuntimeError(f"LAMMPS failed ({r.returncode}): {' '.join(cmd)}")
    return out


def read_dump(path):
    """Last snapshot of a dump custom file as {column: array}, sorted by id."""
    with open(path) as f:
        lines = f.read().splitlines()
    starts = [i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS")]
    if not starts:
        raise RuntimeError(f"no ATOMS section in {path}")
    s = starts[-1]
    cols = lines[s].split()[2:]
    n = None
    for k in range(s - 1, -1, -1):
        if lines[k].startswith("ITEM: NUMBER OF ATOMS"):
            n = int(lines[k + 1])
            break
    rows = []
    for l in lines[s + 1:]:
        if l.startswith("ITEM:"):
            break
        rows.append([float(w) for w in l.split()])
    data = np.array(rows)
    if n is not None and len(rows) != n:
        raise RuntimeError(f"{path}: expected {n} atoms, read {len(rows)}")
    data = data[np.argsort(data[:, cols.index("id")])]
    return {c: data[:, k] for k, c in enumerate(cols)}


def max_rel_diff(a, b, floor=1e-300):
    """Max over columns of |a-b| / max(|a|, |b|, scale) with scale the column's max magnitude."""
    worst = 0.0
    for c in a:
        scale = max(np.max(np.abs(a[c])), np.max(np.abs(b[c])), floor)
        worst = max(worst, float(np.max(np.abs(a[c] - b[c])) / scale))
    return worst


class Checker:
    """Collects named pass/fail checks and prints the closing line."""

    def __init__(self):
        self.passed = 0
        self.failed = 0

    def check(self, ok, what):
        print(("PASS " if ok else "FAIL ") + what)
        if ok:
            self.passed += 1
        else:
            self.failed += 1

    def finish(self):
        print(f"{self.passed} passed, {self.failed} failed")
        sys.exit(1 if self.failed else 0)
