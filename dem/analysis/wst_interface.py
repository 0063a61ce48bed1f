"""Analysis of the interface WST campaign (thesis 4.4.2.2, eq 4.15; 4.4.4, Tables 4.1-4.4; 4.5): the servo's
F_v/F_h band, the loading-rate check of the default point, the tables of DEM inputs against the IM outputs
fitted to the mean curves with their slopes through the origin, and the DTT's best crack length.

Pure functions of the runs' numbers; :mod:`dem.commands.wst_interface_metrics` reads the files.
"""
from __future__ import annotations

import math

import numpy as np

from dem.errors import ConfigError

#: the sweeps of the interface WST and their tables (thesis Tables 4.1-4.4)
TABLES = {"E": "table4_1", "Sigma": "table4_2", "G": "table4_3", "w": "table4_4"}
#: the columns of a table (units: Pa, N/m, m; E_i_over_w_i Pa/m; the rest 1)
TABLE_COLUMNS = ("sweep", "E_int", "Sigma_int", "G_int", "w_i", "E_i", "E_i_over_w_i", "Sigma_i", "G_i",
                 "F_end_over_F_max", "G_fracture_interface", "residual")


def fv_band_metrics(point_groups: dict, tan_half_wedge: float) -> dict:
    """The F_v/F_h band of eq 4.15 over each group of runs.

    point_groups: {name suffix: [point metrics dicts with fv_over_fh_min/max(_after_half_peak)]}.
    For each group and each of the whole run / after half the peak: ``wst_int.Fv_over_Fh_band{name}`` is
    the band's end farther from tan(wedge / 2) (the scorecard row), ``..._min``, ``..._max`` its ends."""
    out = {}
    for name, pts in point_groups.items():
        if not pts:
            raise ConfigError(f"no point metrics for the F_v/F_h band {name or '(servo check)'!r}")
        for suffix in ("", "_after_half_peak"):
            lo = min(p[f"fv_over_fh_min{suffix}"] for p in pts)
            hi = max(p[f"fv_over_fh_max{suffix}"] for p in pts)
            out[f"wst_int.Fv_over_Fh_band{name}{suffix}"] = lo if abs(lo - tan_half_wedge) > abs(hi - tan_half_wedge) else hi
            out[f"wst_int.Fv_over_Fh_min{name}{suffix}"] = lo
            out[f"wst_int.Fv_over_Fh_max{name}{suffix}"] = hi
    return out


def rate_change(peak_fast: dict, peak_slow: dict, name="wst_int") -> dict:
    """A loading-rate check of the campaign's runs (the campaign's rate, or the quasi-static solver) against the
    explicit engine at a converged rate, on the same specimens: for every seed run both ways,
    |F_h,max(campaign) - F_h,max(check)| / F_h,max(check); the metric ``{name}.rate_change`` is the largest
    (the scorecard's converged flag of the rate-dependent rows): ``wst_int`` the default point against the
    servo check, ``dtt`` the DTTs against their rate check, ``wst_coh_ac`` (and ``wst_coh_ac_GIC``, with G_IC
    for F_h,max) the AC calibration's WST against its solver check.

    peak_fast, peak_slow: {seed: F_h,max [N]} (or another positive quantity of the runs). Returns the metric
    and the per-seed changes."""
    seeds = sorted(set(peak_fast) & set(peak_slow))
    if not seeds:
        raise ConfigError(f"the {name} rate check needs one seed run both ways; the campaign's runs have seeds "
                          f"{sorted(peak_fast)}, the check's {sorted(peak_slow)}")
    changes = {s: abs(peak_fast[s] - peak_slow[s]) / peak_slow[s] for s in seeds}
    if not all(math.isfinite(v) for v in changes.values()):
        raise ConfigError(f"non-finite F_h,max in the rate check: {peak_fast} / {peak_slow}")
    return {f"{name}.rate_change": max(changes.values()),
            **{f"{name}.rate_change_seed{s}": v for s, v in changes.items()}}


# ------------------------------------------------------------------------------------- Tables 4.1-4.4
def table_row(sweep: str, mean_attrs: dict, fit: dict) -> dict:
    """One row of Tables 4.1-4.4: the DEM inputs of a sweep point (its mean curve's attributes) and the IM
    outputs fitted to its mean curve (``python -m dem im-fit``: E_i_over_w_i [Pa/m], Sigma_i [Pa], G_i [N/m])."""
    if sweep not in TABLES:
        raise ConfigError(f"sweep {sweep!r}; allowed: {', '.join(TABLES)}")
    a, w_i = mean_attrs, float(mean_attrs["w_i"])
    return {"sweep": sweep, "E_int": float(a["int_E"]), "Sigma_int": float(a["int_sigma"]),
            "G_int": float(a["int_g_c"]), "w_i": w_i, "E_i_over_w_i": float(fit["E_i_over_w_i"]),
            "E_i": float(fit["E_i_over_w_i"]) * w_i, "Sigma_i": float(fit["Sigma_i"]), "G_i": float(fit["G_i"]),
            # where the fitted window ends (G_i needs the softening branch: docs/cohesive.md)
            "F_end_over_F_max": float(a.get("F_end_over_F_max", math.nan)),
            # what the interface's contacts dissipated by the end of the windows (mean of the runs)
            "G_fracture_interface": float(a.get("G_fracture_interface", math.nan)),
            "residual": float(fit.get("residual", math.nan))}


