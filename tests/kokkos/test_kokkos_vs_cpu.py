#!/usr/bin/env python3
# ctest-label: kokkos
"""CPU styles and /kk styles agree per atom after 200 steps of a dense rod packing with many
contacts (frictionless, and with a tangential spring + Coulomb friction): positions relative
to the box, v, omega and quaternions relative to each atom's own magnitude. With the contact
statistics on (compute contacts/spherocyl), the pairs in contact and the contact onsets of
every thermo step are the same numbers on both, the mean overlap agrees to the tolerance.
Shapes: all rods alike (fix nve/fincham/kk then takes one mass and inertia), a third of
them shorter in the same type (per atom), and two types of two shapes; and rods of another
shape that fix deposit adds during a run, under gravity and in contact (in.kk_deposit). The
case 'between' deletes 5 % of the rods and runs 'run 0' between two halves of the run: the
/kk pair style's flattened list (and every other cache) must follow the new atoms."""
import os
import shutil
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import spherocyl_testlib as tl  # noqa: E402


def compare_stats(a, nf):
    """The contacts compute's columns of every thermo step, CPU against /kk."""
    c = tl.lammpslog.read_thermo(os.path.join(a.workdir, 'log.cpu.stats'))[0]
    g = tl.lammpslog.read_thermo(os.path.join(a.workdir, f'log.kk.stats.{nf}'))[0]
    n, on, ov = 'c_cont[1]', 'c_cont[2]', 'c_cont[3]'
    same = (c[n] == g[n]).all() and (c[on] == g[on]).all()
    dov = float(abs(c[ov] - g[ov]).max() / max(abs(c[ov]).max(), 1e-300))
    print(f'stats        neigh {nf}: contacts {c[n].astype(int).tolist()} onsets '
          f'{c[on][-1]:g} (CPU) {g[on][-1]:g} (/kk); mean overlap relative difference {dov:.2e}')
    if c[on][-1] <= 0 or not same or not dov < a.tol:
        print(f'FAIL: stats neigh {nf}: contact counts differ or no onsets, or overlap '
              f'{dov:.3e} >= {a.tol}')
        return False
    # every 7 steps through fix ave/time: contacts, mean overlap, sum of the per-atom counts
    rows = []
    for side in ('cpu.stats', f'kk.stats.{nf}'):
        with open(os.path.join(a.workdir, f'dump.{side}.ave')) as f:
            rows.append([[float(w) for w in ln.split()] for ln in f if ln[0] != '#'])
    cr, gr = rows
    steps = [int(r[0]) for r in cr]
    same = len(cr) == len(gr) and all(x[0] == y[0] and x[1] == y[1] and x[3] == y[3]
                                     for x, y in zip(cr, gr))
    dov7 = max(abs(x[2] - y[2]) / max(abs(x[2]), 1e-300) for x, y in zip(cr, gr))
    sums = all(x[3] == 2 * x[1] for x in cr)
    print(f'stats        neigh {nf}: every 7 steps ({len(cr)} rows, steps {steps[0]}..'
          f'{steps[-1]}): contacts {[int(x[1]) for x in cr[:6]]}... equal {same}, per-atom '
          f'counts sum to 2 x contacts {sums}, mean overlap relative difference {dov7:.2e}')
    if not (same and sums and dov7 < a.tol and any(x[1] > 0 for x in cr)):
        print(f'FAIL: stats neigh {nf}: the statistics every 7 steps differ')
        return False
    return True


def main():
    ap = tl.parser(__doc__)
    ap.add_argument('--n', type=int, default=12)
    ap.add_argument('--steps', type=int, default=200)
    ap.add_argument('--tol', type=float, default=1e-9)
    a, kk = tl.kokkos_start(ap, 'in.kk_dense')

    ok = True
    for case, extra in (('frictionless', {'kt': 0.0, 'mu': 0.0}),
                        ('friction', {'kt': 8.0e5, 'mu': 0.5}),
                        ('stats', {'kt': 0.0, 'mu': 0.0, 'stats': 'yes'}),
                        ('mixed', {'kt': 0.0, 'mu': 0.0, 'shapes': 'mixed'}),
                        ('types', {'kt': 8.0e5, 'mu': 0.5, 'shapes': 'types'}),
                        ('between', {'kt': 8.0e5, 'mu': 0.5, 'between': 'yes'})):
        base = {'n': a.n, 'steps': a.steps, **extra}
        tl.run_lmp(a.lmp, 'in.kk_dense', a.workdir, log=f'log.cpu.{case}', echo='none',
                   variables={**base, 'out': f'dump.cpu.{case}'}, timeout=1800)
        for nf in ('half', 'full') if case == 'frictionless' else ('half',):
            tl.run_lmp(a.lmp, 'in.kk_dense', a.workdir, log=f'log.kk.{case}.{nf}', echo='none',
                       extra=kk + ['-pk', 'kokkos', 'neigh', nf, 'newton', 'off'],
                       variables={**base, 'out': f'dump.kk.{case}.{nf}'}, timeout=1800)
            c = tl.lammpsdump.read_last(os.path.join(a.workdir, f'dump.cpu.{case}'))
            g = tl.lammpsdump.read_last(os.path.join(a.workdir, f'dump.kk.{case}.{nf}'))
            err = tl.per_atom_state_differences(c, g)
            pe = tl.lammpslog.read_thermo(os.path.join(a.workdir, f'log.cpu.{case}'))[0]['PotEng']
            contacts = int((pe > 0).sum())
            worst = max(e.max() for e in err.values())
            print(f'{case:12s} neigh {nf}: N={len(c)} max per-atom relative difference '
                  + ' '.join(f'{k}={v.max():.2e}' for k, v in err.items())
                  + f' (pe>0 at {contacts}/{len(pe)} thermo steps)')
            if not worst < a.tol:
                ok = False
                print(f'FAIL: {case} neigh {nf}: {worst:.3e} >= {a.tol}')
            if case == 'stats':
                ok = compare_stats(a, nf) and ok
    return 0 if deposit_agrees(a, kk) and ok else 1


def deposit_agrees(a, kk):
    """in.kk_deposit: rods of another shape arrive during the run and touch others."""
    shutil.copy(os.path.join(tl.ROOT, 'tests', 'kokkos', 'in.kk_deposit'), a.workdir)
    for side, extra in (('cpu', []),
                        ('kk', kk + ['-pk', 'kokkos', 'neigh', 'half', 'newton', 'off'])):
        tl.run_lmp(a.lmp, 'in.kk_deposit', a.workdir, log=f'log.{side}.deposit', echo='none',
                   extra=extra, variables={'out': f'dump.{side}.deposit'}, timeout=600)
    c = tl.lammpsdump.read_last(os.path.join(a.workdir, 'dump.cpu.deposit'))
    g = tl.lammpsdump.read_last(os.path.join(a.workdir, 'dump.kk.deposit'))
    err = tl.per_atom_state_differences(c, g)
    worst = max(e.max() for e in err.values())
    onsets = tl.lammpslog.read_thermo(os.path.join(a.workdir, 'log.cpu.deposit'))[0]['c_cont[2]']
    print(f'deposit: N={len(c)} contact onsets {onsets[-1]:g}, max per-atom relative '
          'difference ' + ' '.join(f'{k}={v.max():.2e}' for k, v in err.items()))
    if len(c) != 8 or not onsets[-1] > 0 or not worst < a.tol:
        print(f'FAIL: deposit: {len(c)} rods (8 expected), {onsets[-1]:g} contact onsets, '
              f'difference {worst:.3e} >= {a.tol}')
        return False
    return True


if __name__ == '__main__':
    sys.exit(main())
