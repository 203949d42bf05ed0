"""Overlap-free initial configurations of the paper's gas, written as LAMMPS data files.

Rods sit on a jittered simple-cubic lattice (a random subset of its sites when N is not a cube)
with uniformly random axes; rods that overlap a neighbour get a new random axis until no pair
overlaps. Translational velocities are Gaussian with zero total momentum, rescaled so that
T_tr = m <v_x^2> is exactly the requested T; angular velocities are Gaussian in the two
tumbling directions (perpendicular to the axis, no spin about the axis) with
I_perp <w_a^2> = T per direction. Separate random streams for positions, velocities, angular
velocities and orientations make the positions and velocities identical for every xi with the
same seed, so spheres and rods of any aspect ratio start from the same translational state.
"""
import math

import numpy as np

from .params import Gas


def segment_distance(p1, d1, p2, d2):
    """Distance between segments p1 + s d1 and p2 + t d2 (s, t in [0, 1]), row-wise for arrays
    of shape (n, 3). Handles parallel and zero-length segments (closest points, Ericson 2005)."""
    r = p1 - p2
    a = np.einsum("ij,ij->i", d1, d1)
    e = np.einsum("ij,ij->i", d2, d2)
    f = np.einsum("ij,ij->i", d2, r)
    c = np.einsum("ij,ij->i", d1, r)
    b = np.einsum("ij,ij->i", d1, d2)
    eps = 1e-300
    denom = a * e - b * b
    small_a, small_e = a <= eps, e <= eps
    sa = np.where(small_a, 1.0, a)
    se = np.where(small_e, 1.0, e)
    s = np.where(denom > 1e-12 * np.maximum(a * e, eps), np.clip((b * f - c * e) /
                                                                  np.where(denom > 0, denom, 1.0),
                                                                  0.0, 1.0), 0.0)
    t = (b * s + f) / se
    lo, hi = t < 0.0, t > 1.0
    t = np.clip(t, 0.0, 1.0)
    s = np.where(lo, np.clip(-c / sa, 0.0, 1.0), s)
    s = np.where(hi, np.clip((b - c) / sa, 0.0, 1.0), s)
    # degenerate segments: points
    s = np.where(small_a, 0.0, s)
    t = np.where(small_a, np.clip(f / se, 0.0, 1.0), t)
    t = np.where(small_e, 0.0, t)
    s = np.where(small_e & ~small_a, np.clip(-c / sa, 0.0, 1.0), s)
    diff = r + d1 * s[:, None] - d2 * t[:, None]
    return np.sqrt(np.einsum("ij,ij->i", diff, diff))


def random_axes(rng, n):
    u = rng.normal(size=(n, 3))
    return u / np.linalg.norm(u, axis=1)[:, None]


def axis_to_quat(u, spin):
    """Unit quaternions (w, i, j, k) rotating body z onto u, after a spin about body z."""
    q = np.stack([1.0 + u[:, 2], -u[:, 1], u[:, 0], np.zeros(len(u))], axis=1)
    flip = u[:, 2] < -1.0 + 1e-12
    q[flip] = [0.0, 1.0, 0.0, 0.0]
    q /= np.linalg.norm(q, axis=1)[:, None]
    cs, sn = np.cos(0.5 * spin), np.sin(0.5 * spin)
    w1, x1, y1, z1 = q.T
    # q_align * (cs, 0, 0, sn)
    return np.stack([w1 * cs - z1 * sn, x1 * cs + y1 * sn, y1 * cs - x1 * sn, z1 * cs + w1 * sn],
                    axis=1)


def quat_to_axis(q):
    w, x, y, z = q.T
    return np.stack([2 * (x * z + w * y), 2 * (y * z - w * x), w * w - x * x - y * y + z * z], axis=1)


