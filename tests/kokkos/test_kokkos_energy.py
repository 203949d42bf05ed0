#!/usr/bin/env python3
# ctest-label: kokkos
"""Elastic contacts (e_n = 1) in the dense rod packing: the /kk run conserves
ke + erotate + pe as well as the CPU run does (the same integrator and contact kernels)."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import spherocyl_testlib as tl  # noqa: E402


def drift(log):
    e = tl.lammpslog.read_thermo(log)[0]['v_etot']
    return max(abs(x - e[0]) for x in e) / abs(e[0]), len(e)


def main():
    ap = tl.parser(__doc__)
    ap.add_argument('--n', type=int, default=12)
    ap.add_argument('--steps', type=int, default=2000)
    a, kk = tl.kokkos_start(ap, 'in.kk_dense')
    var = {'n': a.n, 'steps': a.steps, 'en': 1.0, 'out': 'dump.energy'}
    tl.run_lmp(a.lmp, 'in.kk_dense', a.workdir, log='log.energy.kk', echo='none',
               extra=kk + ['-pk', 'kokkos', 'neigh', 'half', 'newton', 'off'], variables=var,
               timeout=1800)
    tl.run_lmp(a.lmp, 'in.kk_dense', a.workdir, log='log.energy.cpu', echo='none',
               variables=var, timeout=1800)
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
