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


def test_im_fit_pivot_load_point(tmp_path, capsys):
    """--load-point pivot (hinged plates, wst-cohesive --plate-rotation free) takes y_f and x_f from the
    pivot attributes: an IM curve loaded at (x_f, y_f) = (19 mm, 0.205 m) reads back its parameters; a
    curve of held plates is refused (their couple is not a point load)."""
    im = IM(H=0.22, a=0.056, t=1.0, E_i_over_w_i=4e8, Sigma_i=1.16e4, G_i=6.6, n_springs=72, y_f=0.205,
            x_f=0.019)
    d = np.linspace(0, 0.006, 150)
    attrs = dict(H=0.22, a=0.056, w_i=0.002, t=1.0, W=0.2, x_pivot_at_peak=0.019, y_pivot_at_peak=0.205)
    for rot in ("free", "held"):
        xr.Dataset({"F_h": ("step", im_curve(im, d).F_h), "delta_h": ("step", d)},
                   attrs={**attrs, "plate_rotation": rot}).to_netcdf(tmp_path / f"{rot}.nc", engine="h5netcdf")
    out = tmp_path / "fit.json"
    assert main(["im-fit", "--curve", str(tmp_path / "free.nc"), "--out", str(out), "--load-point", "pivot"]) == 0
    r = json.loads(out.read_text())
    assert (r["x_f"], r["y_f"]) == (pytest.approx(0.019), pytest.approx(0.205))
    assert r["Sigma_i"] == pytest.approx(1.16e4, rel=0.01) and r["G_i"] == pytest.approx(6.6, rel=0.02)
    assert main(["im-fit", "--curve", str(tmp_path / "held.nc"), "--out", str(out), "--load-point", "pivot"]) == 2
    assert "--plate-rotation free" in capsys.readouterr().err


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


def _im_run(path, im, d, n_bins, test, **attrs):
    """A run file of the wst-cohesive contract made by an IM: F_h, delta_h and the crack plane's forces per
    bin (its springs' forces) at every opening."""
    from dem.analysis import interface_model as imod

    F, T, _ = imod.im_path_reference(d, im)
    edges = np.linspace(0.0, im.ligament, n_bins + 1)
    y = im.y_springs
    plane = np.zeros((d.size, n_bins))
    kappa = np.zeros(im.n_springs)
    for s, (dd, tt) in enumerate(zip(d, T)):
        dj = dd - (im.load_height - y) * tt
        f = np.array([imod._spring_force(a, b, im.k_i, im.k_i, im.f_max, im.delta_e, im.delta_max)
                      for a, b in zip(dj, kappa)])
        kappa = np.maximum(kappa, dj)
        plane[s] = np.bincount(np.searchsorted(edges, y, side="right") - 1, weights=f, minlength=n_bins)[:n_bins]
    a = dict(H=im.H, a=im.a, t=im.t, ligament=im.ligament, test=test, w_i=0.002, W=0.2)
    a.update(attrs)
    xr.Dataset({"F_h": ("step", F), "delta_h": ("step", d),
                "F_plane": (("step", "y_plane"), plane, {"bin_edges": edges})},
               coords={"y_plane": 0.5 * (edges[1:] + edges[:-1])}, attrs=a).to_netcdf(path, engine="h5netcdf")
    return path


def test_im_band_reads_an_im_made_pair_back_to_one(tmp_path):
    """A band whose law is the IM's: its uniform-opening test (all springs at once, a = 0) and its WST (the
    IM at y_f = 195 mm) read by im-band give IM peaks equal to the WST's (uniform law, the DTT's profile,
    the resultant's own lever: the IM's moment balance puts it at y_f + tan 7 deg x_f)."""
    law = dict(t=1.0, E_i_over_w_i=3e8, Sigma_i=1.6e4, G_i=3.3, n_springs=72)
    d_dtt = np.linspace(0.0, 2 * 3.3 / 1.6e4 * 1.05, 4000)
    # uniform opening: every point of the band opens by delta_h, the homogeneous IM (thesis 4.5)
    from dem.analysis.interface_model import homogeneous_curve
    edges = np.linspace(0.0, 0.22, 23)
    f_dtt = homogeneous_curve(d_dtt, 0.22, 1.0, 3e8, 1.6e4, 3.3)
    xr.Dataset({"F_h": ("step", f_dtt), "delta_h": ("step", d_dtt),
                "F_plane": (("step", "y_plane"), f_dtt[:, None] * np.diff(edges)[None, :] / 0.22,
                            {"bin_edges": edges})},
               coords={"y_plane": 0.5 * (edges[1:] + edges[:-1])},
               attrs=dict(H=0.22, a=0.0, t=1.0, ligament=0.22, test="dtt", int_sigma=1.4e4)).to_netcdf(
        tmp_path / "dtt.nc", engine="h5netcdf")
    wst = IM(H=0.22, a=0.056, y_f=0.195, **law)
    _im_run(tmp_path / "wst.nc", wst, np.linspace(0.0, 6e-4, 240), 16, "wst", y_load_at_peak=0.195)
    out, met = tmp_path / "band.json", tmp_path / "m.json"
    assert main(["im-band", "--dtt", str(tmp_path / "dtt.nc"), "--wst", str(tmp_path / "wst.nc"),
                 "--out", str(out), "--metrics", str(met)]) == 0
    r = json.loads(out.read_text())
    assert r["band_law"]["Sigma_i"] == pytest.approx(1.6e4, rel=2e-3)
    assert r["band_law"]["G_i"] == pytest.approx(3.3, rel=2e-3)
    assert r["lever_dem"] == pytest.approx(r["lever_im"], rel=2e-3)  # bins of 10 mm: the centres' error
    for case, ratio in r["im_peak_over_dem"].items():
        assert ratio == pytest.approx(1.0, abs=0.01), case
    m = json.loads(met.read_text())
    assert m["wst_int.band_Sigma_over_input"] == pytest.approx(1.6 / 1.4, rel=2e-3)
    # a WST run without the profile is refused with the option to add
    _curve(tmp_path / "bare.nc")
    assert main(["im-band", "--dtt", str(tmp_path / "dtt.nc"), "--wst", str(tmp_path / "bare.nc"),
                 "--out", str(out)]) == 2
