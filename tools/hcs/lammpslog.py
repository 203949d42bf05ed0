"""Readers for what the HCS inputs write: log files (thermo blocks and HCS_INFO lines),
fix ave/time series files (PREFIX.temps) and text dumps (PREFIX.vel.STEP)."""
import glob
import os
import re

import numpy as np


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
    blocks, cols, rows = [], None, []
    with open(log_path) as f:
        for line in f:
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


def read_dump(path):
    """One-snapshot text dump (dump custom): (timestep, dict column -> array)."""
    with open(path) as f:
        lines = f.readlines()
    step = int(lines[lines.index("ITEM: TIMESTEP\n") + 1])
    k = next(i for i, ln in enumerate(lines) if ln.startswith("ITEM: ATOMS"))
    cols = lines[k].split()[2:]
    data = np.loadtxt(lines[k + 1:], ndmin=2)
    return step, {c: data[:, j] for j, c in enumerate(cols)}


def velocity_snapshots(prefix):
    """All PREFIX.vel.STEP dumps, sorted by step: list of (step, columns)."""
    paths = glob.glob(prefix + ".vel.*")
    snaps = [read_dump(p) for p in paths if re.search(r"\.vel\.\d+$", p)]
    return sorted(snaps, key=lambda s: s[0])


def exists(prefix):
    return os.path.exists(prefix + ".temps")
