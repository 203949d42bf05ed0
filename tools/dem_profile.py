#!/usr/bin/python3
"""Packing fraction and nematic order of a rod pile against height, from a LAMMPS dump.

    python3 tools/dem_profile.py settle.final [-o profile.png] [--bin 0.008]
            [--container box|cylinder] [--radius 0.1] [--csv profile.csv]

The dump (examples/dem/in.settle writes one) needs the columns id x y z quatw quati quatj
quatk radius length, and optionally p2 (compute spherocyl/order atom yes). Per horizontal
slab of thickness --bin (default: the largest rod diameter):

  phi   packing fraction: the rod volume in the slab over the slab volume of the container
        (box: its x-y extent from the dump; cylinder: pi R^2). Each rod's volume is spread
        over the slabs by 400 random points inside the spherocylinder (fixed seed), so a rod
        across a slab boundary counts in both (error about 1 % of a rod volume per rod);
  S     largest eigenvalue of Q = <3/2 a a - 1/2 I> of the rods whose centre is in the slab
        (at least 10 of them: S of n random axes is about n^-1/2);
  Qzz   its zz entry: -1/2 when all lie flat, 1 when all stand upright;
  P2    mean per-atom P2 (against the director of the whole pile), if the dump has it.
"""
import argparse
import math
import sys

import numpy as np

# S of n random axes is about n^-1/2: slabs with fewer rods get no S (nan)
MIN_RODS = 10


def read_dump(path):
    """Last snapshot: ({column: array}, box bounds [[lo, hi] x 3])."""
    with open(path) as f:
        lines = f.read().splitlines()
    starts = [k for k, l in enumerate(lines) if l.startswith("ITEM: ATOMS")]
    if not starts:
        sys.exit(f"{path}: no ITEM: ATOMS section")
    s = starts[-1]
    box = None
    for k in range(s - 1, -1, -1):
        if lines[k].startswith("ITEM: BOX BOUNDS"):
            box = np.array([[float(w) for w in lines[k + 1 + d].split()[:2]] for d in range(3)])
            break
    cols = lines[s].split()[2:]
    rows = []
    for l in lines[s + 1:]:
        if l.startswith("ITEM:"):
            break
        rows.append([float(w) for w in l.split()])
    data = np.array(rows)
    return {c: data[:, k] for k, c in enumerate(cols)}, box


def axes(d):
    w, i, j, k = d["quatw"], d["quati"], d["quatj"], d["quatk"]
    return np.stack([2 * (i * k + w * j), 2 * (j * k - w * i), w * w - i * i - j * j + k * k], 1)


def slab_volumes(z, a, r, length, z_edges):
    """Rod volume in each slab, by points uniform inside each rod."""
    rng = np.random.default_rng(2024)
    vol = np.zeros(len(z_edges) - 1)
    npts = 400
    for zi, ai, ri, li in zip(z, a, r, length):
        h = 0.5 * li
        # uniform in the bounding cylinder [-h - r, h + r] x disc(r), keep those within r of
        # the axis segment
        pts = []
        while sum(len(p) for p in pts) < npts:
            u = rng.uniform(-h - ri, h + ri, 2 * npts)
            rad = ri * np.sqrt(rng.uniform(0.0, 1.0, 2 * npts))
            over = np.maximum(np.abs(u) - h, 0.0)
            keep = over * over + rad * rad <= ri * ri
            phi = rng.uniform(0.0, 2 * math.pi, 2 * npts)
            pts.append(np.stack([u, rad * np.cos(phi), rad * np.sin(phi)], 1)[keep])
        p = np.concatenate(pts)[:npts]
        # height of each point: along the axis a, across it any two unit vectors e1, e2
        e1 = np.cross(ai, [1.0, 0.0, 0.0] if abs(ai[0]) < 0.9 else [0.0, 1.0, 0.0])
        e1 /= np.linalg.norm(e1)
        e2 = np.cross(ai, e1)
        hz = zi + p[:, 0] * ai[2] + p[:, 1] * e1[2] + p[:, 2] * e2[2]
        counts, _ = np.histogram(hz, bins=z_edges)
        vol += counts * (math.pi * ri * ri * li + 4.0 / 3.0 * math.pi * ri ** 3) / npts
    return vol


