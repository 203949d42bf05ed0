#!/usr/bin/env python3
# ctest-label: kokkos
"""The /kk styles on 2 MPI ranks (one Kokkos thread, or one GPU, per rank) against the CPU
styles on 1 rank: the dense rod packing of test_kokkos_vs_cpu.py after 200 steps, frictionless
(half and full lists) and with friction; per atom, positions relative to the box, v, omega and
quaternions relative to each atom's own magnitude. Rods migrate and their contacts (and the
friction history) cross the subdomain boundary during the run. Both runs read the same start,
written on 1 rank (the random start itself depends on the number of ranks)."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import spherocyl_testlib as tl  # noqa: E402


def main():
    ap = tl.parser(__doc__)
    ap.add_argument('--n', type=int, default=12)
    ap.add_argument('--steps', type=int, default=200)
    ap.add_argument('--tol', type=float, default=1e-9)
    ap.add_argument('--ranks', type=int, default=2)
    a, kk = tl.kokkos_start(ap, 'in.kk_dense')
    tl.require_mpirun(a, kokkos=True)
    if not a.kk:      # one thread per rank on host backends
        kk = tl.kokkos_args(a.lmp, threads=1)

    tl.run_lmp(a.lmp, 'in.kk_dense', a.workdir, log='log.start', echo='none',
               variables={'n': a.n, 'start': 'start_rods'}, timeout=1800)
    ok = True
    for case, extra in (('frictionless', {'kt': 0.0, 'mu': 0.0}),
                        ('friction', {'kt': 8.0e5, 'mu': 0.5})):
        base = {'data': 'start_rods', 'steps': a.steps, **extra}
        tl.run_lmp(a.lmp, 'in.kk_dense', a.workdir, log=f'log.cpu.{case}', echo='none',
                   variables={**base, 'out': f'dump.cpu.{case}'}, timeout=1800)
        c = tl.lammpsdump.read_last(os.path.join(a.workdir, f'dump.cpu.{case}'))
        for nf in ('half', 'full') if case == 'frictionless' else ('half',):
            tag = f'{case}.{nf}.np{a.ranks}'
            tl.run_lmp(a.lmp, 'in.kk_dense', a.workdir, log=f'log.kk.{tag}', echo='none',
                             nprocs=a.ranks, mpirun=a.mpirun,
                             extra=kk + ['-pk', 'kokkos', 'neigh', nf, 'newton', 'off'],
                             variables={**base, 'out': f'dump.kk.{tag}'}, timeout=1800)
            log = open(os.path.join(a.workdir, f'log.kk.{tag}')).read()
            last = tl.lammpslog.loop_times(log)[-1]
            procs = last['procs']
            g = tl.lammpsdump.read_last(os.path.join(a.workdir, f'dump.kk.{tag}'))
            err = tl.per_atom_state_differences(c, g)
            worst = max(e.max() for e in err.values())
            print(f'{case:12s} neigh {nf}, {procs} ranks ({" ".join(kk)}): N={len(c)} max '
                  'per-atom relative difference to 1 CPU rank '
                  + ' '.join(f'{k}={v.max():.2e}' for k, v in err.items())
                  + f'; {1e3 * last["time"] / last["steps"]:.3f} ms/step')
            # the run must have used the /kk pair style (neighbor list info of the log)
            if procs != a.ranks or 'pair spherocyl/hooke/kk' not in log:
                ok = False
                print(f'FAIL: {case} neigh {nf}: not {a.ranks} ranks with pair '
                      f'spherocyl/hooke/kk ({procs} ranks)')
            if not worst < a.tol:
                ok = False
                print(f'FAIL: {case} neigh {nf}: {worst:.3e} >= {a.tol}')
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main())
