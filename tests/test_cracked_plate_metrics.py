"""cracked-plate-fit's scorecard metrics: seed ensembles of the fitted rows and the rate check over several
crack lengths (its metric the worst pair), on synthetic data whose answers are known by hand."""
import argparse
import json

import numpy as np
import pytest
import xarray as xr

from dem.analysis import lefm
from dem.commands.cracked_plate import fit_main
from dem.errors import ConfigError

W, R, T, FN = 0.096, 0.6e-3, 1.0, 7.2e3
A = np.array([0.0, 0.0035, 0.007, 0.0105, 0.014, 0.0175, 0.021, 0.0245, 0.028, 0.0315, 0.035, 0.0385])
SCALE = {1: 0.98, 2: 1.0, 3: 1.02}        # each seed's plates scale the whole curve


def _data(path):
    smax = np.array([SCALE[s] * lefm.energetic_strength(2.4e6, 0.4e6, 2.5, A, 0.5 * W) for s in SCALE])
    e = np.array([11.5e9, 11.6e9, 11.7e9])
    ds = xr.Dataset({"sigma_max": (("seed", "a"), smax), "E_2d": (("seed", "a"), np.full(smax.shape, 11e9)),
                     "nu_2d": (("seed", "a"), np.full(smax.shape, 0.3)), "E": ("seed", e),
                     "nu": ("seed", np.array([0.29, 0.30, 0.31]))},
                    coords={"seed": list(SCALE), "a": A},
                    attrs={"width": W, "height": 3 * W, "r_mean": R, "thickness": T, "fn_max": FN})
    ds.to_netcdf(path, engine="h5netcdf")


def _run(path, sigma_max, half_crack, seed):
    xr.Dataset({"sigma_max": ((), sigma_max)}, attrs={"half_crack": half_crack, "seed": seed}).to_netcdf(
        path, engine="h5netcdf")
    return str(path)


def _fit(tmp_path, rate):
    _data(tmp_path / "cp.nc")
    args = argparse.Namespace(data=str(tmp_path / "cp.nc"), out=str(tmp_path / "fit.json"),
                              metrics=str(tmp_path / "m.json"), short_max=None, long_min=None, rate_check=rate)
    assert fit_main(args) == 0
    return json.loads((tmp_path / "m.json").read_text()), json.loads((tmp_path / "fit.json").read_text())


def test_fitted_rows_are_ensembles_of_per_seed_fits_and_the_rate_check_is_the_worst_pair(tmp_path):
    # the rate check at a = 0, 28, 38.5 mm: 0.9 %, 2.0 % and 3.1 % changes; the worst is the metric
    rate = []
    for a, v, half in ((0.0, 2.418e6, 2.396e6), (0.028, 1.0e6, 0.98e6), (0.0385, 0.5190e6, 0.5034e6)):
        rate += [_run(tmp_path / f"v{a}.nc", v, a, 1), _run(tmp_path / f"h{a}.nc", half, a, 1)]
    m, fit = _fit(tmp_path, rate)
    st = m["crack.sigma_t"]
    # the pooled fit is the row's value; the per-seed fits scale by 0.98, 1, 1.02: std 0.02 x their mean
    assert st["mean"] == pytest.approx(fit["sigma_t"]) and st["n"] == 3 and st["seeds"] == [1, 2, 3]
    assert st["std"] == pytest.approx(0.02 * st["mean"], rel=1e-3)
    assert m["crack.K_IC"]["std"] == pytest.approx(0.02 * m["crack.K_IC"]["mean"], rel=1e-3)
    # alpha and beta are the per-seed sigma_t and K_IC times exact constants (eq 3.18, 3.19)
    assert m["crack.alpha"]["std"] / m["crack.alpha"]["mean"] == pytest.approx(0.02, rel=1e-3)
    assert m["crack.r"]["std"] == pytest.approx(0.0, abs=1e-3 * m["crack.r"]["mean"])   # a scale keeps r
    assert m["crack.E"]["mean"] == pytest.approx(11.6e9) and m["crack.E"]["std"] == pytest.approx(0.1e9)
    assert m["crack.nu"]["std"] == pytest.approx(0.01)
    assert m["crack.rate_change"] == pytest.approx((0.5190 - 0.5034) / 0.5034)
    assert fit["rate_check"]["worst_half_crack"] == 0.0385 and len(fit["rate_check"]["pairs"]) == 3


def test_rate_check_needs_pairs(tmp_path):
    with pytest.raises(ConfigError, match="pairs RUN.nc RUN_CHECK.nc; got 3 files"):
        _fit(tmp_path, ["a.nc", "b.nc", "c.nc"])
