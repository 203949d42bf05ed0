"""The benchmark gas: the material and geometry of Rubio-Largo et al. 2016 (see
doc/physics_reference.rst), and data files of one gas for three atom styles.

Every style gets the same gas for a given (N, xi, seed): the same lattice sites,
orientations and velocities. Only the file format differs:
  sphere     atom_style sphere             (LAMMPS GRANULAR peers; uses xi = 1 geometry)
  spherocyl  atom_style spherocyl          (our rods; xi = 1 means l = 0)
  body       atom_style body rounded/polyhedron 1 2  (LAMMPS BODY rods: 2 vertices, 1 edge)
"""

import math
import sys
import os

import numpy as np

# the segment-distance and axis helpers of the HCS tools (tools/hcs/datafile.py)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
from hcs.datafile import quat_to_axis, segment_distance  # noqa: E402

# Material and state of the study (doc/physics_reference.rst, parameters).
ETA = 0.045                    # packing fraction
VP = ETA * 2.0**3 / 32768      # particle volume, m^3 (1.098633e-5)
RHO = 2600.0                   # kg/m^3
MASS = RHO * VP                # kg (2.856445e-2)
KN = 2.8e6                     # N/m
EN = 0.88                      # normal restitution
SIGMA_V = 1.0                  # m/s, Gaussian width of each velocity component
M12 = MASS / 2.0               # reduced mass of a pair
TC = math.pi * math.sqrt(M12 / KN)   # 2.243721e-4 s
DT = TC / 50.0                       # 4.487442e-6 s
JITTER = 0.4                         # largest displacement from the lattice site / spacing
VERSION = 2                          # bump when the generated gas changes (data file cache)


def gamma_n_kg_per_s(en=EN):
    """Normal damping (force per velocity) giving restitution en for reduced mass m/2."""
    ln = math.log(en)
    return 2.0 * math.sqrt(KN * M12) * (-ln) / math.sqrt(math.pi**2 + ln**2)


def rod_geometry(xi):
    """Cap radius r and cylinder length l at fixed volume VP and aspect ratio xi."""
    r = (VP / (math.pi * (2.0 * xi - 2.0 / 3.0)))**(1.0 / 3.0)
    return r, 2.0 * r * (xi - 1.0)


def rod_inertia(r, l):
    """(I_perp, I_par) of a solid spherocylinder of density RHO (doc/physics_reference.rst)."""
    ipar = RHO * math.pi * r**4 * (l / 2.0 + 8.0 * r / 15.0)
    iperp = RHO * math.pi * (l**3 * r**2 / 12.0 + l**2 * r**3 / 3.0
                             + 3.0 * l * r**4 / 4.0 + 8.0 * r**5 / 15.0)
    return iperp, ipar


def box_length(n):
    return (n * VP / ETA)**(1.0 / 3.0)


