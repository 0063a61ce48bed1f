"""`wst-cohesive --solver quasi-static`: the explicit run's curve contract on a small AC WST, what the AC
calibration reads, F_v/F_h = tan(phi/2) exact, the interface band's accounts, and a clear error for what the quasi-static solver does not cover."""
import math
import subprocess
import sys

import numpy as np
import pytest
import xarray as xr

from dem.analysis.wst_cohesive import ac_calibration, read_curve
from dem.packing import generate_packing, save_packing

AC = ["--ac-e-cmod", "2e10", "--ac-k-ratio", "4.3", "--ac-sigma", "4e6", "--ac-g-c", "100", "--w-i", "0",
      "--crack-length", "0.012", "--groove-width", "0.008", "--groove-depth", "0.008", "--support-width", "0.006",
      "--delta-max", "2e-4", "--quiet"]


@pytest.fixture(scope="module")
def packing(tmp_path_factory):
    path = tmp_path_factory.mktemp("qs") / "p.h5"
    save_packing(generate_packing(0.04, 0.04, 0.002, 3, progress=False), path)
    return path


def wst(packing, out, *extra):
    return subprocess.run([sys.executable, "-m", "dem", "wst-cohesive", "--packing", str(packing), *AC, *extra,
                           "--out", str(out)], capture_output=True, text=True)


def test_quasi_static_run_writes_the_curve_contract(packing, tmp_path):
    out = tmp_path / "qs.nc"
    p = wst(packing, out, "--solver", "quasi-static", "--n-teeth", "8")
    assert p.returncode == 0, p.stderr
    c = read_curve(out)
    assert c["F_h"].size == c["delta_h"].size == c["F_v"].size > 3
    assert np.all(np.diff(c["delta_h"]) >= 0) and c["attrs"]["solver"] == "quasi_static"
    peak = c["F_h"] > 0.05 * c["F_h"].max()
    assert np.allclose(c["F_v"][peak] / c["F_h"][peak], math.tan(math.radians(7.0)), rtol=1e-10)
    # G_IC is the work of the envelope over the ligament area, as the explicit analysis computes it
    work = np.trapezoid(np.concatenate([[0.0], c["F_h"]]), np.concatenate([[0.0], c["delta_h"]]))
    a = c["attrs"]
    assert a["G_IC"] == pytest.approx(work / (a["ligament"] * a["t"]), rel=1e-9) and a["n_events"] > 0
    # the closure's counters: a stall is a descent accepted at rounding level, one of its iterations
    assert 0 <= a["n_closure_stalls"] <= a["n_closure_iterations"] and a["n_floor_solves"] >= 0
    with xr.open_dataset(out, engine="h5netcdf") as d:
        assert {"break_i", "break_j", "break_x", "break_y", "break_mode", "x", "y", "r", "uy_plates",
                "path_F_h"} <= set(d.variables)
        assert d["break_i"].size == d["break_x"].size == a["n_ruptured"]
        assert "git_commit" in d.attrs and d["F_h"].attrs["units"] == "N"
    # the AC calibration reads a quasi-static WST as it reads an explicit one
    dtt = {"f_max": 4e3, "H": 0.04, "t": 1.0, "ac_sigma": 4e6, "energy_width": a["energy_width"], "seed": 3}
    contact, metrics = ac_calibration([dtt], [{**a, "seed": 3}], {"e_cmod": 2e10, "k_ratio": 4.3}, 2e6, 120.0)
    assert contact["GIC_over_Gc"] == pytest.approx(a["G_IC"] / 100.0)


