"""Fits of cooling curves and statistics of velocity samples."""
import math

import numpy as np

from . import kinetics


def fit_haff_t0(t, temp, t_max=None, temp0=None):
    """Fit T(t) = T0 / (1 + t/t0)^2 and return (t0, T0, rms relative residual).

    Linearised: sqrt(T0/T) - 1 = t / t0. With temp0 given, only the slope is fitted (through
    the origin); otherwise 1/sqrt(T) = a + b t is fitted and T0 = 1/a^2, t0 = a/b. The fit uses
    t <= t_max (all data if None). t must start at the moment dissipation was switched on."""
    t = np.asarray(t, dtype=float)
    temp = np.asarray(temp, dtype=float)
    sel = np.isfinite(temp) & (temp > 0)
    if t_max is not None:
        sel &= t <= t_max
    t, temp = t[sel], temp[sel]
    if len(t) < 3:
        raise ValueError("fit_haff_t0: fewer than 3 usable points")
    y = 1.0 / np.sqrt(temp)
    # the relative noise of T is about constant, so the error of y grows like y: weight 1/y
    w2 = 1.0 / y**2
    if temp0 is None:
        b, a = np.polyfit(t, y, 1, w=np.sqrt(w2))
        temp0 = 1.0 / a**2
        t0 = a / b
    else:
        a = 1.0 / math.sqrt(temp0)
        b = np.sum(w2 * t * (y - a)) / np.sum(w2 * t * t)
        t0 = a / b
    resid = temp / (temp0 * kinetics.haff(t, t0)) - 1.0
    return t0, temp0, float(np.sqrt(np.mean(resid**2)))


def fit_dc(t, ttot, en, gsph, t_max=None, dof=5):
    """D_c such that T_tot/T_tot(0) = 1/(1 + tau)^2 with tau = alpha* D_c G_sph t (Fig. 4).
    Returns (D_c, rms relative residual)."""
    t0, _, rms = fit_haff_t0(t, ttot, t_max=t_max, temp0=float(np.asarray(ttot)[0]))
    return 1.0 / (t0 * kinetics.alpha_star(en, dof) * gsph), rms


def fit_dc_luding(t, ttr, en, gsph, t_max=None):
    """D_c of Fig. 3: T_tr/T_tr(0) against the smooth (e_t = -1) Luding solution
    T = 1/(1 + A tau/2)^2, tau = (2/3) D_c G_sph t, A = (1 - e^2)/4."""
    t0, _, rms = fit_haff_t0(t, ttr, t_max=t_max, temp0=float(np.asarray(ttr)[0]))
    a, _, _ = kinetics.luding_coefficients(en, -1.0)
    # 1 + t/t0 = 1 + (A/2)(2/3) D_c G t  ->  D_c = 3 / (A G t0)
    return 3.0 / (a * gsph * t0), rms


def quality_factor(tau, ttot_norm):
    """Delta(tau) = (T_tot - T_th) / T_th with T_th = 1/(1 + tau)^2 (paper Fig. 4 inset)."""
    tau = np.asarray(tau, dtype=float)
    return np.asarray(ttot_norm, dtype=float) * (1.0 + tau) ** 2 - 1.0


def asymptotic_ratio(t, ttr, trot, last_fraction=0.3, blocks=5):
    """Mean of T_tr/T_rot over the last fraction of the samples, and its standard error from
    the spread of `blocks` block means (successive samples are correlated over several
    collisions, so the plain standard error of the mean would be far too small)."""
    t = np.asarray(t, dtype=float)
    ratio = np.asarray(ttr, dtype=float) / np.asarray(trot, dtype=float)
    sel = t >= t[0] + (1.0 - last_fraction) * (t[-1] - t[0])
    r = ratio[sel]
    if len(r) < 2 * blocks:
        return float(np.mean(r)), float(np.std(r))
    means = [b.mean() for b in np.array_split(r, blocks)]
    return float(np.mean(r)), float(np.std(means, ddof=1) / math.sqrt(blocks))


def kurtosis(x):
    """Non-excess kurtosis <(x-<x>)^4> / <(x-<x>)^2>^2 (3 for a Gaussian)."""
    x = np.asarray(x, dtype=float).ravel()
    d = x - x.mean()
    return float(np.mean(d**4) / np.mean(d**2) ** 2)


def kurtosis_stderr(n):
    """Standard error of the sample kurtosis of n Gaussian samples, sqrt(24/n)."""
    return math.sqrt(24.0 / n)


def histogram_scaled(x, bins=41, span=5.0):
    """Histogram of x / sigma_x on [-span, span] as a probability density, with the Gaussian
    reference. Returns (centres, density, gaussian)."""
    x = np.asarray(x, dtype=float).ravel()
    s = x.std()
    edges = np.linspace(-span, span, bins + 1)
    h, _ = np.histogram((x - x.mean()) / s, bins=edges, density=True)
    c = 0.5 * (edges[1:] + edges[:-1])
    return c, h, np.exp(-0.5 * c * c) / math.sqrt(2 * math.pi)


def homogeneous_window(t, flag_t):
    """End of the homogeneous regime: the first time a breakdown flag is raised (or the end)."""
    return float(flag_t) if flag_t is not None else float(np.asarray(t)[-1])
