#!/usr/bin/python3
# ctest-label: unit
"""HCS analysis on synthetic data with known answers: Haff fit, D_c fit, Delta(tau), the
Luding two-temperature model, Enskog numbers of doc/physics_reference.rst (Haff's law),
restitution from gamma_n,
kurtosis, breakdown flags."""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import spherocyl_testlib as tl  # noqa: E402
from hcs import fits, kinetics, modes, params  # noqa: E402

tl.parse_args(need_lmp=False)
c = tl.Checks()
rng = np.random.default_rng(2024)

# Haff fit recovers t0 from an exact curve with 1 % multiplicative noise
t0, T0 = 0.37, 2.5
t = np.linspace(0.0, 4.0 * t0, 400)
T = T0 * kinetics.haff(t, t0) * (1.0 + 0.01 * rng.normal(size=t.size))
T[0] = T0
fit_t0, fit_T0, rms = fits.fit_haff_t0(t, T, temp0=T0)
c.check(abs(fit_t0 / t0 - 1) < 0.005, f"Haff fit (fixed T0) t0 = {fit_t0:.5f} vs {t0}")
c.check(0.007 < rms < 0.013, f"Haff fit rms residual {rms:.4f} ~ the 1 % noise")
fit_t0f, fit_T0f, _ = fits.fit_haff_t0(t, T)
c.check(abs(fit_t0f / t0 - 1) < 0.01 and abs(fit_T0f / T0 - 1) < 0.005,
        f"Haff fit (free T0) t0 = {fit_t0f:.5f}, T0 = {fit_T0f:.5f}")
# an exponential decay is not Haff: the residual must show it
fit_e = fits.fit_haff_t0(t, T0 * np.exp(-t / t0), temp0=T0)
c.check(fit_e[2] > 0.1, f"exponential cooling gives a large Haff residual ({fit_e[2]:.3f})")

# D_c: build T_tot from a known D_c and recover it; Delta vanishes on the exact curve
en, dc, gsph = 0.9, 1.7, 60.0
tau = kinetics.tau_of_t(t, en, dc, gsph)
ttot = 1.3 / (1.0 + tau) ** 2
fit_dc, _ = fits.fit_dc(t, ttot, en, gsph)
c.check(abs(fit_dc / dc - 1) < 1e-9, f"D_c recovered: {fit_dc:.9f} vs {dc}")
delta = fits.quality_factor(tau, ttot / ttot[0])
c.check(np.max(np.abs(delta)) < 1e-12, "Delta(tau) = 0 on the exact Haff curve")
c.check(abs(fits.quality_factor(1.0, 0.25 * 1.1) - 0.1) < 1e-12, "Delta = 10 % at T = 1.1 T_th")
c.check(abs(kinetics.alpha_star(0.9) - math.sqrt(1.5) * 0.19 / 10) < 1e-15, "alpha* = sqrt(3/2) alpha")

# Fig. 3 D_c: the smooth Luding solution with tau = (2/3) D_c G t, recovered exactly
tl = kinetics.luding_tau_of_t(t, dc, gsph)
tl_T, tl_R = kinetics.luding_solve(tl, en, et=-1.0)
a, b, cc = kinetics.luding_coefficients(en, -1.0)
c.check(b == 0.0 and cc == 0.0 and abs(a - (1 - en * en) / 4) < 1e-15,
        "smooth spheres (e_t = -1): B = C = 0, A = (1 - e^2)/4")
exact = 1.0 / (1.0 + a * tl / 2.0) ** 2
c.check(np.max(np.abs(tl_T / exact - 1)) < 1e-8, "RK4 Luding solution = analytic Haff (smooth)")
c.check(np.max(np.abs(tl_R - 1.0)) < 1e-12, "smooth: rotational temperature stays constant")
fit_dctr, _ = fits.fit_dc_luding(t, tl_T, en, gsph)
c.check(abs(fit_dctr / dc - 1) < 1e-6, f"Fig. 3 D_c recovered: {fit_dctr:.6f}")
# rough spheres: R/T tends to the root of B r^2 + (C - A) r - B = 0
a, b, cc = kinetics.luding_coefficients(en, et=1.0)
r_star = (-(cc - a) + math.sqrt((cc - a) ** 2 + 4 * b * b)) / (2 * b)
tt, rr = kinetics.luding_solve(np.linspace(0, 400, 50), en, et=1.0, r_init=0.2)
c.check(abs(rr[-1] / tt[-1] / r_star - 1) < 1e-3,
        f"rough spheres: R/T -> {rr[-1] / tt[-1]:.5f}, fixed point {r_star:.5f}")

