#!/usr/bin/python3
# ctest-label: unit
"""tools/hcs/runner.run_grid with several jobs (run_case replaced by a stand-in that records
when each case starts): the costliest cases (higher e_n, larger N: Case.work) start first,
the results come back in the order of the cases given, and one job runs them in that order."""
import os
import sys
import threading
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import spherocyl_testlib as tl  # noqa: E402
from hcs import runner  # noqa: E402

a = tl.parse_args(need_lmp=False)
c = tl.Checks()
started, lock = [], threading.Lock()


def fake_run_case(case, lmp, root, np_, mpirun, force, lmp_args=()):
    with lock:
        started.append(case.name)
    time.sleep(0.05)
    return {"name": case.name}


runner.run_case = fake_run_case
cases = [runner.Case("rods", 500, xi, en) for en in (0.88, 0.96) for xi in (2.0, 4.0)] + \
    [runner.Case("granular-spheres", 1000, 1.0, 0.88)]
names = [k.name for k in cases]
work = {k.name: k.work() for k in cases}
c.check(work[cases[2].name] > work[cases[4].name] > work[cases[0].name],
        "Case.work: 1/(1 - e_n^2) and N: rods at 0.96 over spheres at 2x N and 0.88 over rods at 0.88")

res = runner.run_grid(cases, "lmp", a.workdir, jobs=2)
c.check([r["name"] for r in res] == names, "the results come back in the order of the cases")
c.check(set(started[:2]) == {cases[2].name, cases[3].name} and started[2] == cases[4].name,
        f"the costliest cases start first: {started}")
c.check(sorted(started) == sorted(names), "every case ran once")

started.clear()
res = runner.run_grid(cases, "lmp", a.workdir, jobs=1)
c.check(started == names and [r["name"] for r in res] == names,
        "one job runs the cases in the order given")
c.exit()
