"""Scorecard metrics of the interface WST campaign (thesis 4.4.2.2, eq 4.15; 4.4.4): the servo's F_v/F_h
band and the loading-rate check of the default point.

Pure functions of the runs' numbers; :mod:`dem.commands.wst_interface_metrics` reads the files.
"""
from __future__ import annotations

import math

from dem.errors import ConfigError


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


def rate_change(peak_fast: dict, peak_slow: dict) -> dict:
    """The default point's loading-rate check: for every seed run at both rates,
    |F_h,max(campaign rate) - F_h,max(servo check's rate)| / F_h,max(servo check's rate); the metric
    ``wst_int.rate_change`` is the largest (the scorecard's converged flag of the rate-dependent rows).

    peak_fast, peak_slow: {seed: F_h,max [N]}. Returns the metric and the per-seed changes."""
    seeds = sorted(set(peak_fast) & set(peak_slow))
    if not seeds:
        raise ConfigError(f"the rate check needs one seed at both rates; campaign rate seeds {sorted(peak_fast)}, "
                          f"servo check seeds {sorted(peak_slow)}")
    changes = {s: abs(peak_fast[s] - peak_slow[s]) / peak_slow[s] for s in seeds}
    if not all(math.isfinite(v) for v in changes.values()):
        raise ConfigError(f"non-finite F_h,max in the rate check: {peak_fast} / {peak_slow}")
    return {"wst_int.rate_change": max(changes.values()),
            **{f"wst_int.rate_change_seed{s}": v for s, v in changes.items()}}
