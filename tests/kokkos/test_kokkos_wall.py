#!/usr/bin/env python3
# ctest-label: kokkos
"""fix wall/spherocyl/kk against the CPU fix: 60 rods fall onto a wiggling floor between two
side planes (damping effective) or inside a turning z cylinder, with friction between the
rods and on the walls (tangential springs on the device), frictionless too. After 600 steps
every atom's position (relative to the box), velocity, angular velocity and quaternion
(relative to its own magnitude) must agree to 1e-9, the forces on the walls (f_ID, every 20
steps) to 1e-9 of their scale, the contact counts exactly. With an mpirun, the /kk run on 2
ranks too, and rods that touch only the walls on 4 ranks for 3000 steps (to 1e-9: 3000 steps
of sliding friction amplify the rounding differences of the GPU's fused multiply-adds, to
1.7e-11 on an H200): the
springs move between the ranks in the device exchange (-pk kokkos comm device sort device,
which a GPU run uses by default) and in the host exchange (comm no, the default here)."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import spherocyl_testlib as tl  # noqa: E402

INPUT = 'in.kk_walls'


def read_dump(path):
    """The last snapshot's rows (sorted by id, columns in file order) and its box lengths."""
    snap = tl.lammpsdump.read_last(path)
    return snap.data, snap.box


def thermo_rows(log, columns):
    """The rows of every thermo block of a log, for the named columns."""
    rows = []
    for block in tl.lammpslog.read_thermo(log):
        if all(c in block for c in columns):
            rows += [list(r) for r in zip(*(block[c] for c in columns))]
    return rows


def run(a, log, extra=(), variables=None, nprocs=1, infile=INPUT):
    tl.run_lmp(a.lmp, infile, a.workdir, log=log, echo='none', extra=list(extra),
               variables=variables, nprocs=nprocs, mpirun=a.mpirun, timeout=1800)


def compare(workdir, a, b):
    import numpy as np
    c, box = read_dump(os.path.join(workdir, a))
    g, _ = read_dump(os.path.join(workdir, b))
    assert (c[:, 0] == g[:, 0]).all(), 'atom ids differ'
    err = {'x': np.linalg.norm(g[:, 1:4] - c[:, 1:4], axis=1) / box.min()}
    for name, cols in (('v', slice(4, 7)), ('omega', slice(7, 10)), ('quat', slice(10, 14))):
        d = np.linalg.norm(g[:, cols] - c[:, cols], axis=1)
        mag = np.linalg.norm(c[:, cols], axis=1)
        floor = 1e-3 * np.sqrt(np.mean(mag ** 2))
        err[name] = d / np.maximum(mag, floor)
    return {k: float(v.max()) for k, v in err.items()}


# a restart of the /kk run: the same run continued, and continued after read_restart
RESTART_WRITE = """include in.kk_walls
write_restart walls.restart
run 700
write_dump all custom dump.restart.a id x y z vx vy vz modify format float %20.15g sort id
"""
RESTART_READ = """units si
atom_style spherocyl
atom_modify map array
read_restart walls.restart
comm_modify vel yes
neighbor 0.001 bin
fix grav all gravity 9.81 vector 0 0 -1
fix integ all nve/fincham
variable coef string "kn 1e4 en 0.5 kt 3e3 mu 0.4"
fix w all wall/spherocyl ${coef} zplane 0 NULL wiggle z 0.0005 0.02
fix s all wall/spherocyl ${coef} xplane -0.05 0.05 damping effective
timestep 2e-5
run 700
write_dump all custom dump.restart.b id x y z vx vy vz modify format float %20.15g sort id
"""


def restart_check(a, kk, pk):
    """the springs on the device go into the restart file and come back: bit for bit"""
    for name, text in (('in.restart.write', RESTART_WRITE), ('in.restart.read', RESTART_READ)):
        with open(os.path.join(a.workdir, name), 'w') as f:
            f.write(text)
    run(a, 'log.restart.write', kk + pk, {'pair': 'no', 'steps': 700}, infile='in.restart.write')
    run(a, 'log.restart.read', kk + pk, infile='in.restart.read')
    same = open(os.path.join(a.workdir, 'dump.restart.a')).read() == \
        open(os.path.join(a.workdir, 'dump.restart.b')).read()
    print(f'restart      /kk: 700 steps after read_restart '
          f'{"identical to" if same else "DIFFERENT from"} the continued run')
    return same