class Gas:
    """N rods of aspect ratio xi on a jittered simple cubic lattice in a periodic cube."""

    def __init__(self, n, xi, seed):
        self.n, self.xi, self.seed = n, xi, seed
        self.r, self.l = rod_geometry(xi)
        self.iperp, self.ipar = rod_inertia(self.r, self.l)
        self.box = box_length(n)
        rng = np.random.default_rng(seed)
        m = int(math.ceil(n**(1.0 / 3.0) - 1e-9))
        self.spacing = self.box / m
        sites = np.sort(rng.permutation(m**3)[:n])
        self.grid = np.full(m**3, -1)
        self.grid[sites] = np.arange(n)
        self.m = m
        ijk = np.stack(np.unravel_index(sites, (m, m, m)), axis=1)
        self.site = (ijk + 0.5) * self.spacing
        rng_q = np.random.default_rng([seed, 1])    # own streams: the same velocities at every xi
        rng_v = np.random.default_rng([seed, 2])
        # jitter each particle inside its cell (up to JITTER * spacing per component) so that
        # the gas has close pairs and collides from the first step, as a homogeneous gas does
        self.x = self.site + rng_q.uniform(-JITTER, JITTER, (n, 3)) * self.spacing
        self.q = self._random_quats(rng_q, n)
        self.axis = quat_to_axis(self.q)
        for _ in range(200):                  # re-draw place and orientation of touching rods
            bad = self.overlapping()
            if bad.size == 0:
                break
            self.x[bad] = self.site[bad] + rng_q.uniform(-JITTER, JITTER, (bad.size, 3)) \
                * self.spacing
            self.q[bad] = self._random_quats(rng_q, bad.size)
            self.axis[bad] = quat_to_axis(self.q[bad])
        else:
            raise SystemExit("could not place the rods without overlaps")
        v = rng_v.normal(scale=SIGMA_V, size=(n, 3))
        self.v = v - v.mean(axis=0)
        # tumbling only (frictionless contacts never change the spin about the axis);
        # 1/2 I_perp <w^2> per tumbling degree of freedom = 1/2 m SIGMA_V^2
        sw = SIGMA_V * math.sqrt(MASS / self.iperp)
        w = rng_v.normal(scale=sw, size=(n, 3))
        self.w = w - np.einsum("ij,ij->i", w, self.axis)[:, None] * self.axis

    @staticmethod
    def _random_quats(rng, k):
        q = rng.normal(size=(k, 4))                   # uniform on SO(3)
        q /= np.linalg.norm(q, axis=1)[:, None]
        q[q[:, 0] < 0] *= -1
        return q

    def overlapping(self):
        """Indices of rods that touch a neighbour; sets self.min_gap (surface gap).
        Only particles of the 26 neighbouring cells can touch while
        l + 2r < (1 - 2 JITTER) * spacing + spacing (nearest points of next-nearest cells)."""
        if self.l + 2 * self.r >= (2.0 - 2.0 * JITTER) * self.spacing:
            raise SystemExit(f"rods of length {self.l + 2 * self.r} are too long for the "
                             f"lattice spacing {self.spacing}")
        m = self.m
        idx = np.arange(m**3)
        ijk = np.stack(np.unravel_index(idx, (m, m, m)), axis=1)
        half = self.l / 2 * self.axis
        worst, bad = np.inf, []
        for off in [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (1, -1, 0), (1, 0, 1),
                    (1, 0, -1), (0, 1, 1), (0, 1, -1), (1, 1, 1), (1, 1, -1), (1, -1, 1),
                    (1, -1, -1)]:
            nb = np.ravel_multi_index(((ijk + off) % m).T, (m, m, m))
            a, b = self.grid[idx], self.grid[nb]
            ok = (a >= 0) & (b >= 0)
            a, b = a[ok], b[ok]
            sep = self.x[b] - self.x[a]
            sep -= self.box * np.round(sep / self.box)        # b's image next to a
            d = segment_distance(self.x[a] - half[a], 2 * half[a],
                                 self.x[a] + sep - half[b], 2 * half[b]) - 2 * self.r
            worst = min(worst, d.min())
            bad.append(a[d <= 0.02 * self.r])
        self.min_gap = worst
        return np.unique(np.concatenate(bad))

    def _header(self, f, style, extra=""):
        f.write(f"# benchmark gas: style {style} N {self.n} xi {self.xi} seed {self.seed} "
                f"r {self.r:.9e} l {self.l:.9e} eta {ETA} (bench/gas.py)\n\n")
        f.write(f"{self.n} atoms\n{extra}1 atom types\n\n")
        for d in "xyz":
            f.write(f"0 {self.box:.12e} {d}lo {d}hi\n")

    def write(self, path, style):
        with open(path, "w") as f:
            if style == "sphere":
                self._header(f, style)
                f.write("\nAtoms # sphere\n\n")
                for i, x in enumerate(self.x):
                    f.write(f"{i + 1} 1 {2 * self.r:.12e} {RHO} {x[0]:.12e} {x[1]:.12e} {x[2]:.12e}\n")
                self._velocities(f, self.w)
            elif style == "spherocyl":
                self._header(f, style)
                f.write("\nAtoms # spherocyl\n\n")
                for i, (x, q) in enumerate(zip(self.x, self.q)):
                    f.write(f"{i + 1} 1 {2 * self.r:.12e} {self.l:.12e} {RHO} "
                            f"{x[0]:.12e} {x[1]:.12e} {x[2]:.12e} "
                            f"{q[0]:.12e} {q[1]:.12e} {q[2]:.12e} {q[3]:.12e}\n")
                self._velocities(f, self.w)
            elif style == "body":
                if self.l <= 0:
                    raise SystemExit("body rods need l > 0")
                self._header(f, style, f"{self.n} bodies\n")
                f.write("\nAtoms # body\n\n")
                for i, x in enumerate(self.x):
                    f.write(f"{i + 1} 1 1 {MASS:.12e} {x[0]:.12e} {x[1]:.12e} {x[2]:.12e}\n")
                f.write("\nBodies\n\n")
                for i, u in enumerate(self.axis):
                    # space-frame inertia tensor; LAMMPS diagonalises it and keeps the
                    # vertex displacements in the principal frame it finds
                    it = self.iperp * np.eye(3) + (self.ipar - self.iperp) * np.outer(u, u)
                    h = self.l / 2 * u
                    f.write(f"{i + 1} 3 13\n2 1 0\n")
                    f.write(" ".join(f"{v:.12e}" for v in (it[0, 0], it[1, 1], it[2, 2],
                                                          it[0, 1], it[0, 2], it[1, 2])) + "\n")
                    f.write(f"{-h[0]:.12e} {-h[1]:.12e} {-h[2]:.12e}\n")
                    f.write(f"{h[0]:.12e} {h[1]:.12e} {h[2]:.12e}\n")
                    f.write(f"{2 * self.r:.12e}\n")
                # body velocities carry angular momentum: L = I_perp w (w is perpendicular)
                self._velocities(f, self.iperp * self.w)
            else:
                raise SystemExit(f"unknown style {style}")

    def _velocities(self, f, rot):
        f.write("\nVelocities\n\n")
        for i, (v, w) in enumerate(zip(self.v, rot)):
            f.write(f"{i + 1} {v[0]:.12e} {v[1]:.12e} {v[2]:.12e} "
                    f"{w[0]:.12e} {w[1]:.12e} {w[2]:.12e}\n")


