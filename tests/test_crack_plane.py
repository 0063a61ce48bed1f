"""Straight-crack energy of a packing (dem.analysis.crack_plane) on lattices with known answers, and the
force profile across the plane on contacts with known forces."""
import math

import numpy as np
import pytest

from dem.analysis.crack_plane import (crossing_contacts, plane_force_profile, plane_force_profile_reference,
                                      straight_crack_release_ratio)


def _pairs(x, y, d):
    i, j = np.triu_indices(x.size, 1)
    keep = np.abs(np.hypot(x[i] - x[j], y[i] - y[j]) - d) < 1e-9 * d
    return i[keep], j[keep]


def test_square_and_hexagonal_lattices():
    r = 1e-3
    # square lattice, 40 x 40 disks, spacing 2R: one horizontal bond per row crosses -> 1/2
    gx, gy = np.meshgrid(np.arange(40) * 2 * r, np.arange(40) * 2 * r)
    x, y = gx.ravel(), gy.ravel()
    ci, cj = _pairs(x, y, 2 * r)
    x0 = 19.3 * 2 * r
    lo, hi = 5 * 2 * r, 35 * 2 * r   # 30 rows: a length of 30 x 2R
    cross = crossing_contacts(x, y, ci, cj, x0, y_max=hi - 1e-12, y_min=lo - 1e-12)
    assert straight_crack_release_ratio(np.full(x.size, r), ci, cj, cross, hi - lo) == pytest.approx(0.5)
    # hexagonal lattice, rows along x spaced sqrt(3) R: two crossings per row spacing -> 2/sqrt(3)
    rows, cols = 40, 40
    yy = np.repeat(np.arange(rows) * math.sqrt(3) * r, cols)
    xx = np.tile(np.arange(cols) * 2 * r, rows) + np.repeat(np.arange(rows) % 2, cols) * r
    ci, cj = _pairs(xx, yy, 2 * r)
    lo, hi = 5 * math.sqrt(3) * r, 35 * math.sqrt(3) * r
    cross = crossing_contacts(xx, yy, ci, cj, 19.4 * 2 * r, y_max=hi - 1e-12, y_min=lo - 1e-12)
    ratio = straight_crack_release_ratio(np.full(xx.size, r), ci, cj, cross, hi - lo)
    assert ratio == pytest.approx(2 / math.sqrt(3))


def test_smaller_partner_counts_and_bad_length():
    x = np.array([0.0, 1.0])
    y = np.zeros(2)
    r = np.array([0.3, 0.7])
    ci, cj = np.array([0]), np.array([1])
    cross = crossing_contacts(x, y, ci, cj, 0.4)
    assert cross.tolist() == [True]
    assert straight_crack_release_ratio(r, ci, cj, cross, 2.0) == pytest.approx(0.15)
    assert not crossing_contacts(x, y, ci, cj, 1.5).any()
    with pytest.raises(ValueError, match="length"):
        straight_crack_release_ratio(r, ci, cj, cross, 0.0)


def test_plane_force_profile_of_known_contacts():
    """Each crossing contact adds the x component of the force on its left-hand particle, at the height
    where its line of centres crosses the plane; contacts that do not cross, or cross outside the bins,
    add nothing."""
    # 0-1: crosses x0 = 0 at y = 0.15 (i left); 2-3: crosses at y = 0.65 with i on the right;
    # 4-5: both on the left; 6-7: crosses at y = 1.5, above the bins
    x = np.array([-0.1, 0.1, 0.3, -0.1, -0.3, -0.1, -0.1, 0.1])
    y = np.array([0.1, 0.2, 0.7, 0.6, 0.5, 0.5, 1.5, 1.5])
    ci, cj = np.array([0, 2, 4, 6]), np.array([1, 3, 5, 7])
    fn = np.array([10.0, 4.0, 7.0, 3.0])   # tension on i along n (from i to j)
    fs = np.array([2.0, -1.0, 5.0, 0.0])   # along t = (-n_y, n_x)
    f, n = plane_force_profile(ci, cj, fn, fs, x, y, 0.0, 0.0, 1.0, 4)
    n01 = np.array([0.2, 0.1]) / math.hypot(0.2, 0.1)
    f01 = fn[0] * n01[0] + fs[0] * (-n01[1])  # on particle 0 (left)
    n23 = np.array([-0.4, -0.1]) / math.hypot(0.4, 0.1)
    f23_on_2 = fn[1] * n23[0] + fs[1] * (-n23[1])
    expected = np.array([f01, 0.0, -f23_on_2, 0.0])  # particle 3 (left) feels minus the force on 2
    np.testing.assert_allclose(f, expected, rtol=1e-14)
    assert n.tolist() == [1, 0, 1, 0]
    assert f[0] > 0 and f[2] > 0  # both contacts in tension pull the halves together
    # random contacts: the kernel equals its NumPy reference
    rng = np.random.default_rng(5)
    x, y = rng.uniform(-1, 1, 300), rng.uniform(0, 2, 300)
    ci, cj = rng.integers(0, 300, 900), rng.integers(0, 300, 900)
    keep = ci != cj
    ci, cj = ci[keep], cj[keep]
    fn, fs = rng.normal(size=ci.size), rng.normal(size=ci.size)
    a = plane_force_profile(ci, cj, fn, fs, x, y, 0.1, 0.2, 1.8, 7)
    b = plane_force_profile_reference(ci, cj, fn, fs, x, y, 0.1, 0.2, 1.8, 7)
    np.testing.assert_allclose(a[0], b[0], rtol=1e-12, atol=1e-12)
    np.testing.assert_array_equal(a[1], b[1])


