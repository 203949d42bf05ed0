#!/usr/bin/env python3
"""Particle-steps per second of the rod gas (spherocyl/hooke/kk + nve/fincham/kk) and of
LAMMPS's gran/hooke/history/kk + nve/sphere/kk spheres at the same N, particle volume,
packing 0.045, k_n and e_n (tests/kokkos/in.kk_gas), one GPU. Prints one table row per run
and the peak GPU memory seen by nvidia-smi during it. With --ncu n:steps it also times every
kernel of one short run per case at N = n^3 with Nsight Compute (ncu, gpu__time_duration.sum)
and prints the split per time step.

A size n:s1/s2 runs each case for s1 and for s2 steps and also prints the marginal cost of a
step, (loop(s2) - loop(s1)) / (s2 - s1), and the fixed cost of the run, which the loop time of
one run includes: LAMMPS's Kokkos Verlet copies every field the device modified to the host at
the last step's output, so a short run at large N overstates the time per step. --ncu
n:s1/s2 likewise splits the kernels of s2 - s1 steps, without the setup's kernels.
--ncu-detail REGEX[,REGEX...] profiles, for each REGEX in a run of its own, the last launches of
the kernels whose names match it (in the first size's longest run; a REGEX should match one
kernel a step, since the launches to skip are counted in steps) with ncu's launch, occupancy,
throughput and warp-state sections, and prints the lines that say why a kernel is slow
(registers, occupancy, active threads per warp).

  bench_kokkos.py --lmp build/lmp --workdir DIR [--sizes 32:2000,64:1000,128:400,200:200]
                  [--ncu 64:100] [--stats] [--np 2 --mpirun mpirun] [--var sort=0]

Each case's lattice is first scrambled by --warm steps (default 1000) of a hot run, whose end
state (new velocities at T0, zero spin) is saved once per case and size as a restart file; every
measured run, and every profiled one, starts from it (in.kk_gas -var load), so neither times nor
profiles the warm-up. From the bare lattice the rods (neighbor cutoff 55 mm, lattice spacing
62.5 mm) have almost no listed pairs for the first thousand steps and the gas's 1.3 per rod only
after some 10^4, so --warm 0 times a nearly pair-free gas that the paper's gas never is.
--var NAME=VALUE sets any other index variable of in.kk_gas for every run, e.g. sort=0 switches
off LAMMPS's atom sort (default every 1000 steps).
"""
import argparse
import collections
import csv
import io
import re
import os
import shutil
import subprocess
import sys
import threading
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import spherocyl_testlib as tl  # noqa: E402


class GpuMemory(threading.Thread):
    """Peak of nvidia-smi memory.used (MiB) while running."""

    def __init__(self):
        super().__init__(daemon=True)
        self.peak, self.stop = 0, False

    def run(self):
        while not self.stop:
            try:
                out = subprocess.run(['nvidia-smi', '--query-gpu=memory.used',
                                      '--format=csv,noheader,nounits'],
                                     capture_output=True, text=True, timeout=10).stdout
                self.peak = max(self.peak, int(out.split()[0]))
            except Exception:
                pass
            time.sleep(0.25)


def loop_time(log):
    last = tl.lammpslog.loop_times(open(log).read())[-1]
    return last['time'], last['steps'], last['atoms']


def kernel_label(name):
    """A short name for a demangled Kokkos kernel: the LAMMPS functor class and its tag."""
    cls = re.findall(r"LAMMPS_NS::(\w+)", name)
    # with its template arguments: the variants of one tag (e.g. TagFinchamFused<...>) apart
    # (namespaces dropped, to keep the label short)
    tag = [re.sub(r"\w+::", "", t) for t in re.findall(r"(Tag\w+(?:<[^<>]*>)?)", name)]
    kind = re.search(r"Kokkos::Impl::(Parallel\w+|ParallelScan\w*)", name)
    parts = [cls[0] if cls else None, tag[0] if tag else None]
    label = " ".join(p for p in parts if p)
    # Kokkos's own kernels (view fill, copy, init) and functors outside LAMMPS_NS: the
    # functor's class without namespaces, so that each keeps a row of its own
    functor = re.search(r"(Parallel(?:For|Reduce|Scan)\w*)<\s*(?:const\s+)?(?:\w+::)*(\w+)", name)
    # a lambda (this package's comm kernels): the function it is written in; nvcc names a
    # device lambda __nv_dl_wrapper_t<__nv_dl_tag<..., &FUNCTION<...>, n>, ...>
    outer = (re.search(r"__nv_dl_tag<.*?\),\s*&(?:\(anonymous namespace\)::|\w+::)*(\w+)", name)
             or re.search(r"(\w+)(?:<[^<>()]*>)?\([^()]*\)(?:\s*const)?::[{\[]lambda", name))
    if not label and outer:
        return f"{kind.group(1) if kind else 'ParallelFor'} lambda in {outer.group(1)}"
    if not label and functor:
        return f"{kind.group(1) if kind else functor.group(1)} {functor.group(2)}"
    return (kind.group(1) + " " if kind else "") + (label or name[:70])


