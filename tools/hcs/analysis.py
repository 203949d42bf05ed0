"""Analysis of one HCS run (the PREFIX.temps series, the log's HCS_INFO line, the velocity
snapshots) into the numbers of the study: Haff fit, D_c, Delta(tau), T_tr/T_rot, kurtosis,
end of the homogeneous regime."""
import json
import math
import os

import numpy as np

from . import fits, kinetics, lammpslog, modes


def quat_to_matrix(q):
    """Rotation matrices (n, 3, 3), body -> space, of unit quaternions (w, i, j, k)."""
    w, x, y, z = (q[:, k] for k in range(4))
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], axis=1),
        np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], axis=1),
        np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], axis=1)],
        axis=1)


def body_omega(cols):
    """Body-frame angular velocities (n, 3) from a snapshot with omega and quaternions."""
    w = np.stack([cols["omegax"], cols["omegay"], cols["omegaz"]], axis=1)
    q = np.stack([cols["quatw"], cols["quati"], cols["quatj"], cols["quatk"]], axis=1)
    q /= np.linalg.norm(q, axis=1)[:, None]
    return np.einsum("nji,nj->ni", quat_to_matrix(q), w)


def snapshot_stats(cols):
    """Kurtosis of the translational velocity components and of the tumbling angular velocity
    components (body frame x, y for rods; space frame for spheres without quaternions)."""
    v = np.concatenate([cols["vx"] - cols["vx"].mean(), cols["vy"] - cols["vy"].mean(),
                        cols["vz"] - cols["vz"].mean()])
    out = {"n": len(cols["vx"]), "kurtosis_v": fits.kurtosis(v)}
    if "quatw" in cols:
        wb = body_omega(cols)
        out["kurtosis_w"] = fits.kurtosis(wb[:, :2])
        out["axial_spin_fraction"] = float(np.sum(wb[:, 2] ** 2) / max(np.sum(wb**2), 1e-300))
        out["w_tumble"] = wb[:, :2].ravel()
    else:
        w = np.concatenate([cols["omegax"], cols["omegay"], cols["omegaz"]])
        out["kurtosis_w"] = fits.kurtosis(w)
        out["w_tumble"] = w
    out["v"] = v
    return out


def analyze(prefix, log_path, fit_fraction_max=None):
    """All numbers of one run. The fits use the homogeneous window: from the start of the
    dissipative stage to the first breakdown flag of compute hcs/modes (or the end)."""
    info = lammpslog.cooling_info(log_path)
    s = lammpslog.read_series(prefix + ".temps")
    t, ttr, trot, ttot = s["t"], s["Ttr"], s["Trot"], s["Ttot"]
    n = info["N"] / info["volume"]
    m, sigma, nu, en = info["mass"], info["sigma"], info["nu"], float(info["en"])
    xi = float(info["xi"])
    gsph = kinetics.g_sph(n, sigma, nu, ttr[0], m)
    omega0 = kinetics.enskog_omega0(n, sigma, nu, ttr[0], m)
    brk = modes.breakdown(s)
    t_end = brk["end"] if brk["end"] is not None else float(t[-1])
    if fit_fraction_max is not None:
        t_end = min(t_end, fit_fraction_max * float(t[-1]))
    win = t <= t_end
    res = {"prefix": prefix, "style": info.get("style"), "N": info["N"], "xi": xi, "en": en,
           "kn": info.get("kn"), "Ttr0": float(ttr[0]), "Trot0": float(trot[0]),
           "G_sph": gsph, "omega0": omega0, "t_end_run": float(t[-1]), "t_homogeneous": t_end,
           "breakdown": brk, "collisions_per_particle": float(s["coll"][-1]),
           "dt": info["dt"], "log": log_path}
    # collisions against Enskog: the same-volume sphere gas at the measured T_tr(t) (for l = 0
    # the ratio tests the count, for rods it is their collision enhancement)
    c_e = kinetics.enskog_collisions(t, ttr, n, sigma, nu, m)
    if c_e[-1] > 0:
        res.update({"collisions_enskog_sphere": float(c_e[-1]),
                    "collision_ratio_enskog": float(s["coll"][-1] / c_e[-1])})
    if en < 1.0:
        t0_e = kinetics.haff_t0_enskog(en, omega0)
        t0_tr, _, rms_tr = fits.fit_haff_t0(t[win], ttr[win], temp0=float(ttr[0]))
        t0_tr_free, _, _ = fits.fit_haff_t0(t[win], ttr[win])
        # how far the whole run departs from the Haff law of the homogeneous window: after a
        # breakdown the inhomogeneous gas cools more slowly (T above the Haff curve)
        excess = ttr / (ttr[0] * kinetics.haff(t, t0_tr)) - 1.0
        res.update({"t0_enskog": t0_e, "t0_fit_tr": t0_tr, "t0_fit_tr_free": t0_tr_free,
                    "t0_ratio_enskog": t0_tr / t0_e, "haff_rms_tr": rms_tr,
                    "T_final_over_T0": float(ttr[win][-1] / ttr[0]),
                    "haff_excess_final": float(excess[-1]),
                    "haff_excess_max_window": float(np.max(np.abs(excess[win])))})
        if xi > 1.0:
            dc, rms = fits.fit_dc(t[win], ttot[win], en, gsph)
            dc_tr, _ = fits.fit_dc_luding(t[win], ttr[win], en, gsph)
            tau = kinetics.tau_of_t(t, en, dc, gsph)
            delta = fits.quality_factor(tau, ttot / ttot[0])
            res.update({"Dc": dc, "alpha_Dc": kinetics.alpha(en) * dc, "Dc_tr": dc_tr,
                        "haff_rms_tot": rms, "tau_end": float(tau[win][-1]),
                        "delta_max_abs": float(np.max(np.abs(delta[win]))),
                        "delta_final": float(delta[win][-1])})
    if xi > 1.0:
        r, err = fits.asymptotic_ratio(t[win], ttr[win], trot[win])
        res.update({"ratio_tr_rot": r, "ratio_tr_rot_err": err})
    snaps = lammpslog.velocity_snapshots(prefix)
    res["snapshots"] = []
    for step, cols in snaps:
        st = snapshot_stats(cols)
        # the scaled histograms too, so that the figures need no snapshot files (runs made
        # elsewhere, e.g. on a GPU machine, come back as result.json and PREFIX.temps)
        cv, hv, _ = fits.histogram_scaled(st["v"])
        _, hw, _ = fits.histogram_scaled(st["w_tumble"])
        res["snapshots"].append({"step": step, "time": step * info["dt"],
                                 "kurtosis_v": st["kurtosis_v"], "kurtosis_w": st["kurtosis_w"],
                                 "axial_spin_fraction": st.get("axial_spin_fraction"),
                                 "hist_centres": cv.tolist(), "hist_v": hv.tolist(),
                                 "hist_w": hw.tolist()})
    return res


def save(res, path):
    with open(path, "w") as f:
        json.dump(res, f, indent=1, sort_keys=True, default=float)


def load(path):
    """A saved result; its prefix and log are taken to be in the folder of path (they lie
    beside result.json), so a run folder can be moved or copied from another machine."""
    with open(path) as f:
        res = json.load(f)
    here = os.path.dirname(os.path.abspath(path))
    for key in ("prefix", "log"):
        if key in res:
            res[key] = os.path.join(here, os.path.basename(res[key]))
    return res