def test_command_groups_packings_by_radius(tmp_path):
    """`python -m dem crack-plane` on packings of two mean radii: one row per packing and, per radius
    group, the mean of its packings' G_straight/G_c (the size check of 4.3.2, docs/cohesive.md)."""
    import argparse
    import json

    from dem.commands import crack_plane
    from dem.packing import generate_packing, save_packing

    paths = []
    for r_mean, seed in ((0.0012, 1), (0.0012, 2), (0.002, 1)):
        path = tmp_path / f"r{r_mean}_s{seed}.h5"
        save_packing(generate_packing(0.04, 0.044, r_mean, seed=seed, progress=False), path)
        paths.append(str(path))
    p = argparse.ArgumentParser()
    crack_plane.add_arguments(p)
    out = tmp_path / "cp.json"
    common = ["--packing", *paths, "--crack-length", "0.014", "--w-i", "0", "--groove-width", "0.008",
              "--groove-depth", "0.008", "--out", str(out)]
    assert crack_plane.main(p.parse_args(common)) == 0        # the default section of eq 4.13: diameter
    doubled = [r["GIC_straight_over_Gc"] for r in json.loads(out.read_text())["runs"]]
    args = p.parse_args([*common, "--energy-width", "radius"])  # eq 4.13 as printed
    assert crack_plane.main(args) == 0
    d = json.loads(out.read_text())
    assert doubled == pytest.approx([2.0 * r["GIC_straight_over_Gc"] for r in d["runs"]], rel=1e-14)
    runs, groups = d["runs"], d["by_radius"]
    assert len(runs) == 3 and [g["n_packings"] for g in groups] == [2, 1]
    assert groups[0]["mean_radius_m"] < groups[1]["mean_radius_m"]
    small = [r["GIC_straight_over_Gc"] for r in runs[:2]]
    assert groups[0]["GIC_straight_over_Gc"] == pytest.approx(np.mean(small), rel=1e-12)
    assert groups[1]["GIC_straight_over_Gc"] == pytest.approx(runs[2]["GIC_straight_over_Gc"], rel=1e-12)
    # a straight cut through a disordered bonded packing releases less than G_c per area: about
    # 2 Z phi <min R> / (pi^2 <R>), 0.5-0.7 at Z = 3.9-4.3, phi = 0.83 (docs/cohesive.md); 1 would take a
    # hexagonal-like network, Z ~ 5.5-7 (the hexagonal lattice, Z = 6: 2/sqrt(3), test above)
    assert all(0.3 < r["GIC_straight_over_Gc"] < 1.0 for r in runs)
    assert json.loads(d["provenance"]["config"])["w_i"] == 0.0
    assert all(r["G_band_capacity_over_Gc"] == 0.0 for r in runs)  # no band
    # with a band: its contacts include every contact a straight crack below the tip cuts, so the band
    # can dissipate at least G_straight; the band's other contacts add to it
    args = p.parse_args(["--packing", paths[2], "--crack-length", "0.014", "--w-i", "0.002", "--groove-width",
                         "0.008", "--groove-depth", "0.008", "--energy-width", "radius", "--out", str(out)])
    assert crack_plane.main(args) == 0
    r = json.loads(out.read_text())["runs"][0]
    assert r["G_band_capacity_over_Gc"] > r["GIC_straight_over_Gc"] > 0.2
