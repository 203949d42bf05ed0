"""Figures of the HCS study (the paper's Figs. 2-6), the sphere comparison and the breakdown
validation. Uses matplotlib's Agg backend (no display needed)."""
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import analysis, fits, kinetics, lammpslog  # noqa: E402

EN_COLORS = {0.88: "tab:red", 0.9: "tab:blue", 0.96: "tab:green"}


def _series(res):
    return lammpslog.read_series(res["prefix"] + ".temps")


def _color_xi(xi, lo=1.0, hi=4.0):
    return plt.cm.viridis((xi - lo) / max(hi - lo, 1e-9))


def fig2_cooling(results, path, en=0.88):
    """(a) T_tr(t)/T_tr(0) for e_n = en and all xi, with the smooth-sphere solution of paper
    Eq. 1 in real time; (b) asymptotic T_tr/T_rot against xi for every e_n."""
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.5))
    sel = sorted([r for r in results if abs(r["en"] - en) < 1e-9], key=lambda r: r["xi"])
    for r in sel:
        s = _series(r)
        a.loglog(s["t"][1:], s["Ttr"][1:] / s["Ttr"][0], color=_color_xi(r["xi"]),
                 label=f"xi = {r['xi']:g}")
    if sel:
        r = sel[0]
        t = np.geomspace(max(r["t_end_run"] * 1e-3, 1e-6), max(x["t_end_run"] for x in sel), 200)
        tt, _ = kinetics.luding_solve(kinetics.luding_tau_of_t(t, 1.0, r["G_sph"]), en, et=-1.0)
        a.loglog(t, tt, "k--", label="Eq. 1, smooth spheres")
    a.set_xlabel("t (s)")
    a.set_ylabel("T_tr(t) / T_tr(0)")
    a.set_title(f"(a) translational temperature, e_n = {en}")
    a.legend(fontsize=8)
    for e_ in sorted({r["en"] for r in results}):
        rr = sorted([r for r in results if r["en"] == e_ and "ratio_tr_rot" in r],
                    key=lambda r: r["xi"])
        if rr:
            b.errorbar([r["xi"] for r in rr], [r["ratio_tr_rot"] for r in rr],
                       yerr=[r["ratio_tr_rot_err"] for r in rr], marker="o", capsize=3,
                       color=EN_COLORS.get(e_), label=f"e_n = {e_}")
    b.axhline(1.0, color="gray", lw=0.8)
    b.set_xlabel("xi")
    b.set_ylabel("T_tr / T_rot (late times)")
    b.set_title("(b) asymptotic ratio")
    b.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def fig3_collapse(results, path):
    """T_tr/T_tr(0) against D_c G_sph t (Fig. 3 D_c from the smooth Luding solution)."""
    ens = sorted({r["en"] for r in results})
    fig, axes = plt.subplots(1, len(ens), figsize=(4.2 * len(ens), 4), squeeze=False)
    for ax, e_ in zip(axes[0], ens):
        rr = sorted([r for r in results if r["en"] == e_ and "Dc_tr" in r], key=lambda r: r["xi"])
        xmax = 0.0
        for r in rr:
            s = _series(r)
            x = r["Dc_tr"] * r["G_sph"] * s["t"]
            xmax = max(xmax, x[-1])
            ax.loglog(x[1:], s["Ttr"][1:] / s["Ttr"][0], color=_color_xi(r["xi"]),
                      label=f"xi = {r['xi']:g}")
        if xmax > 0:
            x = np.geomspace(xmax * 1e-3, xmax, 200)
            tt, _ = kinetics.luding_solve(2.0 / 3.0 * x, e_, et=-1.0)
            ax.loglog(x, tt, "k--", label="Eq. 1 (smooth)")
        ax.set_xlabel("D_c G_sph t")
        ax.set_ylabel("T_tr / T_tr(0)")
        ax.set_title(f"e_n = {e_}")
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def fig4_haff_tau(results, path, xi_min=1.5):
    """T_tot(tau)/T_tot(0) against tau = alpha* D_c G_sph t for xi > xi_min, with Haff's law;
    inset: Delta(tau)."""
    fig, ax = plt.subplots(figsize=(6.5, 5))
    ins = ax.inset_axes([0.12, 0.1, 0.42, 0.35])
    taumax = 0.0
    for r in sorted([r for r in results if r["xi"] > xi_min and "Dc" in r],
                    key=lambda r: (r["en"], r["xi"])):
        s = _series(r)
        tau = kinetics.tau_of_t(s["t"], r["en"], r["Dc"], r["G_sph"])
        taumax = max(taumax, tau[-1])
        y = s["Ttot"] / s["Ttot"][0]
        ax.loglog(tau[1:], y[1:], color=EN_COLORS.get(r["en"]), alpha=0.35 + 0.15 * r["xi"] / 4)
        ins.plot(tau, fits.quality_factor(tau, y), color=EN_COLORS.get(r["en"]), lw=0.8)
    if taumax > 0:
        tau = np.geomspace(taumax * 1e-3, taumax, 200)
        ax.loglog(tau, 1 / (1 + tau) ** 2, "k--", label="Haff 1/(1+tau)^2")
    for e_, col in EN_COLORS.items():
        ax.plot([], [], color=col, label=f"e_n = {e_}")
    ax.set_xlabel("tau = alpha* D_c(xi) G_sph t")
    ax.set_ylabel("T_tot / T_tot(0)")
    ax.set_title(f"Haff's law in tau, xi > {xi_min}")
    ax.legend(fontsize=8, loc="upper right")
    ins.axhline(0.1, color="gray", lw=0.6, ls=":")
    ins.axhline(-0.1, color="gray", lw=0.6, ls=":")
    ins.set_xlabel("tau", fontsize=7)
    ins.set_ylabel("Delta", fontsize=7)
    ins.tick_params(labelsize=6)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def fig5_dc(results, path):
    """(a) alpha D_c(xi) and (b) D_c(xi) for every e_n."""
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    for e_ in sorted({r["en"] for r in results}):
        rr = sorted([r for r in results if r["en"] == e_ and "Dc" in r], key=lambda r: r["xi"])
        if not rr:
            continue
        xi = [r["xi"] for r in rr]
        a.plot(xi, [r["alpha_Dc"] for r in rr], "o-", color=EN_COLORS.get(e_), label=f"e_n = {e_}")
        b.plot(xi, [r["Dc"] for r in rr], "o-", color=EN_COLORS.get(e_), label=f"e_n = {e_}")
        b.plot(xi, [r["Dc_tr"] for r in rr], "x:", color=EN_COLORS.get(e_),
               label=f"Fig. 3 convention, e_n = {e_}")
    a.set_xlabel("xi")
    a.set_ylabel("alpha D_c")
    a.set_title("(a)")
    b.set_xlabel("xi")
    b.set_ylabel("D_c")
    b.set_title("(b)")
    a.legend(fontsize=8)
    b.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def fig6_distributions(res, path, times=None):
    """Scaled velocity and tumbling angular velocity distributions of one run at its snapshot
    times (the snapshots nearest to `times` in s, if given), with the unit Gaussian. Uses the
    histograms saved in the result (analysis.analyze) when there are any, else the snapshots."""
    snaps = res.get("snapshots") or []
    if not snaps or "hist_v" not in snaps[0]:
        snaps = []
        for step, cols in lammpslog.velocity_snapshots(res["prefix"]):
            st = analysis.snapshot_stats(cols)
            c, hv, _ = fits.histogram_scaled(st["v"])
            _, hw, _ = fits.histogram_scaled(st["w_tumble"])
            snaps.append({"step": step, "kurtosis_v": st["kurtosis_v"],
                          "kurtosis_w": st["kurtosis_w"], "hist_centres": c, "hist_v": hv,
                          "hist_w": hw})
    dt = res.get("dt") or 0.0
    if times:
        pick = sorted({min(range(len(snaps)), key=lambda k: abs(snaps[k]["step"] * dt - tt))
                       for tt in times})
        snaps = [snaps[k] for k in pick]
    elif len(snaps) > 4:    # the start and three later times, evenly spread
        snaps = [snaps[int(round(i * (len(snaps) - 1) / 3))] for i in range(4)]
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    for k, sn in enumerate(snaps):
        col = plt.cm.plasma(k / max(len(snaps) - 1, 1))
        lab = f"t = {sn['step'] * dt:.3g} s"
        c = np.asarray(sn["hist_centres"])
        a.semilogy(c, sn["hist_v"], "o", ms=3, color=col,
                   label=f"{lab}, kurt {sn['kurtosis_v']:.2f}")
        b.semilogy(c, sn["hist_w"], "o", ms=3, color=col,
                   label=f"{lab}, kurt {sn['kurtosis_w']:.2f}")
    for ax in (a, b):
        x = np.linspace(-5, 5, 200)
        ax.semilogy(x, np.exp(-x * x / 2) / math.sqrt(2 * math.pi), "k--", label="Gaussian")
        ax.set_ylim(1e-5, 1)
        ax.legend(fontsize=7)
    a.set_xlabel("v_i / sigma_v")
    a.set_ylabel("P")
    a.set_title(f"(a) velocities, xi = {res['xi']:g}, e_n = {res['en']}")
    b.set_xlabel("w_i / sigma_w (tumbling, body frame)")
    b.set_title("(b) angular velocities")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def fig_run(res, path):
    """One run: temperatures with the Haff fit, T_tr/T_rot, Delta(tau) and the modes."""
    s = _series(res)
    t = s["t"]
    fig, ax = plt.subplots(2, 2, figsize=(10, 7))
    a = ax[0][0]
    for key, lab in (("Ttr", "T_tr"), ("Trot", "T_rot"), ("Ttot", "T_tot")):
        a.loglog(t[1:], s[key][1:] / s[key][0], label=lab)
    if "t0_fit_tr" in res:
        a.loglog(t[1:], kinetics.haff(t[1:], res["t0_fit_tr"]), "k--",
                 label=f"Haff fit t0 = {res['t0_fit_tr']:.4g} s")
    if res.get("t0_enskog") and res["xi"] == 1.0:
        a.loglog(t[1:], kinetics.haff(t[1:], res["t0_enskog"]), "k:",
                 label=f"Enskog t0 = {res['t0_enskog']:.4g} s")
    if res["breakdown"].get("end"):
        a.axvline(res["breakdown"]["end"], color="r", lw=0.8, label="breakdown flag")
    a.set_xlabel("t (s)")
    a.set_ylabel("T / T(0)")
    a.legend(fontsize=7)
    a.set_title(f"{res['style']} N={res['N']} xi={res['xi']:g} e_n={res['en']}")
    b = ax[0][1]
    b.semilogx(t[1:], s["Ttr"][1:] / s["Trot"][1:])
    b.axhline(1, color="gray", lw=0.8)
    b.set_xlabel("t (s)")
    b.set_ylabel("T_tr / T_rot")
    c = ax[1][0]
    if "Dc" in res:
        tau = kinetics.tau_of_t(t, res["en"], res["Dc"], res["G_sph"])
        c.plot(tau, fits.quality_factor(tau, s["Ttot"] / s["Ttot"][0]))
        c.axhline(0.1, ls=":", color="gray")
        c.axhline(-0.1, ls=":", color="gray")
        c.set_xlabel(f"tau (D_c = {res['Dc']:.3f})")
        c.set_ylabel("Delta(tau)")
    else:
        c.plot(t, s["Ttr"] / (s["Ttr"][0] * kinetics.haff(t, res.get("t0_fit_tr", 1e300))) - 1)
        c.set_xlabel("t (s)")
        c.set_ylabel("T_tr / Haff fit - 1")
    d = ax[1][1]
    if "modes1" in s:
        d.semilogy(s["coll"], s["modes1"], label="S(k_min)")
        d.semilogy(s["coll"], s["modes2"], label="V_perp(k_min)")
        d.semilogy(s["coll"], s["modes3"], label="V_par(k_min)")
        d.axhline(5, ls=":", color="gray")
        d.legend(fontsize=7)
    d.set_xlabel("collisions per particle")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def fig_modes(runs, path):
    """Breakdown validation: S(k_min), V_perp(k_min) and the flow fraction against collisions
    per particle, for labelled runs [(label, res), ...]."""
    fig, (a, b, c) = plt.subplots(1, 3, figsize=(14, 4))
    for label, res in runs:
        s = _series(res)
        if res.get("t0_fit_tr"):
            c.plot(s["coll"], s["Ttr"] / (s["Ttr"][0] * kinetics.haff(s["t"], res["t0_fit_tr"])),
                   label=label)
        l1, = a.semilogy(s["coll"], s["modes2"], label=f"{label}: V_perp")
        a.semilogy(s["coll"], s["modes1"], ls="--", color=l1.get_color(), label=f"{label}: S")
        b.semilogy(s["coll"], np.maximum(s["modes4"], 1e-8), color=l1.get_color(), label=label)
        if res["breakdown"].get("end") is not None:
            tend = res["breakdown"]["end"]
            cend = np.interp(tend, s["t"], s["coll"])
            a.axvline(cend, color=l1.get_color(), lw=0.8, ls=":")
    a.axhline(5, color="gray", lw=0.8)
    a.set_xlabel("collisions per particle")
    a.set_ylabel("mode energy / uncorrelated value")
    a.legend(fontsize=7)
    b.set_xlabel("collisions per particle")
    b.set_ylabel("KE fraction in the k_min shear flow")
    b.legend(fontsize=7)
    c.axhline(1.0, color="gray", lw=0.8)
    c.set_xlabel("collisions per particle")
    c.set_ylabel("T_tr / Haff law of the homogeneous window")
    c.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def fig_spheres(runs, path):
    """Cooling curves of [(label, res), ...] from the same start, with Enskog's Haff law."""
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    for label, res in runs:
        s = _series(res)
        y = s["Ttr"] / s["Ttr"][0]
        a.loglog(s["t"][1:], y[1:], label=label)
        if res.get("t0_enskog"):
            b.plot(s["t"], y * (1 + s["t"] / res["t0_enskog"]) ** 2 - 1, label=label)
    r0 = runs[0][1]
    if r0.get("t0_enskog"):
        s = _series(r0)
        a.loglog(s["t"][1:], kinetics.haff(s["t"][1:], r0["t0_enskog"]), "k--",
                 label="Haff, Enskog t0")
    a.set_xlabel("t (s)")
    a.set_ylabel("T_tr / T_tr(0)")
    a.legend(fontsize=7)
    b.axhline(0, color="k", lw=0.8)
    b.set_xlabel("t (s)")
    b.set_ylabel("T_tr / T_Haff,Enskog - 1")
    b.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