def test_quasi_static_interface_wst_accounts_for_the_band(packing, tmp_path):
    """With an interface band the run carries the interface's inputs as the explicit run does, the load
    ratio stays exact, and the two fracture accounts (AC, interface) add up to what the events released."""
    out = tmp_path / "itf.nc"
    p = wst(packing, out, "--solver", "quasi-static", "--n-teeth", "8", "--w-i", "0.004", "--int-E", "8e5",
            "--int-sigma", "1.4e4", "--int-g-c", "5.5", "--thesis-fit")
    assert p.returncode == 0, p.stderr
    c = read_curve(out)
    a = c["attrs"]
    assert a["int_sigma"] == 1.4e4 and a["int_g_c"] == 5.5 and a["int_E"] == 8e5 and a["n_interface_contacts"] > 0
    assert a["int_e_cmod"] == pytest.approx(8e5 / a["int_E_over_Ecmod"], rel=1e-12)
    # the IM's load point (--load-point measured): where the plates' F_h acts, within the groove's faces
    assert a["H"] - 0.008 - 0.004 <= a["y_load_at_peak"] <= a["H"]
    peak = c["F_h"] > 0.05 * c["F_h"].max()
    assert np.allclose(c["F_v"][peak] / c["F_h"][peak], math.tan(math.radians(7.0)), rtol=1e-10)
    with xr.open_dataset(out, engine="h5netcdf") as d:
        released = float(d["energy_released"].sum())
    area = a["ligament"] * a["t"]
    assert a["G_fracture_interface"] > 0 and "stop_message" in a  # why a path ended early ("" when it did not)
    assert (a["G_fracture_ac"] + a["G_fracture_interface"]) * area == pytest.approx(released, rel=1e-9)


def test_quasi_static_dtt_meets_the_explicit_one(packing, tmp_path):
    """The face-grip DTT of the AC calibration (4.4.2.1) by both solvers on one specimen: the same peak and
    the same crack. The explicit run is frictionless (mu = 0) and slow enough that halving its rate moves the
    peak by < 0.2 %: the quasi-static solver has no friction and no rate, so what is left is the solver."""
    dtt = ["--test", "dtt", "--grip", "edges", "--crack-length", "0", "--delta-max", "1e-3", "--stop-fraction",
           "0.02", "--mu", "0"]
    qs, ex = tmp_path / "qs.nc", tmp_path / "ex.nc"
    for out, extra in ((qs, ["--solver", "quasi-static", "--n-teeth", "64"]), (ex, ["--v-h", "0.02"])):
        p = wst(packing, out, *dtt, *extra)
        assert p.returncode == 0, p.stderr
    c, e = read_curve(qs), read_curve(ex)
    a = c["attrs"]
    assert a["test"] == "dtt" and a["grip"] == "edges" and a["solver"] == "quasi_static"
    assert a["f_max"] == pytest.approx(e["attrs"]["f_max"], rel=0.02)
    # both separate the block completely: F_h falls below stop_fraction x F_max on either path
    assert c["F_h"][-1] <= 0.02 * a["f_max"] and e["F_h"][-1] <= 0.02 * e["attrs"]["f_max"]
    with xr.open_dataset(qs, engine="h5netcdf") as dq, xr.open_dataset(ex, engine="h5netcdf") as dx:
        assert "F_v" not in dq.variables and "y_load" not in dq.variables
        crack = [{tuple(sorted(ij)) for ij in zip(d["break_i"].values.tolist(), d["break_j"].values.tolist())}
                 for d in (dq, dx)]
        # every contact the quasi-static path damaged released energy that is in the fracture account
        released = float(dq["energy_released"].sum())
    assert len(crack[0] & crack[1]) / len(crack[0] | crack[1]) >= 0.8
    assert a["G_fracture_ac"] * a["ligament"] * a["t"] == pytest.approx(released, rel=1e-9)
    work = np.trapezoid(np.concatenate([[0.0], c["F_h"]]), np.concatenate([[0.0], c["delta_h"]]))
    assert a["G_IC"] == pytest.approx(work / (a["ligament"] * a["t"]), rel=1e-9)
    assert a["G_IC"] * a["ligament"] * a["t"] >= released * (1 - 1e-9)  # the work holds what the contacts released


def test_what_the_quasi_static_solver_does_not_cover_is_a_config_error(packing, tmp_path):
    out = tmp_path / "bad.nc"
    p = wst(packing, out, "--solver", "quasi-static", "--plate-mu", "0.3")
    assert p.returncode == 2 and "plate_mu" in p.stderr and "explicit" in p.stderr, p.stderr
    assert not out.exists()
    # the explicit engine's options (a rate, the servo, dashpots, records) are refused by name, never ignored
    for option, value in (("--v-h", "0.001"), ("--beta-visc", "0.003"), ("--servo-every", "5"),
                          ("--record-every", "50"), ("--ramp-opening", "4e-5")):
        p = wst(packing, out, "--solver", "quasi-static", option, value)
        assert p.returncode == 2 and f"{option} = " in p.stderr and "--solver explicit" in p.stderr, p.stderr
        assert not out.exists()
