"""Uniaxial tension of bonded plates: quasi-static loading, crack weakening, determinism, CLI chain."""
import json
import subprocess
import sys

import numpy as np
import pytest
import xarray as xr

from dem.experiments.tension import uniaxial_tension
from dem.packing import generate_packing, save_packing

W, H, R = 0.024, 0.072, 0.0012
LAW = dict(e_cmod=20e9, k_ratio=3.5, fn_max=7.2e3, fs_max=7.2e3)


def static_tension_moduli(plate, eps=1e-5):
    """E_2D and nu_2D of the clamped-band tension test at equilibrium (the same bands and eps_xx fit): the
    bands are displaced by eps * L0 and the plate is relaxed until the unbalanced force ratio is 1e-7."""
    from dem.bonding import make_bonds
    from dem.solver.explicit import ContactMaterial, Simulation
    from dem.specimens.cracks import band

    p = plate.particles.copy()
    bonds = make_bonds(p, LAW["e_cmod"], LAW["k_ratio"], fn_max=LAW["fn_max"], fs_max=LAW["fs_max"])
    sim = Simulation(p, bonds, materials=ContactMaterial(LAW["e_cmod"], LAW["k_ratio"]), progress=False)
    bt = 4.0 * p.r.max()
    bot, top = band(p, "y", "min", bt), band(p, "y", "max", bt)
    sim.add_group("bottom", bot)
    sim.add_group("top", top)
    l0 = p.y[top].mean() - p.y[bot].mean()
    x0 = p.x.copy()
    n_ramp = 2000
    sim.fix("bottom")
    sim.set_velocity("top", vx=0.0, vy=eps * l0 / (n_ramp * sim.dt), omega=0.0)
    sim.run(n_ramp)
    sim.fix("top")
    sim.run_until_equilibrium(1e-7, max_steps=400_000)
    stress = -sim.reaction("top")[1] / (W * p.thickness)
    strain = (sim.displacement("top")[1] - sim.displacement("bottom")[1]) / l0
    mid = np.abs(plate.particles.y - 0.5 * H) <= 0.25 * H
    eps_xx = np.polyfit(x0[mid], p.x[mid] - x0[mid], 1)[0]
    return stress / strain, -eps_xx / strain


@pytest.fixture(scope="module")
def plate():
    return generate_packing(W, H, R, 1, progress=False)


def test_quasi_static_peak_independent_of_rate(plate):
    fast = uniaxial_tension(plate.particles, W, H, velocity=0.01, progress=False, **LAW)
    slow = uniaxial_tension(plate.particles, W, H, velocity=0.005, progress=False, **LAW)
    assert abs(slow.sigma_max - fast.sigma_max) / slow.sigma_max < 0.02
    # strength of the order of eq 3.18 with 0.1 < alpha < 0.4 (the thesis's random packings: 0.20)
    alpha = fast.sigma_max * R / LAW["fn_max"]
    assert 0.1 < alpha < 0.4
    # elastic part: a 2D modulus below E_cmod and a 2D Poisson ratio in (0, 1), equal to the quasi-static
    # answer (relaxed to equilibrium) of the same boundary conditions
    assert 0.2 * LAW["e_cmod"] < fast.e_2d < LAW["e_cmod"] and 0.0 < fast.nu_2d < 1.0
    e_imp, nu_imp = static_tension_moduli(plate)
    assert fast.e_2d == pytest.approx(e_imp, rel=0.05)
    assert fast.nu_2d == pytest.approx(nu_imp, abs=0.05)
    # bonds broke, mostly in tension (mode I)
    modes = fast.breaks["mode"]
    assert len(modes) > 0 and modes.count("tension") >= modes.count("shear")


def test_crack_weakens_and_run_is_deterministic(plate):
    a = uniaxial_tension(plate.particles, W, H, half_crack=0.006, progress=False, **LAW)
    b = uniaxial_tension(plate.particles, W, H, half_crack=0.006, progress=False, **LAW)
    full = uniaxial_tension(plate.particles, W, H, half_crack=0.0, progress=False, **LAW)
    assert a.n_cut > 0 and a.sigma_max < full.sigma_max
    np.testing.assert_array_equal(a.stress, b.stress)
    assert a.breaks == b.breaks


