"""Analysis of the cohesive wedge-splitting and direct tension tests (thesis 4.3.2, 4.4, 4.5).

A curve is the dict of one run or mean-curve file (:func:`read_curve`): ``F_h`` [N], ``delta_h`` [m], ``F_v`` [N]
(zeros for a DTT) along ``step``, and the file's attributes (H, a, w_i, t, W [m]: the contract with the
interface model, dem.analysis.interface_model). Functions here are pure: the commands of
dem.commands.wst_cohesive and dem.commands.wst_cohesive_aggregate read the files and write what these return.

* :func:`fv_band`: the F_v/F_h band of the servo of eq 4.15;
* :func:`mean_curve`, :func:`mean_point`: the mean curve of a point's specimens and its numbers;
* :func:`rate_change`, :func:`group_by_radius`, :func:`checks`: the loading-rate and particle-size checks of 4.3.2;
* :func:`ac_calibration`: the measured strength and energy calibration of the AC cohesive law;
* :func:`e_over_ecmod`: E / E_cmod of eq 3.12 at a k_ratio (the interface band's E_int -> E_cmod).
"""
from __future__ import annotations

import json
import math

import numpy as np

from dem.errors import ConfigError

#: records with F_h below this fraction of F_h,max are left out of the F_v/F_h band (0/0 at the start and
#: in the tail of the test)
BAND_MIN_FRACTION = 0.05
#: the attributes of the first run that a mean curve keeps
MEAN_KEEP = ("H", "a", "w_i", "t", "W", "ligament", "v_h", "r_mean", "test", "int_E", "int_sigma", "int_g_c",
             "int_e_cmod", "int_k_ratio", "ac_e_cmod", "ac_k_ratio", "ac_sigma", "ac_g_c", "energy_width",
             "plate_rotation")


def read_curve(path) -> dict:
    """F_h, delta_h, F_v (zeros where absent) and the attributes of a run or mean-curve netCDF file."""
    import xarray as xr

    with xr.open_dataset(path, engine="h5netcdf") as d:
        out = {k: d[k].values.copy() for k in ("F_h", "delta_h") if k in d}
        out["F_v"] = d["F_v"].values.copy() if "F_v" in d else np.zeros_like(out["F_h"])
        out["attrs"] = dict(d.attrs)
    return out


def fv_band(force_h, force_v, min_fraction=BAND_MIN_FRACTION, after_fraction=0.0):
    """(min, max) of F_v / F_h over the records where F_h >= min_fraction x F_h,max, from the first
    record where F_h reaches after_fraction x F_h,max on (0: the whole test)."""
    fh = np.asarray(force_h, float)
    fv = np.asarray(force_v, float)
    fmax = fh.max(initial=0.0)
    keep = fh >= min_fraction * fmax
    if after_fraction > 0 and keep.any():
        first = int(np.argmax(fh >= after_fraction * fmax))
        keep[:first] = False
    if not keep.any():
        return math.nan, math.nan
    r = fv[keep] / fh[keep]
    return float(r.min()), float(r.max())


def mean_curve(curves, n_points=400):
    """Mean F_h, F_v [N] of several runs on a common delta_h grid [m]; returns (grid, F_h, F_v, F_h per run).

    A run that ended by complete rupture (its F_h below the stop fraction: attribute ``stop_reason`` "force",
    or none in files without it) counts as F = 0 beyond its end; a run that ended while still carrying load
    (``"opening"`` or ``"delta_max"``: a window of the curve) ends the grid, so that no mean mixes a carried
    load with an unknown one. The grid runs from 0 to the largest opening, or to the smallest end of a
    windowed run."""
    dmax = max(float(c["delta_h"].max()) for c in curves)
    windowed = [float(c["delta_h"].max()) for c in curves
                if str(c["attrs"].get("stop_reason", "force")) in ("opening", "delta_max")]
    if windowed:
        dmax = min(dmax, min(windowed))
    grid = np.linspace(0.0, dmax, n_points)
    fh = np.zeros((len(curves), n_points))
    fv = np.zeros_like(fh)
    for k, c in enumerate(curves):
        d = np.concatenate([[0.0], c["delta_h"]])
        order = np.argsort(d, kind="stable")
        fh[k] = np.interp(grid, d[order], np.concatenate([[0.0], c["F_h"]])[order], right=0.0)
        fv[k] = np.interp(grid, d[order], np.concatenate([[0.0], c["F_v"]])[order], right=0.0)
    return grid, fh.mean(axis=0), fv.mean(axis=0), fh


def _attr_runs(curves, key):
    return [float(c["attrs"].get(key, math.nan)) for c in curves]