class Configuration:
    """Positions, axes, quaternions, velocities, angular velocities of one gas."""

    def __init__(self, gas, temperature, seed=12345, jitter=None, max_sweeps=2000):
        self.gas = gas
        self.temperature = temperature
        n, box = gas.n, gas.box
        nc = int(math.ceil(n ** (1.0 / 3.0) - 1e-9))
        a = box / nc
        reach = gas.l + 2.0 * gas.r
        if jitter is None:    # as large as the lattice allows for the caps, at most 0.2 a
            jitter = max(0.0, min(0.2, 0.45 * (1.0 - 2.0 * gas.r / a)))
        if a * (1.0 - 2.0 * jitter) <= 2.0 * gas.r:
            raise ValueError(f"lattice spacing {a:.4g} too small for spheres of diameter "
                             f"{2 * gas.r:.4g}; lower the packing fraction")
        rng_pos = np.random.default_rng([seed, 1])
        rng_vel = np.random.default_rng([seed, 2])
        rng_ang = np.random.default_rng([seed, 3])
        rng_ori = np.random.default_rng([seed, 4])
        sites = np.sort(rng_pos.choice(nc**3, size=n, replace=False))
        ijk = np.stack(np.unravel_index(sites, (nc, nc, nc)), axis=1)
        x = (ijk + 0.5 + rng_pos.uniform(-jitter, jitter, size=(n, 3))) * a
        self.x = x
        u = random_axes(rng_ori, n)
        spin = rng_ori.uniform(0.0, 2.0 * math.pi, size=n)
        # neighbour sites that could touch: centre distance < reach + jitter margin
        occ = -np.ones(nc**3, dtype=np.int64)
        occ[sites] = np.arange(n)
        m = int(math.ceil((reach + 2 * jitter * a * math.sqrt(3)) / a))
        offsets = [(i, j, k) for i in range(-m, m + 1) for j in range(-m, m + 1)
                   for k in range(-m, m + 1) if (i, j, k) > (0, 0, 0)]
        pairs = []
        for off in offsets:
            nb = np.ravel_multi_index(tuple(((ijk + off) % nc).T), (nc, nc, nc))
            jdx = occ[nb]
            ok = jdx >= 0
            pairs.append(np.stack([np.arange(n)[ok], jdx[ok]], axis=1))
        pairs = np.concatenate(pairs) if pairs else np.zeros((0, 2), dtype=np.int64)
        pairs = pairs[pairs[:, 0] != pairs[:, 1]]
        self.redraws = 0
        check = pairs
        for sweep in range(max_sweeps):
            bad = self._overlapping(check, u)
            if len(bad) == 0:
                break
            who = np.unique(bad[:, 0])
            u[who] = random_axes(rng_ori, len(who))
            self.redraws += len(who)
            moved = np.zeros(n, dtype=bool)
            moved[who] = True
            check = pairs[moved[pairs[:, 0]] | moved[pairs[:, 1]]]
        else:
            raise RuntimeError(f"could not remove overlaps after {max_sweeps} sweeps")
        self.u = u
        self.quat = axis_to_quat(u, spin)
        # translational velocities: zero momentum, exact T_tr = m <v_x^2>
        v = rng_vel.normal(size=(n, 3))
        v -= v.mean(axis=0)
        v *= math.sqrt(temperature / gas.mass / np.mean(v * v))
        self.v = v
        # tumbling angular velocities: u x g is Gaussian in the plane perpendicular to u
        g = rng_ang.normal(size=(n, 3))
        w = np.cross(u, g)
        if n > 1:
            w *= math.sqrt(2.0 * n * temperature / gas.i_perp / np.sum(w * w))
        self.omega = w

    def _overlapping(self, pairs, u):
        if len(pairs) == 0:
            return pairs
        gas, box = self.gas, self.gas.box
        i, j = pairs[:, 0], pairs[:, 1]
        dx = self.x[i] - self.x[j]
        dx -= box * np.round(dx / box)
        half = 0.5 * gas.l
        p1 = dx - half * u[i]
        p2 = -half * u[j]
        dist = segment_distance(p1, gas.l * u[i], p2, gas.l * u[j])
        return pairs[dist < 2.0 * gas.r * (1.0 + 1e-9)]

    def min_gap(self):
        """Smallest surface gap over all pairs (O(N^2) chunks; for tests on small N)."""
        gas, box, n = self.gas, self.gas.box, self.gas.n
        best = math.inf
        for i in range(n - 1):
            j = np.arange(i + 1, n)
            dx = self.x[i] - self.x[j]
            dx -= box * np.round(dx / box)
            half = 0.5 * gas.l
            p1 = dx - half * self.u[i]
            p2 = -half * self.u[j]
            d = segment_distance(p1, np.broadcast_to(gas.l * self.u[i], p2.shape).copy(), p2,
                                 gas.l * self.u[j])
            best = min(best, float(d.min()) - 2 * gas.r)
        return best

    def rot_temperature(self):
        return float(np.sum(0.5 * self.gas.i_perp * np.sum(self.omega**2, axis=1)) / self.gas.n)

    def tr_temperature(self):
        return float(self.gas.mass * np.mean(self.v**2))

    def _header(self, title):
        b = self.gas.box
        return (f"{title}\n\n{self.gas.n} atoms\n1 atom types\n\n0 {b:.12g} xlo xhi\n"
                f"0 {b:.12g} ylo yhi\n0 {b:.12g} zlo zhi\n\n")

    def _velocities(self):
        lines = ["\nVelocities\n"]
        for k in range(self.gas.n):
            v, w = self.v[k], self.omega[k]
            lines.append(f"{k + 1} {v[0]:.12g} {v[1]:.12g} {v[2]:.12g} "
                         f"{w[0]:.12g} {w[1]:.12g} {w[2]:.12g}")
        return "\n".join(lines) + "\n"

    def write_spherocyl(self, path):
        g = self.gas
        out = [self._header(f"SPHEROCYL HCS gas N={g.n} xi={g.xi} eta={g.eta} "
                            f"T={self.temperature:.6g}"), "Atoms # spherocyl\n"]
        for k in range(g.n):
            x, q = self.x[k], self.quat[k]
            out.append(f"{k + 1} 1 {2 * g.r:.12g} {g.l:.12g} {g.density:.12g} {x[0]:.12g} "
                       f"{x[1]:.12g} {x[2]:.12g} {q[0]:.12g} {q[1]:.12g} {q[2]:.12g} {q[3]:.12g}")
        with open(path, "w") as f:
            f.write("\n".join(out) + "\n" + self._velocities())

    def write_sphere(self, path):
        """atom_style sphere file: spheres of the same volume (the xi = 1 gas) at the same
        positions and velocities."""
        g = self.gas
        d = g.sphere_diameter
        out = [self._header(f"SPHEROCYL HCS gas as LAMMPS spheres N={g.n} eta={g.eta} "
                            f"T={self.temperature:.6g}"), "Atoms # sphere\n"]
        for k in range(g.n):
            x = self.x[k]
            out.append(f"{k + 1} 1 {d:.12g} {g.density:.12g} {x[0]:.12g} {x[1]:.12g} "
                       f"{x[2]:.12g}")
        with open(path, "w") as f:
            f.write("\n".join(out) + "\n" + self._velocities())


def make(n, xi, temperature, seed=12345, **gas_kw):
    return Configuration(Gas(n, xi, **gas_kw), temperature, seed=seed)
