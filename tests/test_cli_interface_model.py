"""The im-* commands: the curve contract of im-fit, bad input (exit 2), the experiments' metrics, determinism."""
import json

import numpy as np
import pytest
import xarray as xr

from dem.analysis.interface_model import IM, im_curve
from dem.cli import main

SMALL = json.dumps({"n_springs": 24, "n_steps": 300,
                    "convergence": {"n_values": [4, 8, 16], "n_ref": 48, "n_points": 100}})


def _curve(path, **attrs):
    im = IM(H=0.22, a=0.056, t=1.0, E_i_over_w_i=4e8, Sigma_i=1.16e4, G_i=6.6, n_springs=72)
    d = np.linspace(0, 0.006, 150)
    a = dict(H=0.22, a=0.056, w_i=0.002, t=1.0, W=0.2)
    a.update(attrs)
    xr.Dataset({"F_h": ("step", im_curve(im, d).F_h), "delta_h": ("step", d)}, attrs=a).to_netcdf(
        path, engine="h5netcdf")
    return path


def test_im_fit_reads_the_curve_contract(tmp_path):
    out = tmp_path / "fit.json"
    assert main(["im-fit", "--curve", str(_curve(tmp_path / "c.nc")), "--out", str(out)]) == 0
    r = json.loads(out.read_text())
    assert r["E_i_over_w_i"] == pytest.approx(4e8, rel=0.01) and r["G_i"] == pytest.approx(6.6, rel=0.01)
    assert r["E_i"] == pytest.approx(8e5, rel=0.01) and "git_commit" in r["provenance"]


def test_im_fit_measured_load_point(tmp_path, capsys):
    """--load-point measured reads y_f from the curve: a curve made by the IM loaded at y_f = 0.2 m is
    fitted back to its parameters with it, and read stiffer and stronger with y_f = H (eq 4.20)."""
    im = IM(H=0.22, a=0.056, t=1.0, E_i_over_w_i=4e8, Sigma_i=1.16e4, G_i=6.6, n_springs=72, y_f=0.2)
    d = np.linspace(0, 0.006, 150)
    path = tmp_path / "low.nc"
    xr.Dataset({"F_h": ("step", im_curve(im, d).F_h), "delta_h": ("step", d)},
               attrs=dict(H=0.22, a=0.056, w_i=0.002, t=1.0, W=0.2, y_load_at_peak=0.2)).to_netcdf(
        path, engine="h5netcdf")
    fits = {}
    for point in ("measured", "top"):
        out = tmp_path / f"{point}.json"
        assert main(["im-fit", "--curve", str(path), "--out", str(out), "--load-point", point]) == 0
        fits[point] = json.loads(out.read_text())
    assert fits["measured"]["y_f"] == pytest.approx(0.2)
    assert fits["measured"]["Sigma_i"] == pytest.approx(1.16e4, rel=0.01)
    assert fits["measured"]["E_i_over_w_i"] == pytest.approx(4e8, rel=0.03)  # measured 1.5 % (fit grid)
    assert fits["top"]["Sigma_i"] > 1.05 * 1.16e4 and fits["top"]["E_i_over_w_i"] > 1.1 * 4e8
    # a curve without the attribute
    assert main(["im-fit", "--curve", str(_curve(tmp_path / "c.nc")), "--out", str(tmp_path / "f.json"),
                 "--load-point", "measured"]) == 2
    assert "needs the attribute y_load_at_peak" in capsys.readouterr().err


def test_im_fit_bad_input_exits_2(tmp_path, capsys):
    bad = xr.Dataset({"F": ("step", np.ones(5))}, attrs=dict(H=0.2, a=0.05, w_i=0.002, t=1.0, W=0.2))
    bad.to_netcdf(tmp_path / "bad.nc", engine="h5netcdf")
    assert main(["im-fit", "--curve", str(tmp_path / "bad.nc"), "--out", str(tmp_path / "f.json")]) == 2
    assert "needs variable F_h along dimension step" in capsys.readouterr().err
    c = _curve(tmp_path / "noattr.nc", a=0.3)
    assert main(["im-fit", "--curve", str(c), "--out", str(tmp_path / "f.json")]) == 2
    assert main(["im-experiments", "--spec", '{"kim": {"Sigma_i": -1}}', "--out-nc", str(tmp_path / "e.nc"),
                 "--out-json", str(tmp_path / "e.json"), "--metrics", str(tmp_path / "m.json")]) == 2
    assert "interface_model.kim.Sigma_i = -1" in capsys.readouterr().err
    assert not (tmp_path / "f.json").exists()


def test_convergence_and_experiments_write_metrics_deterministically(tmp_path):
    conv = [str(tmp_path / "c.nc"), str(tmp_path / "c.json")]
    assert main(["im-convergence", "--spec", SMALL, "--out-nc", conv[0], "--out-json", conv[1]]) == 0
    outs = []
    for k in range(2):
        files = [str(tmp_path / f"e{k}.nc"), str(tmp_path / f"e{k}.json"), str(tmp_path / f"m{k}.json")]
        assert main(["im-experiments", "--spec", SMALL, "--convergence", conv[1], "--out-nc", files[0],
                     "--out-json", files[1], "--metrics", files[2]]) == 0
        outs.append(files)
    m = json.loads(open(outs[0][2]).read())
    assert m["kim.K_IC"] == pytest.approx(0.82e6, rel=0.005)
    assert m["im.converged_n"] == json.loads(open(conv[1]).read())["converged_n"]
    for a, b in zip(*outs):
        assert open(a, "rb").read() == open(b, "rb").read()  # same config, same bytes
    with xr.open_dataset(outs[0][0], engine="h5netcdf") as ds:
        assert list(ds["case"].values) == ["kim", "P6", "P7", "P8"]
        assert ds["F_h"].attrs["units"] == "N" and "config" in ds.attrs