def _slope(x, y) -> float:
    """Slope through the origin of the finite (x, y) pairs (dem.analysis.interface_model.linear_relation)."""
    from dem.analysis.interface_model import linear_relation

    ok = np.isfinite(np.asarray(x, float)) & np.isfinite(np.asarray(y, float))
    return linear_relation(x, y)["slope"] if ok.any() else math.nan


def table_metrics(rows) -> dict:
    """The linear relations of Tables 4.1-4.4 (rows of :func:`table_row`): the slopes through the origin of
    E_i, Sigma_i, G_i against E_int, Sigma_int, G_int, and the thickness sweep's changes from the thinnest band
    to the thickest, with the slope of E_i/w_i against E_int/w_i (1: E_i = E_int at every thickness)."""
    by = {n: [r for r in rows if r["sweep"] == n] for n in TABLES}
    out = {}
    for sweep, x, y, key in (("E", "E_int", "E_i", "Ei"), ("Sigma", "Sigma_int", "Sigma_i", "Sigma"),
                             ("G", "G_int", "G_i", "G")):
        if by[sweep]:
            out[f"wst_int.{key}_slope"] = _slope([r[x] for r in by[sweep]], [r[y] for r in by[sweep]])
    if len(by["w"]) >= 2:
        w = sorted(by["w"], key=lambda r: r["w_i"])
        out["wst_int.G_change_thin_to_thick"] = w[-1]["G_i"] / w[0]["G_i"] - 1.0
        # Table 4.4 keeps G_i at 6.5 N/m and lowers Sigma_i by 1.62/1.42: its text's "14 %" is the strength's
        # change (docs/cohesive.md), so both are reported
        out["wst_int.Sigma_change_thin_to_thick"] = w[-1]["Sigma_i"] / w[0]["Sigma_i"] - 1.0
        out["wst_int.stiffness_vs_inverse_thickness"] = _slope([r["E_int"] / r["w_i"] for r in w],
                                                               [r["E_i_over_w_i"] for r in w])
    return out


def dtt_metrics(curves, sigma_i_reference=None) -> dict:
    """The direct tension tests of 4.5 (curves of dem.analysis.wst_cohesive.read_curve, several crack lengths a
    and seeds): the peak stress of each a's mean curve, F_h,max / (H t) [Pa], with the seed scatter of the
    specimens' own peaks (``dtt.peak_stress_a{a}mm``); ``dtt.best_a`` [m], the crack length whose peak stress is
    nearest the runs' interface strength Sigma^t_int (the reading of config/reference.yaml); with
    ``sigma_i_reference`` [Pa] (the IM's Sigma_i of the WST: the homogeneous IM's peak) also
    ``dtt.best_a_vs_Sigma_i``, the other reading."""
    from dem.analysis.wst_cohesive import mean_curve
    from dem.ensemble import ensemble

    by_a, out, peaks = {}, {}, {}
    for c in curves:
        by_a.setdefault(float(c["attrs"]["a"]), []).append(c)
    for a, cs in sorted(by_a.items()):
        _, fh, _, _ = mean_curve(cs)
        ht = float(cs[0]["attrs"]["H"]) * float(cs[0]["attrs"]["t"])
        peaks[a] = float(fh.max()) / ht
        out[f"dtt.peak_stress_a{a * 1e3:g}mm"] = {
            **ensemble([float(np.max(c["F_h"])) / ht for c in cs], note="std over each specimen's peak "
                       "stress; mean: the peak of the mean curve, the value dtt.best_a reads"),
            "mean": peaks[a]}
    sigma_int = sorted({float(cs[0]["attrs"]["int_sigma"]) for cs in by_a.values()})
    if len(sigma_int) != 1:
        raise ConfigError(f"the DTT runs have interface strengths {sigma_int} Pa; dtt.best_a needs one")
    out["dtt.Sigma_int_reference"] = sigma_int[0]
    out["dtt.best_a"] = min(peaks, key=lambda a: abs(peaks[a] - sigma_int[0]))
    if sigma_i_reference is not None:
        out["dtt.best_a_vs_Sigma_i"] = min(peaks, key=lambda a: abs(peaks[a] - sigma_i_reference))
        out["dtt.Sigma_i_reference"] = sigma_i_reference
    return out


