"""End of homogeneous cooling from compute hcs/modes output.

The compute reports, at the smallest wave number 2 pi / L, the density structure factor
S = |rho_k|^2 / sum m^2 (modes1) and the transverse (vortex) and longitudinal momentum-mode
energies over their values in a gas without spatial correlations (modes2, modes3), plus the
fraction of the translational energy in the fundamental transverse flow (modes4). In a
homogeneous gas all three ratios stay of order 1 (means over 3 independent wave vectors of
exponential variables); a vortex or cluster instability makes them grow by orders of
magnitude. The flag is the first time a ratio exceeds the threshold for `persist`
consecutive samples.
"""
import numpy as np

DENSITY_THRESHOLD = 5.0
VORTEX_THRESHOLD = 5.0


def first_crossing(t, y, threshold, persist=3):
    t = np.asarray(t, dtype=float)
    above = np.asarray(y, dtype=float) > threshold
    run = 0
    for k, a in enumerate(above):
        run = run + 1 if a else 0
        if run >= persist:
            return float(t[k - persist + 1])
    return None


def breakdown(series, density_threshold=DENSITY_THRESHOLD, vortex_threshold=VORTEX_THRESHOLD,
              persist=3):
    """dict with the onset times of vortices and clusters (None where not seen) and the end of
    the homogeneous regime (the earlier onset, or None), from a read_series() dict."""
    if "modes1" not in series:
        return {"modes": False, "vortex_onset": None, "cluster_onset": None, "end": None}
    t = series["t"]
    tv = first_crossing(t, series["modes2"], vortex_threshold, persist)
    tc = first_crossing(t, series["modes1"], density_threshold, persist)
    ends = [x for x in (tv, tc) if x is not None]
    return {"modes": True, "vortex_onset": tv, "cluster_onset": tc,
            "end": min(ends) if ends else None,
            "max_S": float(np.max(series["modes1"])), "max_Vperp": float(np.max(series["modes2"])),
            "max_flow_fraction": float(np.max(series["modes4"]))}
