"""The helper library of every Python test (tests/scripts, tests/kokkos): options, running lmp
(also under mpirun and with the /kk styles), lmp -h queries, skips and pass/fail checks.
Dumps and logs are read with the readers of tools/hcs (lammpsdump, lammpslog), re-exported
here; the HCS analysis (hcs.*) is importable after this module.

A test script starts with
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
    import spherocyl_testlib as tl
"""
import argparse
import functools
import os
import re
import shutil
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "tools"))

from hcs import lammpsdump, lammpslog  # noqa: E402,F401  (re-exported for the tests)

SKIP = 77             # ctest SKIP_RETURN_CODE
HOST_THREADS = 2      # Kokkos threads of the /kk tests on OpenMP/Serial builds
MPI_ENV = {"OMPI_ALLOW_RUN_AS_ROOT": "1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1",
           "OMPI_MCA_rmaps_base_oversubscribe": "1"}


# ---- options ---------------------------------------------------------------------------------

def parser(description=None):
    """The options every test takes (ctest passes all three); add more, then parse_args()."""
    p = argparse.ArgumentParser(description=description)
    p.add_argument("--lmp", default=os.path.join(ROOT, "build", "lmp"))
    p.add_argument("--mpirun", default=shutil.which("mpirun") or "")
    p.add_argument("--workdir", default=None,
                   help="work directory (default build/tests/<script name>)")
    return p


def parse_args(p=None, need_lmp=True):
    """Parses the options: lmp made absolute (runs happen in the work directory) and, with
    need_lmp, checked to be an executable; mpirun None unless it is an executable; the work
    directory created."""
    a = (p or parser()).parse_args()
    a.lmp = os.path.abspath(a.lmp)
    if need_lmp and not (os.path.isfile(a.lmp) and os.access(a.lmp, os.X_OK)):
        sys.exit(f"error: --lmp {a.lmp} is not an executable LAMMPS (build it first: "
                 "bash scripts/build.sh)")
    a.mpirun = shutil.which(a.mpirun) if a.mpirun else None
    if a.workdir is None:
        name = os.path.splitext(os.path.basename(sys.argv[0]))[0]
        a.workdir = os.path.join(ROOT, "build", "tests", name)
    a.workdir = os.path.abspath(a.workdir)
    os.makedirs(a.workdir, exist_ok=True)
    return a


# ---- skips and checks ------------------------------------------------------------------------

def skip(reason):
    print(f"SKIP: {reason}")
    sys.exit(SKIP)


def kokkos_required():
    """CI sets SPHEROCYL_REQUIRE_KOKKOS=1 where the /kk styles must be tested."""
    return os.environ.get("SPHEROCYL_REQUIRE_KOKKOS", "0") not in ("", "0")


def skip_kokkos(reason):
    """Skip a kokkos test, or fail it when SPHEROCYL_REQUIRE_KOKKOS=1."""
    if kokkos_required():
        print(f"FAIL: {reason} (SPHEROCYL_REQUIRE_KOKKOS=1: the kokkos tests must run here)")
        sys.exit(1)
    skip(reason)


def require_mpirun(a, kokkos=False):
    if not a.mpirun:
        (skip_kokkos if kokkos else skip)("no mpirun (pass --mpirun; Open MPI: openmpi-bin)")


class Checks:
    """Named pass/fail checks; exit() prints the tally and exits 1 if any failed."""

    def __init__(self):
        self.passed = 0
        self.failed = 0

    def check(self, ok, what):
        print(("PASS " if ok else "FAIL ") + what)
        if ok:
            self.passed += 1
        else:
            self.failed += 1
        return ok

    def exit(self):
        print(f"{self.passed} passed, {self.failed} failed")
        sys.exit(1 if self.failed else 0)


# ---- lmp -h ----------------------------------------------------------------------------------

@functools.lru_cache(maxsize=None)
def lmp_help(lmp):
    r = subprocess.run([lmp, "-h"], capture_output=True, text=True, timeout=120)
    return r.stdout


