"""Calibration closure: (E, nu) -> (E_cmod, k_ratio) inverts eq 3.11-3.12; out-of-reach targets refused."""
import json

import numpy as np
import pytest

from dem.analysis.elastic import THESIS, evaluate
from dem.calibration import calibrate
from dem.cli import main as cli
from dem.errors import ConfigError

FIT = {"nu_a": 0.15, "nu_b": 0.10, "e_c": -0.18, "e_d": 0.80, "k_ratio_min": 1.0, "k_ratio_max": 4.5,
       "plane": "stress"}


@pytest.mark.parametrize("coeffs,kw", [(FIT, {}), (None, {"thesis": True})])
def test_round_trip(coeffs, kw):
    c = calibrate(9e9, 0.25, coeffs, **kw)
    co = coeffs or THESIS
    nu, er = evaluate(co, c.k_ratio)
    assert nu == pytest.approx(0.25, rel=1e-12)
    assert er * c.e_cmod == pytest.approx(9e9, rel=1e-12)
    assert not c.extrapolated


def test_thesis_example_11_gpa_034():
    # thesis: nu = 0.34 needs k_ratio ~ 4.5 and E = 11 GPa needs E_cmod ~ 20 GPa (Section 3.4.4 / 3.5)
    c = calibrate(11e9, 0.34, thesis=True)
    assert c.k_ratio == pytest.approx(np.exp((0.34 - 0.0913) / 0.1645), rel=1e-12)
    assert 4.5 < c.k_ratio < 4.6 and c.extrapolated            # 0.8 % beyond the fitted 4.5
    assert c.e_cmod == pytest.approx(11e9 / (-0.1793 * np.log(c.k_ratio) + 0.807), rel=1e-12)
    assert 20e9 < c.e_cmod < 21e9


def test_out_of_reach_is_refused():
    with pytest.raises(ConfigError, match=r"nu = 0\.45 is outside the reach"):
        calibrate(11e9, 0.45, FIT)
    with pytest.raises(ConfigError, match="outside the reach"):
        calibrate(11e9, 0.05, FIT)
    with pytest.raises(ConfigError, match="E = "):
        calibrate(-1.0, 0.2, FIT)
    with pytest.raises(ConfigError, match="no fit"):
        calibrate(1e9, 0.2)


def test_cli(tmp_path, capsys):
    fj = tmp_path / "fit.json"
    fj.write_text(json.dumps(FIT))
    assert cli(["calibrate", "--E", "11e9", "--nu", "0.3", "--fit", str(fj), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["k_ratio"] == pytest.approx(np.exp((0.3 - 0.10) / 0.15))
    assert cli(["calibrate", "--E", "11e9", "--nu", "0.34", "--thesis"]) == 0
    assert "E_cmod" in capsys.readouterr().out
    assert cli(["calibrate", "--E", "11e9", "--nu", "0.45", "--fit", str(fj)]) == 2
    assert "reach" in capsys.readouterr().err
    assert cli(["calibrate", "--E", "11e9", "--nu", "0.3", "--fit", str(tmp_path / "none.json")]) == 2