def main():
    import argparse
    p = argparse.ArgumentParser(description="write a benchmark gas data file")
    p.add_argument("--style", required=True, choices=["sphere", "spherocyl", "body"])
    p.add_argument("--n", type=int, default=4096)
    p.add_argument("--xi", type=float, default=1.0)
    p.add_argument("--seed", type=int, default=20161)
    p.add_argument("--out", required=True)
    a = p.parse_args()
    gas = Gas(a.n, 1.0 if a.style == "sphere" else a.xi, a.seed)
    gas.write(a.out, a.style)
    print(f"{a.out}: N {a.n} xi {gas.xi} r {gas.r:.6e} l {gas.l:.6e} box {gas.box:.6f} "
          f"min gap/r {gas.min_gap / gas.r:.3f}")


if __name__ == "__main__":
    main()


def haff_ratio(t, ke0, n, en=EN):
    """Haff's law T(t)/T(0) for the sphere gas (xi = 1) starting from translational kinetic
    energy ke0 of n spheres (doc/physics_reference.rst, Haff's law: Enskog frequency with
    Carnahan-Starling g)."""
    r, _ = rod_geometry(1.0)
    vth = math.sqrt(2.0 * ke0 / (3.0 * n * MASS))
    g = (1.0 - ETA / 2.0) / (1.0 - ETA)**3
    omega0 = 4.0 * math.sqrt(math.pi) * (ETA / VP) * (2.0 * r)**2 * g * vth
    t0 = 6.0 / ((1.0 - en**2) * omega0)
    return 1.0 / (1.0 + t / t0)**2
