#!/usr/bin/env python3
# ctest-label: kokkos
"""CPU styles and /kk styles agree per atom after 200 steps of a dense rod packing with many
contacts (frictionless, and with a tangential spring + Coulomb friction): positions relative
to the box, v, omega and quaternions relative to each atom's own magnitude."""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import kk_common as kc


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--n', type=int, default=12)
    ap.add_argument('--steps', type=int, default=200)
    ap.add_argument('--tol', type=float, default=1e-9)
    a, kk = kc.start(ap, 'in.kk_dense')
    if kk is None:
        return kc.SKIP
    import numpy as np

    ok = True
    for case, extra in (('frictionless', {'kt': 0.0, 'mu': 0.0}),
                        ('friction', {'kt': 8.0e5, 'mu': 0.5})):
        base = {'n': a.n, 'steps': a.steps, **extra}
        kc.run(a.lmp, 'in.kk_dense', a.workdir, f'log.cpu.{case}',
               variables={**base, 'out': f'dump.cpu.{case}'})
        for nf in ('half', 'full') if case == 'frictionless' else ('half',):
            kc.run(a.lmp, 'in.kk_dense', a.workdir, f'log.kk.{case}.{nf}',
                   extra=kk + ['-pk', 'kokkos', 'neigh', nf, 'newton', 'off'],
                   variables={**base, 'out': f'dump.kk.{case}.{nf}'})
            c, box = kc.read_dump(os.path.join(a.workdir, f'dump.cpu.{case}'))
            g, _ = kc.read_dump(os.path.join(a.workdir, f'dump.kk.{case}.{nf}'))
            assert (c[:, 0] == g[:, 0]).all(), 'atom ids differ'
            dx = g[:, 1:4] - c[:, 1:4]
            dx -= box * np.round(dx / box)           # periodic images
            err = {'x': np.linalg.norm(dx, axis=1) / box.min()}
            for name, cols in (('v', slice(4, 7)), ('omega', slice(7, 10)),
                               ('quat', slice(10, 14))):
                d = np.linalg.norm(g[:, cols] - c[:, cols], axis=1)
                mag = np.linalg.norm(c[:, cols], axis=1)
                floor = 1e-3 * np.sqrt(np.mean(mag ** 2))
                err[name] = d / np.maximum(mag, floor)
            rows_c = kc.thermo_rows(os.path.join(a.workdir, f'log.cpu.{case}'), ['Step', 'PotEng'])
            contacts = sum(1 for r in rows_c if r[1] > 0)
            worst = max(e.max() for e in err.values())
            print(f'{case:12s} neigh {nf}: N={len(c)} max per-atom relative difference '
                  + ' '.join(f'{k}={v.max():.2e}' for k, v in err.items())
                  + f' (pe>0 at {contacts}/{len(rows_c)} thermo steps)')
            if not worst < a.tol:
                ok = False
                print(f'FAIL: {case} neigh {nf}: {worst:.3e} >= {a.tol}')
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main())
