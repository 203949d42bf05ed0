#!/usr/bin/env python3
# ctest-label: kokkos
"""Homogeneous cooling of a rod gas (xi = 3, packing 0.045, e_n = 0.88): the /kk run and the
CPU run give the same cooling curve E(t)/E(0) of the translational + rotational kinetic energy,
within the statistical spread of N rods (trajectories decorrelate, the curves must not)."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import spherocyl_testlib as tl  # noqa: E402


def curve(log):
    th = tl.lammpslog.read_thermo(log)[0]
    rows = list(zip(th['Time'], th['KinEng'], th['c_erot']))
    e0 = rows[0][1] + rows[0][2]
    return [(r[0], (r[1] + r[2]) / e0, r[2] / (r[1] + r[2])) for r in rows]


def main():
    ap = tl.parser(__doc__)
    ap.add_argument('--n', type=int, default=14)
    ap.add_argument('--steps', type=int, default=8000)
    ap.add_argument('--vth', type=float, default=20.0)
    ap.add_argument('--tol', type=float, default=0.05)
    a, kk = tl.kokkos_start(ap, 'in.kk_gas')
    var = {'n': a.n, 'steps': a.steps, 'vth': a.vth, 'thermo': a.steps // 20, 'skin': 0.006}
    tl.run_lmp(a.lmp, 'in.kk_gas', a.workdir, log='log.hcs.kk', echo='none',
               extra=kk + ['-pk', 'kokkos', 'neigh', 'half', 'newton', 'off'], variables=var,
               timeout=1800)
    tl.run_lmp(a.lmp, 'in.kk_gas', a.workdir, log='log.hcs.cpu', echo='none', variables=var,
               timeout=1800)
    g, c = curve(os.path.join(a.workdir, 'log.hcs.kk')), curve(os.path.join(a.workdir, 'log.hcs.cpu'))
    assert len(g) == len(c) > 10
    print('    time      E/E0 kk   E/E0 cpu   Erot/E kk  Erot/E cpu')
    worst = 0.0
    for (t, ek, rk), (_, ec, rc) in zip(g, c):
        print(f'{t:9.5f}  {ek:9.5f}  {ec:9.5f}   {rk:9.5f}  {rc:9.5f}')
        worst = max(worst, abs(ek - ec) / ec)
    cooled = c[-1][1]
    print(f'N = {a.n ** 3}: E/E0 falls to {cooled:.3f}; max |kk - cpu| / cpu = {worst:.3e}')
    ok = cooled < 0.7 and worst < a.tol
    if not ok:
        print('FAIL: cooling curves differ (or the gas did not cool)')
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main())
