"""The brittle rupture commands' ``--solver quasi-static | explicit`` switch (issue 25): the same output
variables either way, the same peak, a config error for what only the explicit engine can do, and the
config keys ``cracked_plate.solver`` / ``wst_brittle.solver`` in the schema."""
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from dem import cli
from dem.config import check_config, deep_merge, read_yaml
from dem.errors import ConfigError

ROOT = Path(__file__).resolve().parent.parent
SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"
LAW = ["--e-cmod", "2e10", "--k-ratio", "3.5", "--fn-max", "7.2e3", "--fs-max", "7.2e3"]


@pytest.fixture(scope="module")
def plate_runs(tmp_path_factory):
    from dem.packing import generate_packing, save_packing

    d = tmp_path_factory.mktemp("plate")
    # the 12 mm x 36 mm plate of tests/test_sequentially_linear.py (182 disks, a = 2 mm)
    save_packing(generate_packing(0.012, 0.036, 0.0008, seed=1, progress=False), d / "p.h5")
    out = {}
    for solver, extra in (("quasi-static", []), ("explicit", ["--velocity", "0.005"])):
        path = d / f"{solver}.nc"
        assert cli.main(["cracked-plate", "--packing", str(d / "p.h5"), "--half-crack", "0.002", *LAW,
                         "--solver", solver, *extra, "--quiet", "--out", str(path)]) == 0
        out[solver] = xr.open_dataset(path, engine="h5netcdf").load()
    return d, out


def test_cracked_plate_solver_switch_writes_the_same_variables_and_peak(plate_runs):
    _, runs = plate_runs
    qs, ex = runs["quasi-static"], runs["explicit"]
    # the science variables are the same (the explicit run adds its saved states for VTK export only)
    science = {v for v in ex.data_vars if not v.startswith(("state_", "particle_", "contact_"))}
    assert science <= set(qs.data_vars)
    for v in science:
        assert qs[v].dims == ex[v].dims and qs[v].attrs.get("units") == ex[v].attrs.get("units"), v
    assert qs.attrs["solver"] == "quasi_static" and ex.attrs["solver"] == "explicit"
    assert qs.attrs["n_events"] >= qs.attrs["n_breaks"] >= 1 and qs.attrs["n_factorisations"] >= 1
    assert qs.attrs["n_solves"] >= qs.attrs["n_events"] and qs.attrs["n_cg_iterations"] >= qs.attrs["n_solves"]
    assert 0 <= qs.attrs["n_closure_stalls"] <= qs.attrs["n_closure_iterations"]
    assert 0 <= qs.attrs["n_floor_solves"] <= qs.attrs["n_solves"] and qs.attrs["n_detached"] >= 0
    assert ex.attrs["n_steps"] > 0
    # the explicit engine at 5 mm/s is rate-converged on this plate (halving the rate moves Sigma_max by
    # < 0.5 %, tests/test_sequentially_linear.py) and its quasi-static limit is the sequentially linear
    # path: the peaks agree to the 3 %
    assert abs(float(qs["sigma_max"]) / float(ex["sigma_max"]) - 1) < 0.03
    # both start on the same intact network: the elastic slopes agree to the explicit curve's sampling
    assert float(qs["E_2d"]) == pytest.approx(float(ex["E_2d"]), rel=0.02)
    # the envelope's peak is its largest stress; the breaks are the bonds the solver broke, in order
    assert float(qs["sigma_max"]) == pytest.approx(float(qs["stress"].max()), rel=1e-12)
    assert np.all(np.diff(qs["break_step"].values) > 0)


def test_cracked_plate_aggregate_takes_either_solver(plate_runs, tmp_path):
    d, _ = plate_runs
    assert cli.main(["cracked-plate-aggregate", "--out", str(tmp_path / "agg.nc"), str(d / "quasi-static.nc")]) == 0
    with xr.open_dataset(tmp_path / "agg.nc", engine="h5netcdf") as agg:
        assert agg.attrs["solver"] == "quasi_static" and agg["sigma_max"].shape == (1, 1)


@pytest.mark.parametrize("option, value", [("--beta-visc", "0.003"), ("--alpha", "0.7"), ("--velocity", "0.01"),
                                           ("--record-every", "100"), ("--start-fraction", "0.8")])
def test_quasi_static_refuses_what_only_the_explicit_engine_does(plate_runs, tmp_path, option, value, capsys):
    d, _ = plate_runs
    rc = cli.main(["cracked-plate", "--packing", str(d / "p.h5"), "--half-crack", "0.002", *LAW,
                   "--solver", "quasi-static", option, value, "--out", str(tmp_path / "x.nc")])
    err = capsys.readouterr().err
    assert rc == 2 and not (tmp_path / "x.nc").exists()
    assert f"{option} = {value}" in err and "cracked_plate.solver = quasi_static" in err
    assert "only the explicit solver (--solver explicit) supports it" in err


def test_wst_quasi_static_refuses_an_opening_rate(plate_runs, tmp_path, capsys):
    d, _ = plate_runs
    rc = cli.main(["wst-brittle", "--packing", str(d / "p.h5"), "--a-over-b", "0.4", *LAW, "--solver",
                   "quasi-static", "--v-h", "0.01", "--out", str(tmp_path / "x.nc")])
    assert rc == 2 and "--v-h = 0.01" in capsys.readouterr().err


@pytest.mark.parametrize("section", ["cracked_plate", "wst_brittle"])
def test_schema_accepts_both_solvers_and_rejects_others(section):
    base = read_yaml(ROOT / "config" / "config.yaml")
    for solver in ("quasi_static", "explicit"):
        check_config(deep_merge(base, {section: {"solver": solver}}), SCHEMA)
    with pytest.raises(ConfigError) as e:
        check_config(deep_merge(base, {section: {"solver": "quasi-static"}}), SCHEMA)
    assert f"{section}.solver = 'quasi-static'; must be one of 'quasi_static', 'explicit'" in str(e.value)
