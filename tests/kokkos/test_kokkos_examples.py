#!/usr/bin/env python3
# ctest-label: kokkos
"""Every example input (examples/*/in.*, found by glob) runs with the /kk styles
(-k on ... -sf kk -pk kokkos neigh half newton off) and gives the thermo output of the same
input without the suffix: each run's last thermo row, column by column, to a relative 1e-8.
This catches /kk styles that run but silently compute something else.

The inputs are copied (the whole examples/ tree, so that one example may read another's data)
into a work folder, once for the CPU and once for the /kk runs, and rewritten:
  * every `run N` line with N other than 0 (a literal, ${var} or $(expr)) becomes
    `run STEPS` (default 50); `run 0` stays;
  * before each run line, `thermo_modify format float %.16g` (8 digits would hide any
    difference below 1e-8);
  * at the end, `info system computes fixes`: the styles in use, so the test can require the
    atom style of the /kk run to be a /kk one and list the styles that ran on the host.
Inputs of several modes run once per mode (MODES below); an input not named there runs with
its defaults, so a new example is covered as it is added. Both runs must exit 0 and print no
ERROR. A mode that cannot run under KOKKOS (NO_KK, with the reason) must fail there with the
error named, so the test notices when it starts to work.
"""
import glob
import os
import re
import shutil
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import spherocyl_testlib as tl  # noqa: E402

EXAMPLES = os.path.join(tl.ROOT, "examples")

# -var settings per input (relative to examples/): one run per entry
MODES = {
    "collision/in.collision": [{"case": c} for c in
                               ("headon", "endtoend", "crossed", "offcentre", "tshape")]
    + [{"case": "offcentre", "damping": "effective"}, {"case": "tshape", "limit": "yes"}],
    "dem/in.pour": [{}, {"integ": "nve"}, {"insert": "deposit"}],
    "hcs/in.hcs": [{}, {"start": "lattice", "n": 4, "ndump": 0},
                   {"data": "../spheres-vs-rods/data.rods-xi1", "ndump": 0}],
}
# modes that cannot run under KOKKOS: input -> (test of the -var settings, error, reason)
NO_KK = {
    "dem/in.pour": (lambda v: v.get("insert", "pour") == "pour",
                    "Cannot yet use fix pour with the KOKKOS package",
                    "LAMMPS's fix pour refuses KOKKOS (GRANULAR/fix_pour.cpp); "
                    "-var insert deposit (fix deposit) runs instead"),
}
# looser bounds: input -> (tolerance, reason); none needed so far
TOLERANCE = {}
RUN = re.compile(r"^(\s*run\s+)(\S+)(.*)$")
STYLE = re.compile(r"^(?:Atom style\s+=\s+(\S+)|Atoms .* style = (\S+)"
                   r"|(?:Compute|Fix)\[\s*\d+\]:\s+\S+\s+style = (\S+))", re.M)


def rewrite(path, steps):
    """Shortens every `run N` (N != 0) of the input file to `run steps`, prints thermo floats
    in full before each run and lists the styles at the end."""
    lines = []
    with open(path) as f:
        for line in f:
            m = RUN.match(line)
            if m:
                lines.append("thermo_modify format float %.16g\n")
                if m.group(2) != "0":
                    line = f"{m.group(1)}{steps}{m.group(3)}\n"
            lines.append(line)
    lines.append("\ninfo system computes fixes\n")
    with open(path, "w") as f:
        f.writelines(lines)


def styles(out):
    """The atom style, then the pair, compute and fix styles that `info` names in LAMMPS
    output (without LAMMPS's internal fixes, whose names are in capitals)."""
    names = [next(g for g in m.groups() if g).rstrip(",") for m in STYLE.finditer(out)]
    return names[:1] + [n for n in names[1:] if not n.isupper()]


def last_rows(log):
    """The last thermo row of each run of a log: list of dicts column -> value."""
    return [{c: v[-1] for c, v in block.items()} for block in tl.lammpslog.read_thermo(log)]


def compare(cpu, kk):
    """Worst relative difference over the last rows of all runs, and its (run, column);
    None if the runs or columns differ."""
    if len(cpu) != len(kk) or any(a.keys() != b.keys() for a, b in zip(cpu, kk)):
        return None
    worst, where = 0.0, None
    for k, (a, b) in enumerate(zip(cpu, kk)):
        for c in a:
            scale = max(abs(a[c]), abs(b[c]))
            d = abs(a[c] - b[c]) / scale if scale > 0 else 0.0
            if d >= worst:
                worst, where = d, (k, c)
    return worst, where


