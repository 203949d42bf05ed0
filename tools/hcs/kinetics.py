"""Kinetic theory of the homogeneous cooling state.

Temperatures are the paper's (Eq. 3): T_tr = (2/3N) sum m v^2 / 2 = m <v_x^2>,
T_rot = (1/N) sum I w^2 / 2 over the two tumbling degrees of freedom,
T_tot = 3/5 T_tr + 2/5 T_rot.
"""
import math

import numpy as np


def carnahan_starling_g(nu):
    """Pair correlation at contact g(sigma) = (1 - nu/2) / (1 - nu)^3."""
    return (1.0 - 0.5 * nu) / (1.0 - nu) ** 3


def enskog_omega0(n, sigma, nu, t0, m):
    """Enskog collision frequency per particle omega_0 = 4 sqrt(pi) n sigma^2 g sqrt(T/m),
    n = number density, sigma = diameter, nu = packing fraction, t0 = m <v_x^2> (J)."""
    return 4.0 * math.sqrt(math.pi) * n * sigma**2 * carnahan_starling_g(nu) * math.sqrt(t0 / m)


def enskog_collisions(t, ttr, n, sigma, nu, m):
    """Cumulative collisions per particle of an Enskog sphere gas whose temperature follows the
    series ttr(t) (J): the trapezoidal integral of omega_0(T(t)) from t[0]."""
    t, ttr = np.asarray(t, dtype=float), np.asarray(ttr, dtype=float)
    w = np.array([enskog_omega0(n, sigma, nu, x, m) for x in ttr])
    out = np.zeros_like(t)
    out[1:] = np.cumsum(0.5 * (w[1:] + w[:-1]) * np.diff(t))
    return out


def g_sph(n, sigma, nu, t0, m):
    """The paper's Eq. 2, G_sph = 8 (2a)^2 n sqrt(pi/m) g(2a) T(0)^(1/2) with sigma = 2a.
    With T = m <v_x^2> this is twice the Enskog collision frequency per particle."""
    return 8.0 * sigma**2 * n * math.sqrt(math.pi / m) * carnahan_starling_g(nu) * math.sqrt(t0)


def haff_t0_enskog(en, omega0):
    """Haff cooling time of smooth inelastic spheres, t_0 = 6 / ((1 - e^2) omega_0)."""
    return 6.0 / ((1.0 - en * en) * omega0)


def haff(t, t0):
    """T(t) / T(0) = 1 / (1 + t/t0)^2."""
    return 1.0 / (1.0 + np.asarray(t, dtype=float) / t0) ** 2


def alpha(en, dof=5):
    """The paper's dissipation factor alpha = (1 - e_n^2) / (2 D)."""
    return (1.0 - en * en) / (2.0 * dof)


def alpha_star(en, dof=5):
    """Effective dissipation factor alpha* = sqrt(3/2) alpha (paper Section 4)."""
    return math.sqrt(1.5) * alpha(en, dof)


def tau_of_t(t, en, dc, gsph, dof=5):
    """tau = alpha* D_c G_sph t (paper Fig. 4)."""
    return alpha_star(en, dof) * dc * gsph * np.asarray(t, dtype=float)


def luding_coefficients(en, et=-1.0, q=0.4):
    """A, B, C of the Luding et al. 1998 two-temperature model (paper Eq. 1) in 3D.
    h = q (1 + e_t) / (2q + 2); e_t = -1 is perfectly smooth (h = 0, B = C = 0)."""
    h = q * (1.0 + et) / (2.0 * q + 2.0)
    a = (1.0 - en * en) / 4.0 + h * (1.0 - h)
    b = h * h / q
    c = (h / q) * (1.0 - h / q)
    return a, b, c


def luding_solve(tau, en, et=-1.0, q=0.4, t_init=1.0, r_init=1.0):
    """Integrate dT/dtau = -A T^1.5 + B T^0.5 R, dR/dtau = B T^1.5 - C T^0.5 R (RK4 on the
    given increasing tau grid, sub-stepped). Returns T(tau), R(tau) normalised by T(0)."""
    a, b, c = luding_coefficients(en, et, q)

    def rhs(y):
        tt, rr = max(y[0], 0.0), y[1]
        s = math.sqrt(tt)
        return np.array([-a * tt * s + b * s * rr, b * tt * s - c * s * rr])

    tau = np.asarray(tau, dtype=float)
    out = np.empty((len(tau), 2))
    y = np.array([t_init, r_init], dtype=float)
    cur = 0.0
    for k, target in enumerate(tau):
        span = target - cur
        nsub = max(1, int(math.ceil(abs(span) / 0.01)))
        h = span / nsub
        for _ in range(nsub):
            k1 = rhs(y)
            k2 = rhs(y + 0.5 * h * k1)
            k3 = rhs(y + 0.5 * h * k2)
            k4 = rhs(y + h * k3)
            y = y + h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
        cur = target
        out[k] = y
    return out[:, 0], out[:, 1]


def luding_tau_of_t(t, dc, gsph, dof_tr=3):
    """Luding's time scale tau = (2/D) G t with the rod collision rate G = D_c G_sph (Fig. 3)."""
    return 2.0 / dof_tr * dc * gsph * np.asarray(t, dtype=float)


def sonine_a2(en, d=3):
    """Leading Sonine coefficient of the HCS velocity distribution of smooth spheres
    (van Noije & Ernst 1998): a2 = 16 (1-e)(1-2e^2) / (9 + 24d - 8ed + 41e + 30(1-e)e^2).
    The HCS kurtosis of one velocity component is 3 (1 + a2)."""
    return 16.0 * (1 - en) * (1 - 2 * en * en) / (9 + 24 * d - 8 * en * d + 41 * en
                                                  + 30 * (1 - en) * en * en)
