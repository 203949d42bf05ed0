"""Reader of LAMMPS text dumps (dump custom, write_dump custom): every snapshot with its
timestep, box bounds and named columns. The one dump reader of the tools, the benchmarks and
the tests (tests/common/spherocyl_testlib.py)."""
import numpy as np


class Snapshot:
    """One snapshot: step, box lo/hi (3-vectors), column names in file order and the
    per-atom data (rows sorted by atom id when read with sort_by_id and an id column exists)."""

    def __init__(self, step, lo, hi, names, data):
        self.step, self.lo, self.hi, self.names, self.data = step, lo, hi, names, data

    @property
    def box(self):
        """Box edge lengths (hi - lo)."""
        return self.hi - self.lo

    def __len__(self):
        return self.data.shape[0]

    def __getitem__(self, name):
        return self.data[:, self.names.index(name)]

    def columns(self):
        """dict column name -> array."""
        return {c: self.data[:, k] for k, c in enumerate(self.names)}


def _parse(path, lines, k, sort_by_id):
    """The snapshot whose 'ITEM: TIMESTEP' line is lines[k]; returns (snapshot, next index)."""
    def fail(what, at):
        raise ValueError(f"{path}:{at + 1}: {what}")

    step = natoms = names = None
    lo, hi = np.zeros(3), np.zeros(3)
    j = k
    while j < len(lines):
        line = lines[j]
        if line.startswith("ITEM: TIMESTEP"):
            if step is not None:
                fail("new TIMESTEP before the ATOMS section", j)
            step = int(lines[j + 1])
            j += 2
        elif line.startswith("ITEM: NUMBER OF ATOMS"):
            natoms = int(lines[j + 1])
            j += 2
        elif line.startswith("ITEM: BOX BOUNDS"):
            for d in range(3):
                w = lines[j + 1 + d].split()
                lo[d], hi[d] = float(w[0]), float(w[1])
            j += 4
        elif line.startswith("ITEM: ATOMS"):
            if step is None or natoms is None:
                fail("ATOMS section without TIMESTEP or NUMBER OF ATOMS", j)
            names = line.split()[2:]
            rows = lines[j + 1:j + 1 + natoms]
            if len(rows) < natoms or any(r.startswith("ITEM:") for r in rows):
                fail(f"expected {natoms} atom lines after the ATOMS header", j)
            try:
                data = np.loadtxt(rows, ndmin=2) if natoms else np.zeros((0, len(names)))
            except ValueError as e:
                fail(f"non-numeric atom line ({e})", j)
            if data.shape[1] != len(names):
                fail(f"{data.shape[1]} values per atom line, header names {len(names)}", j)
            if sort_by_id and "id" in names:
                data = data[np.argsort(data[:, names.index("id")], kind="stable")]
            return Snapshot(step, lo, hi, names, data), j + 1 + natoms
        elif line.startswith("ITEM:"):       # UNITS, TIME: one value line
            j += 2
        elif line.strip():
            fail(f"unexpected line {line.strip()[:60]!r}", j)
        else:
            j += 1
    fail("snapshot without an ATOMS section", k)


def read_snapshots(path, sort_by_id=True):
    """All snapshots of a dump file, in file order."""
    with open(path) as f:
        lines = f.read().splitlines()
    snaps, k = [], 0
    while k < len(lines):
        if not lines[k].strip():
            k += 1
            continue
        if not lines[k].startswith("ITEM: TIMESTEP"):
            raise ValueError(f"{path}:{k + 1}: expected 'ITEM: TIMESTEP', read {lines[k][:60]!r}")
        s, k = _parse(path, lines, k, sort_by_id)
        snaps.append(s)
    if not snaps:
        raise ValueError(f"{path}: no snapshot (not a LAMMPS text dump)")
    return snaps


def read_first(path, sort_by_id=True):
    return read_snapshots(path, sort_by_id)[0]


def read_last(path, sort_by_id=True):
    return read_snapshots(path, sort_by_id)[-1]
