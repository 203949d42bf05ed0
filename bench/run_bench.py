#!/usr/bin/python3
"""SPHEROCYL benchmark suite: one command runs it and writes doc/performance.rst.

    bench/run_bench.py --lmp build/lmp            # full suite
    bench/run_bench.py --lmp build/lmp --quick    # a smoke run (short, 1 repetition)

The same gas (packing 0.045, the paper's material, e_n = 0.88, bench/gas.py) is run with
  rods xi=1..4      pair spherocyl/hooke + fix nve/fincham (ours)
  granular          pair granular hooke ... damping coeff_restitution + fix nve/sphere (LAMMPS)
  hooke/history     pair gran/hooke/history + fix nve/sphere (LAMMPS)
  BODY rods xi=3    pair body/rounded/polyhedron + fix nve/body (LAMMPS)
Runs of one group are interleaved (A B C ... A B C ...), each repeated --reps times. Timing is
LAMMPS's own "Loop time"; peak memory is /usr/bin/time -v's maximum resident set size (for
MPI runs: of the largest rank). One-rank runs are pinned with taskset to --core.
This is not a test: it prints figures and ratios, and exits 0 unless nothing could run.
"""

import argparse
import datetime
import json
import os
import platform
import re
import shlex
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import body_pair  # noqa: E402
import gas  # noqa: E402  (also puts tools/ on the path)
from hcs import lammpslog  # noqa: E402

# name: (label, input file, data style, xi, per-style variables)
CASES = {
    "rod1": ("rods xi=1 (l=0)", "in.spherocyl_rods", "spherocyl", 1.0, {}),
    "rod2": ("rods xi=2", "in.spherocyl_rods", "spherocyl", 2.0, {}),
    "rod3": ("rods xi=3", "in.spherocyl_rods", "spherocyl", 3.0, {}),
    "rod4": ("rods xi=4", "in.spherocyl_rods", "spherocyl", 4.0, {}),
    "granular": ("LAMMPS granular hooke spheres", "in.sphere_granular", "sphere", 1.0, {}),
    "hookehist": ("LAMMPS gran/hooke/history spheres", "in.sphere_hooke_history", "sphere", 1.0,
                  {"gamman": gas.gamma_n_kg_per_s() / gas.M12}),
    "body3": ("LAMMPS BODY rods xi=3", "in.body_rods", "body", 3.0,
              {"cn": gas.gamma_n_kg_per_s()}),
    # long rods do not fit the lattice of gas.py: spherocyl/create places them in the input
    "packed3": ("rods xi=3, packing 0.1", "in.spherocyl_packed", None, 3.0, {"phi": 0.1}),
    "packed20": ("rods xi=20, packing 0.1", "in.spherocyl_packed", None, 20.0, {"phi": 0.1}),
    # the same with the input's own skin of 9 mm (about 2 r at xi = 20, r at xi = 3): the long
    # rods' neighbor list is made again a third as often
    "packed3w": ("rods xi=3, packing 0.1, 9 mm skin", "in.spherocyl_packed", None, 3.0,
                 {"phi": 0.1, "skin": 0.009}),
    "packed20w": ("rods xi=20, packing 0.1, 9 mm skin", "in.spherocyl_packed", None, 20.0,
                  {"phi": 0.1, "skin": 0.009}),
}
PACKED = ("packed3", "packed20", "packed3w", "packed20w")
MPI_STEPS = 0.3   # 2-rank runs are shorter: they are slow whenever the 2 cores are shared
REFS = ("granular", "hookehist")
SPHERES = ("rod1", "granular", "hookehist")    # l = 0: Haff's law applies
GAS = [c for c in CASES if c not in PACKED]      # the cases of the lattice gas

# Steps per run: each run lasts about a second or more at full speed on one core.
STEPS = {4096: {"fast": 10000, "body": 1000, "packed": 3000},
         32768: {"fast": 1000, "body": 100},
         262144: {"fast": 200, "body": 20}}


