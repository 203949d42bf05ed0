#!/usr/bin/env python3
# ctest-label: kokkos
"""compute hcs/modes/kk (binning on the device, FFT on the host) gives the vector and the shell
array of the CPU compute: rods with per-atom masses that collide, and point particles with
per-type masses in free flight, both with a shear wave on a thermal start. At step 0 the
state is the same in both runs, later the /kk trajectory differs from the CPU one by roundoff;
all values must agree to 1e-10. Both runs must also see the shear wave as the exact Fourier
sums over the particles of the start do: V_perp(k_min), far above its uncorrelated value 1, and
the share of the kinetic energy in the |n| = 1 transverse flow, within 3 % (the cloud-in-cell
estimate aliases a little of the other modes in)."""
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import spherocyl_testlib as tl  # noqa: E402

TOL = 1e-10       # CPU against /kk
TOL_EXACT = 0.03  # cloud-in-cell estimate against the exact Fourier sums


def read_array(path):
    """{step: list of shell rows} of the fix ave/time file (header lines '#', then 'step n'
    and n rows 'i |k| S V_perp V_par count')."""
    out, step = {}, None
    for ln in open(path):
        w = ln.split()
        if not w or ln.startswith('#'):
            continue
        if len(w) == 2:
            step = int(w[0])
            out[step] = []
        else:
            out[step].append([float(x) for x in w[1:]])
    return out


def rel_diff(a, b):
    """Max |a - b| / max(|a|, |b|) over two equally shaped lists of values (floored at 1e-12 of
    the largest magnitude, for values that are zero in both runs)."""
    if len(a) != len(b):
        raise ValueError(f'{len(a)} values against {len(b)}')
    floor = 1e-12 * max(max(abs(x) for x in a), 1e-300)
    return max(abs(x - y) / max(abs(x), abs(y), floor) for x, y in zip(a, b))


def exact_kmin(snap):
    """V_perp(k_min) (mean over the six |n| = 1 vectors) and the flow fraction of compute
    hcs/modes from the exact sums j_k = sum_i m_i (v_i - V) exp(-i k.x_i) of a dump snapshot."""
    import numpy as np
    m = snap['c_mass']
    x = np.column_stack([snap[c] for c in ('x', 'y', 'z')])
    v = np.column_stack([snap[c] for c in ('vx', 'vy', 'vz')])
    mtot = m.sum()
    dv = v - (m[:, None] * v).sum(0) / mtot
    ke = 0.5 * (m * (dv ** 2).sum(1)).sum()
    noise = 2.0 / 3.0 * (m ** 2 * (dv ** 2).sum(1)).sum()
    perp2 = []
    for d in range(3):
        for sign in (1.0, -1.0):
            khat = np.zeros(3)
            khat[d] = 1.0
            j = (m[:, None] * dv * np.exp(-1j * sign * 2.0 * np.pi * x[:, d] / snap.box[d])
                 [:, None]).sum(0)
            perp2.append(float((np.abs(j - khat * (khat @ j)) ** 2).sum()))
    return np.mean(perp2) / noise, sum(perp2) / (2.0 * mtot) / ke


def flat(rows):
    return [x for r in rows for x in r]


def run(a, kk, style, tag, dump='none'):
    log, arr = f'log.{style}.{tag}', f'modes.{style}.{tag}'
    var = {'style': style, 'N': a.n, 'out': arr, 'steps': a.steps, 'every': a.every,
           'dump': dump}
    extra = kk + ['-pk', 'kokkos', 'neigh', 'half', 'newton', 'off'] if kk else []
    r = tl.run_lmp(a.lmp, 'in.kk_modes', a.workdir, log=log, variables=var, extra=extra,
                   check=False, timeout=1800)
    if 'requires FFTW3' in r.out:
        tl.skip('compute hcs/modes built without FFTW3')
    if r.rc != 0:
        print(r.out[-3000:])
        raise RuntimeError(f'lmp failed ({r.rc}): {style} {tag}')
    # the style that ran, from "info computes"
    got = re.findall(r'^Compute\[\s*\d+\]:\s+m,\s+style = ([^,\s]+)',
                     open(os.path.join(a.workdir, log)).read(), re.M)
    want = 'hcs/modes/kk' if kk else 'hcs/modes'
    if got != [want]:
        raise RuntimeError(f'{log}: compute m has style {got}, not {want}')
    thermo = tl.lammpslog.read_thermo(os.path.join(a.workdir, log))[0]
    cols = [f'c_m[{k}]' for k in range(1, 5)]
    vec = {int(s): [thermo[c][j] for c in cols] for j, s in enumerate(thermo['Step'])}
    return vec, read_array(os.path.join(a.workdir, arr))


def main():
    ap = tl.parser(__doc__)
    ap.add_argument('--n', type=int, default=1000, help='particles')
    ap.add_argument('--steps', type=int, default=200)
    ap.add_argument('--every', type=int, default=50)
    a, kk = tl.kokkos_start(ap, 'in.kk_modes')
    if not tl.has_style(a.lmp, 'compute', 'hcs/modes'):
        tl.skip(f'{a.lmp} has no compute hcs/modes')
    c = tl.Checks()
    for style in ('rod', 'point'):
        cpu_vec, cpu_arr = run(a, None, style, 'cpu', dump=f'start_{style}')
        kk_vec, kk_arr = run(a, kk, style, 'kk')
        steps = sorted(cpu_vec)
        ok_rows = (steps == sorted(kk_vec) and sorted(cpu_arr) == steps and
                   sorted(kk_arr) == steps and len(steps) == a.steps // a.every + 1)
        c.check(ok_rows, f'{style}: vector and array at steps {steps} in both runs')
        if not ok_rows:
            continue
        d0 = max(rel_diff(cpu_vec[0], kk_vec[0]), rel_diff(flat(cpu_arr[0]), flat(kk_arr[0])))
        dv = max(rel_diff(cpu_vec[s], kk_vec[s]) for s in steps)
        da = max(rel_diff(flat(cpu_arr[s]), flat(kk_arr[s])) for s in steps)
        c.check(d0 < TOL, f'{style}: step 0 (same state), vector and array agree: max rel. '
                f'diff {d0:.2e}')
        c.check(dv < TOL and da < TOL, f'{style}: steps 0-{steps[-1]}, max rel. diff vector '
                f'{dv:.2e}, array {da:.2e} (< {TOL:g})')
        vperp, frac = exact_kmin(tl.lammpsdump.read_first(os.path.join(a.workdir,
                                                                       f'start_{style}')))
        for tag, vec in (('cpu', cpu_vec[0]), ('kk', kk_vec[0])):
            c.check(vperp > 10.0 and abs(vec[1] / vperp - 1.0) < TOL_EXACT and
                    abs(vec[3] / frac - 1.0) < TOL_EXACT,
                    f'{style} {tag}: the shear wave: V_perp(k_min) {vec[1]:.3f} (exact sum '
                    f'{vperp:.3f}), flow fraction {vec[3]:.5f} (exact {frac:.5f})')
    c.exit()


if __name__ == '__main__':
    main()