# Enskog numbers of doc/physics_reference.rst (Haff's law) for the paper's sphere gas
gas = params.Gas(32768, 1.0)
g = kinetics.carnahan_starling_g(0.045)
c.check(abs(g - 1.122294) < 1e-6, f"Carnahan-Starling g(0.045) = {g:.6f}")
n = gas.n / gas.box**3
w1 = kinetics.enskog_omega0(n, gas.sphere_diameter, 0.045, gas.mass * 1.0, gas.mass)
c.check(abs(w1 / 24.79 - 1) < 1e-3, f"omega_0 = {w1:.4f} v_th (reference 24.79)")
for e_, ref in ((0.88, 1.0727), (0.90, 1.2737), (0.96, 3.0867)):
    t0e = kinetics.haff_t0_enskog(e_, w1)
    c.check(abs(t0e / ref - 1) < 1e-3, f"t_0(e={e_}) = {t0e:.4f}/v_th (reference {ref})")
c.check(abs(kinetics.g_sph(n, gas.sphere_diameter, 0.045, gas.mass, gas.mass) / (2 * w1) - 1)
        < 1e-12, "paper Eq. 2: G_sph = 2 omega_0 with T = m <v_x^2>")
c.check(abs(gas.dt - 4.487442e-6) < 1e-11 and abs(gas.t_c - 2.243721e-4) < 1e-9,
        f"t_c = {gas.t_c:.6e}, dt = {gas.dt:.6e}")

# gamma_n from e: integrate the damped oscillator through one contact and measure e
m_r, kn = gas.mass / 2, params.KN
for e_ in (0.88, 0.96):
    gam = params.gamma_n(m_r, kn, e_)
    x, v, h = 0.0, -1.0, params.contact_time(m_r, kn, e_) / 20000
    while True:
        acc = (-kn * x - gam * v) / m_r    # x < 0 is overlap here: force pushes back
        v += h * acc
        x += h * v
        if x >= 0.0:
            break
    c.check(abs(v - e_) < 2e-3, f"gamma_n(e={e_}) gives restitution {v:.5f}")

# kurtosis
c.check(abs(fits.kurtosis(rng.normal(size=200000)) - 3) < 4 * fits.kurtosis_stderr(200000),
        "Gaussian kurtosis 3")
c.check(abs(fits.kurtosis(rng.uniform(size=200000)) - 1.8) < 0.02, "uniform kurtosis 1.8")
c.check(abs(kinetics.sonine_a2(0.88) + 0.0107) < 5e-4, "HCS Sonine a2(0.88) ~ -0.0107")

# asymptotic ratio and breakdown flags
ratio, err = fits.asymptotic_ratio(t, 0.9 * np.ones_like(t), np.ones_like(t))
c.check(abs(ratio - 0.9) < 1e-12 and err < 1e-12, "asymptotic T_tr/T_rot")
s_ok = {"t": t, "modes1": rng.exponential(size=(3, t.size)).mean(axis=0),
        "modes2": rng.exponential(size=(3, t.size)).mean(axis=0), "modes4": 0 * t}
s_bad = dict(s_ok)
s_bad["modes2"] = s_ok["modes2"] * np.exp(np.maximum(t - 0.8, 0) * 10)
b_ok, b_bad = modes.breakdown(s_ok), modes.breakdown(s_bad)
c.check(b_ok["end"] is None, "no breakdown flagged in a homogeneous (noise-only) series")
c.check(b_bad["vortex_onset"] is not None and 0.8 < b_bad["vortex_onset"] < 1.1
        and b_bad["cluster_onset"] is None,
        f"growing vortex mode flagged at t = {b_bad['vortex_onset']}")
c.exit()
