"""The fatigue campaign's scorecard metrics (dem.analysis.fatigue): the default beam's rows as seed ensembles
over its packings (fatigue.Fv0_vs_beam, fatigue.N04_*), on synthetic run datasets whose answers are known by
hand."""
import numpy as np
import pytest
import xarray as xr

from dem.analysis.fatigue import fatigue_metrics

H, A, T, EPS, E = 0.1, 0.2, 1.0, 150e-6, 11e9
F_EB = 2.0 * E * T * H**3 / 12.0 * EPS / (A * H)    # 13,750 N: the thesis's beam-theory force


def run(seed, f0, life, eps=EPS):
    n = np.array([0.0, 0.5 * life, life])
    return xr.Dataset({"n_cycles": ("step", n), "ratio": ("step", np.array([1.0, 0.7, 0.4])),
                       "F0": ((), f0), "cycles_to_stop": ((), life), "F_timoshenko": ((), 1.01 * F_EB)},
                      attrs={"height": H, "span": A, "thickness": T, "eps_max": eps, "seed": seed, "beta": 3.0})


def test_default_beams_over_seeds_give_mean_std_n():
    runs = {"d1": run(1, 13_089.0, 588_825.0), "d2": run(2, 13_823.0, 311_158.0), "d3": run(3, 13_278.0, 351_780.0),
            "e1": run(1, 13_089.0, 1.7e6, 115e-6), "e2": run(2, 13_823.0, 0.9e6, 115e-6),
            "e3": run(3, 13_278.0, 1.0e6, 115e-6)}
    spec = {"default": "d1", "default_seeds": ["d1", "d2", "d3"], "eps115": "e1", "eps115_seeds": ["e1", "e2", "e3"]}
    m = fatigue_metrics(runs, spec, young=E)
    n = m["fatigue.N04_150"]
    lives = np.array([588_825.0, 311_158.0, 351_780.0])
    assert n["mean"] == pytest.approx(lives.mean()) and n["std"] == pytest.approx(lives.std(ddof=1))
    assert (n["n"], n["seeds"]) == (3, [1, 2, 3])
    f = m["fatigue.Fv0_vs_beam"]
    assert f["mean"] == pytest.approx(np.mean([13_089.0, 13_823.0, 13_278.0]) / F_EB)
    assert m["fatigue.N04_115"]["mean"] == pytest.approx(1.2e6) and m["fatigue.N04_115"]["n"] == 3
    # the sweeps' packing keeps its own life (the Delta_N_C ratios compare with it)
    assert m["fatigue.default.N04_150"] == 588_825.0


def test_without_seed_roles_the_rows_are_the_single_runs():
    m = fatigue_metrics({"d1": run(1, 13_658.0, 256_523.0)}, {"default": "d1"}, young=E)
    assert m["fatigue.N04_150"] == 256_523.0 and m["fatigue.Fv0_vs_beam"] == pytest.approx(13_658.0 / F_EB)
    assert "fatigue.N04_115" not in m
