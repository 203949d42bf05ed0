#!/usr/bin/python3
# ctest-label: input
"""The SLURM job scripts of examples/cluster: every script passes `bash -n` (and shellcheck,
where installed) and sets no site-specific partition or account; the CPU script runs the HCS input here at N = 64 with a
stand-in `srun` (mpirun -np 2, or the command itself without mpirun), from a data file and
from the lattice start, analyses it with tools/hcs_analyze.py (or says it skipped that, where
matplotlib is missing), and refuses a lattice start of a non-cube N; one task of the study
array runs a whole case at N = 64 and leaves the folder and result.json that
tools/run_hcs_study.py expects for it."""
import glob
import json
import os
import re
import shutil
import stat
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import spherocyl_testlib as tl  # noqa: E402
from hcs import lammpslog, runner  # noqa: E402

CLUSTER = os.path.join(tl.ROOT, "examples", "cluster")
JOBS = ("hcs_cpu.sh", "hcs_gpu.sh", "hcs_study_array.sh")
SITE = re.compile(r"^#SBATCH\s+(-p|-A|-q|--partition|--account|--qos|--reservation)\b", re.M)
SHORT = "-var elastic 0.5 -var tcool 0.2 -var nsnap 1 -var ndump 1 -var modes 0"


def shim(folder, command):
    """A folder holding an executable `srun` that runs `command "$@"`."""
    os.makedirs(folder, exist_ok=True)
    path = os.path.join(folder, "srun")
    with open(path, "w") as f:
        f.write(f'#!/bin/sh\nexec {command} "$@"\n')
    os.chmod(path, os.stat(path).st_mode | stat.S_IXUSR)
    return folder


def job(a, script, srun_dir, out, **settings):
    """Runs a job script as sbatch would, outside SLURM; returns (rc, output)."""
    env = {k: v for k, v in os.environ.items() if not k.startswith("SLURM_")}
    env.update(tl.MPI_ENV)
    env.update({"PATH": srun_dir + os.pathsep + env.get("PATH", ""), "LMP": a.lmp,
                "PYTHON": sys.executable, "OUT": out, "N": "64"})
    env.update({k: str(v) for k, v in settings.items()})
    r = subprocess.run(["bash", os.path.join(CLUSTER, script)], cwd=a.workdir, env=env,
                       capture_output=True, text=True, timeout=600)
    return r.returncode, r.stdout + r.stderr


def main():
    a = tl.parse_args()
    tl.skip_unless_styles(a.lmp, ("pair", "spherocyl/hooke"), ("fix", "nve/fincham"))
    c = tl.Checks()

    scripts = sorted(glob.glob(os.path.join(CLUSTER, "*.sh")))
    names = [os.path.basename(s) for s in scripts]
    c.check(all(j in names for j in JOBS), f"job scripts {', '.join(JOBS)} are there")
    for s in scripts:
        r = subprocess.run(["bash", "-n", s], capture_output=True, text=True)
        c.check(r.returncode == 0, f"bash -n {os.path.basename(s)} {r.stderr.strip()}")
        site = SITE.findall(open(s).read())
        c.check(not site, f"{os.path.basename(s)}: no site-specific #SBATCH {site or ''}")
    if shutil.which("shellcheck"):
        r = subprocess.run(["shellcheck", "-x", "-P", "SCRIPTDIR"] + scripts,
                           capture_output=True, text=True)
        c.check(r.returncode == 0, f"shellcheck finds nothing {r.stdout[-2000:]}")

    mpi = shim(os.path.join(a.workdir, "srun-mpi"),
               " ".join(tl.mpirun_cmd(a.mpirun, 2)) if a.mpirun else "")
    ranks = 2 if a.mpirun else 1
    mpl = subprocess.run([sys.executable, "-c", "import matplotlib"]).returncode == 0
    direct = shim(os.path.join(a.workdir, "srun-direct"), "")

    for start in ("data", "lattice"):
        out = os.path.join(a.workdir, f"cpu-{start}")
        rc, text = job(a, "hcs_cpu.sh", mpi if start == "data" else direct, out,
                       START=start, HCS_VARS=SHORT)
        n = ranks if start == "data" else 1
        log = os.path.join(out, "log.lammps")
        if not c.check(rc == 0 and os.path.exists(log), f"hcs_cpu.sh START={start} N=64 "
                       f"on {n} rank(s): exit 0 ({rc})"):
            print(text[-3000:])
            continue
        info = lammpslog.cooling_info(log)
        loops = lammpslog.loop_times(open(log).read())
        c.check(info["N"] == 64 and loops and all(x["procs"] == n for x in loops),
                f"  log: N = {info['N']}, runs on {sorted({x['procs'] for x in loops})} ranks")
        c.check(os.path.exists(os.path.join(out, "hcs.temps")), "  hcs.temps is written")
        if mpl:
            c.check(os.path.exists(os.path.join(out, "result.json")),
                    "  tools/hcs_analyze.py wrote result.json")
        else:
            c.check("analysis skipped" in text, "  no matplotlib here: the analysis is skipped, "
                    "with the command for later")

    rc, text = job(a, "hcs_cpu.sh", direct, os.path.join(a.workdir, "cpu-bad"),
                   START="lattice", N=60)
    c.check(rc != 0 and "needs a cube N" in text, "START=lattice N=60 stops: needs a cube N")

    # array task 2 of the default grid: xi = 3, e_n = 0.88
    study = os.path.join(a.workdir, "study")
    rc, text = job(a, "hcs_study_array.sh", direct, study, SLURM_ARRAY_TASK_ID=2)
    name = runner.Case("rods", 64, 3.0, 0.88, seed=1).name
    res = os.path.join(study, name, "result.json")
    if c.check(rc == 0 and os.path.exists(res),
               f"hcs_study_array.sh task 2: exit 0, {name}/result.json ({rc})"):
        r = json.load(open(res))
        c.check(r["name"] == name and r["kind"] == "rods" and r["N"] == 64
                and abs(r["en"] - 0.88) < 1e-12 and os.path.isabs(r["prefix"])
                and "t0_fit_tr" in r,
                f"  result.json: {r['name']}, kind {r['kind']}, N {r['N']}, e_n {r['en']}, "
                f"Haff t0 {r.get('t0_fit_tr', float('nan')):.4g} s")
    else:
        print(text[-3000:])
    rc, text = job(a, "hcs_study_array.sh", direct, study, SLURM_ARRAY_TASK_ID=8)
    c.check(rc != 0 and "only 4 x 2 cases" in text, "array task 8 stops: the grid has 8 cases")
    c.exit()


if __name__ == "__main__":
    main()
