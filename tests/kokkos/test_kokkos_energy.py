#!/usr/bin/env python3
# ctest-label: kokkos
"""Elastic contacts (e_n = 1) in the dense rod packing: the /kk run conserves
ke + erotate + pe as well as the CPU run does (the same integrator and contact kernels)."""
import argparse
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import kk_common as kc


def drift(log):
    rows = kc.thermo_rows(log, ['Step', 'v_etot'])
    e0 = rows[0][1]
    return max(abs(r[1] - e0) for r in rows) / abs(e0), len(rows)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--n', type=int, default=12)
    ap.add_argument('--steps', type=int, default=2000)
    a, kk = kc.start(ap, 'in.kk_dense')
    if kk is None:
        return kc.SKIP
    var = {'n': a.n, 'steps': a.steps, 'en': 1.0, 'out': 'dump.energy'}
    kc.run(a.lmp, 'in.kk_dense', a.workdir, 'log.energy.kk',
           extra=kk + ['-pk', 'kokkos', 'neigh', 'half', 'newton', 'off'], variables=var)
    kc.run(a.lmp, 'in.kk_dense', a.workdir, 'log.energy.cpu', variables=var)
    d_kk, n = drift(os.path.join(a.workdir, 'log.energy.kk'))
    d_cpu, _ = drift(os.path.join(a.workdir, 'log.energy.cpu'))
    print(f'e_n = 1, {a.steps} steps, {n} thermo rows: max |E(t) - E(0)| / E(0) '
          f'kk = {d_kk:.3e}, cpu = {d_cpu:.3e}')
    # the same scheme: the same size of energy error (not bitwise: chaotic trajectories)
    ok = d_kk < 1e-3 and d_kk < 2.0 * d_cpu + 1e-7
    if not ok:
        print('FAIL: /kk energy error not like the CPU one')
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main())
