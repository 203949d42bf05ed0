#!/usr/bin/env python3
# ctest-label: kokkos
"""fix wall/spherocyl/kk against the CPU fix: 120 rods fall onto a wiggling floor between two
side planes (damping effective) or inside a turning z cylinder, with friction between the
rods and on the walls (tangential springs on the device), frictionless too. After 600 steps
every atom's position (relative to the box), velocity, angular velocity and quaternion
(relative to its own magnitude) must agree to 1e-9, and the forces on the walls (f_ID) to
1e-9 of their scale. With an mpirun, the /kk run on 2 ranks too (the springs move between the
ranks in the device exchange) against the CPU run on 1."""
import argparse
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import kk_common as kc

INPUT = 'in.kk_walls'


def compare(workdir, a, b):
    import numpy as np
    c, box = kc.read_dump(os.path.join(workdir, a))
    g, _ = kc.read_dump(os.path.join(workdir, b))
    assert (c[:, 0] == g[:, 0]).all(), 'atom ids differ'
    err = {'x': np.linalg.norm(g[:, 1:4] - c[:, 1:4], axis=1) / box.min()}
    for name, cols in (('v', slice(4, 7)), ('omega', slice(7, 10)), ('quat', slice(10, 14))):
        d = np.linalg.norm(g[:, cols] - c[:, cols], axis=1)
        mag = np.linalg.norm(c[:, cols], axis=1)
        floor = 1e-3 * np.sqrt(np.mean(mag ** 2))
        err[name] = d / np.maximum(mag, floor)
    return {k: float(v.max()) for k, v in err.items()}


def wall_forces(workdir, log):
    cols = ['f_w[1]', 'f_w[2]', 'f_w[3]', 'f_w[4]', 'f_s[1]', 'f_s[2]', 'f_s[3]', 'f_s[4]']
    return kc.thermo_rows(os.path.join(workdir, log), cols)


def run_mpi(a, kk, log, variables, nprocs):
    cmd = [a.mpirun, '--allow-run-as-root', '--oversubscribe', '-np', str(nprocs), a.lmp,
           '-in', INPUT, '-log', log, '-nocite', '-echo', 'none', '-screen', 'none']
    for k, v in variables.items():
        cmd += ['-var', k, str(v)]
    cmd += kk
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT='1', OMPI_ALLOW_RUN_AS_ROOT_CONFIRM='1')
    r = subprocess.run(cmd, cwd=a.workdir, capture_output=True, text=True, timeout=1800, env=env)
    if r.returncode != 0:
        sys.stdout.write(r.stdout[-3000:] + r.stderr[-3000:])
        raise RuntimeError('lmp failed: ' + ' '.join(cmd))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--steps', type=int, default=600)
    ap.add_argument('--tol', type=float, default=1e-9)
    a, kk = kc.start(ap, INPUT)
    if kk is None:
        return kc.SKIP
    import numpy as np
    # two host threads where there is no GPU: the rods of one thread's loop touch the walls
    kk = [('2' if w == '1' and kk[k - 1] == 't' else w) for k, w in enumerate(kk)]
    pk = ['-pk', 'kokkos', 'neigh', 'half', 'newton', 'off']

    ok = True
    cases = (('plane', {'wall': 'plane'}), ('cylinder', {'wall': 'cylinder'}),
             ('frictionless', {'wall': 'plane', 'kt': 0.0, 'mu': 0.0}))
    for case, extra in cases:
        base = {'steps': a.steps, **extra}
        kc.run(a.lmp, INPUT, a.workdir, f'log.cpu.{case}', variables={**base, 'out': f'dump.cpu.{case}'})
        runs = [('1 rank', f'dump.kk.{case}', f'log.kk.{case}', 1)]
        if a.mpirun and case != 'frictionless':
            runs.append(('2 ranks', f'dump.kk2.{case}', f'log.kk2.{case}', 2))
        for label, dump, log, nprocs in runs:
            v = {**base, 'out': dump}
            if nprocs == 1:
                kc.run(a.lmp, INPUT, a.workdir, log, extra=kk + pk, variables=v)
            else:
                run_mpi(a, kk + pk, log, v, nprocs)
            err = compare(a.workdir, f'dump.cpu.{case}', dump)
            fc = np.array(wall_forces(a.workdir, f'log.cpu.{case}'))
            fk = np.array(wall_forces(a.workdir, log))
            force_cols = [0, 1, 2, 4, 5, 6]
            scale = np.abs(fc[:, force_cols]).max()
            ferr = float(np.abs(fk[:, force_cols] - fc[:, force_cols]).max() / scale)
            same_contacts = bool((fk[:, [3, 7]] == fc[:, [3, 7]]).all())
            contacts = int(fc[-1, 3] + fc[-1, 7])
            worst = max(max(err.values()), ferr)
            print(f'{case:12s} /kk {label}: N=120 max per-atom relative difference '
                  + ' '.join(f'{k}={v:.2e}' for k, v in err.items())
                  + f'; wall forces {ferr:.2e} of {scale:.3g} N; {contacts} wall contacts at '
                  f'the end, contact counts {"equal" if same_contacts else "DIFFER"}')
            if not (worst < a.tol and same_contacts and contacts > 10):
                ok = False
                print(f'FAIL: {case} {label}: {worst:.3e} (tolerance {a.tol})')
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main())
