"""Elastic calibration analysis (thesis 3.4.2-3.4.4): aggregation, the eq 3.11-3.12 fit, metrics, figures."""
import json

import numpy as np
import pytest
import xarray as xr

from dem.analysis.elastic import THESIS, aggregate, evaluate, fit, metrics
from dem.cli import main as cli
from dem.commands.ctt import to_dataset
from dem.errors import ConfigError
from dem.experiments.ctt import CTTResult
from dem.io import write_netcdf

A, B, C, D = 0.15, 0.10, -0.18, 0.80   # synthetic truth, close to but not the thesis's


def fake_run(tmp_path, seed, e_cmod, k_ratio, noise=0.0, plane="stress"):
    x = np.log(k_ratio)
    nu = A * x + B + noise
    e = (C * x + D) * e_cmod * (1 + noise)
    res = CTTResult(E=e, nu=nu, E_star=e, nu_star=nu, sigma_xx=nu * 1e6, sigma_xx_left=nu * 1e6, sigma_yy=1e6,
                    sigma_yy_bottom=1e6, eps_yy=1e6 / e, plane=plane, solver="implicit", e_cmod=e_cmod,
                    k_ratio=k_ratio, thickness=1.0, length_x=0.32, length_y=0.32, n_particles=6964,
                    n_contacts=13800, mean_coordination=3.96, wall_time_s=1.0)
    out = tmp_path / f"s{seed}_e{e_cmod:g}_k{k_ratio:g}.nc"
    write_netcdf(to_dataset(res, seed, {"fake": True}), out)
    return out


def campaign(tmp_path, seeds=(1, 2, 3), noise=None):
    noise = noise or {}
    paths = []
    for s in seeds:
        for e in (1e9, 5e9, 10e9, 20e9, 50e9):
            paths.append(fake_run(tmp_path, s, e, 1.0, noise.get(s, 0.0)))
        for k in (1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5):
            paths.append(fake_run(tmp_path, s, 10e9, k, noise.get(s, 0.0)))
    return paths


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    # each seed offsets nu by a constant and scales E: the per-seed fits differ only in b and in (c, d)
    return campaign(tmp_path_factory.mktemp("runs"), noise={1: -0.01, 2: 0.0, 3: 0.01})


def test_aggregate_shapes_nan_and_units(runs):
    ds = aggregate(runs)
    assert dict(ds.sizes) == {"seed": 3, "e_cmod": 5, "k_ratio": 8}
    assert ds["E"].attrs["units"] == "Pa" and ds["nu"].attrs["units"] == "1"
    assert "long_name" in ds["E"].attrs and ds.e_cmod.attrs["units"] == "Pa"
    # k_ratio 2 was run only at 10 GPa
    assert np.isnan(ds["E"].sel(seed=1, e_cmod=1e9, k_ratio=2.0))
    assert float(ds["nu"].sel(seed=2, e_cmod=10e9, k_ratio=2.0)) == pytest.approx(A * np.log(2) + B)
    assert float(ds["nu"].sel(seed=3, e_cmod=10e9, k_ratio=2.0)) == pytest.approx(A * np.log(2) + B + 0.01)
    assert "git_commit" in ds.attrs and ds.attrs["plane"] == "stress"


def test_aggregate_refuses_conflicts_and_mixed_conventions(tmp_path):
    a = fake_run(tmp_path, 1, 10e9, 1.0)
    (tmp_path / "b").mkdir()
    b = fake_run(tmp_path / "b", 1, 10e9, 1.0, noise=0.01)
    with pytest.raises(ConfigError, match="already given"):
        aggregate([a, b])
    (tmp_path / "c").mkdir()
    c = fake_run(tmp_path / "c", 2, 10e9, 1.0, plane="strain")
    with pytest.raises(ConfigError, match="plane"):
        aggregate([a, c])


