"""Constrained tensile test (thesis Section 3.4.1, eq 3.9-3.10): implicit = explicit, plane conventions,
physics of the identified moduli, CLI output."""
import math

import numpy as np
import pytest
import xarray as xr

from dem.cli import main as cli
from dem.errors import ConfigError
from dem.experiments.ctt import constrained_tensile_test, deposition_packing, moduli_from_ctt
from dem.packing import Packing, generate_packing, save_packing

R = 1e-3


@pytest.fixture(scope="module")
def packing():
    """A thesis-type packing (radius expansion, Section 3.3), 20 mm square, ~110 disks."""
    return generate_packing(0.02, 0.02, R, 7, progress=False)


@pytest.mark.parametrize("k_ratio", [1.0, 3.0])
def test_implicit_ctt_equals_explicit_ctt(packing, k_ratio):
    p = packing.particles
    imp = constrained_tensile_test(p, 10e9, k_ratio)
    exp = constrained_tensile_test(p, 10e9, k_ratio, solver="explicit", equilibrium_ratio=1e-6)
    # required: 1 %; measured ~1e-6 (the explicit run stops at an unbalanced-force ratio of 1e-6)
    assert exp.E == pytest.approx(imp.E, rel=1e-3)
    assert exp.nu == pytest.approx(imp.nu, rel=1e-3)
    assert exp.explicit_steps > 0


def test_implicit_ctt_equals_explicit_on_exactly_touching_packing():
    p = deposition_packing(0.02, 0.02, R, seed=5)
    imp = constrained_tensile_test(p, 20e9, 2.0, bond_gap=1e-9 * R)
    exp = constrained_tensile_test(p, 20e9, 2.0, bond_gap=1e-9 * R, solver="explicit")
    assert exp.E == pytest.approx(imp.E, rel=1e-4)
    assert exp.nu == pytest.approx(imp.nu, rel=1e-4)


def test_ctt_physics(packing):
    p = packing.particles
    base = constrained_tensile_test(p, 10e9, 1.0)
    # equilibrium: both lateral boundaries carry the same sigma_xx, the bottom carries sigma_yy
    assert base.sigma_xx_left == pytest.approx(base.sigma_xx, rel=1e-8)
    assert base.sigma_yy_bottom == pytest.approx(base.sigma_yy, rel=1e-8)
    # linear elasticity: E proportional to E_cmod, nu independent of it; both independent of the load
    # level and of the thickness (kn grows with t, the stresses divide by t)
    twice = constrained_tensile_test(p, 20e9, 1.0, sigma_yy=3e5)
    assert twice.E == pytest.approx(2 * base.E, rel=1e-10)
    assert twice.nu == pytest.approx(base.nu, rel=1e-10)
    assert twice.eps_yy == pytest.approx(base.eps_yy * 0.3 / 2, rel=1e-10)
    thick = p.copy()
    thick.thickness = 0.05
    assert constrained_tensile_test(thick, 10e9, 1.0).E == pytest.approx(base.E, rel=1e-10)
    # a bonded disk packing is stiffer in E than a continuum of modulus E_cmod? No: E < E_cmod, and a softer
    # shear spring (larger kn/ks) lowers E and raises nu (thesis Figures 3.6, 3.7)
    assert 0.5 < base.E / 10e9 < 1.0 and 0.0 < base.nu < 0.3
    soft = constrained_tensile_test(p, 10e9, 4.5)
    assert soft.E < base.E and soft.nu > base.nu and soft.nu < 0.5


def test_plane_conventions_invert_hookes_law():
    E, nu, s_yy = 5e9, 0.3, 1e6
    # plane stress, eps_xx = 0: sigma_xx = nu sigma_yy, eps_yy = sigma_yy (1 - nu^2) / E
    got = moduli_from_ctt(nu * s_yy, s_yy, s_yy * (1 - nu**2) / E, "stress")
    assert got[:2] == pytest.approx((E, nu), rel=1e-12)
    # plane strain: sigma_xx = nu / (1 - nu) sigma_yy, eps_yy = sigma_yy (1 + nu)(1 - 2 nu) / (E (1 - nu))
    s_xx = nu / (1 - nu) * s_yy
    eps = s_yy * (1 + nu) * (1 - 2 * nu) / (E * (1 - nu))
    e_s, nu_s, e_star, nu_star = moduli_from_ctt(s_xx, s_yy, eps, "strain")
    assert (e_s, nu_s) == pytest.approx((E, nu), rel=1e-12)
    assert nu_star == pytest.approx(nu / (1 - nu)) and e_star == pytest.approx(E / (1 - nu**2))
    # the thesis's printed relation nu* = nu / (1 - nu^2) inverts to something else
    e_t, nu_t, _, _ = moduli_from_ctt(s_xx, s_yy, eps, "strain-thesis")
    assert nu_t / (1 - nu_t**2) == pytest.approx(nu_star, rel=1e-12) and not math.isclose(nu_t, nu, rel_tol=1e-3)
    with pytest.raises(ConfigError, match="plane"):
        moduli_from_ctt(s_xx, s_yy, eps, "axisymmetric")


def test_bad_input_names_the_key(packing):
    with pytest.raises(ConfigError, match="e_cmod"):
        constrained_tensile_test(packing.particles, -1.0, 1.0)
    with pytest.raises(ConfigError, match="solver"):
        constrained_tensile_test(packing.particles, 1e10, 1.0, solver="magic")


def test_cli_writes_netcdf_with_units_and_provenance(packing, tmp_path, capsys):
    pk = tmp_path / "p.h5"
    save_packing(packing, pk)
    out = tmp_path / "run.nc"
    rc = cli(["ctt", "--packing", str(pk), "--e-cmod", "1e10", "--k-ratio", "1.5", "--out", str(out)])
    assert rc == 0
    with xr.open_dataset(out, engine="h5netcdf") as ds:
        assert ds["E"].attrs["units"] == "Pa" and ds["nu"].attrs["units"] == "1"
        assert "long_name" in ds["E"].attrs
        for k in ("e_cmod", "k_ratio", "seed", "n_particles", "n_contacts", "mean_coordination", "plane",
                  "git_commit", "config"):
            assert k in ds.attrs
        assert ds.attrs["seed"] == 7 and ds.attrs["plane"] == "stress"
        ref = constrained_tensile_test(packing.particles, 1e10, 1.5)
        assert float(ds["E"]) == pytest.approx(ref.E, rel=1e-12)
        assert float(ds["sigma_yy"]) == 1e6
    assert cli(["ctt", "--packing", str(tmp_path / "none.h5"), "--e-cmod", "1e10", "--k-ratio", "1",
                "--out", str(tmp_path / "x.nc")]) == 2
    assert cli(["ctt", "--packing", str(pk), "--e-cmod", "0", "--k-ratio", "1", "--out", str(tmp_path / "x.nc")]) == 2
    assert not (tmp_path / "x.nc").exists()
    assert "e_cmod" in capsys.readouterr().err