# ---------------------------------------------------------------------------------- the IM against a band
def band_check(dtt, wst, n_springs, x_f, wedge_angle):
    """The IM's assumptions one at a time against a DEM WST: the band law of a uniform-opening DTT of the
    same specimen spread evenly (the thesis's IM), placed where the DTT's crack plane carries it (spring
    weights from its force profile), and referred to the DEM's own lever (the height of the resultant of
    the forces across the crack plane at the WST's peak) instead of the plates' load point.

    dtt, wst: dicts of the two runs (path, delta_h [m], F_h [N], attrs, k: the record of the peak, plane: the
    crack plane's force per bin at the peak [N], y_plane: bin centres [m], edges: bin edges [m]); x_f [m],
    wedge_angle [rad]: the IM's load point and wedge. Returns (result, metrics wst_int.band_*)."""
    from dataclasses import replace

    from dem.analysis.interface_model import IM, band_law_from_curve, im_curve, weights_from_profile

    if n_springs < 2:
        raise ConfigError(f"--n-springs = {n_springs}; must be >= 2")
    if dtt["attrs"].get("test") != "dtt" or float(dtt["attrs"]["a"]) != 0.0:
        raise ConfigError(f"--dtt {dtt['path']}: needs a DTT with a = 0 (found test = {dtt['attrs'].get('test')!r}, "
                          f"a = {dtt['attrs']['a']!r})")
    if wst["attrs"].get("test") != "wst":
        raise ConfigError(f"--wst {wst['path']}: needs a WST run (found test = {wst['attrs'].get('test')!r})")
    try:
        law = band_law_from_curve(dtt["delta_h"], dtt["F_h"], float(dtt["attrs"]["ligament"]),
                                  float(dtt["attrs"]["t"]))
    except ValueError as e:
        raise ConfigError(f"--dtt {dtt['path']}: {e} (a DTT whose peak is an inertial spike of the grips' start: "
                          "lower its v_h)") from None
    if law["end_fraction"] > 0.1:
        raise ConfigError(f"--dtt {dtt['path']}: the curve ends at {law['end_fraction']:.0%} of its peak; the "
                          "band's G_i needs complete separation (raise --delta-max of the DTT)")
    y_f = float(wst["attrs"].get("y_load_at_peak", math.nan))
    if not math.isfinite(y_f):
        raise ConfigError(f"--wst {wst['path']}: attribute y_load_at_peak missing")
    H, a, t = float(wst["attrs"]["H"]), float(wst["attrs"]["a"]), float(wst["attrs"]["t"])
    base = IM(H=H, a=a, t=t, E_i_over_w_i=law["E_i_over_w_i"], Sigma_i=law["Sigma_i"], G_i=law["G_i"],
              n_springs=n_springs, x_f=x_f, y_f=y_f, wedge_angle=wedge_angle)
    # the DTT's crack plane at its peak: force per unit height relative to the band's mean strength
    try:
        w = weights_from_profile(base, dtt["edges"], dtt["plane"], stress=law["Sigma_i"])
    except ValueError as e:
        raise ConfigError(f"--dtt {dtt['path']}: {e}") from None
    # the WST's crack plane at its peak: the resultant of the crossing forces and its height
    f_w, y_w = wst["plane"], wst["y_plane"]
    f_sum = float(f_w.sum())
    lever = float(np.sum(f_w * y_w) / f_sum)
    grid = np.linspace(0.0, 3.0 * float(wst["delta_h"][wst["k"]]), 900)
    cases = {"uniform": base, "profile": replace(base, weights=w)}
    note = ""
    if lever > (H - a) * (1.0 - 0.5 / n_springs):
        cases["profile_dem_lever"] = replace(base, weights=w, y_f=lever, vertical_force="none")
    else:  # springs alone cannot put their resultant inside the ligament: the support / plates carry the moment
        note = (f"the crossing forces' resultant acts at {lever:.4g} m, inside the ligament (H - a = {H - a:.4g} m): "
                "no rigid-halves IM has that lever; profile_dem_lever not computed")
    peaks = {k: im_curve(m, grid).peak for k, m in cases.items()}
    peaks.setdefault("profile_dem_lever", None)
    f_max = float(wst["F_h"][wst["k"]])
    ratio = {k: None if v is None else v / f_max for k, v in peaks.items()}
    res = {"band_law": law, "dtt": str(dtt["path"]), "wst": str(wst["path"]),
           "F_h_max_dem": f_max, "plane_sum_at_peak": f_sum, "lever_dem": lever, "y_load_at_peak": y_f,
           "lever_im": y_f + math.tan(0.5 * wedge_angle) * x_f, "im_peak": peaks, "im_peak_over_dem": ratio,
           "note": note, "units": {"E_i_over_w_i": "Pa/m", "Sigma_i": "Pa", "G_i": "N/m", "F": "N", "lever": "m"}}
    sigma_in = dtt["attrs"].get("int_sigma")
    metrics = {"wst_int.band_im_uniform_over_dem": ratio["uniform"],
               "wst_int.band_im_profile_over_dem": ratio["profile"],
               "wst_int.band_im_dem_lever_over_dem": ratio["profile_dem_lever"],
               "wst_int.band_Sigma_over_input": None if sigma_in is None else law["Sigma_i"] / float(sigma_in)}
    return res, metrics