def groups(args):
    """(title, N, ranks, cases) groups; runs inside a group are interleaved."""
    g = [("N=4096, 1 rank", 4096, 1, GAS),
         ("N=32768, 1 rank", 32768, 1, GAS),
         ("N=4096, packing 0.1, 1 rank", 4096, 1, list(PACKED))]
    if not args.no_mpi:
        mpi = [c for c in ("rod1", "rod3", "granular", "body3") if c in CASES]
        # 1 and 2 ranks interleaved in one group, so both see the same machine
        g.append(("N=4096, 1 and 2 ranks", 4096, (1, 2), mpi))
        g.append(("N=32768, 1 and 2 ranks", 32768, (1, 2), mpi))
    if not args.no_large:
        big = ["rod1", "rod3", "granular", "body3"]
        g.append(("N=262144, 1 rank", 262144, 1, [c for c in big if c in CASES]))
    if args.only:
        keep = set(args.only.split(","))
        g = [(t, n, p, [c for c in cs if c in keep]) for t, n, p, cs in g]
    return [x for x in g if x[3]]


def data_file(args, style, n, xi):
    if style is None:                    # the input creates its particles
        return "none"
    path = os.path.join(args.workdir, f"gas{gas.VERSION}_{style}_N{n}_xi{xi:g}_s{args.seed}.data")
    if not os.path.exists(path):
        g = gas.Gas(n, xi, args.seed)
        g.write(path + ".tmp", style)
        os.replace(path + ".tmp", path)
    return path