def gas_command(lmp, kk, neigh, n, steps, style, stats, extra_vars):
    """One silent run of in.kk_gas, as the profiler runs it (in the work directory)."""
    return [lmp, '-in', 'in.kk_gas', '-log', 'none', '-screen', 'none', '-echo', 'none'] + kk + \
        ['-pk', 'kokkos', 'neigh', neigh, 'newton', 'off', '-var', 'n', str(n), '-var', 'steps',
         str(steps), '-var', 'style', style, '-var', 'stats', str(stats)] + \
        [w for k, v in extra_vars.items() for w in ('-var', k, str(v))]


def run_gas(a, kk, neigh, log, variables):
    """One run of in.kk_gas in the work directory, as the timings run it (log file log)."""
    tl.run_lmp(a.lmp, 'in.kk_gas', a.workdir, log=log, echo='none', timeout=1800, nprocs=a.np,
               mpirun=a.mpirun, extra=kk + ['-pk', 'kokkos', 'neigh', neigh, 'newton', 'off'],
               variables=variables)


def ncu_split(lmp, workdir, kk, neigh, n, steps, style, stats, extra_vars):
    """Per-kernel GPU time of one run (ncu --csv --page raw): {label: (launches, total ms)}."""
    ncu = shutil.which('ncu')
    if ncu is None:
        return None
    cmd = [ncu, '--metrics', 'gpu__time_duration.sum', '--csv', '--page', 'raw',
           '--kernel-name-base', 'demangled'] + \
        gas_command(lmp, kk, neigh, n, steps, style, stats, extra_vars)
    r = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True, timeout=1800)
    text = r.stdout[r.stdout.find('"ID"'):] if '"ID"' in r.stdout else ''
    rows = list(csv.reader(io.StringIO(text)))
    if len(rows) < 3:
        print(f'ncu gave no kernel table (rc {r.returncode}): {r.stderr[-500:]}')
        return None
    head, units = rows[0], rows[1]
    ki, ti = head.index('Kernel Name'), head.index('gpu__time_duration.sum')
    scale = {'nsecond': 1e-6, 'usecond': 1e-3, 'msecond': 1.0, 'second': 1e3}.get(units[ti], 1e-6)
    out = collections.defaultdict(lambda: [0, 0.0])
    for row in rows[2:]:
        try:
            t = float(row[ti].replace(',', ''))
        except (ValueError, IndexError):
            continue
        e = out[kernel_label(row[ki])]
        e[0] += 1
        e[1] += t * scale
    return out


DETAIL_LINES = re.compile(r"^\s*(Duration|Registers Per Thread|Block Size|Theoretical Occupancy|"
                          r"Achieved Occupancy|Memory Throughput|DRAM Throughput|Compute \(SM\) "
                          r"Throughput|L1/TEX Hit Rate|L2 Hit Rate|Warp Cycles Per Issued "
                          r"Instruction|Avg. Active Threads Per Warp|Block Limit Registers)\b")


def ncu_detail(lmp, workdir, kk, neigh, n, steps, style, stats, extra_vars, regex):
    """ncu's sections for the last 3 launches (of steps + setup) of the kernels
    matching regex; the whole page goes to a file, the telling lines to stdout."""
    ncu = shutil.which('ncu')
    if ncu is None:
        print('no ncu: --ncu-detail skipped')
        return
    skip = max(0, steps - 3)
    cmd = [ncu, '--kernel-name-base', 'demangled', '--kernel-name', f'regex:{regex}',
           '--launch-skip', str(skip), '--launch-count', '3']
    for section in ('LaunchStats', 'Occupancy', 'SpeedOfLight', 'MemoryWorkloadAnalysis',
                    'WarpStateStats'):
        cmd += ['--section', section]
    cmd += gas_command(lmp, kk, neigh, n, steps, style, stats, extra_vars)
    r = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True, timeout=1800)
    tag = re.sub(r'\W+', '_', regex)
    path = os.path.join(workdir, f'ncu.detail.{style}.{neigh}.{n}.{tag}.txt')
    with open(path, 'w') as f:
        f.write(r.stdout + r.stderr)
    print(f'\nncu sections, {style} {neigh}, N = {n ** 3}, kernels matching {regex!r}, launches '
          f'after {skip} (whole page: {path})')
    for line in r.stdout.splitlines():
        if re.match(r'^\s{2}\S', line) and '(' in line and ')' in line and 'Section' not in line:
            print(kernel_label(line.strip()))
        elif DETAIL_LINES.match(line):
            print('  ' + ' '.join(line.split()))


