"""Helpers of the Kokkos tests: run lmp with and without the /kk styles, read dumps."""
import os
import shutil
import subprocess
import sys

SKIP = 77


def kokkos_args(lmp):
    """-k/-sf arguments for this lmp: GPU if it was built with CUDA, else host threads.
    Returns None if lmp has no KOKKOS package."""
    try:
        out = subprocess.run([lmp, '-h'], capture_output=True, text=True, timeout=60).stdout
    except (OSError, subprocess.TimeoutExpired):
        return None
    # every lmp -h mentions the -kokkos switch; only KOKKOS builds print the package API line
    api = [l for l in out.splitlines() if 'KOKKOS package API' in l]
    if not api:
        return None
    gpu = 'CUDA' in api[0] or 'HIP' in api[0] or 'SYCL' in api[0]
    k = ['-k', 'on', 'g', '1'] if gpu else ['-k', 'on', 't', '1']
    return k + ['-sf', 'kk']


def start(ap, infile):
    """Common start of a Kokkos test: adds the shared options to the parser `ap`, parses them,
    finds the Kokkos flags and copies `infile` (next to this file) into the work directory.
    Returns (args, kokkos flags), the flags None when lmp has no KOKKOS package."""
    ap.add_argument('--lmp', required=True)
    ap.add_argument('--workdir', required=True)
    ap.add_argument('--mpirun', default=None)
    ap.add_argument('--kk', default=None, help='override the -k/-sf/-pk arguments')
    a = ap.parse_args()
    a.lmp = os.path.abspath(a.lmp)    # lmp runs in the work directory
    kk = a.kk.split() if a.kk else kokkos_args(a.lmp)
    if kk is None:
        print('SKIP: this lmp has no KOKKOS package (build with -D PKG_KOKKOS=on)')
        return a, None
    os.makedirs(a.workdir, exist_ok=True)
    here = os.path.dirname(os.path.abspath(__file__))
    shutil.copy(os.path.join(here, infile), os.path.join(a.workdir, infile))
    return a, kk


def run(lmp, infile, workdir, log, extra=(), variables=None, timeout=1800):
    cmd = [lmp, '-in', infile, '-log', log, '-nocite', '-echo', 'none', '-screen', 'none']
    for k, v in (variables or {}).items():
        cmd += ['-var', k, str(v)]
    cmd += list(extra)
    r = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True, timeout=timeout)
    if r.returncode != 0:
        sys.stdout.write(r.stdout[-3000:] + r.stderr[-3000:])
        tail = open(os.path.join(workdir, log)).read()[-3000:] if os.path.exists(
            os.path.join(workdir, log)) else ''
        sys.stdout.write(tail)
        raise RuntimeError('lmp failed: ' + ' '.join(cmd))
    return cmd


def read_dump(path):
    """id -> list of floats (x y z vx vy vz wx wy wz qw qi qj qk), and the box lengths."""
    import numpy as np
    lines = open(path).read().splitlines()
    box = []
    for k, line in enumerate(lines):
        if line.startswith('ITEM: BOX'):
            for b in lines[k + 1:k + 4]:
                lo, hi = map(float, b.split()[:2])
                box.append(hi - lo)
        if line.startswith('ITEM: ATOMS'):
            data = np.array([[float(w) for w in l.split()] for l in lines[k + 1:]])
            break
    data = data[np.argsort(data[:, 0])]
    return data, np.array(box)


def thermo_rows(log, columns):
    """Rows of the thermo table of a log file as float lists (all runs), by header names."""
    rows, header = [], None
    for line in open(log):
        w = line.split()
        if w[:1] == ['Step']:
            header = w
            continue
        if header and len(w) == len(header):
            try:
                vals = [float(x) for x in w]
            except ValueError:
                header = None
                continue
            rows.append([vals[header.index(c)] for c in columns])
        elif header and w[:1] == ['Loop']:
            header = None
    return rows