def mean_point(curves, n_points=400):
    """The mean curve of one point's runs and the point's numbers: (xarray.Dataset without provenance,
    metrics dict: G_IC [N/m] per run and mean, F_h,max of the mean [N], the F_v/F_h band over the runs, ...)."""
    import xarray as xr

    from dem.experiments.wst_cohesive import released_energy

    grid, fh, fv, each = mean_curve(curves, n_points)
    a0 = curves[0]["attrs"]
    attrs = {k: a0[k] for k in MEAN_KEEP if k in a0}
    gic = [float(c["attrs"]["G_IC"]) for c in curves]
    lo, hi = min(_attr_runs(curves, "fv_over_fh_min")), max(_attr_runs(curves, "fv_over_fh_max"))
    lo2 = min(_attr_runs(curves, "fv_over_fh_min_after_half_peak"))
    hi2 = max(_attr_runs(curves, "fv_over_fh_max_after_half_peak"))
    y_peak = _attr_runs(curves, "y_load_at_peak")
    e_mean = released_energy(grid, fh)
    attrs.update({"n_runs": len(curves), "G_IC_runs": json.dumps(gic), "G_IC_mean_curve": e_mean / (
        float(a0["ligament"]) * float(a0["t"])), "fv_over_fh_min": lo, "fv_over_fh_max": hi,
        "f_max": float(fh.max()), "F_end_over_F_max": float(fh[-1] / fh.max()) if fh.max() > 0 else math.nan,
        "y_load_at_peak_runs": json.dumps(y_peak), "y_load_at_peak": float(np.mean(y_peak))})
    g_frac = _attr_runs(curves, "G_fracture_interface")
    attrs.update({"G_fracture_interface_runs": json.dumps(g_frac), "G_fracture_interface": float(np.mean(g_frac))})
    for k in ("x_pivot_at_peak", "y_pivot_at_peak"):  # the plates' pivot (runs without it: none)
        attrs[k] = float(np.mean(_attr_runs(curves, k)))
    ds = xr.Dataset({"F_h": ("step", fh, {"units": "N"}), "delta_h": ("step", grid, {"units": "m"}),
                     "F_v": ("step", fv, {"units": "N"}),
                     "F_h_runs": (("run", "step"), each, {"units": "N"})},
                    coords={"step": np.arange(grid.size)}, attrs=attrs)
    metrics = {"G_IC_mean": float(np.mean(gic)), "G_IC_runs": gic, "f_max": float(fh.max()), "fv_over_fh_min": lo,
               "fv_over_fh_max": hi, "fv_over_fh_min_after_half_peak": lo2, "fv_over_fh_max_after_half_peak": hi2,
               "n_runs": len(curves), "F_end_over_F_max": attrs["F_end_over_F_max"],
               "G_fracture_interface_runs": g_frac,
               "steps": [int(c["attrs"].get("n_steps", 0)) for c in curves]}
    return ds, metrics


# ------------------------------------------------------------------------------------------------ checks
def rate_change(curve_a, curve_b, n_points=400):
    """Largest |F_h,a - F_h,b| over a common delta_h grid, over the larger peak F_h [-]."""
    dmax = min(float(curve_a["delta_h"].max()), float(curve_b["delta_h"].max()))
    grid = np.linspace(0.0, dmax, n_points)
    fa = np.interp(grid, np.concatenate([[0.0], curve_a["delta_h"]]), np.concatenate([[0.0], curve_a["F_h"]]))
    fb = np.interp(grid, np.concatenate([[0.0], curve_b["delta_h"]]), np.concatenate([[0.0], curve_b["F_h"]]))
    return float(np.max(np.abs(fa - fb)) / max(fa.max(), fb.max()))


def group_by_radius(items, radius, rel=0.05):
    """Group items by their achieved mean radius [m]: a sorted radius within ``rel`` of its group's
    smallest joins the group. The packing generator shrinks the radii by ~1.5-2 % and by slightly
    different amounts per seed (R_mean = 4 mm gives 3.92-3.94 mm), so rounding would split one nominal
    size into several groups. Returns {mean radius of the group [m]: [items]}, sorted by radius."""
    order = sorted(range(len(items)), key=lambda k: radius(items[k]))
    groups = []
    for k in order:
        r = radius(items[k])
        if groups and r <= groups[-1][0] * (1.0 + rel):
            groups[-1][1].append(k)
        else:
            groups.append((r, [k]))
    return {float(np.mean([radius(items[k]) for k in ks])): [items[k] for k in ks] for _, ks in groups}