class WarmStates:
    """The saved end of each (style, n) warm-up, made on first use (in.kk_gas -var save)."""

    def __init__(self, a, kk, extra_vars):
        self.a, self.kk, self.extra_vars, self.files = a, kk, extra_vars, {}

    def run_vars(self, style, neigh, n):
        """in.kk_gas variables of a run of this case that starts from its warm state."""
        if self.a.warm == 0:
            return dict(self.extra_vars, warm=0)
        name = f'warm_{style}_{n}_{self.a.warm}'    # if-comparable: letters, digits, '_'
        if name not in self.files:
            t0 = time.time()
            run_gas(self.a, self.kk, neigh, f'log.{name}',
                    {'n': n, 'style': style, **self.extra_vars, 'warm': self.a.warm,
                     'save': name})
            if not os.path.exists(os.path.join(self.a.workdir, name)):
                raise SystemExit(f'the warm-up of {style} at n = {n} wrote no {name}')
            print(f'(warm-up of {style}, N = {n ** 3}, {self.a.warm} steps, saved as {name}: '
                  f'{time.time() - t0:.1f} s)', flush=True)
            self.files[name] = os.path.join(self.a.workdir, name)
        return dict(self.extra_vars, warm=0, load=name)

    def remove(self):
        for path in self.files.values():
            os.remove(path)


