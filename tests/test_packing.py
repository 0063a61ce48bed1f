"""Packing generator (thesis Section 3.3): counts, overlap ratio, floaters, radii, determinism, files.

The thesis's square sample (Figure 3.3): 40 mm x 40 mm, mean radius 1 mm, 429 particles, h_r ~ 1e-9,
no floater. N is set from the initial solid fraction (0.86 by default), so the count test below only
checks that rule; the checks that can fail are the ones on the *achieved* geometry: the mean radius after
the stress-control shrink, the final solid fraction recomputed by hand, h_r, floaters and the bounds.
"""
import math

import numpy as np
import pytest

from dem.errors import ConfigError
from dem.packing import (generate_packing, load_packing, packing_statistics, particle_count,
                         radius_bounds, save_packing)

W = H = 0.04
R_MEAN = 1e-3
SEEDS = (1, 2, 3, 4, 5)


@pytest.fixture(scope="module")
def packings():
    return {s: generate_packing(W, H, R_MEAN, s, progress=False) for s in SEEDS}


def test_radius_bounds_and_count_rule():
    r_min, r_max = radius_bounds(1e-3, 1.6)
    assert r_max / r_min == pytest.approx(1.6)
    assert 0.5 * (r_min + r_max) == pytest.approx(1e-3)
    # E[R^2] = 1e-6 + (0.4615e-3)^2 / 12 = 1.01775e-6 m^2; 0.86 * 1.6e-3 / (pi * 1.01775e-6) = 430.3
    assert particle_count(W, H, 1e-3, 1.6, 0.86) == 430


@pytest.mark.parametrize("seed", SEEDS)
def test_thesis_square_sample(packings, seed):
    pk = packings[seed]
    s = pk.stats
    p = pk.particles
    assert abs(s["n_particles"] - 429) <= 0.05 * 429
    assert s["n_floaters"] == 0
    assert abs(s["overlap_ratio"] - 1e-9) / 1e-9 < 0.2
    # the stress-control shrink is small: the achieved mean radius stays within 5 % of the request
    # (measured: 1.5-3.7 % below it, the more the more the initial assembly overlapped)
    assert abs(s["r_mean_achieved"] - R_MEAN) / R_MEAN < 0.05
    assert s["r_mean_achieved"] == pytest.approx(float(np.mean(p.r)), rel=1e-12)
    # the reported (final, touching) solid fraction is the one of the arrays, recomputed by hand
    phi = float(np.sum(np.pi * p.r**2)) / (W * H)
    assert s["solid_fraction"] == pytest.approx(phi, rel=1e-12)
    assert s["porosity"] == pytest.approx(1.0 - phi, rel=1e-12)
    # a jammed frictionless disk packing: phi between random loose and hexagonal, Z near isostatic 4
    assert 0.78 < phi < 0.86
    assert 3.4 < s["mean_coordination"] < 4.2
    # everything inside the box up to overlaps of the order of h_r * R
    assert np.all(p.x - p.r > -1e-9 * R_MEAN * 100) and np.all(p.x + p.r < W + 1e-7)
    assert np.all(p.y - p.r > -1e-9 * R_MEAN * 100) and np.all(p.y + p.r < H + 1e-7)


@pytest.mark.parametrize("seed", SEEDS)
def test_radii_bounds_and_ratio(packings, seed):
    pk = packings[seed]
    r = pk.particles.r
    s = pk.stats
    r_min, r_max = radius_bounds(R_MEAN, 1.6)
    lo, hi = s["r_min_bound"], s["r_max_bound"]
    assert hi / lo == pytest.approx(1.6, rel=1e-12)
    assert lo == pytest.approx(r_min * s["radius_scale"]) and hi == pytest.approx(r_max * s["radius_scale"])
    assert 0.95 < s["radius_scale"] <= 1.0
    assert np.all(r >= lo) and np.all(r <= hi * (1 + 1e-12))
    assert r.max() / r.min() <= 1.6 * (1 + 1e-12)
    # uniform distribution: both ends are populated
    assert r.min() < lo * 1.02 and r.max() > hi * 0.98


def test_statistics_recomputed_from_arrays(packings):
    pk = packings[1]
    p = pk.particles
    s = packing_statistics(p.x, p.y, p.r, W, H)
    for k in ("n_particles", "n_contacts", "mean_coordination", "overlap_ratio", "n_floaters", "porosity"):
        assert s[k] == pk.stats[k]
    # brute-force contact count and h_r
    d = np.hypot(p.x[:, None] - p.x[None, :], p.y[:, None] - p.y[None, :])
    ov = np.triu(p.r[:, None] + p.r[None, :] - d, 1)
    iu = np.triu_indices(p.n, 1)
    ovl = ov[iu][ov[iu] > 0]
    assert ovl.size == s["n_contacts"]
    assert s["overlap_ratio"] == pytest.approx(np.mean(ovl) / np.mean(p.r), rel=1e-9)