def command(args, case, n, ranks, steps, data, log):
    label, infile, style, xi, extra = CASES[case]
    var = {"data": data, "steps": steps, "dt": repr(gas.DT), "skin": args.skin,
           "thermo": max(steps // 5, 1), "kn": gas.KN, "en": gas.EN}
    if style is None:
        var.update(n=n, xi=xi, seed=args.seed)
    var.update(extra)
    lmp = [args.lmp, "-in", os.path.join(HERE, infile), "-log", log,
           "-screen", "none"]
    for k, v in var.items():
        lmp += ["-var", k, str(v)]
    if ranks == 1:
        pre = ["taskset", "-c", str(args.core)]
    else:
        # waiting ranks yield the core: on a machine shared with other work a spinning rank
        # would otherwise stall its partner whenever the scheduler takes one of the cores
        pre = [args.mpirun, "--allow-run-as-root", "--oversubscribe", "--bind-to", "none",
               "--mca", "mpi_yield_when_idle", "1", "-np", str(ranks)]
    return ["/usr/bin/time", "-v"] + pre + lmp


def parse(log, stderr):
    out = {}
    text = open(log).read() if os.path.exists(log) else ""
    loops = lammpslog.loop_times(text)
    if loops:
        out["loop"] = loops[0]["time"]
        out["steps"] = loops[0]["steps"]
        out["natoms"] = loops[0]["atoms"]
    m = re.search(r"([0-9.]+)% CPU use", text)
    if m:
        out["cpu"] = float(m.group(1))
    for sec in ("Pair", "Neigh", "Comm", "Modify"):
        m = re.search(rf"^{sec}\s*\|.*\|\s*([0-9.]+)\s*$", text, re.M)
        if m:
            out[sec.lower()] = float(m.group(1))
    m = re.search(r"Neighbor list builds = (\d+)", text)
    if m:
        out["builds"] = int(m.group(1))
    m = re.search(r"Total # of neighbors = (\d+)", text)
    if m:
        out["neighbors"] = int(m.group(1))
    # thermo of the first run: first and last kinetic energy (column 2)
    blocks = lammpslog.parse_thermo(text.splitlines())
    if blocks and len(blocks[0]) >= 2:
        ke = list(blocks[0].values())[1]
        if len(ke) >= 2:
            out["ke0"], out["ke1"] = float(ke[0]), float(ke[-1])
    m = re.search(r"Maximum resident set size \(kbytes\): (\d+)", stderr)
    if m:
        out["rss_mb"] = int(m.group(1)) / 1024.0
    err = re.findall(r"^ERROR.*$", text + "\n" + stderr, re.M)
    if err:
        out["error"] = err[0][:200]
    return out


def run_one(args, case, n, ranks, rep, mpi_set=False):
    label, infile, style, xi, extra = CASES[case]
    kind = "body" if case == "body3" else "packed" if case in PACKED else "fast"
    steps = max(1, int(STEPS[n][kind] * args.steps_scale * (MPI_STEPS if mpi_set else 1)))
    data = data_file(args, style, n, xi)
    tag = "mpi." if mpi_set else ""
    log = os.path.join(args.workdir, f"log.{tag}{case}.N{n}.np{ranks}.r{rep}")
    cmd = command(args, case, n, ranks, steps, data, log)
    load0 = os.getloadavg()[0]
    t0 = time.time()
    p = subprocess.run(cmd, cwd=HERE, capture_output=True, text=True)
    res = parse(log, p.stderr)
    res.update(case=case, n=n, ranks=ranks, rep=rep, rc=p.returncode, wall=time.time() - t0,
               load=load0, cmd=cmd, set="mpi" if mpi_set else "")
    if p.returncode != 0 and "error" not in res:
        res["error"] = (p.stderr.strip().splitlines() or ["exit %d" % p.returncode])[-1][:200]
    if "loop" in res:
        res["pss"] = res["natoms"] * res["steps"] / res["loop"]
    return res


def median_minmax(vals):
    return statistics.median(vals), min(vals), max(vals)


def fmt(x, spec=".3g"):
    return format(x, spec) if x is not None else "n/a"


def summarise(results):
    """{(n, ranks, case): dict of medians, min, max, rss, cpu, ...}."""
    out = {}
    for r in results:
        key = (r["n"], r["ranks"], r["case"])
        out.setdefault(("mpi",) + key if r.get("set") == "mpi" else key, []).append(r)
    summ = {}
    for key, rs in out.items():
        ok = [r for r in rs if "pss" in r]
        s = {"runs": len(rs), "ok": len(ok), "error": next((r["error"] for r in rs
                                                            if "error" in r), None)}
        if ok:
            s["pss"] = median_minmax([r["pss"] for r in ok])
            s["rss"] = max(r.get("rss_mb", 0) for r in ok)
            s["cpu"] = statistics.median([r.get("cpu", 0) for r in ok])
            s["steps"] = ok[0]["steps"]
            s["ke"] = statistics.median([r["ke1"] / r["ke0"] for r in ok if "ke0" in r
                                         and r["ke0"] > 0]) if any("ke0" in r for r in ok) \
                else None
            if key[-1] in SPHERES and ok[0].get("ke0"):
                s["haff"] = gas.haff_ratio(ok[0]["steps"] * gas.DT, ok[0]["ke0"], ok[0]["natoms"])
            s["pair"] = statistics.median([r.get("pair", 0) for r in ok])
            s["neigh"] = statistics.median([r.get("neigh", 0) for r in ok])
            s["modify"] = statistics.median([r.get("modify", 0) for r in ok])
            s["comm"] = statistics.median([r.get("comm", 0) for r in ok])
            # the fastest repetition: noise on a shared machine only ever adds time
            b = max(ok, key=lambda r: r["pss"])
            s["best"] = {k: b.get(k, 0) for k in ("pss", "pair", "neigh", "modify", "comm")}
            s["nb"] = ok[0].get("neighbors", 0) / max(ok[0]["natoms"], 1)
            s["cmd"] = ok[0]["cmd"]
        summ[key] = s
    return summ


def shell_cmd(cmd):
    """A representative command line, with the work directory abbreviated."""
    return " ".join(shlex.quote(c) for c in cmd)


def table(rows, header):
    widths = [max(len(str(x)) for x in col) for col in zip(header, *rows)]
    line = " ".join("=" * w for w in widths)
    out = [line, " ".join(str(h).ljust(w) for h, w in zip(header, widths)), line]
    for r in rows:
        out.append(" ".join(str(x).ljust(w) for x, w in zip(r, widths)))
    out.append(line)
    return "\n".join(out)


def ref_pss(summ, n, ranks, pre=()):
    """Particle-steps/s of the faster LAMMPS sphere peer (the stricter reference)."""
    v = [summ[pre + (n, ranks, c)]["pss"][0] for c in REFS
         if summ.get(pre + (n, ranks, c), {}).get("pss")]
    return max(v) if v else None


def report(args, results, summ, grps, elapsed, machine, peer):
    L = []
    intro = open(os.path.join(HERE, "performance_intro.rst")).read()
    L.append(intro.rstrip() + "\n")
    L.append("Results\n-------\n")
    L.append(f"Generated by ``bench/run_bench.py`` on {machine['date']}; "
             f"{machine['cpu']}, {machine['ncpu']} cores; {machine['compiler']}, "
             f"``-O3 -DNDEBUG`` (Release); LAMMPS 4Feb2025; Open MPI "
             f"{machine['mpi']}. The whole suite took {elapsed / 60:.1f} min "
             f"({len(results)} runs, {args.reps} repetitions per case, interleaved).\n")
    L.append("Columns: particle-steps/s = N x steps / Loop time, median over the repetitions, "
             "with min-max; *cost vs spheres* = (particle-steps/s of the faster LAMMPS sphere "
             "peer) / (particle-steps/s of the case), so 1.5 means 1.5x the cost per "
             "particle-step; *CPU* is LAMMPS's own \"% CPU use\" (below 100 % the core was "
             "shared with other processes); *KE ratio* is the translational kinetic energy at "
             "the end of the run over that at the start, in brackets Haff's law for the spheres (the sphere peers follow it within a few per mille when the run is long enough for collisions to matter); *nbr/atom* is the half neighbor list "
             "length per atom; Pair/Neigh/Modify are the shares of the loop time.\n")
    for title, n, ranks, cases in grps:
        rows = []
        pre = ("mpi",) if isinstance(ranks, tuple) else ()
        if pre:                          # the table shows the 2-rank runs of the group
            title, ranks = f"N={n}, 2 ranks", 2
        ref = ref_pss(summ, n, ranks, pre)
        for c in cases:
            s = summ.get(pre + (n, ranks, c))
            if not s:
                continue
            if not s.get("pss"):
                why = re.sub(r"^ERROR: | \(src/.*$", "", s["error"] or "?")
                rows.append([CASES[c][0], "-", "not run: " + why] + ["-"] * 7)
                continue
            med, lo, hi = s["pss"]
            rows.append([CASES[c][0], s["steps"], f"{med:.3e}", f"{lo:.2e} - {hi:.2e}",
                         f"{ref / med:.2f}" if ref else "n/a",
                         f"{s['rss']:.0f}", f"{s['cpu']:.0f}",
                         fmt(s["ke"], ".4f") + (f" ({s['haff']:.4f})" if "haff" in s else ""),
                         f"{s['nb']:.2f}",
                         f"{s['pair']:.0f}/{s['neigh']:.0f}/{s['modify']:.0f}"])
        L.append(f"{title}\n{'~' * len(title)}\n")
        L.append(table(rows, ["case", "steps", "particle-steps/s", "min - max",
                              "cost vs spheres", "peak RSS MB", "CPU %", "KE ratio",
                              "nbr/atom", "Pair/Neigh/Modify %"]) + "\n")
    # cost versus N
    ns = sorted({n for _, n, p, _ in grps if p == 1})   # the 1-rank groups
    if len(ns) > 1:
        rows = []
        for c in CASES:
            vals = [summ.get((n, 1, c), {}).get("pss") for n in ns]
            if not any(vals):
                continue
            base = next((v[0] for v in vals if v), None)
            rows.append([CASES[c][0]] + [f"{v[0]:.3e} ({base / v[0]:.2f})" if v else "-"
                                         for v in vals])
        L.append("Cost versus N (1 rank)\n~~~~~~~~~~~~~~~~~~~~~~\n")
        L.append("Median particle-steps/s; in brackets the cost per particle-step relative to "
                 "the smallest N (1.00 = perfectly linear cost in N).\n")
        L.append(table(rows, ["case"] + [f"N={n}" for n in ns]) + "\n")
    # MPI
    mp = [(n, c) for _, n, p, cs in grps if isinstance(p, tuple) for c in cs]
    if mp:
        rows = []
        for n, c in mp:
            s1, s2 = summ.get(("mpi", n, 1, c), {}), summ.get(("mpi", n, 2, c), {})
            if s1.get("pss") and s2.get("pss"):
                rows.append([CASES[c][0], n, s1["steps"], f"{s1['pss'][0]:.3e}",
                             f"{s2['pss'][0]:.3e}", f"{s2['pss'][0] / s1['pss'][0]:.2f}",
                             f"{s1['cpu']:.0f}", f"{s2['cpu']:.0f}", f"{s1['rss']:.0f}",
                             f"{s2['rss']:.0f}"])
        if rows:
            L.append("MPI: 1 versus 2 ranks\n~~~~~~~~~~~~~~~~~~~~~\n")
            L.append("1-rank and 2-rank runs of one case interleaved in the same group (same "
                     "steps). Speed-up = particle-steps/s with 2 ranks over 1 rank (2.00 is "
                     "ideal); the 2 ranks use both cores of the machine, which other work "
                     "shares (CPU columns: LAMMPS's % CPU use of rank 0). Peak RSS of the "
                     "largest rank.\n")
            L.append(table(rows, ["case", "N", "steps", "1 rank", "2 ranks", "speed-up",
                                  "CPU % 1", "CPU % 2", "RSS MB 1", "RSS MB 2"]) + "\n")
    if peer:
        L.append("BODY rods: two-rod collisions\n~~~~~~~~~~~~~~~~~~~~~~~~~~~~~\n")
        L.append("``bench/body_pair.py``: two xi = 3 BODY rods with the benchmark's contact "
                 "mapping, approaching at 1 m/s with a 2 mm surface gap. Restitution = "
                 "(relative velocity after) / (relative velocity before); -1 means the "
                 "velocities never changed.\n")
        L.append(table([[a, b] for a, b in peer], ["collision", "result"]) + "\n")
    L.append(targets(summ))
    L.append("Commands\n--------\n")
    L.append("The suite::\n\n    bench/run_bench.py " + " ".join(
        shlex.quote(a) for a in getattr(args, "argv", sys.argv[1:])) + "\n")
    L.append("One run of each case (N=4096, 1 rank; data files written by ``bench/gas.py``, "
             "e.g. ``/usr/bin/python3 bench/gas.py --style body --n 4096 --xi 3 --out "
             "gas.data``)::\n")
    for c in CASES:
        s = summ.get((4096, 1, c), {})
        if s.get("cmd"):
            cmd = [os.path.relpath(x, os.path.dirname(HERE)) if os.path.isabs(x) and
                   x.startswith(os.path.dirname(HERE)) else x for x in s["cmd"]]
            cmd = [os.path.basename(x) if x.startswith(args.workdir) else x for x in cmd]
            L.append("    " + shell_cmd(cmd))
    L.append("")
    return "\n".join(L) + "\n"


def targets(summ):
    """The cost targets of the integrator and contact issues, from N=4096 on one core."""
    out = ["Targets\n-------\n"]
    def get(c):  # noqa: E306
        s = summ.get((4096, 1, c), {})
        return s if s.get("pss") else None
    def cost(c, sec=None, stat="median"):  # noqa: E306  s per particle-step, loop or section
        s = get(c)
        if not s:
            return None
        if stat == "best":
            b = s["best"]
            return (b[sec] / 100.0 if sec else 1.0) / b["pss"]
        return (s[sec] / 100.0 if sec else 1.0) / s["pss"][0]
    def row(what, a, b, limit):  # noqa: E306  a, b: (case, section) of rods and reference
        m = [cost(*a), cost(*b)]
        x = [cost(*a, stat="best"), cost(*b, stat="best")]
        if None in m + x or m[1] <= 0 or x[1] <= 0:
            return
        med, best = m[0] / m[1], x[0] / x[1]
        status = lambda r: "met" if r <= limit else f"missed by {r / limit:.2f}x"  # noqa: E731
        rows.append([what, f"{med:.2f}x", f"{best:.2f}x", f"<= {limit:g}x",
                     f"{status(med)} / {status(best)}"])
    rows = []
    g = "granular"
    row("fix nve/fincham (Modify) per rod-step, xi=3, vs fix nve/sphere per sphere-step",
        ("rod3", "modify"), (g, "modify"), 1.5)
    row("whole step, rods l=0 vs LAMMPS granular spheres", ("rod1",), (g,), 1.3)
    row("whole step, rods xi=3 vs LAMMPS granular spheres", ("rod3",), (g,), 2.0)
    row("Pair per rod-step, xi=3, vs LAMMPS granular Pair per sphere-step",
        ("rod3", "pair"), (g, "pair"), 3.0)
    row("Pair per rod-step, l=0, vs LAMMPS granular Pair per sphere-step",
        ("rod1", "pair"), (g, "pair"), 1.2)
    row("rods xi=20 vs xi=3 per rod-step, packing 0.1", ("packed20",), ("packed3",), 3.0)
    row("the same, 9 mm skin", ("packed20w",), ("packed3w",), 3.0)
    if get("rod3") and get("body3"):
        x = get("rod3")["pss"][0] / get("body3")["pss"][0]
        rows.append(["particle-steps/s, rods xi=3 over LAMMPS BODY rods xi=3", f"{x:.1f}x", "",
                     "(BODY misses end contacts)", ""])
    if rows:
        out.append("N=4096, one core. *median*: from the medians of the tables above; "
                   "*best*: from the fastest repetition of each case (on a shared machine "
                   "noise only adds time, so the fastest run is the closest to the cost of "
                   "the code itself). A section's cost per particle-step is its share of the "
                   "loop time over particle-steps/s.\n")
        out.append(table(rows, ["target", "median", "best", "target", "status (median / best)"])
                   + "\n")
    else:
        out.append("Not evaluated (the rod styles did not run).\n")
    return "\n".join(out) + "\n"


def machine_info():
    cpu = "unknown CPU"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    def first(cmd):  # noqa: E306
        try:
            return subprocess.run(cmd, capture_output=True, text=True).stdout.splitlines()[0]
        except (OSError, IndexError):
            return "unknown"
    mpi = first(["mpirun", "--version"]).split()[-1]
    return {"date": datetime.datetime.now().strftime("%Y-%m-%d %H:%M"), "cpu": cpu,
            "ncpu": os.cpu_count(), "compiler": first(["c++", "--version"]), "mpi": mpi,
            "host": platform.node()}


def report_again(args):
    """The page from the stored results of the last suite (after an edit of the intro)."""
    with open(os.path.join(args.workdir, "results.json")) as f:
        d = json.load(f)
    old = argparse.Namespace(**d["args"])
    results = d["results"]
    text = report(old, results, summarise(results), groups(old), d.get("elapsed", 0.0),
                  d["machine"], [tuple(x) for x in d.get("peer") or []])
    with open(args.out, "w") as f:
        f.write(text)
    print(f"wrote {args.out} from {len(results)} stored runs")
    return 0


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    root = os.path.dirname(HERE)
    p.add_argument("--lmp", default=os.path.join(root, "build", "lmp"))
    p.add_argument("--mpirun", default="/usr/bin/mpirun")
    p.add_argument("--workdir", default=os.path.join(root, "build", "bench"))
    p.add_argument("--out", default=os.path.join(root, "doc", "performance.rst"))
    p.add_argument("--reps", type=int, default=3)
    p.add_argument("--core", type=int, default=1, help="core for one-rank runs (taskset)")
    p.add_argument("--seed", type=int, default=20161)
    p.add_argument("--skin", type=float, default=0.003, help="neighbor skin, m")
    p.add_argument("--steps-scale", type=float, default=1.0)
    p.add_argument("--only", help="comma-separated case names: " + ",".join(CASES))
    p.add_argument("--no-mpi", action="store_true")
    p.add_argument("--no-large", action="store_true", help="skip N=262144")
    p.add_argument("--quick", action="store_true", help="1 repetition, 1/10 of the steps")
    p.add_argument("--report-only", action="store_true",
                   help="write the page again from the last suite's results.json (no runs)")
    args = p.parse_args()
    args.argv = sys.argv[1:]
    if args.report_only:
        return report_again(args)
    if args.quick:
        args.reps, args.steps_scale = 1, args.steps_scale * 0.1
    args.lmp = os.path.abspath(args.lmp)
    args.workdir = os.path.abspath(args.workdir)
    os.makedirs(args.workdir, exist_ok=True)
    grps = groups(args)
    machine = machine_info()
    t0 = time.time()
    results = []
    for title, n, ranks, cases in grps:
        print(f"== {title}: writing data files", flush=True)
        for c in cases:
            data_file(args, CASES[c][2], n, CASES[c][3])
        for rep in range(args.reps):            # interleaved: A B C ... A B C ...
            for c, p in [(c, p) for c in cases
                         for p in (ranks if isinstance(ranks, tuple) else (ranks,))]:
                r = run_one(args, c, n, p, rep, mpi_set=isinstance(ranks, tuple))
                results.append(r)
                if "pss" in r:
                    print(f"  {c:10s} np {p} rep {rep}: {r['pss']:.3e} particle-steps/s  "
                          f"loop {r['loop']:.3f} s  CPU {r.get('cpu', 0):.0f}%  "
                          f"RSS {r.get('rss_mb', 0):.0f} MB  KE {r.get('ke1', 0) / max(r.get('ke0', 1), 1e-300):.4f}",
                          flush=True)
                else:
                    print(f"  {c:10s} rep {rep}: FAILED {r.get('error')}", flush=True)
    elapsed = time.time() - t0
    summ = summarise(results)
    peer = []
    if "body3" in {c for _, _, _, cs in grps for c in cs}:
        try:
            peer = body_pair.checks(args.lmp, args.workdir)
        except Exception as e:          # a failed check is reported, not fatal
            peer = [("two-rod BODY collisions", f"failed: {e}")]
        for a, b in peer:
            print(f"  BODY {a}: {b}")
    with open(os.path.join(args.workdir, "results.json"), "w") as f:
        json.dump({"machine": machine, "args": vars(args), "results": results,
                   "elapsed": elapsed, "peer": peer}, f, indent=1)
    text = report(args, results, summ, grps, elapsed, machine, peer)
    os.makedirs(os.path.dirname(args.out), exist_ok=True)
    with open(args.out, "w") as f:
        f.write(text)
    print(targets(summ))
    print(f"wrote {args.out}; suite time {elapsed / 60:.1f} min")
    return 0 if any("pss" in r for r in results) else 1


if __name__ == "__main__":
    sys.exit(main())