def parse_size(spec):
    """'n:steps' or 'n:s1/s2' (two runs, s1 < s2): n and the step counts."""
    n, steps = spec.split(':')
    counts = [int(c) for c in steps.split('/')]
    if len(counts) > 2 or counts != sorted(set(counts)):
        raise SystemExit(f'bad size {spec!r}: n:steps or n:s1/s2 with s1 < s2')
    return int(n), counts


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--lmp', required=True)
    ap.add_argument('--workdir', required=True)
    ap.add_argument('--sizes', default='32:2000,64:1000,128:400,200:200')
    ap.add_argument('--cases', default='rod:half,rod:full,sphere:half')
    ap.add_argument('--ncu', default=None, help='n:steps of the per-kernel split (ncu)')
    ap.add_argument('--stats', action='store_true',
                    help='rods count their contacts (compute contacts/spherocyl)')
    ap.add_argument('--np', type=int, default=1, help='MPI ranks (all on the one GPU)')
    ap.add_argument('--mpirun', default=shutil.which('mpirun'))
    ap.add_argument('--ncu-detail', default=None, metavar='REGEX[,REGEX]',
                    help='ncu sections of the last launches of the kernel matching each REGEX')
    ap.add_argument('--warm', type=int, default=1000,
                    help='steps of the hot run that scrambles the lattice before each run')
    ap.add_argument('--var', action='append', default=[], metavar='NAME=VALUE',
                    help='an index variable of in.kk_gas for every run (repeatable)')
    a = ap.parse_args()
    extra_vars = dict(v.split('=', 1) for v in a.var)
    if any(k in ('n', 'steps', 'style', 'stats', 'warm', 'save', 'load') for k in extra_vars):
        raise SystemExit('--var cannot set n, steps, style, stats, warm, save or load: use '
                         '--sizes, --cases, --stats, --warm')
    if a.warm < 0:
        raise SystemExit('--warm must be >= 0')
    a.lmp = os.path.abspath(a.lmp)
    kk = tl.kokkos_args(a.lmp)
    if kk is None:
        print('no KOKKOS in this lmp: nothing to measure')
        return 1
    os.makedirs(a.workdir, exist_ok=True)
    here = os.path.dirname(os.path.abspath(__file__))
    shutil.copy(os.path.join(here, 'in.kk_gas'), os.path.join(a.workdir, 'in.kk_gas'))
    try:
        base = subprocess.run(['nvidia-smi', '--query-gpu=memory.used',
                               '--format=csv,noheader,nounits'],
                              capture_output=True, text=True).stdout.strip()
    except OSError:
        base = 'n/a (no nvidia-smi)'
    print(f'GPU memory in use before the runs: {base} MiB')
    start = (f'each case from the saved end of a {a.warm}-step warm-up' if a.warm else
             'from the bare lattice: --warm 0')
    print('in.kk_gas variables: ' + ' '.join(f'{k}={v}' for k, v in extra_vars.items()) +
          f' ({start})')
    warm = WarmStates(a, kk, extra_vars)
    print(f'{"style":7s} {"neigh":5s} {"N":>9s} {"steps":>6s} {"loop s":>9s} '
          f'{"ms/step":>9s} {"particle-steps/s":>17s} {"peak MiB":>9s}')
    marginal = []
    for size in a.sizes.split(','):
        n, counts = parse_size(size)
        for case in a.cases.split(','):
            style, neigh = case.split(':')
            run_vars = warm.run_vars(style, neigh, n)
            loops = []
            for steps in counts:
                log = f'log.bench.{style}.{neigh}.{n}.{steps}'
                mon = GpuMemory()
                mon.start()
                run_gas(a, kk, neigh, log, {'n': n, 'steps': steps, 'style': style,
                                            'stats': int(a.stats), **run_vars})
                mon.stop = True
                mon.join()
                t, s, natoms = loop_time(os.path.join(a.workdir, log))
                loops.append((s, t))
                print(f'{style:7s} {neigh:5s} {natoms:9d} {s:6d} {t:9.3f} {1e3 * t / s:9.3f} '
                      f'{natoms * s / t:17.4e} {mon.peak:9d}', flush=True)
            if len(loops) == 2:
                (s1, t1), (s2, t2) = loops
                step = (t2 - t1) / (s2 - s1)
                marginal.append((style, neigh, natoms, s1, s2, step, t1 - s1 * step))
    if marginal:
        print(f'\nmarginal cost of a step (from two step counts; fixed = the rest of a run)\n'
              f'{"style":7s} {"neigh":5s} {"N":>9s} {"steps":>10s} {"ms/step":>9s} '
              f'{"particle-steps/s":>17s} {"fixed s":>8s}')
        for style, neigh, natoms, s1, s2, step, fixed in marginal:
            print(f'{style:7s} {neigh:5s} {natoms:9d} {f"{s1}/{s2}":>10s} {1e3 * step:9.3f} '
                  f'{natoms / step:17.4e} {fixed:8.3f}')
    if a.ncu:
        n, counts = parse_size(a.ncu)
        for case in a.cases.split(','):
            style, neigh = case.split(':')
            run_vars = warm.run_vars(style, neigh, n)
            runs = [ncu_split(a.lmp, a.workdir, kk, neigh, n, steps, style, int(a.stats),
                              run_vars) for steps in counts]
            if not all(runs):
                continue
            if len(runs) == 2:    # the kernels of the s2 - s1 extra steps alone
                steps = counts[1] - counts[0]
                split = {}
                for k, (cnt, ms) in runs[1].items():
                    cnt0, ms0 = runs[0].get(k, (0, 0.0))
                    if cnt > cnt0:    # kernels of the setup alone differ by noise only
                        split[k] = (cnt - cnt0, ms - ms0)
                what = f'steps {counts[0] + 1}-{counts[1]} (the difference of two runs)'
            else:
                steps, split = counts[0], runs[0]
                what = f'{steps} steps (+ setup)'
            total = sum(v[1] for v in split.values())
            print(f'\nper-kernel GPU time, {style} {neigh}, N = {n ** 3}, {what}, '
                  f'ncu gpu__time_duration.sum: {total / steps:.4f} ms/step in kernels')
            rows = sorted(split.items(), key=lambda kv: -kv[1][1])[:14]
            w = max(len('kernel'), *(len(label) for label, _ in rows))  # labels are not cut
            print(f'{"kernel":{w}s} {"launches":>8s} {"us/step":>9s} {"%":>6s}')
            for label, (cnt, ms) in rows:
                print(f'{label:{w}s} {cnt:8d} {1e3 * ms / steps:9.2f} '
                      f'{100 * ms / total:6.1f}')
    if a.ncu_detail:
        n, counts = parse_size(a.sizes.split(',')[0])
        for case in a.cases.split(','):
            style, neigh = case.split(':')
            run_vars = warm.run_vars(style, neigh, n)
            for regex in a.ncu_detail.split(','):    # one run each: the skip counts matches
                ncu_detail(a.lmp, a.workdir, kk, neigh, n, counts[-1], style, int(a.stats),
                           run_vars, regex)
    warm.remove()
    return 0


if __name__ == '__main__':
    sys.exit(main())
