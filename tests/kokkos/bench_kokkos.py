#!/usr/bin/env python3
"""Particle-steps per second of the rod gas (spherocyl/hooke/kk + nve/fincham/kk) and of
LAMMPS's gran/hooke/history/kk + nve/sphere/kk spheres at the same N, particle volume,
packing 0.045, k_n and e_n (tests/kokkos/in.kk_gas), one GPU. Prints one table row per run
and the peak GPU memory seen by nvidia-smi during it.

  bench_kokkos.py --lmp build/lmp --workdir DIR [--sizes 32:2000,64:1000,128:400,200:200]
"""
import argparse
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


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--lmp', required=True)
    ap.add_argument('--workdir', required=True)
    ap.add_argument('--sizes', default='32:2000,64:1000,128:400,200:200')
    ap.add_argument('--cases', default='rod:half,rod:full,sphere:half')
    a = ap.parse_args()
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
    print(f'{"style":7s} {"neigh":5s} {"N":>9s} {"steps":>6s} {"loop s":>9s} '
          f'{"ms/step":>9s} {"particle-steps/s":>17s} {"peak MiB":>9s}')
    for size in a.sizes.split(','):
        n, steps = map(int, size.split(':'))
        for case in a.cases.split(','):
            style, neigh = case.split(':')
            log = f'log.bench.{style}.{neigh}.{n}'
            mon = GpuMemory()
            mon.start()
            tl.run_lmp(a.lmp, 'in.kk_gas', a.workdir, log=log, echo='none', timeout=1800,
                       extra=kk + ['-pk', 'kokkos', 'neigh', neigh, 'newton', 'off'],
                       variables={'n': n, 'steps': steps, 'style': style})
            mon.stop = True
            mon.join()
            t, s, natoms = loop_time(os.path.join(a.workdir, log))
            print(f'{style:7s} {neigh:5s} {natoms:9d} {s:6d} {t:9.3f} {1e3 * t / s:9.3f} '
                  f'{natoms * s / t:17.4e} {mon.peak:9d}', flush=True)
    return 0


if __name__ == '__main__':
    sys.exit(main())