def checks(rate, size):
    """The loading-rate and particle-size checks of 4.3.2 from one run per rate (same specimen) and runs of
    several mean radii and seeds: (every number of the checks, scorecard metrics wst_coh.*)."""
    rate = sorted(rate, key=lambda c: -float(c["attrs"]["v_h"]))
    changes = [rate_change(rate[k], rate[k + 1]) for k in range(len(rate) - 1)]
    by_r = {r: [float(c["attrs"]["G_IC"]) for c in cs]
            for r, cs in group_by_radius(size, lambda c: float(c["attrs"]["r_mean"])).items()}
    radii = sorted(by_r)
    means = np.array([np.mean(by_r[r]) for r in radii])
    spread = float((means.max() - means.min()) / means.mean())
    g_c = float(size[0]["attrs"]["ac_g_c"])
    # the energy at every rate (not scored: the row reads the curve point by point)
    g_rate = [float(c["attrs"]["G_IC"]) for c in rate]
    out = {"rates": [float(c["attrs"]["v_h"]) for c in rate], "rate_change_consecutive": changes,
           "rate_steps": [int(c["attrs"]["n_steps"]) for c in rate],
           "radii": radii, "G_IC_by_radius": {f"{r:.4g}": by_r[r] for r in radii}, "G_IC_mean_by_radius": means.tolist(),
           "size_spread": spread, "G_c": g_c, "GIC_over_Gc_by_radius": (means / g_c).tolist(),
           "fv_over_fh": [[float(c["attrs"]["fv_over_fh_min"]), float(c["attrs"]["fv_over_fh_max"])]
                          for c in rate + size], "G_IC_by_rate": g_rate}
    metrics = {"wst_coh.rate_converged": changes[-1], "wst_coh.size_spread_GIC": spread,
               "wst_coh.rate_change_GIC": abs(g_rate[-2] - g_rate[-1]) / g_rate[-1],
               "wst_coh.GIC_over_Gc_prelim": float(means.mean() / g_c)}
    return out, metrics


# ------------------------------------------------------------------------------------------------ calibration
def ac_calibration(dtt, wst, calibration, target_sigma, target_gic):
    """Measured strength and energy calibration of the cohesive law (Sigma^t vs sigma_n, G_IC vs G_c).

    dtt, wst: the attributes of the AC direct tension runs (grip edges, no crack) and wedge-splitting runs
    (no interface), made at reference contact values (sigma_ref [Pa], G_c,ref [N/m]); calibration: the
    (E, nu) -> (E_cmod, k_ratio) dict; target_sigma [Pa], target_gic [N/m]: the AC's Sigma^t and G_IC. The
    measured ratios Sigma^t / sigma_n = F_max / (H t) / sigma_ref and G_IC / G_c give the contact values of the
    targets by proportion (one fixed-point step: the ratios are taken as independent of the values).
    Returns (the AC contact parameters, scorecard metrics: the ratios as ensembles over the runs' seeds)."""
    from dem.ensemble import ensemble

    r_sigma = [float(a["f_max"]) / (float(a["H"]) * float(a["t"])) / float(a["ac_sigma"]) for a in dtt]
    r_g = [float(a["G_IC"]) / float(a["ac_g_c"]) for a in wst]
    widths = sorted({str(a.get("energy_width", "radius")) for a in dtt + wst})
    if len(widths) != 1:
        raise ConfigError(f"the calibration runs mix energy_width = {', '.join(widths)}; one section of eq 4.13 only")
    sig_ratio, g_ratio = float(np.mean(r_sigma)), float(np.mean(r_g))
    out = {"e_cmod": float(calibration["e_cmod"]), "k_ratio": float(calibration["k_ratio"]),
           "sigma_n": target_sigma / sig_ratio, "sigma_s": target_sigma / sig_ratio,
           "g_c": target_gic / g_ratio, "Sigma_t_over_sigma_n": sig_ratio, "Sigma_t_over_sigma_n_runs": r_sigma,
           "GIC_over_Gc": g_ratio, "GIC_over_Gc_runs": r_g, "target_Sigma_t": target_sigma,
           "target_G_IC": target_gic, "reference_sigma": float(dtt[0]["ac_sigma"]),
           "reference_G_c": float(wst[0]["ac_g_c"]), "energy_width": widths[0], "elastic_calibration": calibration}

    def seeds_of(runs):
        s = [int(a.get("seed", -1)) for a in runs]
        return s if min(s) >= 0 and len(set(s)) == len(s) else None

    # one ratio per run (one specimen per seed): the rows' ensembles
    metrics = {"wst_coh.GIC_over_Gc": ensemble(r_g, seeds_of(wst), "one AC WST per packing seed"),
               "wst_coh.Sigma_t_over_sigma_n": ensemble(r_sigma, seeds_of(dtt), "one AC DTT per packing seed")}
    return out, metrics


def e_over_ecmod(k_ratio, coefficients) -> float:
    """E / E_cmod [-] of eq 3.12 (dem.analysis.elastic.evaluate) at ``k_ratio`` with a fit's coefficients
    (a fit.json's dict or dem.analysis.elastic.THESIS); ConfigError where it is not > 0."""
    from dem.analysis.elastic import evaluate

    ratio = float(evaluate({k: float(coefficients[k]) for k in ("nu_a", "nu_b", "e_c", "e_d")}, k_ratio)[1])
    if not ratio > 0:
        raise ConfigError(f"the fit gives E / E_cmod = {ratio!r} <= 0 at k_ratio = {k_ratio!r}")
    return ratio
