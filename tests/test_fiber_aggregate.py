"""The fiber campaign's aggregate (dem.analysis.fiber) on synthetic fatigue runs whose answers are known by
hand: cycles at equal F_v/F_v0 (linear in N between steps), the means over seeds, the life-ratio rows."""
import json

import numpy as np
import pytest
import xarray as xr

from dem.analysis.fiber import LEVELS, aggregate
from dem.analysis.fiber_fv0_sweep import fv0_table

FIT = {"setup": "double_lap", "reach_fraction": 1.0, "kt_min": 1e8, "kt_max": 2e9}


def run(case, seed, life):
    """F/F0 falls linearly in N from 1 to 0.4 at N = life."""
    return xr.Dataset({"n_cycles": ("step", np.array([0.0, 0.5 * life, life])),
                       "ratio": ("step", np.array([1.0, 0.7, 0.4])), "force": ("step", np.array([1e4, 7e3, 4e3]))},
                      attrs={"case": case, "seed": seed, "cycles_to_stop": life, "stopped_by": "stop_ratio"})


def test_life_ratio_and_cycles_at_equal_stiffness():
    runs = [run("kt1.63_R_150", 2, 3e5), run("kt1.63_150", 1, 1e5), run("kt1.63_R_150", 1, 2e5),
            run("kt1.63_150", 2, 1e5)]
    ds, m = aggregate(FIT, fatigue=runs)
    row = m["fiber.life_ratio_stiff"]
    assert row["mean"] == pytest.approx(2.5e5 / 1e5)          # the ratio of the mean lives
    assert row["std"] == pytest.approx(np.std([2.0, 3.0], ddof=1)) and row["n"] == 2 and row["seeds"] == [1, 2]
    assert json.loads(ds.attrs["fatigue_cases"]) == ["kt1.63_150", "kt1.63_R_150"]
    k = int(np.nonzero(LEVELS == 0.56)[0][0])
    # between (0.5 life, 0.7) and (life, 0.4): N(0.56) = life (0.5 + 0.5 * 0.14 / 0.3)
    assert ds["fatigue_mean_cycles"].values[1, k] == pytest.approx(2.5e5 * (0.5 + 0.5 * 0.14 / 0.3))
    assert ds["fatigue_cycles"].values[0, :, 0].tolist() == [0.0, 0.0]      # F/F0 = 1 at N = 0
    assert m["coupled.life_ratio_smooth"] is None and "fiber.life_ratio_bonded" not in m
    assert fv0_table(ds, FIT).startswith("No F_v0(k_n,int) sweep")