def largest_eigenvalue(a):
    q = 1.5 * np.einsum("ni,nj->ij", a, a) / len(a) - 0.5 * np.eye(3)
    return float(np.linalg.eigvalsh(q)[-1]), float(q[2, 2])


def profile(d, box, bin_width, container, radius):
    z, r, length = d["z"], d["radius"], d["length"]
    a = axes(d)
    top = float(np.max(z + 0.5 * length * np.abs(a[:, 2]) + r))
    zlo = 0.0 if box is None else float(box[2][0])
    nb = max(1, int(math.ceil((top - zlo) / bin_width)))
    edges = zlo + bin_width * np.arange(nb + 1)
    if container == "cylinder":
        area = math.pi * radius * radius
    else:
        area = float((box[0][1] - box[0][0]) * (box[1][1] - box[1][0]))
    vol = slab_volumes(z, a, r, length, edges)
    rows = []
    for k in range(nb):
        inside = (z >= edges[k]) & (z < edges[k + 1])
        n = int(inside.sum())
        s, qzz = largest_eigenvalue(a[inside]) if n >= MIN_RODS else (float("nan"), float("nan"))
        p2 = float(np.mean(d["p2"][inside])) if ("p2" in d and n) else float("nan")
        rows.append((0.5 * (edges[k] + edges[k + 1]), vol[k] / (area * bin_width), n, s, qzz, p2))
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dump")
    ap.add_argument("-o", "--output", default=None, help="plot file (png, pdf)")
    ap.add_argument("--csv", default=None, help="write the table to this file")
    ap.add_argument("--bin", type=float, default=None, help="slab thickness (default: 2 r max)")
    ap.add_argument("--container", choices=("box", "cylinder"), default="box")
    ap.add_argument("--radius", type=float, default=None, help="cylinder radius (cylinder)")
    a = ap.parse_args()
    d, box = read_dump(a.dump)
    for c in ("z", "quatw", "quati", "quatj", "quatk", "radius", "length"):
        if c not in d:
            sys.exit(f"{a.dump}: no column {c}")
    if a.container == "cylinder" and a.radius is None:
        sys.exit("--container cylinder needs --radius")
    if box is None and a.container == "box":
        sys.exit(f"{a.dump}: no box bounds for the box cross-section")
    rods = d["length"] > 0.0
    d = {k: v[rods] for k, v in d.items()}
    width = a.bin if a.bin else 2.0 * float(d["radius"].max())
    rows = profile(d, box, width, a.container, a.radius)

    header = "z_mid_m phi n_rods S Qzz P2"
    lines = [header] + [f"{z:.5f} {phi:.4f} {n:d} {s:.4f} {qzz:.4f} {p2:.4f}"
                        for z, phi, n, s, qzz, p2 in rows]
    print("\n".join(lines))
    if a.csv:
        with open(a.csv, "w") as f:
            f.write("\n".join(l.replace(" ", ",") for l in lines) + "\n")
    if a.output:
        try:
            import matplotlib
        except ImportError:  # the table above is the result; the plot is optional
            print(f"matplotlib not available: {a.output} not written", file=sys.stderr)
            return
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        zs = np.array([r[0] for r in rows])
        fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(8, 4.5), sharey=True)
        ax1.plot([r[1] for r in rows], zs, "o-")
        ax1.set_xlabel("packing fraction")
        ax1.set_ylabel("height z (m)")
        ax2.plot([r[3] for r in rows], zs, "o-", label="S (slab)")
        ax2.plot([r[4] for r in rows], zs, "s--", label="$Q_{zz}$")
        if "p2" in d:
            ax2.plot([r[5] for r in rows], zs, "^:", label="mean $P_2$")
        ax2.axvline(0.0, color="0.7", lw=0.8)
        ax2.set_xlabel("nematic order")
        ax2.legend(loc="best", fontsize=8)
        fig.suptitle(f"{a.dump}: {int(rods.sum())} rods, slabs of {width:g} m")
        fig.tight_layout()
        fig.savefig(a.output, dpi=120)
        print(f"wrote {a.output}")


if __name__ == "__main__":
    main()
