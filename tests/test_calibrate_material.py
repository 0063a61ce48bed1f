"""Material -> contact parameters, all four (E, nu, Sigma^t, G_IC -> E_cmod, k_ratio, sigma, G_c): the
proportion of the AC ratios, its reach, bad values at the CLI (exit 2, the key named, no file), and the
elastic round trip through constrained tensile tests."""
import json
import math

import numpy as np
import pytest
import xarray as xr

from dem.analysis.elastic import fit as elastic_fit
from dem.calibration import brittleness, calibrate, calibrate_material
from dem.cli import main as cli
from dem.errors import ConfigError
from dem.experiments.ctt import constrained_tensile_test
from dem.packing import generate_packing

FIT = {"nu_a": 0.15, "nu_b": 0.10, "e_c": -0.18, "e_d": 0.80, "k_ratio_min": 1.0, "k_ratio_max": 4.5,
       "plane": "stress"}
#: an ac_contact.json of wst-cohesive-calibrate: ratios measured at 4 MPa, 100 N/m with E_cmod 20 GPa
AC = {"Sigma_t_over_sigma_n": 0.5, "GIC_over_Gc": 0.6, "reference_sigma": 4e6, "reference_G_c": 100.0,
      "e_cmod": 20e9, "k_ratio": 4.0, "energy_width": "radius"}


def test_reference_point_gives_the_reference_contact_values():
    # the target whose elastic part needs E_cmod = 20 GPa and whose Sigma^t, G_IC are those the reference
    # runs measured (0.5 x 4 MPa, 0.6 x 100 N/m) maps back to the reference contact values, brittleness equal
    k = 3.0
    E = 20e9 * (FIT["e_c"] * math.log(k) + FIT["e_d"])
    nu = FIT["nu_a"] * math.log(k) + FIT["nu_b"]
    out = calibrate_material(E, nu, 2e6, 60.0, FIT, AC)
    assert out["e_cmod"] == pytest.approx(20e9, rel=1e-12) and out["k_ratio"] == pytest.approx(k, rel=1e-12)
    assert out["sigma_n"] == out["sigma_s"] == pytest.approx(4e6, rel=1e-12)
    assert out["g_c"] == pytest.approx(100.0, rel=1e-12)
    assert out["brittleness"] == pytest.approx(brittleness(20e9, 100.0, 4e6), rel=1e-12)
    assert out["energy_width"] == "radius"


def test_strength_reach_is_a_brittleness_factor():
    cal = calibrate(11e9, 0.25, FIT)
    lo, hi = calibrate_material(11e9, 0.25, 2e6, 120.0, FIT, AC)["tensile_strength_range"]
    # E_cmod G_c / sigma^2 scales as 1/Sigma^t^2: a factor 2 of brittleness is sqrt(2) of Sigma^t
    assert hi / lo == pytest.approx(2.0, rel=1e-12)
    b_ref = brittleness(20e9, 100.0, 4e6)
    b_hi = brittleness(cal.e_cmod, 120.0 / 0.6, lo * (1 + 1e-9) / 0.5)   # the weakest reachable strength
    assert b_hi == pytest.approx(2 * b_ref, rel=1e-6)
    for s in (lo * (1 + 1e-9), hi * (1 - 1e-9)):
        calibrate_material(11e9, 0.25, s, 120.0, FIT, AC)
    for s in (lo * (1 - 1e-6), hi * (1 + 1e-6)):
        with pytest.raises(ConfigError, match=r"tensile_strength = .* is outside the reach"):
            calibrate_material(11e9, 0.25, s, 120.0, FIT, AC)


def test_reach_spans_the_calibrations_own_target():
    # the campaign applied its ratios at 2 MPa, 120 N/m: contact 4 MPa, 200 N/m at E_cmod 20 GPa, twice the
    # reference brittleness; the reach is that span widened by 2 at each end: sqrt(2 x 2 x 2) in Sigma^t
    ac = {**AC, "target_Sigma_t": 2e6, "target_G_IC": 120.0}
    out = calibrate_material(11e9, 0.25, 2e6, 120.0, FIT, ac)
    b_ref = brittleness(20e9, 100.0, 4e6)
    assert out["brittleness_span"] == pytest.approx([b_ref, 2 * b_ref], rel=1e-12)
    assert out["brittleness_reach"] == pytest.approx([b_ref / 2, 4 * b_ref], rel=1e-12)
    lo, hi = out["tensile_strength_range"]
    assert hi / lo == pytest.approx(math.sqrt(8.0), rel=1e-12)
    assert brittleness(out["e_cmod"], 120.0 / 0.6, lo / 0.5) == pytest.approx(4 * b_ref, rel=1e-12)


