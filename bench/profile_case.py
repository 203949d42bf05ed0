#!/usr/bin/python3
"""Profile one benchmark case on one core and print the hottest functions.

    bench/profile_case.py rod3 [--n 4096] [--steps 10000] [--tool perf|callgrind]

perf records the software cpu-clock event (this VM has no hardware counters); callgrind counts
instructions (about 50x slower; use fewer steps). Output files go to the bench work directory.
"""
import argparse
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import run_bench  # noqa: E402


def main():
    p = argparse.ArgumentParser()
    p.add_argument("case", choices=list(run_bench.CASES))
    p.add_argument("--n", type=int, default=4096)
    p.add_argument("--steps", type=int, default=10000)
    p.add_argument("--tool", choices=["perf", "callgrind"], default="perf")
    p.add_argument("--lmp", default=os.path.join(os.path.dirname(HERE), "build", "lmp"))
    p.add_argument("--workdir", default=os.path.join(os.path.dirname(HERE), "build", "bench"))
    p.add_argument("--core", type=int, default=1)
    p.add_argument("--top", type=int, default=25)
    a = p.parse_args()
    a.lmp, a.workdir = os.path.abspath(a.lmp), os.path.abspath(a.workdir)
    a.seed, a.skin, a.mpirun = 20161, 0.003, "/usr/bin/mpirun"
    os.makedirs(a.workdir, exist_ok=True)
    label, infile, style, xi, extra = run_bench.CASES[a.case]
    data = run_bench.data_file(a, style, a.n, xi)
    log = os.path.join(a.workdir, f"log.profile.{a.case}")
    cmd = run_bench.command(a, a.case, a.n, 1, a.steps, data, log)[2:]   # drop /usr/bin/time -v
    out = os.path.join(a.workdir, f"{a.tool}.{a.case}.N{a.n}.out")
    if a.tool == "perf":
        subprocess.run(["perf", "record", "-q", "-e", "cpu-clock", "-F", "4000", "-o", out]
                       + cmd, check=True)
        rep = subprocess.run(["perf", "report", "-i", out, "--no-children", "--stdio",
                              "--comm", "lmp", "--sort", "symbol"], capture_output=True,
                             text=True).stdout
        lines = [x for x in rep.splitlines() if x.strip() and not x.startswith("#")]
    else:
        subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}"]
                       + cmd[3:], check=True, capture_output=True)      # no taskset needed
        rep = subprocess.run(["callgrind_annotate", out], capture_output=True, text=True).stdout
        lines = rep.split("file:function", 1)[-1].splitlines()[2:]
    print(f"{a.tool} profile of {label}, N={a.n}, {a.steps} steps ({out}):")
    for x in lines[:a.top]:
        print("  " + x.strip()[:150])
    print(open(log).read().split("Loop time")[1].split("Nlocal")[0] if os.path.exists(log) else "")


if __name__ == "__main__":
    main()