def test_same_seed_bit_identical_other_seed_differs(packings, tmp_path):
    a = packings[2]
    b = generate_packing(W, H, R_MEAN, 2, progress=False)
    for k in ("x", "y", "r"):
        assert np.array_equal(getattr(a.particles, k), getattr(b.particles, k))
    c = packings[3]
    assert a.particles.n != c.particles.n or not np.array_equal(a.particles.x, c.particles.x)
    f1, f2 = tmp_path / "a.h5", tmp_path / "b.h5"
    save_packing(a, f1, command="test")
    save_packing(b, f2, command="test")
    assert f1.read_bytes() == f2.read_bytes()


def test_save_load_round_trip(packings, tmp_path):
    import h5py

    pk = packings[4]
    f = tmp_path / "p.h5"
    save_packing(pk, f)
    back = load_packing(f)
    for k in ("x", "y", "r"):
        assert np.array_equal(getattr(back.particles, k), getattr(pk.particles, k))
    assert back.width == W and back.height == H
    assert back.params == pk.params
    for k, v in pk.stats.items():
        if k != "wall_time_s":
            assert back.stats[k] == v, k
    with h5py.File(f, "r") as h:
        assert h["x"].attrs["units"] == "m" and h["r"].attrs["units"] == "m"
        for k in ("seed", "ratio", "target_overlap", "eta", "tolerance", "overlap_ratio", "n_floaters",
                  "porosity", "mean_coordination", "dem_version", "git_commit"):
            assert k in h.attrs, k
        assert "wall_time_s" not in h.attrs


def test_walls_not_counted_option_fails_clearly():
    """Without wall contacts, disks along a wall need a third disk contact they cannot get within the
    radius cap; removing them would erode the packing, so the generator stops with a clear error."""
    with pytest.raises(ConfigError) as e:
        generate_packing(0.02, 0.02, 1e-3, 7, progress=False, count_wall_contacts=False)
    for w in ("floater", "count_wall_contacts = False", "max_removed_fraction"):
        assert w in str(e.value)


@pytest.mark.parametrize("kwargs, words", [
    (dict(r_mean=-1e-3), ["r_mean", "-0.001", "> 0"]),
    (dict(ratio=0.9), ["ratio", "0.9", ">= 1"]),
    (dict(width=0.003), ["box", "0.003", "R_max"]),
    (dict(bogus_key=1), ["unknown", "bogus_key", "allowed"]),
    (dict(tolerance=1.5), ["tolerance", "1.5", "< 1"]),
    (dict(seed=-1), ["seed", "-1", "integer >= 0"]),
])
def test_bad_arguments(kwargs, words):
    args = dict(width=W, height=H, r_mean=R_MEAN, seed=1)
    args.update(kwargs)
    with pytest.raises(ConfigError) as e:
        generate_packing(args.pop("width"), args.pop("height"), args.pop("r_mean"), args.pop("seed"),
                         progress=False, **args)
    for w in words:
        assert w in str(e.value)


def test_scaling_law_eq_3_7(packings):
    """Each iteration multiplied the radii by X_R = eta (h_T - h_r) + 1 (steps halved only on collapse)."""
    pk = packings[5]
    h = np.array(pk.history["h_r"])
    xr = np.array(pk.history["x_r"])
    if pk.stats["n_backtracks"] == 0:
        assert np.allclose(xr, 0.1 * (1e-9 - h) + 1.0, rtol=0, atol=1e-15)
        assert math.prod(xr) == pytest.approx(pk.stats["radius_scale"], rel=1e-12)
    assert h[0] > 1e-3  # the initial assembly is strongly overlapping (Figure 3.3a: 1.37e-2)


def test_relaxation_kernel_matches_explicit_simulation():
    """The dedicated frictionless relaxation (no rotation, normal springs, walls, local damping) moves the
    disks exactly as the generic explicit engine does with mu = 0 and the same time step."""
    from dem.packing import _place, _Relaxer, validate_params
    from dem.solver.explicit import ContactMaterial, Simulation
    from dem.state import Particles, Walls

    side = 0.01
    params = validate_params(side, side, 1e-3, 1)
    rng = np.random.default_rng(0)
    r = rng.uniform(0.77e-3, 1.23e-3, 24)
    x, y = _place(0.5 * r, side, side, rng)  # placed at half size, expanded: strongly overlapping
    pre = _Relaxer(x, y, r, side, side, params)
    pre.relax(1e-2, 0, 20000)  # settle first: the violent first steps outrun any Verlet skin
    r *= 1.002  # then compress a little
    rel = _Relaxer(x.copy(), y.copy(), r.copy(), side, side, params)
    sim = Simulation(Particles(x.copy(), y.copy(), r.copy(), 1.0, 2400.0),
                     walls=Walls.box(side, side, kn=params["e_cmod"]),
                     materials=ContactMaterial(params["e_cmod"], 1.0, 0.0), alpha=0.7, dt=rel.dt,
                     progress=False, ke_runaway_factor=np.inf, record_every=0)
    rel.relax(1e-300, 300, 300)
    sim.run(300)
    moved = np.hypot(rel.x - x, rel.y - y)
    assert moved.max() > 1e-7  # it did move
    assert np.allclose(rel.x, sim.p.x, rtol=0, atol=1e-12)
    assert np.allclose(rel.y, sim.p.y, rtol=0, atol=1e-12)