def run(a, extra, folder, infile, variables, log, expect_ok=True):
    """Runs one input in its folder; returns (exit 0 without ERROR, screen output). Prints
    the output's tail if the outcome is not the expected one."""
    r = tl.run_lmp(a.lmp, infile, folder, log=log, variables=variables, extra=extra,
                   screen=True, echo="none", timeout=600, check=False)
    ok = r.rc == 0 and "ERROR" not in r.out and os.path.exists(os.path.join(folder, log))
    if ok != expect_ok:
        print(r.out[-2500:])
    return ok, r.out


def main():
    ap = tl.parser(__doc__)
    ap.add_argument("--steps", type=int, default=50, help="length of each shortened run")
    ap.add_argument("--tol", type=float, default=1e-8)
    ap.add_argument("--kk", default=None,
                    help='replace the -k/-sf arguments (e.g. "-k on t 1 -sf kk")')
    ap.add_argument("--only", default=None, help="regex: run only the matching inputs")
    a = tl.parse_args(ap)
    kk = a.kk.split() if a.kk else tl.kokkos_args(a.lmp)
    if kk is None:
        tl.skip_kokkos(f"{a.lmp} has no KOKKOS package: it needs a LAMMPS built with "
                       "-D PKG_KOKKOS=on and a Kokkos (doc/kokkos_spherocyl.rst)")
    kk = kk + ["-pk", "kokkos", "neigh", "half", "newton", "off"]

    inputs = sorted(os.path.relpath(p, EXAMPLES)
                    for p in glob.glob(os.path.join(EXAMPLES, "*", "in.*")))
    if a.only:
        inputs = [i for i in inputs if re.search(a.only, i)]
    ck = tl.Checks()
    if not a.only:
        stale = sorted((set(MODES) | set(NO_KK) | set(TOLERANCE)) - set(inputs))
        ck.check(not stale, f"every input named in MODES, NO_KK, TOLERANCE exists "
                 f"({', '.join(stale) or 'yes'})")
    trees = {}
    for side in ("cpu", "kk"):
        trees[side] = os.path.join(a.workdir, side)
        shutil.rmtree(trees[side], ignore_errors=True)
        shutil.copytree(EXAMPLES, trees[side])
        for i in inputs:
            rewrite(os.path.join(trees[side], i), a.steps)

    print(f"{len(inputs)} inputs, runs of {a.steps} steps, /kk arguments: {' '.join(kk)}")
    for i in inputs:
        tol = TOLERANCE.get(i, (a.tol, ""))[0]
        for k, variables in enumerate(MODES.get(i, [{}])):
            name = f"{i} " + " ".join(f"{v}={x}" for v, x in variables.items())
            log = f"log.{os.path.basename(i)[3:]}.{k}"
            folder = {side: os.path.join(trees[side], os.path.dirname(i)) for side in trees}
            t0 = time.time()
            infile = os.path.basename(i)
            cpu_ok, _ = run(a, [], folder["cpu"], infile, variables, log)
            no_kk = NO_KK.get(i)
            if no_kk and no_kk[0](variables):
                kk_ok, kk_out = run(a, kk, folder["kk"], infile, variables, log, expect_ok=False)
                ck.check(cpu_ok, f"{name}: CPU run exits 0 without ERROR")
                ck.check(not kk_ok and no_kk[1] in kk_out,
                         f"{name}: not run under KOKKOS: {no_kk[2]} (the /kk run stops with "
                         f"'{no_kk[1]}'; if it runs now, move it out of NO_KK)")
                continue
            kk_ok, kk_out = run(a, kk, folder["kk"], infile, variables, log)
            if not ck.check(cpu_ok and kk_ok, f"{name}: CPU and /kk runs exit 0 without ERROR"):
                continue
            used = styles(kk_out)
            host = sorted({st for st in used[1:] if not st.endswith("/kk") and st != "none"})
            ck.check(used and used[0].endswith("/kk"),
                     f"{name}: /kk run with atom style {used[0] if used else '?'}; "
                     f"styles on the host: {', '.join(host) or 'none'}")
            rows = {side: last_rows(os.path.join(folder[side], log)) for side in trees}
            cmp_ = compare(rows["cpu"], rows["kk"])
            if not ck.check(cmp_ is not None and rows["cpu"],
                            f"{name}: the same thermo runs and columns ({len(rows['cpu'])} runs)"):
                continue
            worst, (run_k, col) = cmp_
            ck.check(worst < tol, f"{name}: last thermo rows of {len(rows['cpu'])} runs agree: "
                     f"max relative difference {worst:.2e} ({col}, run {run_k + 1}) < {tol:g} "
                     f"[{time.time() - t0:.1f} s]")
    ck.exit()


if __name__ == "__main__":
    main()