def test_fit_recovers_coefficients_and_seed_spread(runs):
    ds = aggregate(runs)
    f = fit(ds)
    assert f["e_cmod"] == 10e9 and f["n_seeds"] == 3 and f["k_ratio_max"] == 4.5
    assert f["nu_a"] == pytest.approx(A, rel=1e-10) and f["nu_b"] == pytest.approx(B, rel=1e-10)
    assert f["e_c"] == pytest.approx(C, rel=1e-10) and f["e_d"] == pytest.approx(D, rel=1e-10)
    assert f["nu_a_std"] == pytest.approx(0.0, abs=1e-12)
    assert f["nu_b_std"] == pytest.approx(0.01, rel=1e-9)              # std of (-0.01, 0, 0.01), ddof 1
    assert f["e_d_std"] == pytest.approx(D * 0.01, rel=1e-9)
    assert f["thesis"] == THESIS and f["r2_nu"] == pytest.approx(1.0)
    m = metrics(ds, f)
    assert m["elastic.nu_kr3.5"]["mean"] == pytest.approx(A * np.log(3.5) + B)
    assert m["elastic.E_over_Ecmod_kr4.5"]["mean"] == pytest.approx(C * np.log(4.5) + D)
    # the seed ensembles: nu_b shifts by (-0.01, 0, 0.01) over the seeds, so nu by the same (std 0.01)
    assert m["elastic.nu_kr3.5"]["std"] == pytest.approx(0.01, rel=1e-9) and m["elastic.nu_kr3.5"]["n"] == 3
    # E scales by (1 - 0.01, 1, 1 + 0.01): E/E_cmod at 4.5 by the same, std 0.01 (C ln 4.5 + D)
    assert m["elastic.E_over_Ecmod_kr4.5"]["std"] == pytest.approx(0.01 * (C * np.log(4.5) + D), rel=1e-9)
    assert m["elastic.E_linear_in_Ecmod"] == pytest.approx(1.0, abs=1e-12)   # the seed means are on a line
    assert m["elastic.seed_spread_E"] == pytest.approx(0.01, rel=1e-6)
    assert m["elastic.nu_independent_of_Ecmod"] == pytest.approx(0.0, abs=1e-12)
    # the thesis's own numbers through the same evaluation: eq 3.11 at 3.5 gives 0.297, eq 3.12 0.582
    nu, er = evaluate(THESIS, 3.5)
    assert (round(nu, 3), round(er, 3)) == (0.297, 0.582)


def test_cli_chain_writes_fit_metrics_and_figures(runs, tmp_path):
    paths = runs
    nc = tmp_path / "elastic" / "elastic.nc"
    assert cli(["elastic-aggregate", "--out", str(nc)] + [str(p) for p in paths]) == 0
    fj, mj = tmp_path / "fit.json", tmp_path / "metrics.json"
    assert cli(["elastic-fit", "--data", str(nc), "--out", str(fj), "--metrics", str(mj)]) == 0
    f = json.loads(fj.read_text())
    for k in ("nu_a", "nu_b", "e_c", "e_d", "nu_a_std", "nu_b_std", "e_c_std", "e_d_std", "thesis"):
        assert k in f
    m = json.loads(mj.read_text())
    assert set(m) == {"elastic.nu_kr3.5", "elastic.E_over_Ecmod_kr3.5", "elastic.nu_kr4.5",
                      "elastic.E_over_Ecmod_kr4.5", "elastic.E_linear_in_Ecmod", "elastic.seed_spread_E",
                      "elastic.nu_independent_of_Ecmod"}
    assert m["elastic.E_linear_in_Ecmod"] == pytest.approx(1.0, abs=1e-3)
    figs = tmp_path / "figures"
    assert cli(["elastic-figures", "--data", str(nc), "--fit", str(fj), "--outdir", str(figs)]) == 0
    for name in ("fig3_5_E_vs_Ecmod.png", "fig3_6_E_vs_kratio.png", "fig3_7_nu_vs_kratio.png"):
        assert (figs / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert cli(["elastic-fit", "--data", str(tmp_path / "none.nc"), "--out", str(fj)]) == 2
    with xr.open_dataset(nc, engine="h5netcdf") as ds:
        assert ds.attrs["n_runs"] == len(paths)


def test_real_ctt_runs_through_the_chain(tmp_path):
    """Two tiny packings, three k_ratios, the real CTT: E falls and nu rises with k_ratio (Figures 3.6, 3.7)."""
    from dem.packing import generate_packing, save_packing

    runs = []
    for seed in (1, 2):
        pk = tmp_path / f"p{seed}.h5"
        save_packing(generate_packing(0.016, 0.016, 1e-3, seed, progress=False), pk)
        for k in (1.0, 2.0, 4.0):
            out = tmp_path / f"r{seed}_{k}.nc"
            assert cli(["ctt", "--packing", str(pk), "--e-cmod", "1e10", "--k-ratio", str(k), "--out", str(out)]) == 0
            runs.append(out)
    ds = aggregate(runs)
    f = fit(ds)
    assert f["nu_a"] > 0 and f["e_c"] < 0
    assert 0.6 < f["e_d"] < 0.95 and 0.0 < f["nu_b"] < 0.3