def crossings(workdir, start, end):
    """rods whose x or y changed sign: they moved to another rank of a 2 x 2 grid"""
    import numpy as np
    a = np.loadtxt(os.path.join(workdir, start), skiprows=9)
    b, _ = read_dump(os.path.join(workdir, end))
    return int(np.sum((np.sign(a[:, 1]) != np.sign(b[:, 1])) |
                      (np.sign(a[:, 2]) != np.sign(b[:, 2]))))


def wall_forces(workdir, log):
    cols = ['f_w[1]', 'f_w[2]', 'f_w[3]', 'f_w[4]', 'f_s[1]', 'f_s[2]', 'f_s[3]', 'f_s[4]']
    return thermo_rows(os.path.join(workdir, log), cols)


def main():
    ap = tl.parser(__doc__)
    ap.add_argument('--steps', type=int, default=600)
    ap.add_argument('--tol', type=float, default=1e-9)
    a, kk = tl.kokkos_start(ap, INPUT)
    import numpy as np
    # two host threads where there is no GPU: the rods of one thread's loop touch the walls
    kk = [('2' if w == '1' and kk[k - 1] == 't' else w) for k, w in enumerate(kk)]
    pk_device = ['-pk', 'kokkos', 'neigh', 'half', 'newton', 'off', 'comm', 'device', 'sort',
                 'device']
    pk_host = ['-pk', 'kokkos', 'neigh', 'half', 'newton', 'off', 'comm', 'no', 'sort', 'no']

    ok = True
    # (name, input variables, rank counts of the /kk runs, tolerance)
    cases = (('plane', {'wall': 'plane'}, (1, 2), a.tol),
             ('cylinder', {'wall': 'cylinder'}, (1, 2), a.tol),
             ('frictionless', {'wall': 'plane', 'kt': 0.0, 'mu': 0.0}, (1,), a.tol),
             # rods on their own, only the walls' forces: the same per-atom arithmetic, so
             # rounding alone; 3000 steps of sliding and rolling across the rank boundaries
             ('sliding', {'wall': 'plane', 'pair': 'no', 'steps': 3000}, (1, 4), 1e-9),
             # the same through the host (classic) exchange, the default of host builds
             ('sliding-host', {'wall': 'plane', 'pair': 'no', 'steps': 3000}, (4,), 1e-9))
    for case, extra, ranks, tol in cases:
        pk = pk_host if case.endswith('-host') else pk_device
        base = {'steps': a.steps, **extra}
        run(a, f'log.cpu.{case}',
            variables={**base, 'out': f'dump.cpu.{case}', 'start': f'start.{case}'})
        runs = [(f'{n} rank' + ('s' if n > 1 else ''), f'dump.kk{n}.{case}', f'log.kk{n}.{case}', n)
                for n in ranks if n == 1 or a.mpirun]
        crossed = crossings(a.workdir, f'start.{case}', f'dump.cpu.{case}')
        for label, dump, log, nprocs in runs:
            v = {**base, 'out': dump}
            if nprocs == 1:
                run(a, log, kk + pk, v)
            else:
                # one thread per rank: several threaded ranks on few cores spin for ever
                kk1 = [('1' if w == '2' and kk[k - 1] == 't' else w) for k, w in enumerate(kk)]
                run(a, log, kk1 + pk, v, nprocs=nprocs)
            err = compare(a.workdir, f'dump.cpu.{case}', dump)
            fc = np.array(wall_forces(a.workdir, f'log.cpu.{case}'))
            fk = np.array(wall_forces(a.workdir, log))
            force_cols = [0, 1, 2, 4, 5, 6]
            scale = np.abs(fc[:, force_cols]).max()
            ferr = float(np.abs(fk[:, force_cols] - fc[:, force_cols]).max() / scale)
            same_contacts = bool((fk[:, [3, 7]] == fc[:, [3, 7]]).all())
            floor, side = int(fc[:, 3].sum()), int(fc[:, 7].sum())
            worst = max(max(err.values()), ferr)
            print(f'{case:12s} /kk {label}: {crossed} of 60 rods moved across x = 0 or y = 0; '
                  f'max per-atom relative difference '
                  + ' '.join(f'{k}={v:.2e}' for k, v in err.items())
                  + f'; wall forces {ferr:.2e} of {scale:.3g} N; contacts (summed over the '
                  f'thermo steps) floor {floor}, side {side}, '
                  f'{"equal" if same_contacts else "DIFFERENT"} on /kk')
            if not (worst < tol and same_contacts and floor > 50 and side > 0):
                ok = False
                print(f'FAIL: {case} {label}: {worst:.3e} (tolerance {tol})')
    ok = restart_check(a, kk, pk_device) and ok
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main())
