"""The interface WST campaign's metrics: the F_v/F_h band of eq 4.15 and the default point's rate check."""
import json
import math

import numpy as np
import pytest
import xarray as xr

from dem.analysis.wst_interface import fv_band_metrics, rate_change
from dem.errors import ConfigError

TAN7 = math.tan(math.radians(7.0))


def _pt(lo, hi, lo2=None, hi2=None):
    return {"fv_over_fh_min": lo, "fv_over_fh_max": hi, "fv_over_fh_min_after_half_peak": lo2 or lo,
            "fv_over_fh_max_after_half_peak": hi2 or hi}


def test_band_reports_the_end_farther_from_tan7():
    m = fv_band_metrics({"": [_pt(0.110, 0.130)], "_campaign": [_pt(0.120, 0.125), _pt(0.075, 0.124)]}, TAN7)
    assert m["wst_int.Fv_over_Fh_band"] == 0.110            # |0.110 - 0.1228| = 0.013 > |0.130 - 0.1228| = 0.007
    assert m["wst_int.Fv_over_Fh_min_campaign"] == 0.075 and m["wst_int.Fv_over_Fh_max_campaign"] == 0.125
    assert m["wst_int.Fv_over_Fh_band_campaign"] == 0.075   # the low end is 0.048 off, the high one 0.002
    with pytest.raises(ConfigError, match="no point metrics"):
        fv_band_metrics({"": []}, TAN7)


def test_rate_change_by_hand_on_the_common_seeds():
    m = rate_change({1: 1008.0, 2: 950.0, 3: 990.0}, {1: 841.0})
    assert m["wst_int.rate_change"] == pytest.approx((1008.0 - 841.0) / 841.0, rel=1e-15)   # 0.1986
    assert set(m) == {"wst_int.rate_change", "wst_int.rate_change_seed1"}
    m = rate_change({1: 100.0, 2: 97.0}, {1: 101.0, 2: 100.0})
    assert m["wst_int.rate_change"] == pytest.approx(0.03)   # seed 2 is the worse pair
    with pytest.raises(ConfigError, match="wst_int rate check needs one seed run both ways"):
        rate_change({2: 1.0}, {1: 1.0})
    # the DTTs' check names its metric by its campaign
    assert rate_change({1: 3205.0}, {1: 3261.0}, name="dtt") == pytest.approx(
        {"dtt.rate_change": 56.0 / 3261.0, "dtt.rate_change_seed1": 56.0 / 3261.0}, rel=1e-15)


def test_command_reads_the_runs(tmp_path):
    from dem.cli import main

    runs = {}
    for name, seed, f in (("fast1", 1, 880.0), ("fast2", 2, 900.0), ("slow1", 1, 800.0)):
        p = tmp_path / f"{name}.nc"
        xr.Dataset({"F_h": ("step", np.array([0.0, f]))}, attrs={"seed": seed, "f_max": f}).to_netcdf(
            p, engine="h5netcdf")
        runs[name] = str(p)
    pts = []
    for k, (lo, hi) in enumerate(((0.11, 0.13), (0.10, 0.12))):
        p = tmp_path / f"point{k}.json"
        p.write_text(json.dumps(_pt(lo, hi)))
        pts.append(str(p))
    out = tmp_path / "m.json"
    assert main(["wst-interface-metrics", "--servo-point", pts[0], "--points", *pts, "--fast-runs", runs["fast1"],
                 runs["fast2"], "--slow-runs", runs["slow1"], "--out", str(out)]) == 0
    m = json.loads(out.read_text())
    assert m["wst_int.rate_change"] == pytest.approx(0.1) and m["wst_int.Fv_over_Fh_band_campaign"] == 0.10
    assert not any(k.startswith("dtt.") for k in m)  # no DTT runs given: no DTT check
    # with the DTTs and their rate check (the runs' seeds pair them)
    assert main(["wst-interface-metrics", "--servo-point", pts[0], "--points", *pts, "--fast-runs", runs["fast1"],
                 "--slow-runs", runs["slow1"], "--dtt-runs", runs["fast2"], "--dtt-check-runs", runs["fast2"],
                 "--out", str(out)]) == 0
    assert json.loads(out.read_text())["dtt.rate_change"] == 0.0


def test_ac_check_command_reads_f_max_and_g_ic_by_seed(tmp_path):
    """wst-cohesive-ac-check: per seed, |X(campaign solver) - X(explicit)| / X(explicit) of F_h,max and G_IC."""
    from dem.cli import main

    paths = {}
    for name, seed, f, g in (("qs1", 1, 63308.0, 93.8), ("qs2", 2, 60000.0, 90.0), ("ex1", 1, 62252.0, 94.0),
                             ("ex2", 2, 61000.0, 95.0)):
        p = tmp_path / f"{name}.nc"
        xr.Dataset({"F_h": ("step", np.array([0.0, f]))}, attrs={"seed": seed, "f_max": f, "G_IC": g}).to_netcdf(
            p, engine="h5netcdf")
        paths[name] = str(p)
    out = tmp_path / "m.json"
    assert main(["wst-cohesive-ac-check", "--runs", paths["qs2"], paths["qs1"], "--reference-runs", paths["ex1"],
                 paths["ex2"], "--out", str(out)]) == 0
    m = json.loads(out.read_text())
    assert m["wst_coh_ac.rate_change_seed2"] == pytest.approx(1000.0 / 61000.0, rel=1e-14)
    assert m["wst_coh_ac.rate_change"] == pytest.approx(1056.0 / 62252.0, rel=1e-14)  # seed 1 is the worse F
    assert m["wst_coh_ac_GIC.rate_change_seed1"] == pytest.approx(0.2 / 94.0, rel=1e-12)
    assert m["wst_coh_ac_GIC.rate_change"] == pytest.approx(5.0 / 95.0, rel=1e-14)  # and seed 2 the worse G
    # a reference of another specimen is no check
    assert main(["wst-cohesive-ac-check", "--runs", paths["qs2"], "--reference-runs", paths["ex1"],
                 "--out", str(tmp_path / "n.json")]) == 2
    assert not (tmp_path / "n.json").exists()
