"""wst-brittle-aggregate's scorecard metric: F_max/F_LEFM at the a/b farthest from 1 (seed means) as a seed
ensemble of that a/b's specimens. Synthetic runs, the LEFM force by the same formula (eq 3.20)."""
import argparse
import json

import numpy as np
import pytest
import xarray as xr

from dem.analysis import lefm
from dem.commands.wst_brittle import aggregate_main

FN, R, T, B = 7.2e3, 0.6e-3, 1.0, 0.1


def test_peak_over_lefm_is_an_ensemble_of_the_worst_a_over_b(tmp_path):
    fit = tmp_path / "fit.json"
    fit.write_text(json.dumps({"beta": 1.36, "E_2d": 11.6e9}))
    k_ic = float(lefm.toughness_from_beta(1.36, FN, R, T))
    # seed means 1.05 at a/b = 0.4 and 0.85 at 0.6: the worst is 0.6, whose seeds give 0.80, 0.85, 0.90
    ratios = {(1, 0.4): 1.0, (2, 0.4): 1.05, (3, 0.4): 1.1, (1, 0.6): 0.80, (2, 0.6): 0.85, (3, 0.6): 0.90}
    runs = []
    for (seed, ab), q in ratios.items():
        a = ab * B
        f = q * float(lefm.wst_peak_force(k_ic, a, B, T))
        path = tmp_path / f"s{seed}_{ab}.nc"
        xr.Dataset({"f_max": ((), f)}, attrs={"seed": seed, "a_over_b": ab, "a": a, "b": B, "fn_max": FN,
                                             "r_mean": R, "thickness": T}).to_netcdf(path, engine="h5netcdf")
        runs.append(str(path))
    args = argparse.Namespace(crack_fit=str(fit), out=str(tmp_path / "w.nc"), metrics=str(tmp_path / "m.json"),
                              rate_check=None, runs=runs)
    assert aggregate_main(args) == 0
    m = json.loads((tmp_path / "m.json").read_text())
    w = m["wst_brittle.peak_over_lefm"]
    assert w["mean"] == pytest.approx(0.85) and w["std"] == pytest.approx(0.05) and w["seeds"] == [1, 2, 3]
    assert m["wst_brittle.worst_a_over_b"] == 0.6
