"""Readers of LAMMPS output: log files and screen output (thermo blocks, "Loop time" lines,
HCS_INFO lines), fix ave/time series files (PREFIX.temps) and the HCS velocity dumps
(PREFIX.vel.STEP, read with lammpsdump). The one log reader of the tools, the benchmarks and
the tests."""
import glob
import os
import re

import numpy as np

from . import lammpsdump


def _number(s):
    try:
        return int(s)
    except ValueError:
        try:
            return float(s)
        except ValueError:
            return s


def read_info(log_path):
    """The HCS_INFO key=value lines of a log, as a list of dicts in order."""
    out = []
    with open(log_path) as f:
        for line in f:
            if line.startswith("HCS_INFO"):
                out.append({k: _number(v) for k, v in
                            (kv.split("=", 1) for kv in line.split()[1:] if "=" in kv)})
    return out


def cooling_info(log_path):
    """The HCS_INFO line of the dissipative stage."""
    for d in read_info(log_path):
        if d.get("stage") == "cooling":
            return d
    raise ValueError(f"{log_path}: no 'HCS_INFO stage=cooling' line (run did not start "
                     "the dissipative stage)")


def read_thermo(log_path):
    """Thermo blocks of a LAMMPS log: a list of dicts column -> numpy array, one per run."""
    with open(log_path) as f:
        return parse_thermo(f)


def parse_thermo(lines):
    """Thermo blocks of LAMMPS output lines (a log file or captured screen output)."""
    blocks, cols, rows = [], None, []
    for line in lines:
        words = line.split()
        if words and words[0] == "Step":
            cols, rows = words, []
            continue
        if cols is not None:
            if line.startswith("Loop time") or not words:
                if rows:
                    blocks.append({c: np.array([r[k] for r in rows])
                                   for k, c in enumerate(cols)})
                cols, rows = None, []
                continue
            try:
                vals = [float(w) for w in words]
            except ValueError:
                continue    # warnings interleaved with thermo output
            if len(vals) == len(cols):
                rows.append(vals)
    if cols is not None and rows:
        blocks.append({c: np.array([r[k] for r in rows]) for k, c in enumerate(cols)})
    return blocks


LOOP = re.compile(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")


def loop_times(text):
    """Each run's "Loop time of T on P procs for S steps with N atoms" line of LAMMPS output
    text, as dicts with keys time, procs, steps, atoms."""
    return [{"time": float(t), "procs": int(p), "steps": int(s), "atoms": int(n)}
            for t, p, s, n in LOOP.findall(text)]


def _clean(name):
    name = re.sub(r"^[vcf]_", "", name)
    return name.replace("[", "").replace("]", "")


def read_series(path):
    """A fix ave/time file: dict column -> array; v_/c_ prefixes and brackets dropped
    (v_Ttr -> Ttr, c_modes[2] -> modes2)."""
    names = None
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                words = line[1:].split()
                if words and words[0] == "TimeStep":
                    names = [_clean(w) for w in words]
            else:
                break
    if names is None:
        raise ValueError(f"{path}: no '# TimeStep ...' header")
    data = np.loadtxt(path, comments="#", ndmin=2)
    if data.shape[1] != len(names):
        raise ValueError(f"{path}: {data.shape[1]} columns but header names {len(names)}")
    return {n: data[:, k] for k, n in enumerate(names)}


def velocity_snapshots(prefix):
    """All PREFIX.vel.STEP dumps, sorted by step: list of (step, columns)."""
    paths = [p for p in glob.glob(prefix + ".vel.*") if re.search(r"\.vel\.\d+$", p)]
    snaps = [lammpsdump.read_first(p, sort_by_id=False) for p in paths]
    return sorted(((s.step, s.columns()) for s in snaps), key=lambda s: s[0])


def exists(prefix):
    return os.path.exists(prefix + ".temps")