def has_style(lmp, kind, name):
    """True if the LAMMPS executable lists the style (lmp -h), kind e.g. 'pair', 'fix'."""
    m = re.search(rf"^\* {kind} styles:?\s*$(.*?)^\* ", lmp_help(lmp), re.I | re.M | re.S)
    return bool(m) and name in m.group(1).split()


def skip_unless_styles(lmp, *styles):
    """Skips the test unless every (kind, name) style is in lmp."""
    for kind, name in styles:
        if not has_style(lmp, kind, name):
            skip(f"{kind} style {name} is not in {lmp}")


def kokkos_args(lmp, threads=HOST_THREADS):
    """-k/-sf arguments for this lmp: one GPU if it was built for CUDA/HIP/SYCL, else `threads`
    host threads. None if lmp has no KOKKOS package."""
    try:
        out = lmp_help(lmp)
    except (OSError, subprocess.TimeoutExpired):
        return None
    # every lmp -h mentions the -kokkos switch; only KOKKOS builds print the package API line
    api = [line for line in out.splitlines() if "KOKKOS package API" in line]
    if not api:
        return None
    gpu = any(b in api[0] for b in ("CUDA", "HIP", "SYCL"))
    k = ["-k", "on", "g", "1"] if gpu else ["-k", "on", "t", str(threads)]
    return k + ["-sf", "kk"]


# ---- running lmp -----------------------------------------------------------------------------

def mpirun_cmd(mpirun, nprocs):
    return [mpirun, "--allow-run-as-root", "--oversubscribe", "-np", str(nprocs)]


class Run:
    """What run_lmp returns: the exit status rc and out = stdout + stderr."""

    def __init__(self, rc, out):
        self.rc, self.out = rc, out


def run_lmp(lmp, infile, workdir, log="none", nprocs=1, mpirun=None, variables=None,
            extra=(), screen=False, echo=None, timeout=None, always_mpirun=False, check=True):
    """Runs lmp -in infile (relative to workdir, where it runs) on nprocs ranks; returns a Run.
    screen=False adds -screen none; echo sets -echo. Runs on one rank use mpirun only with
    always_mpirun. With check, raises RuntimeError (after printing the output and the log
    tail) if lmp fails."""
    cmd = [lmp, "-in", infile, "-log", log, "-nocite"]
    if not screen:
        cmd += ["-screen", "none"]
    if echo:
        cmd += ["-echo", echo]
    for k, v in (variables or {}).items():
        cmd += ["-var", k, str(v)]
    cmd += list(extra)
    if nprocs > 1 or always_mpirun:
        if not mpirun:
            raise RuntimeError(f"{nprocs} ranks asked but there is no mpirun")
        cmd = mpirun_cmd(mpirun, nprocs) + cmd
    r = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True, timeout=timeout,
                       env=dict(os.environ, **MPI_ENV))
    if r.returncode != 0 and check:
        print(r.stdout[-3000:] + r.stderr[-3000:])
        logpath = os.path.join(workdir, log)
        if log != "none" and os.path.exists(logpath):
            print(open(logpath).read()[-3000:])
        raise RuntimeError(f"lmp failed ({r.returncode}): {' '.join(cmd)}")
    if nprocs > 1 and check:
        check_ranks(r.stdout + r.stderr, os.path.join(workdir, log) if log != "none" else None,
                    nprocs, cmd)
    return Run(r.returncode, r.stdout + r.stderr)


def check_ranks(out, logpath, nprocs, cmd=()):
    """Raises RuntimeError unless every `Loop time of ... on N procs` line of the run (screen
    output and log) has N = nprocs. A LAMMPS built without MPI under mpirun runs nprocs
    identical serial copies, whose dumps agree with a 1-rank run whatever the code does."""
    text = out
    if logpath and os.path.exists(logpath):
        with open(logpath) as f:
            text += f.read()
    procs = {t["procs"] for t in lammpslog.loop_times(text)}
    if procs and procs != {nprocs}:
        raise RuntimeError(f"{nprocs} ranks asked, but the run reports {sorted(procs)} "
                           f"(a LAMMPS built without MPI?): {' '.join(cmd)}")


