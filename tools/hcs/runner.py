"""Running HCS cases with LAMMPS: one case, or the study grid (resumable: a case whose
result.json exists is not run again; several cases at once with jobs > 1, e.g. on one GPU)."""
import concurrent.futures
import glob
import os
import subprocess
import sys
import time

from . import analysis, datafile, params

# the /kk styles on one GPU; half neighbor lists with newton off are the fastest setting for
# both spherocyl/hooke/kk and gran/hooke/history/kk (doc/kokkos_spherocyl.rst)
KOKKOS_GPU_ARGS = ["-k", "on", "g", "1", "-sf", "kk", "-pk", "kokkos", "neigh", "half",
                   "newton", "off"]

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
INPUTS = {"rods": os.path.join(ROOT, "examples", "hcs", "in.hcs"),
          "granular-spheres": os.path.join(ROOT, "examples", "spheres-vs-rods",
                                           "in.granular-spheres")}


class Case:
    """kind: 'rods' (our styles; xi = 1 is the l = 0 sphere) or 'granular-spheres' (LAMMPS's
    sphere styles). tcool: dissipative stage in Haff times t_0 of the same-volume sphere gas;
    elastic: elastic stage in Enskog collisions per particle. pair and cevery (sphere cases):
    LAMMPS's sphere pair style (granular, or gran/hooke/history which has a /kk variant) and
    the sampling interval of its contact count."""

    def __init__(self, kind, n, xi, en, seed=1, vth=5.0, elastic=5.0, tcool=5.0, modes=16,
                 damping="reduced", eta=params.ETA, nsnap=12, ndump=0, tstop=0.04, tag="",
                 pair="granular", cevery=10):
        if kind not in INPUTS:
            raise ValueError(f"unknown case kind {kind}")
        self.kind, self.n, self.xi, self.en, self.seed = kind, n, xi, en, seed
        self.vth, self.elastic, self.tcool, self.modes = vth, elastic, tcool, modes
        self.damping, self.eta, self.nsnap, self.ndump, self.tag = damping, eta, nsnap, ndump, tag
        self.tstop = tstop    # stop once T_tr/T_tr(0) < tstop (0: run tcool Haff times)
        self.pair, self.cevery = pair, cevery

    def work(self):
        """Relative cost of the run, to start the longest first: steps scale as the Haff time,
        t0 ~ 1/(1 - e_n^2), and each step as N."""
        return self.n / max(1.0 - self.en**2, 1e-6)

    @property
    def name(self):
        base = f"{self.kind}_xi{self.xi:g}_en{self.en:g}_N{self.n}_s{self.seed}"
        if self.damping != "reduced":
            base += f"_{self.damping}"
        if abs(self.eta - params.ETA) > 1e-12:
            base += f"_eta{self.eta:g}"
        return base + (f"_{self.tag}" if self.tag else "")

    def lammps_vars(self, data, prefix):
        # with tstop the run ends when T_tr/T_tr(0) < tstop; tcool is then only the upper
        # bound (1.2 x the sphere-gas Haff time of that drop) that spaces the snapshots
        tcool = self.tcool
        if self.tstop > 0:
            tcool = 1.2 * (1.0 / self.tstop**0.5 - 1.0)
        v = {"data": data, "en": self.en, "elastic": self.elastic, "tcool": tcool,
             "modes": self.modes, "prefix": prefix, "nsnap": self.nsnap, "tstop": self.tstop}
        if self.kind == "rods":
            v.update({"damping": self.damping, "ndump": self.ndump})
        else:
            v.update({"pair": self.pair, "cevery": self.cevery})
        return v


def run_case(case, lmp, root, np_=1, mpirun="/usr/bin/mpirun", force=False, quiet=False,
             lmp_args=()):
    """Run (unless done) and analyse one case in root/case.name; returns the result dict.
    lmp_args: extra LAMMPS command-line arguments (e.g. KOKKOS_GPU_ARGS)."""
    lmp, root = os.path.abspath(lmp), os.path.abspath(root)
    d = os.path.join(root, case.name)
    res_path = os.path.join(d, "result.json")
    if os.path.exists(res_path) and not force:
        return analysis.load(res_path)
    os.makedirs(d, exist_ok=True)
    data = os.path.join(d, "data.start")
    gas = params.Gas(case.n, case.xi, eta=case.eta)
    conf = datafile.Configuration(gas, gas.mass * case.vth**2, seed=case.seed)
    if case.kind == "rods":
        conf.write_spherocyl(data)
    else:
        conf.write_sphere(data)
    log = os.path.join(d, "log.lammps")
    prefix = os.path.join(d, "hcs")
    # snapshots of an earlier run of this case would mix into the analysis
    for old in glob.glob(prefix + ".*"):
        os.remove(old)
    cmd = [lmp, "-in", INPUTS[case.kind], "-log", log, "-screen", "none"] + list(lmp_args)
    if np_ > 1:
        cmd = [mpirun, "--allow-run-as-root", "--oversubscribe", "-np", str(np_)] + cmd
    for k, v in case.lammps_vars(data, prefix).items():
        cmd += ["-var", k, str(v)]
    t_start = time.time()
    r = subprocess.run(cmd, cwd=d, capture_output=True, text=True)
    wall = time.time() - t_start
    if r.returncode != 0:
        tail = open(log).read()[-2500:] if os.path.exists(log) else ""
        raise RuntimeError(f"LAMMPS failed for {case.name} (rc {r.returncode}):\n{tail}\n"
                           f"{r.stdout[-1500:]}\n{r.stderr[-1500:]}")
    res = analysis.analyze(prefix, log)
    res.update({"name": case.name, "kind": case.kind, "seed": case.seed, "vth": case.vth,
                "wall_s": wall, "np": np_, "lmp_args": " ".join(lmp_args)})
    analysis.save(res, res_path)
    if not quiet:
        print(f"  {case.name}: {wall:.1f} s", flush=True)
    return res


def run_grid(cases, lmp, root, np_=1, mpirun="/usr/bin/mpirun", force=False, jobs=1,
             lmp_args=()):
    """Run all cases (resumable), jobs of them at a time, with a progress line per case;
    returns the results in the order of cases. With jobs > 1 the costliest cases start first
    (Case.work), so that the grid does not end with one long run alone."""
    t_all = time.time()
    todo = []
    for k, case in enumerate(cases):
        done = os.path.exists(os.path.join(root, case.name, "result.json")) and not force
        print(f"[{k + 1}/{len(cases)}] {case.name}" + (" (done, skipped)" if done else " ..."),
              flush=True)
        todo.append(case)

    def one(case):
        r = run_case(case, lmp, root, np_, mpirun, force, lmp_args=lmp_args)
        print(f"      elapsed {(time.time() - t_all) / 60:.1f} min", flush=True)
        return r

    if jobs <= 1:
        results = [one(c) for c in todo]
    else:
        with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
            futures = {k: pool.submit(one, todo[k])
                       for k in sorted(range(len(todo)), key=lambda k: -todo[k].work())}
            results = [futures[k].result() for k in range(len(todo))]
    sys.stdout.flush()
    return results
