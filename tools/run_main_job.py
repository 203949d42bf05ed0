#!/usr/bin/python3
"""The README's main job: a small HCS case of rods (N = 1000, xi = 3, e_n = 0.88) with the
paper's parameters, its LAMMPS granular-sphere reference from the same translational start,
the analysis and one plot.

  tools/run_main_job.py --lmp build/lmp --out out/main
  tools/run_main_job.py --lmp build-gpu/lmp --kokkos --n 32768 --out out/main-gpu   # one GPU

Writes OUT/<case>/ (data, log, series, snapshots, result.json), OUT/main_job.png and
OUT/summary.txt. Runs in about 1-2 minutes on one core of a 2-core machine. --kokkos: the
/kk styles on one GPU, the spheres with LAMMPS's gran/hooke/history/kk. The two cases run one
after the other: two LAMMPS processes on one GPU share it by time slices (run at once, each
took about 3.9 ms per step on an H100, against 0.38 ms for in.hcs alone; doc/howto_hcs.rst).
--mps runs them at once under a CUDA MPS daemon of their own (tools/hcs/mps.py), where they
run side by side.
"""
import argparse
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from hcs import mps, runner  # noqa: E402
from hcs_analyze import summary  # noqa: E402

try:    # a GPU machine may lack matplotlib: the runs and the summary need only numpy
    from hcs import plots  # noqa: E402
except ImportError as e:
    plots, NO_PLOTS = None, str(e)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--lmp", default=os.path.join(runner.ROOT, "build", "lmp"))
    p.add_argument("--out", default=os.path.join(runner.ROOT, "out", "main"))
    p.add_argument("--n", type=int, default=1000, help="number of rods (default 1000)")
    p.add_argument("--xi", type=float, default=3.0)
    p.add_argument("--en", type=float, default=0.88)
    p.add_argument("--np", type=int, default=1, help="MPI ranks")
    p.add_argument("--force", action="store_true", help="rerun finished cases")
    p.add_argument("--kokkos", action="store_true",
                   help="the /kk styles on one GPU: " + " ".join(runner.KOKKOS_GPU_ARGS))
    p.add_argument("--mps", action="store_true",
                   help="both cases at once under a CUDA MPS daemon (one GPU)")
    p.add_argument("--lmp-args", default="", help="other LAMMPS command-line arguments")
    a = p.parse_args(argv)
    lmp_args = a.lmp_args.split() or (runner.KOKKOS_GPU_ARGS if a.kokkos else [])
    if not os.access(a.lmp, os.X_OK):
        p.error(f"no LAMMPS executable at {a.lmp} (build first: cmake --build build)")
    os.makedirs(a.out, exist_ok=True)
    t_start = time.time()
    common = dict(seed=1, vth=5.0, elastic=5.0, tstop=0.04, modes=16)
    rods = runner.Case("rods", a.n, a.xi, a.en, ndump=2, **common)
    sph = dict(pair="gran/hooke/history", cevery=100) if a.kokkos else {}
    spheres = runner.Case("granular-spheres", a.n, 1.0, a.en, **common, **sph)
    print(f"main job: {rods.name} and {spheres.name} in {a.out}"
          + (f" (LAMMPS arguments {' '.join(lmp_args)})" if lmp_args else "")
          + (", both at once under CUDA MPS" if a.mps else ""), flush=True)
    with mps.daemon(enabled=a.mps):
        r_rods, r_sph = runner.run_grid([rods, spheres], a.lmp, a.out, a.np, force=a.force,
                                        jobs=2 if a.mps else 1, lmp_args=lmp_args)
    png = os.path.join(a.out, "main_job.png")
    if plots:
        plots.fig_run(r_rods, png)
        plots.fig_spheres([(f"rods xi={a.xi:g}", r_rods),
                           (f"LAMMPS {spheres.pair} spheres", r_sph)],
                          os.path.join(a.out, "main_job_vs_spheres.png"))
    else:
        png = (f"none ({NO_PLOTS}); run this again with the same --out where matplotlib is: "
               "it keeps the finished runs and draws the plots")
    text = summary(r_rods) + "\n" + summary(r_sph) + \
        f"\nwall time {time.time() - t_start:.0f} s (LAMMPS: rods {r_rods['wall_s']:.0f} s, " \
        f"spheres {r_sph['wall_s']:.0f} s)\nplots: {png}\n"
    with open(os.path.join(a.out, "summary.txt"), "w") as f:
        f.write(text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