def run_script(a, script, name, nprocs=1, variables=None, **kw):
    """Writes the input text `script` to workdir/name and runs it (run_lmp) with screen output;
    skips the test if nprocs > 1 and there is no mpirun."""
    if nprocs > 1:
        require_mpirun(a)
    with open(os.path.join(a.workdir, name), "w") as f:
        f.write(script)
    return run_lmp(a.lmp, name, a.workdir, nprocs=nprocs, mpirun=a.mpirun,
                   variables=variables, screen=True, **kw)


# ---- stand-ins ---------------------------------------------------------------------------------

# nvidia-cuda-mps-control for tests on machines without a GPU: it logs each call (its
# arguments, the pipe directory, a command read on stdin) to $STUB_LOG, makes the daemon's
# control pipe for -d and removes it for quit
MPS_CONTROL_STUB = """#!/bin/sh
echo "args=$* pipe=$CUDA_MPS_PIPE_DIRECTORY" >> "$STUB_LOG"
if [ "$1" = -d ]; then touch "$CUDA_MPS_PIPE_DIRECTORY/control"; exit 0; fi
read cmd
echo "stdin=$cmd" >> "$STUB_LOG"
[ "$cmd" = quit ] && rm -f "$CUDA_MPS_PIPE_DIRECTORY/control"
exit 0
"""


def write_executable(path, text):
    with open(path, "w") as f:
        f.write(text)
    os.chmod(path, os.stat(path).st_mode | 0o100)
    return path


# ---- comparisons -----------------------------------------------------------------------------

def max_rel_diff(a, b, floor=1e-300):
    """Max over columns of |a-b| / max(|a|, |b|, scale) with scale the column's max magnitude
    (a, b: dicts column -> array)."""
    import numpy as np
    worst = 0.0
    for c in a:
        scale = max(np.max(np.abs(a[c])), np.max(np.abs(b[c])), floor)
        worst = max(worst, float(np.max(np.abs(a[c] - b[c])) / scale))
    return worst


# ---- Kokkos tests ----------------------------------------------------------------------------

def kokkos_start(p, infile):
    """Common start of a Kokkos test: adds --kk (replaces the -k/-sf arguments) to the
    parser p, parses, finds the Kokkos arguments and copies `infile` (from tests/kokkos) into
    the work directory. Returns (args, kokkos args); skips (or fails, see skip_kokkos) when lmp
    has no KOKKOS package."""
    p.add_argument("--kk", default=None,
                   help='replace the -k/-sf arguments (e.g. "-k on t 1 -sf kk")')
    a = parse_args(p)
    kk = a.kk.split() if a.kk else kokkos_args(a.lmp)
    if kk is None:
        skip_kokkos(f"{a.lmp} has no KOKKOS package: it needs a LAMMPS built with "
                    "-D PKG_KOKKOS=on and a Kokkos (doc/kokkos_spherocyl.rst)")
    shutil.copy(os.path.join(ROOT, "tests", "kokkos", infile), os.path.join(a.workdir, infile))
    return a, kk


def per_atom_state_differences(ref, other):
    """Per-atom differences of two final states of tests/kokkos/in.kk_dense (lammpsdump
    snapshots with id x y z vx vy vz omegax omegay omegaz and the 4 quaternion components):
    position relative to the box (periodic images folded), v, omega and quat relative to each
    atom's own magnitude (floored at 1e-3 of the rms). Returns {name: array}."""
    import numpy as np
    c, g = ref.data, other.data
    if c.shape != g.shape or not (c[:, 0] == g[:, 0]).all():
        raise ValueError("the two dumps hold different atoms")
    box = ref.box
    dx = g[:, 1:4] - c[:, 1:4]
    dx -= box * np.round(dx / box)
    err = {"x": np.linalg.norm(dx, axis=1) / box.min()}
    for name, cols in (("v", slice(4, 7)), ("omega", slice(7, 10)), ("quat", slice(10, 14))):
        d = np.linalg.norm(g[:, cols] - c[:, cols], axis=1)
        mag = np.linalg.norm(c[:, cols], axis=1)
        floor = 1e-3 * np.sqrt(np.mean(mag ** 2))
        err[name] = d / np.maximum(mag, floor)
    return err