@pytest.mark.parametrize("argv,key", [
    (["--E=-11e9", "--nu", "0.3"], "E = -11000000000.0"),
    (["--E", "11e9", "--nu", "0.5"], "nu = 0.5"),
    (["--E", "11e9", "--nu", "0.3", "--tensile-strength", "9e6"], "tensile_strength = 9000000.0 Pa"),
    (["--E", "11e9", "--nu", "0.3", "--tensile-strength=-2e6"], "tensile_strength = -2000000.0 Pa"),
    (["--E", "11e9", "--nu", "0.3", "--tensile-strength", "2e6", "--G-IC", "0"], "G_IC = 0.0 N/m"),
])
def test_cli_bad_value_exit_2_names_it_writes_nothing(tmp_path, capsys, argv, key):
    fj, aj, out = tmp_path / "fit.json", tmp_path / "ac.json", tmp_path / "contact.json"
    fj.write_text(json.dumps(FIT))
    aj.write_text(json.dumps(AC))
    if any(a.startswith("--tensile-strength") for a in argv) and "--G-IC" not in argv:
        argv = argv + ["--G-IC", "120"]
    assert cli(["calibrate", *argv, "--fit", str(fj), "--ac-fit", str(aj), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert key in err
    assert not out.exists() and sorted(p.name for p in tmp_path.iterdir()) == ["ac.json", "fit.json"]


def test_cli_writes_the_four_parameters_with_provenance(tmp_path, capsys):
    fj, aj, out = tmp_path / "fit.json", tmp_path / "ac.json", tmp_path / "sub" / "contact.json"
    fj.write_text(json.dumps(FIT))
    aj.write_text(json.dumps(AC))
    assert cli(["calibrate", "--E", "11e9", "--nu", "0.3", "--tensile-strength", "2e6", "--G-IC", "120",
                "--fit", str(fj), "--ac-fit", str(aj), "--out", str(out)]) == 0
    d = json.loads(out.read_text())
    assert d["k_ratio"] == pytest.approx(np.exp((0.3 - 0.10) / 0.15), rel=1e-12)
    assert d["sigma_n"] == pytest.approx(2e6 / 0.5) and d["g_c"] == pytest.approx(120 / 0.6)
    assert d["provenance"]["git_commit"] and json.loads(d["provenance"]["config"])["G_IC"] == 120.0
    assert cli(["calibrate", "--E", "11e9", "--nu", "0.3", "--tensile-strength", "2e6", "--fit", str(fj)]) == 2
    assert "--G-IC" in capsys.readouterr().err


def test_round_trip_through_the_ctt():
    """Fit eq 3.11-3.12 on CTTs of three small packings, calibrate a target inside the fit, run the CTT at
    the calibrated contact parameters: the seeds' mean E and nu are the target's within the fit's seed
    spread at that point (the error the fit reports)."""
    e0, ks, seeds = 1e10, [1.0, 2.0, 3.0, 4.5], [1, 2, 3]
    packs = [generate_packing(0.02, 0.02, 1e-3, s, progress=False).particles for s in seeds]
    runs = [[constrained_tensile_test(p, e0, k) for k in ks] for p in packs]
    dims = ("seed", "e_cmod", "k_ratio")
    ds = xr.Dataset({v: (dims, np.array([[[getattr(r, v) for r in rs]] for rs in runs]).reshape(3, 1, 4))
                     for v in ("E", "nu")}, coords={"seed": seeds, "e_cmod": [e0], "k_ratio": ks},
                    attrs={"plane": "stress"})
    f = elastic_fit(ds)
    target_E, target_nu = 11e9, float(np.mean(f["nu_a"] * np.log([1.5, 3.5]) + f["nu_b"]))
    cal = calibrate(target_E, target_nu, f)
    assert cal.nu_spread > 0 and cal.E_spread > 0 and not cal.extrapolated
    back = [constrained_tensile_test(p, cal.e_cmod, cal.k_ratio) for p in packs]
    assert abs(np.mean([b.nu for b in back]) - target_nu) <= cal.nu_spread
    assert abs(np.mean([b.E for b in back]) - target_E) <= cal.E_spread
