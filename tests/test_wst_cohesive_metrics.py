"""The Chapter 4 metrics that read seeds or a reference: dtt.best_a against the interface's own strength
Sigma^t_int (and the IM's Sigma_i as the other reading), the DTT peak stresses as seed ensembles, and the AC
calibration's ratios as ensembles over its runs. Synthetic curves, answers by hand."""
import argparse
import json

import numpy as np
import pytest
import xarray as xr

from dem.commands.wst_interface_metrics import table_main

H, T = 0.22, 1.0


def dtt_run(path, a, peak_stress, seed):
    d = np.linspace(1e-6, 1e-3, 200)
    f = peak_stress * H * T * np.sin(np.pi * d / 1e-3)        # peak at mid-window, F_h -> 0 at the end
    xr.Dataset({"F_h": ("step", f), "delta_h": ("step", d)},
               attrs={"H": H, "t": T, "a": a, "int_sigma": 1.4e4, "stop_reason": "force", "seed": seed}
               ).to_netcdf(path, engine="h5netcdf")
    return str(path)


def test_dtt_best_a_reads_the_interface_strength_and_reports_the_other_reading(tmp_path):
    # mean peaks: a = 0: 2.0e4 Pa, a = 2 mm: 1.7e4 Pa, a = 14 mm: 1.45e4 Pa (three specimens each, +-5 %)
    runs = []
    for a, s in ((0.0, 2.0e4), (0.002, 1.7e4), (0.014, 1.45e4)):
        for k, scale in enumerate((0.95, 1.0, 1.05)):
            runs.append(dtt_run(tmp_path / f"a{a}_s{k}.nc", a, scale * s, k + 1))
    ref = tmp_path / "im_fit.json"
    ref.write_text(json.dumps({"Sigma_i": 1.65e4}))           # the WST's IM strength, 1.18 x Sigma_int
    args = argparse.Namespace(points=[], dtt=runs, dtt_reference=str(ref), outdir=str(tmp_path / "out"),
                              metrics=str(tmp_path / "m.json"))
    assert table_main(args) == 0
    m = json.loads((tmp_path / "m.json").read_text())
    assert m["dtt.best_a"] == 0.014                             # |1.45e4 - 1.4e4| is the smallest
    assert m["dtt.best_a_vs_Sigma_i"] == 0.002                  # |1.7e4 - 1.65e4| is the smallest
    assert m["dtt.Sigma_int_reference"] == 1.4e4 and m["dtt.Sigma_i_reference"] == 1.65e4
    p = m["dtt.peak_stress_a14mm"]
    assert p["n"] == 3 and p["std"] == pytest.approx(0.05 * 1.45e4, rel=2e-3)   # std of (0.95, 1, 1.05) x
    assert p["mean"] == pytest.approx(1.45e4, rel=2e-3)        # the mean curve's peak


def test_ac_calibration_ratios_are_ensembles_of_its_runs(tmp_path):
    from dem.commands.wst_cohesive_aggregate import calibrate_main

    def run(path, **attrs):
        xr.Dataset({"F_h": ("step", np.array([0.0, 1.0, 0.0])), "delta_h": ("step", np.array([0.0, 1e-4, 2e-4]))},
                   attrs={"energy_width": "diameter", **attrs}).to_netcdf(path, engine="h5netcdf")
        return str(path)

    # DTT: F_max / (H t) / sigma_ref = 0.9, 1.0, 1.1; WST: G_IC / G_c = 1.1, 1.2, 1.3
    dtt = [run(tmp_path / f"d{s}.nc", f_max=q * 2e6 * 0.03, H=0.03, t=1.0, ac_sigma=2e6, seed=s)
           for s, q in ((1, 0.9), (2, 1.0), (3, 1.1))]
    wst = [run(tmp_path / f"w{s}.nc", G_IC=q * 100.0, ac_g_c=100.0, seed=s) for s, q in ((1, 1.1), (2, 1.2), (3, 1.3))]
    cal = tmp_path / "cal.json"
    cal.write_text(json.dumps({"e_cmod": 2e10, "k_ratio": 4.5}))
    args = argparse.Namespace(dtt=dtt, wst=wst, calibration=str(cal), target_sigma=2e6, target_gic=120.0,
                              out=str(tmp_path / "ac.json"), metrics=str(tmp_path / "m.json"))
    assert calibrate_main(args) == 0
    m = json.loads((tmp_path / "m.json").read_text())
    g = m["wst_coh.GIC_over_Gc"]
    assert (g["mean"], g["std"], g["n"], g["seeds"]) == (pytest.approx(1.2), pytest.approx(0.1), 3, [1, 2, 3])
    s = m["wst_coh.Sigma_t_over_sigma_n"]
    assert s["mean"] == pytest.approx(1.0) and s["std"] == pytest.approx(0.1)
    assert json.loads((tmp_path / "ac.json").read_text())["g_c"] == pytest.approx(100.0)   # 120 / 1.2