def test_free_ends_are_softer_than_grips(plate):
    """Holding x and rotation of the loaded bands adds kinematic constraints, so the clamped plate cannot be
    softer than the one loaded along y only (minimum potential energy); both stay close (the plate is 3x as
    tall as wide), and an unknown end condition is refused by name."""
    from dem.errors import ConfigError

    clamped = uniaxial_tension(plate.particles, W, H, ends="clamped", progress=False, **LAW)
    free = uniaxial_tension(plate.particles, W, H, ends="free", progress=False, **LAW)
    assert free.e_2d <= clamped.e_2d
    assert free.e_2d == pytest.approx(clamped.e_2d, rel=0.10)
    assert free.sigma_max == pytest.approx(clamped.sigma_max, rel=0.10)
    with pytest.raises(ConfigError, match="ends"):
        uniaxial_tension(plate.particles, W, H, ends="glued", progress=False, **LAW)
    with pytest.raises(ConfigError, match="beta_visc"):
        uniaxial_tension(plate.particles, W, H, beta_visc=-0.01, progress=False, **LAW)


def test_cli_chain(tmp_path, plate):
    pk = tmp_path / "p.h5"
    save_packing(plate, pk)
    runs = []
    for a in (0.0, 0.003, 0.006, 0.0075):
        out = tmp_path / f"r{a}.nc"
        subprocess.run([sys.executable, "-m", "dem", "cracked-plate", "--packing", str(pk), "--half-crack", str(a),
                        "--e-cmod", "20e9", "--k-ratio", "3.5", "--fn-max", "7.2e3", "--fs-max", "7.2e3",
                        "--solver", "quasi-static", "--quiet", "--out", str(out)], check=True, capture_output=True)
        runs.append(str(out))
    agg = tmp_path / "cp.nc"
    subprocess.run([sys.executable, "-m", "dem", "cracked-plate-aggregate", "--out", str(agg), *runs], check=True)
    fit, met = tmp_path / "fit.json", tmp_path / "m.json"
    subprocess.run([sys.executable, "-m", "dem", "cracked-plate-fit", "--data", str(agg), "--out", str(fit),
                    "--metrics", str(met)], check=True)
    m = json.loads(met.read_text())
    assert set(m) >= {"crack.sigma_t", "crack.K_IC", "crack.alpha", "crack.beta", "crack.r", "crack.a_t"}
    with xr.open_dataset(agg, engine="h5netcdf") as d:
        assert d["sigma_max"].dims == ("seed", "a") and d["sigma_max"].attrs["units"] == "Pa"
        assert "git_commit" in d.attrs
    bad = subprocess.run([sys.executable, "-m", "dem", "cracked-plate", "--packing", str(pk), "--half-crack", "0.05",
                          "--e-cmod", "20e9", "--k-ratio", "3.5", "--fn-max", "7.2e3", "--fs-max", "7.2e3",
                          "--out", str(tmp_path / "bad.nc")], capture_output=True, text=True)
    assert bad.returncode == 2 and "half_crack" in bad.stderr and not (tmp_path / "bad.nc").exists()


def test_a_crack_that_cuts_the_plate_is_an_error_not_a_curve(plate):
    """At a = 9 mm the crack of the 24 mm plate (seed 1) leaves no bond path between the bands: the intact
    network's Sigma / eps is rounding (about -0.4 Pa against its bonds' 2e10 Pa scale). The quasi-static run ends
    with an error that says so instead of tracing "events" at strains of 1e7; at 7.5 mm it runs."""
    from dem.experiments.tension_quasi_static import uniaxial_tension_quasi_static
    from dem.solver.implicit import SingularSystemError

    law = dict(e_cmod=20e9, k_ratio=3.5, fn_max=7.2e3, fs_max=7.2e3)
    with pytest.raises(SingularSystemError, match="does not carry the load of its bands"):
        uniaxial_tension_quasi_static(plate.particles, W, H, half_crack=0.009, **law)
    ok = uniaxial_tension_quasi_static(plate.particles, W, H, half_crack=0.0075, **law)
    assert ok.rupture.n_events >= 1 and 0 < ok.strain_at_peak < 1e-3 and ok.sigma_max > 0


def test_the_command_of_a_cut_plate_fails_and_writes_nothing(plate, tmp_path, capsys):
    from dem.cli import main

    save_packing(plate, tmp_path / "p.h5")
    out = tmp_path / "r.nc"
    code = main(["cracked-plate", "--packing", str(tmp_path / "p.h5"), "--half-crack", "0.009", "--e-cmod", "20e9",
                 "--k-ratio", "3.5", "--fn-max", "7.2e3", "--fs-max", "7.2e3", "--solver", "quasi-static", "--quiet",
                 "--out", str(out)])
    assert code != 0 and "no bond path between the bands" in capsys.readouterr().err and not out.exists()
