"""Cohesive WST / DTT specimens and runs (thesis 4.3.2, 4.4, 4.5) on a tiny packing."""
import math

import numpy as np
import pytest

from dem.experiments import wst_cohesive as W
from dem.packing import generate_packing
from dem.specimens import cracks
from dem.specimens.wst_interface import InterfaceGeometry, build_dtt, build_wst_interface

GEOM = dict(width=0.04, height=0.044, crack_length=0.014, w_i=0.002, groove_width=0.008, groove_depth=0.008,
            support_width=0.008)
AC = W.CohesiveMaterial(2e10, 4.5, 4e6, 4e6, 100.0)
ITF = W.CohesiveMaterial(1e6, 1.0, 1.4e4, 1.4e4, 5.5)
#: the contact reading that the short windows and rates of the instrument tests below are sized for (U_c on
#: t min R, plates at the AC's mu); the servo, the stop rules, the accounts and the plane profile do not depend
#: on it, and the readings themselves are tested by test_cohesive_contact_parameters and
#: test_plate_friction_is_its_own_key
SIZED = dict(energy_width="radius", plate_mu=None)


@pytest.fixture(scope="module")
def packing():
    return generate_packing(0.04, 0.044, 0.0012, seed=3)


def test_interface_band_and_crack(packing):
    g = InterfaceGeometry(**GEOM)
    spec = build_wst_interface(packing.particles, g)
    p = spec.particles
    ci, cj = spec.pairs
    xc = 0.5 * g.width
    y_tip = g.height - g.crack_length
    band = p.material == 1
    assert band.any() and np.all(np.abs(p.x[band] - xc) <= g.w_i) and np.all(p.y[band] <= y_tip)
    crossing = (p.x[ci] - xc) * (p.x[cj] - xc) < 0
    # every contact bridging the plane below the tip is an interface contact (no AC bridge) ...
    assert np.all(spec.interface_contact[crossing & (np.minimum(p.y[ci], p.y[cj]) <= y_tip)])
    # ... and so is every contact of two band particles; the others are AC
    both = band[ci] & band[cj]
    assert np.all(spec.interface_contact[both])
    assert not np.any(spec.interface_contact[~both & ~crossing])
    # no contact crosses the starter crack (groove bottom to tip)
    from dem.state import Contacts

    c = Contacts(ci, cj, 0, np.zeros(ci.size), np.zeros(ci.size))
    cross = cracks.crossing_contacts(p, c, (xc, g.height - g.groove_depth), (xc, y_tip))
    assert not cross.any() and spec.n_cut > 0
    assert spec.ligament == pytest.approx(y_tip - float(np.min(p.y - p.r)))
    assert spec.left.size >= 2 and spec.right.size >= 2 and spec.support.size >= 1


def test_cohesive_contact_parameters(packing):
    spec = build_wst_interface(packing.particles, InterfaceGeometry(**GEOM))
    p = spec.particles
    ci, cj = spec.pairs
    c = W.cohesive_contacts(p, ci, cj, spec.interface_contact, AC, ITF, energy_width="radius")
    rmin = np.minimum(p.r[ci], p.r[cj])
    itf = spec.interface_contact
    e = np.where(itf, ITF.e_cmod, AC.e_cmod)
    np.testing.assert_allclose(c.kn, e * p.thickness * 2 * rmin / (p.r[ci] + p.r[cj]), rtol=1e-14)  # eq 3.5
    np.testing.assert_allclose(c.kn / c.ks, np.where(itf, ITF.k_ratio, AC.k_ratio), rtol=1e-14)
    np.testing.assert_allclose(c.fn_max, np.where(itf, ITF.sigma_n, AC.sigma_n) * 2 * p.thickness * rmin)  # 4.11
    np.testing.assert_allclose(c.param[:, 1], np.where(itf, ITF.g_c, AC.g_c) * p.thickness * rmin)  # eq 4.13
    assert np.all(c.param[:, 0] == 0.0) and np.all(c.damage == 0.0)
    # energy_width "diameter" (the default, dem.laws.cohesive): U_c on the section of eq 4.11, the rest unchanged
    c2 = W.cohesive_contacts(p, ci, cj, spec.interface_contact, AC, ITF)
    np.testing.assert_allclose(c2.param[:, 1], 2.0 * c.param[:, 1], rtol=1e-15)
    np.testing.assert_array_equal(c2.fn_max, c.fn_max)
    np.testing.assert_array_equal(c2.kn, c.kn)


def test_dtt_grips(packing):
    g = InterfaceGeometry(**{**GEOM, "crack_length": 0.0, "pin_height": 0.006})
    mid = build_dtt(packing.particles, g, grip="mid")
    edges = build_dtt(packing.particles, g, grip="edges")
    assert mid.n_cut == 0 and 0 < mid.left.size < edges.left.size
    assert np.all(np.abs(mid.particles.y[mid.left] - 0.022) <= 0.003)
    # the band runs over the whole height when a = 0
    band = mid.particles.material == 1
    assert mid.particles.y[band].max() > 0.04
    # a point grip is one particle per face, the face particle nearest to mid-height: a hinge
    point = build_dtt(packing.particles, g, grip="point")
    assert point.left.size == 1 and point.right.size == 1
    q = point.particles
    for grp, face in ((point.left, mid.left), (point.right, mid.right)):
        assert grp[0] in face  # within the pin band, on the face
        assert abs(q.y[grp[0]] - 0.022) == pytest.approx(np.min(np.abs(q.y[face] - 0.022)))


def test_servo_drives_the_wedge_ratio_and_the_crack_follows_the_interface(packing):
    """Eq 4.15 with the plates' current contact stiffness (the default, frictional plates) drives F_v/F_h
    towards tan 7 deg (compared with plates held vertically); the ruptured contacts all lie in the band
    (1000 times weaker than the AC)."""
    g = InterfaceGeometry(**GEOM)
    assert g.plate_contact == "frictional"
    weak = W.CohesiveMaterial(1e6, 1.0, 1.4e4, 1.4e4, 1.0)  # G_c = 1 N/m: contacts rupture early
    tan7 = math.tan(math.radians(7.0))
    err = {}
    for servo in (True, False):
        spec = build_wst_interface(packing.particles, g)
        res = W.run_cohesive(spec, AC, weak, v_h=0.01, servo=servo, record_every=50,
                             delta_max=1.5e-4 if servo else 5e-5, progress=False, **SIZED)
        fh, fv = res.force_h, res.force_v
        keep = fh > 0.3 * fh.max()
        err[servo] = float(np.median(np.abs(fv[keep] / fh[keep] - tan7)))
        if servo:
            assert res.n_ruptured > 0 and res.stop_reason == "delta_max"
            bx = np.asarray(res.breaks["x"])
            assert np.all(np.abs(bx - 0.5 * g.width) <= g.w_i + spec.particles.r.max())
            # the plates' F_h acts on the groove faces: between the groove bottom and the top face
            pp = spec.particles
            y0 = float(np.min(pp.y - pp.r))
            plate_y = pp.y[np.concatenate([spec.left, spec.right])] - y0
            yl = res.y_load[fh > 0.3 * fh.max()]
            assert res.y_load.shape == fh.shape and np.all(np.isfinite(yl))
            assert np.all((yl >= plate_y.min() - 1e-12) & (yl <= plate_y.max() + 1e-12))
            # the support's resisting moment is recorded beside it, finite, and small against F_h y_load
            # on this specimen (measured 3 % at thesis scale)
            ms = res.m_support[fh > 0.3 * fh.max()]
            assert res.m_support.shape == fh.shape and np.all(np.isfinite(ms))
            assert np.all(np.abs(ms) < 0.5 * fh[fh > 0.3 * fh.max()] * yl)
            # each plate's vertical force is recorded; the servo drives their mean
            assert res.force_v_plates.shape == (fh.size, 2)
            np.testing.assert_allclose(res.force_v_plates.mean(1), fv, rtol=1e-12, atol=1e-12)
    # tiny specimen: the plate forces carry dynamic noise; the median error is what the servo controls
    # (measured 0.024 with the servo, 0.42 without)
    assert err[True] < 0.05 and err[True] < 0.1 * err[False], err


def test_opening_rule_ends_a_run_on_the_softening_branch(packing):
    """stop_opening_factor: the run ends once delta_h reaches k x the opening at F_h,max, after a
    rupture (a frictional-plate WST opens like a hinge and its F_h decays too slowly for the force rule)."""
    g = InterfaceGeometry(**GEOM)
    weak = W.CohesiveMaterial(1e6, 1.0, 1.4e4, 1.4e4, 1.0)
    spec = build_wst_interface(packing.particles, g)
    res = W.run_cohesive(spec, AC, weak, v_h=0.02, record_every=50, stop_opening_factor=1.5, delta_max=1e-3,
                         progress=False, **SIZED)
    assert res.stop_reason == "opening" and res.n_ruptured > 0
    d_peak = res.delta_h[int(np.argmax(res.force_h))]
    assert 1.5 * d_peak <= res.delta_h[-1] < 1.5 * d_peak + 2e-6  # one record of 50 steps at 20 mm/s: < 2 um
    assert res.force_h[-1] > 0.02 * res.f_max  # ended by the window, not by the force rule
    with pytest.raises(Exception, match="stop_opening_factor"):
        W.run_cohesive(spec, AC, weak, stop_opening_factor=1.0, progress=False)
    # the window's force condition: the same run goes on until F_h has also fallen to 30 % of its peak
    f_w = 0.3
    assert res.force_h[-1] > f_w * res.f_max  # (so that the condition has something to do here)
    longer = W.run_cohesive(spec, AC, weak, v_h=0.02, record_every=50, stop_opening_factor=1.5,
                            window_force_fraction=f_w, delta_max=1e-3, progress=False, **SIZED)
    assert longer.stop_reason == "opening"
    assert longer.force_h[-1] <= f_w * longer.f_max < longer.force_h[-2]  # ends at the first record below
    n = res.step.size  # bit-identical up to where the shorter window ended
    np.testing.assert_array_equal(longer.force_h[:n], res.force_h)
    for bad, match in ((1.2, "window_force_fraction"), (0.01, "stop_fraction")):
        with pytest.raises(Exception, match=match):
            W.run_cohesive(spec, AC, weak, stop_opening_factor=1.5, window_force_fraction=bad, progress=False)
    with pytest.raises(Exception, match="stop_opening_factor too"):
        W.run_cohesive(spec, AC, weak, window_force_fraction=0.5, progress=False)


def _half_motion(x0, y0, ux, uy, sel):
    """Least-squares rigid motion (tx, ty, theta) of the particles ``sel`` about their centroid."""
    xm, ym = x0[sel].mean(), y0[sel].mean()
    n = int(sel.sum())
    a = np.vstack([np.column_stack([np.ones(n), np.zeros(n), -(y0[sel] - ym)]),
                   np.column_stack([np.zeros(n), np.ones(n), x0[sel] - xm])])
    sol, *_ = np.linalg.lstsq(a, np.concatenate([ux[sel], uy[sel]]), rcond=None)
    return sol, ym


def test_frictional_plates_let_the_halves_rotate(packing):
    """Loading plates (4.4.2.2): frictional plates (not bonded, as PFC walls) let each half rotate, so the
    interface opens like a hinge (wide at the tip, closed near the bottom, as in the IM of 4.4.3);
    bonded rigid plates clamp the halves' rotation and the soft interface opens almost uniformly."""
    opening = {}
    for pc in ("frictional", "bonded"):
        g = InterfaceGeometry(**GEOM, plate_contact=pc)
        spec = build_wst_interface(packing.particles, g)
        p = spec.particles
        plate = np.zeros(p.n, bool)
        plate[spec.left] = plate[spec.right] = True
        ci, cj = spec.pairs
        assert np.any(plate[ci] ^ plate[cj]) == (pc == "bonded")  # frictional: no plate-specimen bond
        x0, y0 = p.x.copy(), p.y.copy()
        # frictional: the default servo gain; bonded: the fixed sum of its campaigns
        res = W.run_cohesive(spec, AC, ITF, v_h=0.01, record_every=50, delta_max=8e-6, progress=False,
                             servo_k="active" if pc == "frictional" else "sum")
        q = res.particles
        ux, uy = q.x - x0, q.y - y0
        xc = 0.5 * g.width
        halves = [(x0 < xc - g.w_i) & ~plate & (p.material == 0), (x0 > xc + g.w_i) & ~plate & (p.material == 0)]
        (txl, _, thl), yl = _half_motion(x0, y0, ux, uy, halves[0])
        (txr, _, thr), yr = _half_motion(x0, y0, ux, uy, halves[1])
        y_tip, y_bot = g.height - g.crack_length, float(np.min(p.y - p.r))

        def gap(y):  # horizontal opening of the interface at height y (rigid halves) [m]
            return (txr - thr * (y - yr)) - (txl - thl * (y - yl))

        opening[pc] = (gap(y_bot), gap(y_tip))
        assert res.n_ruptured == 0 and gap(y_tip) > 0
    fb, ft = opening["frictional"]
    bb, bt = opening["bonded"]
    assert fb < 0.25 * ft, opening   # hinge: the bottom of the interface barely opens (or closes)
    assert bb > 0.5 * bt, opening    # clamped: nearly uniform opening


def test_hinged_plates_pass_a_force_and_no_couple(packing):
    """plate_rotation "free": each plate turns rigidly about its pivot (its centroid) so that the specimen's
    forces on it have no moment about the pivot, a hinge as the IM's point load (eq 4.20-4.22); a held
    plate (the thesis's walls) carries a couple against the rotating half and so stiffens the test."""
    g = InterfaceGeometry(**GEOM)
    out = {}
    for rot in ("held", "free"):
        spec = build_wst_interface(packing.particles, g)
        p = spec.particles
        x0, y0 = p.x[spec.left].copy(), p.y[spec.left].copy()
        gap0 = p.x[spec.right].mean() - x0.mean()
        res = W.run_cohesive(spec, AC, ITF, v_h=0.01, record_every=50, delta_max=8e-5, progress=False,
                             plate_rotation=rot)
        q = res.particles
        fh = res.force_h
        on = fh > 0.3 * fh.max()
        lever = fh[on] * (res.pivot[on, 0, 1] - float(np.min(p.y - p.r)))  # F_h x the pivot's height [N m]
        couple = np.abs(res.plate_moment[on]).max(axis=1)
        out[rot] = (res, couple / lever)
        # the plate moves rigidly: its particles keep their distances (to rounding)
        d0 = np.hypot(x0[:, None] - x0[None], y0[:, None] - y0[None])
        d1 = np.hypot(q.x[spec.left][:, None] - q.x[spec.left][None], q.y[spec.left][:, None] - q.y[spec.left][None])
        assert np.abs(d1 - d0).max() < 1e-15
        # delta_h is the opening of the pivots (the centroids; the last record's extras may come a step late)
        np.testing.assert_allclose(res.delta_h[-1], res.pivot[-1, 1, 0] - res.pivot[-1, 0, 0] - gap0,
                                   rtol=0, atol=2.5 * 0.01 * res.dt)
    held, free = out["held"], out["free"]
    assert np.all(held[0].plate_theta == 0.0)
    th = free[0].plate_theta[-1]
    assert th[0] > 0 > th[1]  # each plate turns with its half: the left one counter-clockwise
    # the hinge's moment about its pivot is servo noise (measured < 1 %); the held plate's couple is not
    assert free[1].max() < 0.03 and held[1].max() > 0.05, (free[1].max(), held[1].max())
    # without the couple the specimen opens more easily: lower F_h at the same opening
    assert np.interp(6e-5, free[0].delta_h, free[0].force_h) < 0.9 * np.interp(6e-5, held[0].delta_h,
                                                                               held[0].force_h)
    from dem.errors import ConfigError

    spec = build_wst_interface(packing.particles, g)
    with pytest.raises(ConfigError, match="plate_rotation = 'loose'"):
        W.run_cohesive(spec, AC, ITF, plate_rotation="loose", progress=False)
    with pytest.raises(ConfigError, match="for the WST"):
        W.run_cohesive(build_dtt(packing.particles, g), AC, ITF, test="dtt", plate_rotation="free", progress=False)


def test_plate_rotational_stiffness_of_one_contact():
    """k_rot = kn (n . u)^2 + ks (s . u)^2, u = e_z x (c - P): a plate particle at the origin (r = 1) touching
    a specimen particle at (2, 0); contact point (1, 0). Pivot (0, -1): u = (-1, 1), k = kn + ks; pivot at
    the contact point: 0; a law (a) contact in tension carries nothing."""
    from dem.laws import COHESIVE, LINEAR

    plate = np.array([1, 0], np.int8)
    x, y, r = np.array([0.0, 2.0]), np.array([0.0, 0.0]), np.array([1.0, 1.0])
    ci, cj = np.array([0]), np.array([1])
    kn, ks = np.array([3.0]), np.array([2.0])

    def k(px, py, law=COHESIVE, fn=0.0):
        return W._plates_rotational_stiffness_kernel(plate, np.array([px, 0.0]), np.array([py, 0.0]), ci, cj,
                                                     np.array([law], np.int8), kn, ks, np.array([fn]), x, y, r,
                                                     np.int8(LINEAR))
    assert k(0.0, -1.0) == (5.0, 0.0)
    assert k(1.0, 0.0) == (0.0, 0.0)
    assert k(0.0, 0.0)[0] == pytest.approx(2.0)  # u = (0, 1): pure shear lever
    assert k(0.0, -1.0, law=LINEAR, fn=1.0) == (0.0, 0.0) and k(0.0, -1.0, law=LINEAR, fn=-1.0) == (5.0, 0.0)


def test_released_energy_trapezoid():
    d = np.array([1.0, 2.0, 3.0])
    f = np.array([2.0, 2.0, 0.0])
    # from the origin: 0.5*2*1 + 2*1 + 0.5*2*1
    assert W.released_energy(d, f) == pytest.approx(4.0)


def test_bad_input_names_the_key(packing):
    with pytest.raises(Exception, match="crack_length"):
        build_wst_interface(packing.particles, InterfaceGeometry(**{**GEOM, "crack_length": 0.004}))
    with pytest.raises(Exception, match="sigma_n"):
        W.CohesiveMaterial(1e9, 1.0, -1.0, 1.0, 1.0).validate("ac")
    from dem.errors import ConfigError

    spec = build_wst_interface(packing.particles, InterfaceGeometry(**GEOM))
    with pytest.raises(ConfigError, match="beta_visc = -0.1"):
        W.run_cohesive(spec, AC, ITF, beta_visc=-0.1, progress=False)


def test_contact_dashpots_reach_the_solver(packing, monkeypatch):
    """beta_visc (thesis eq 3.1-3.2; the workflow's engine.beta_visc) is the solver's dashpot ratio, beside
    the local damping alpha; the dashpot kernel itself is tested in test_explicit / test_kernel_reference."""
    seen = {}
    real = W.Simulation

    def spy(*args, **kwargs):
        seen.update(alpha=kwargs.get("alpha"), beta_visc=kwargs.get("beta_visc"))
        return real(*args, **kwargs)

    monkeypatch.setattr(W, "Simulation", spy)
    spec = build_wst_interface(packing.particles, InterfaceGeometry(**GEOM))
    with pytest.raises(RuntimeError, match="no complete rupture"):
        W.run_cohesive(spec, AC, ITF, beta_visc=0.003, max_steps=20, progress=False)
    assert seen == {"alpha": 0.7, "beta_visc": 0.003}


def _curve_file(path, d, f, **attrs):
    import xarray as xr

    from dem.io import write_netcdf

    base = {"H": 0.22, "a": 0.056, "w_i": 0.002, "t": 1.0, "W": 0.2, "ligament": 0.164}
    write_netcdf(xr.Dataset({"F_h": ("step", f), "delta_h": ("step", d), "F_v": ("step", 0.1228 * f)},
                            attrs={**base, **attrs}), path)
    return str(path)


def test_mean_curve_and_rate_change(tmp_path):
    from dem.analysis.wst_cohesive import mean_curve, rate_change
    from dem.analysis.wst_cohesive import read_curve as _read_curve

    d = np.linspace(1e-5, 1e-3, 50)
    f = 500.0 * np.sin(np.pi * d / 1e-3) + 1.0
    a = _read_curve(_curve_file(tmp_path / "a.nc", d, f))
    b = _read_curve(_curve_file(tmp_path / "b.nc", d, 1.1 * f))
    grid, fh, _, each = mean_curve([a, b])
    np.testing.assert_allclose(fh, 1.05 * np.interp(grid, np.r_[0, d], np.r_[0, f]), rtol=1e-12)
    assert rate_change(a, a) == 0.0
    assert rate_change(a, b) == pytest.approx(0.1 * f.max() / (1.1 * f.max()), rel=1e-3)
    # a run that ended while still carrying load (a window) ends the mean's grid; a complete rupture
    # counts as F = 0 beyond its end
    short = _read_curve(_curve_file(tmp_path / "c.nc", d[:30], f[:30], stop_reason="opening"))
    grid, fh, _, _ = mean_curve([a, short])
    assert grid[-1] == pytest.approx(d[29])
    np.testing.assert_allclose(fh, np.interp(grid, np.r_[0, d], np.r_[0, f]), rtol=1e-12)
    broken = _read_curve(_curve_file(tmp_path / "e.nc", d[:30], f[:30], stop_reason="force"))
    grid, fh, _, _ = mean_curve([a, broken])
    assert grid[-1] == pytest.approx(d[-1]) and fh[-1] == pytest.approx(0.5 * f[-1])


def test_table_slopes_from_im_fits(tmp_path):
    """Slopes through the origin of the IM outputs against the DEM inputs (Tables 4.1-4.3)."""
    import argparse
    import json

    from dem.commands.wst_interface_metrics import table_main

    d = np.linspace(1e-5, 1e-3, 20)
    f = np.ones_like(d)
    points = []
    for k, (name, e, s, g) in enumerate([("E", 8e5, 1.4e4, 5.5), ("E", 8e6, 1.4e4, 5.5), ("Sigma", 8e5, 6e3, 5.5),
                                         ("Sigma", 8e5, 2.2e4, 5.5), ("G", 8e5, 1.4e4, 1.0),
                                         ("G", 8e5, 1.4e4, 20.0)]):
        mean = _curve_file(tmp_path / f"m{k}.nc", d, f, int_E=e, int_sigma=s, int_g_c=g)
        fit = tmp_path / f"f{k}.json"
        fit.write_text(json.dumps({"E_i_over_w_i": e / 0.002, "Sigma_i": 1.16 * s, "G_i": 1.15 * g}))
        points.append(f"{name}={mean}={fit}")
    # Table 4.4: two bands, the stiffness inversely proportional to the thickness, Sigma_i and G_i falling
    for k, (w_i, s_i, g_i) in enumerate([(0.008, 1.42e4, 5.59), (0.002, 1.62e4, 6.5)]):
        mean = _curve_file(tmp_path / f"w{k}.nc", d, f, int_E=1e6, int_sigma=1.4e4, int_g_c=5.5, w_i=w_i)
        fit = tmp_path / f"fw{k}.json"
        fit.write_text(json.dumps({"E_i_over_w_i": 1e6 / w_i, "Sigma_i": s_i, "G_i": g_i}))
        points.append(f"w={mean}={fit}")
    args = argparse.Namespace(points=points, dtt=[], dtt_reference=None, outdir=str(tmp_path / "out"),
                              metrics=str(tmp_path / "m.json"))
    assert table_main(args) == 0
    m = json.loads((tmp_path / "m.json").read_text())
    assert m["wst_int.Ei_slope"] == pytest.approx(1.0)
    assert m["wst_int.Sigma_slope"] == pytest.approx(1.16)
    assert m["wst_int.G_slope"] == pytest.approx(1.15)
    assert (tmp_path / "out" / "table4_2.csv").read_text().count("\n") == 3
    assert m["wst_int.stiffness_vs_inverse_thickness"] == pytest.approx(1.0)
    assert m["wst_int.G_change_thin_to_thick"] == pytest.approx(5.59 / 6.5 - 1.0)
    assert m["wst_int.Sigma_change_thin_to_thick"] == pytest.approx(1.42 / 1.62 - 1.0)


def test_size_check_groups_one_nominal_radius_across_seeds():
    """Seeds of one nominal radius shrink by slightly different amounts (4 mm -> 3.92-3.94 mm): they form
    one group of the size check, distinct sizes stay apart."""
    from dem.analysis.wst_cohesive import group_by_radius

    radii = [0.00394, 0.00099, 0.00392, 0.00197, 0.00393, 0.00098, 0.00295]
    groups = group_by_radius(radii, float)
    assert [len(g) for g in groups.values()] == [2, 1, 1, 3]
    assert sorted(groups[max(groups)]) == [0.00392, 0.00393, 0.00394]
    assert abs(max(groups) - 0.00393) < 1e-12


def test_plate_vertical_stiffness_counts_the_load_carrying_contacts():
    """The gain of eq 4.15 with servo_k = "active" (PFC's wall servo: the stiffness of the plate's current
    contacts): sum of kn n_y^2 + ks n_x^2 over the plate's bonded contacts and its law (a) contacts in
    compression; contacts inside the plate, or open law (a) contacts, carry nothing."""
    from types import SimpleNamespace

    from dem.laws import COHESIVE, LINEAR

    # particle 0, 1: the plate; 2 below 0 (vertical contact), 3 at 30 deg from 1, 4 beside 1 (open)
    s3 = math.sqrt(3.0)
    p = SimpleNamespace(x=np.array([0.0, 1.0, 0.0, 1.0 + s3, 2.0]), y=np.array([0.0, 0.0, -2.0, -1.0, 0.0]))
    c = SimpleNamespace(i=np.array([0, 0, 1, 1]), j=np.array([1, 2, 3, 4]),
                        law=np.array([COHESIVE, LINEAR, COHESIVE, LINEAR], np.int8),
                        fn=np.array([0.0, -5.0, 0.0, 0.0]), kn=np.array([7.0, 3.0, 2.0, 9.0]),
                        ks=np.array([7.0, 1.0, 4.0, 9.0]))
    inside = np.array([True, True, False, False, False])
    k = W._plate_vertical_stiffness(SimpleNamespace(c=c, p=p), inside)
    # contact 0-2: vertical normal -> kn = 3; contact 1-3 at 30 deg: kn sin^2 + ks cos^2 = 2/4 + 4 * 3/4
    assert k == pytest.approx(3.0 + 0.5 + 3.0, rel=1e-14)
    c.fn[1] = 0.0  # the law (a) contact opens: only the bond remains
    assert W._plate_vertical_stiffness(SimpleNamespace(c=c, p=p), inside) == pytest.approx(3.5, rel=1e-14)
    # the compiled pass against the NumPy reference on a random network
    rng = np.random.default_rng(3)
    n, m = 60, 300
    p = SimpleNamespace(x=rng.random(n), y=rng.random(n))
    i = rng.integers(0, n, m)
    j = (i + 1 + rng.integers(0, n - 1, m)) % n
    c = SimpleNamespace(i=i, j=j, law=rng.choice(np.array([COHESIVE, LINEAR], np.int8), m),
                        fn=rng.normal(size=m), kn=rng.random(m), ks=rng.random(m))
    inside = rng.random(n) < 0.3
    sim = SimpleNamespace(c=c, p=p)
    assert W._plate_vertical_stiffness(sim, inside) == pytest.approx(
        W._plate_vertical_stiffness_reference(sim, inside), rel=1e-12)
    # both plates in one pass (the servo's): each plate as the NumPy reference, and bit-equal to its own pass
    right = ~inside & (rng.random(n) < 0.4)
    plate = inside.astype(np.int8) + 2 * right.astype(np.int8)
    kl, kr = W._plates_vertical_stiffness_kernel(plate, c.i, c.j, c.law, c.kn, c.ks, c.fn, p.x, p.y,
                                                 np.int8(LINEAR))
    assert kl == pytest.approx(W._plate_vertical_stiffness_reference(sim, inside), rel=1e-12)
    assert kr == pytest.approx(W._plate_vertical_stiffness_reference(sim, right), rel=1e-12)
    assert kl == W._plate_vertical_stiffness(sim, inside) and kr == W._plate_vertical_stiffness(sim, right)


def test_ac_contact_of_another_energy_width_is_refused(tmp_path):
    """A calibration made with one reading of eq 4.13 must not be used with the other (G_c off by 2)."""
    import argparse
    import json

    from dem.commands.wst_cohesive import _ac_material, add_run_arguments
    from dem.errors import ConfigError

    path = tmp_path / "ac.json"
    path.write_text(json.dumps({"e_cmod": 2e10, "k_ratio": 4.5, "sigma_n": 4e6, "sigma_s": 4e6, "g_c": 100.0,
                                "energy_width": "radius"}))
    p = argparse.ArgumentParser()
    add_run_arguments(p)
    same = p.parse_args(["--packing", "x.h5", "--out", "y.nc", "--ac-contact", str(path), "--energy-width", "radius"])
    assert _ac_material(same).g_c == 100.0
    other = p.parse_args(["--packing", "x.h5", "--out", "y.nc", "--ac-contact", str(path)])  # the default
    with pytest.raises(ConfigError, match="energy_width = 'radius'.*--energy-width 'diameter'"):
        _ac_material(other)
    # the friction after rupture (--mu) reaches the AC material, --int-mu the band's only; a negative one is
    # refused by name
    from dem.commands.wst_cohesive import _interface_material

    args = p.parse_args(["--packing", "x.h5", "--out", "y.nc", "--ac-contact", str(path), "--mu", "0.3",
                         "--energy-width", "radius", "--int-mu", "0.0", "--int-E", "8e5", "--int-sigma", "1.4e4", "--int-g-c", "5.5",
                         "--thesis-fit"])
    assert _ac_material(args).mu == 0.3 and _interface_material(args)[0].mu == 0.0
    args.int_mu = None
    assert _interface_material(args)[0].mu == 0.3
    args.mu = -0.1
    with pytest.raises(ConfigError, match="ac.mu = -0.1"):
        _ac_material(args).validate("ac")


def test_checks_read_rate_and_size(tmp_path):
    """wst-cohesive-checks: the rate row is the largest change of F_h between the two slowest rates over
    the peak; the energy change between them, the spread of G_IC over the radii and G_IC / G_c follow."""
    import json

    import xarray as xr

    from dem.cli import main

    d = np.linspace(0.0, 1e-4, 50)
    shape = d / 1e-5 * np.exp(1.0 - d / 1e-5)  # peak 1 at 10 um

    def curve(name, v_h, scale, g_ic, r_mean):
        path = tmp_path / f"{name}.nc"
        xr.Dataset({"F_h": ("step", 1000.0 * scale * shape), "delta_h": ("step", d)},
                   attrs={"v_h": v_h, "n_steps": 10, "G_IC": g_ic, "r_mean": r_mean, "ac_g_c": 0.3,
                          "fv_over_fh_min": 0.12, "fv_over_fh_max": 0.125}).to_netcdf(path, engine="h5netcdf")
        return str(path)

    rate = [curve("v10", 0.01, 1.2, 0.3, 0.002), curve("v1", 0.001, 1.03, 0.2, 0.002),
            curve("v05", 0.0005, 1.0, 0.19, 0.002)]
    size = [curve("r1", 0.001, 1.0, 0.24, 0.001), curve("r2a", 0.001, 1.0, 0.18, 0.002),
            curve("r2b", 0.001, 1.0, 0.2, 0.00201)]
    out, metrics = tmp_path / "checks.json", tmp_path / "m.json"
    assert main(["wst-cohesive-checks", "--rate", *rate, "--size", *size, "--out", str(out),
                 "--metrics", str(metrics)]) == 0
    m = json.loads(metrics.read_text())
    assert m["wst_coh.rate_converged"] == pytest.approx(0.03 / 1.03, rel=1e-6)
    assert m["wst_coh.rate_change_GIC"] == pytest.approx(0.01 / 0.19)
    assert m["wst_coh.size_spread_GIC"] == pytest.approx((0.24 - 0.19) / 0.215)
    assert m["wst_coh.GIC_over_Gc_prelim"] == pytest.approx(0.215 / 0.3)


def test_support_moment_of_a_symmetric_opening():
    """support_moment: the two halves' contributions add for a mirror-symmetric field (f_y equal on mirror
    particles) and cancel for a rigid-body tilt (f_y antisymmetric)."""
    from types import SimpleNamespace

    x = np.array([0.096, 0.099, 0.101, 0.104])  # plane at 0.1 m
    idx = np.arange(4)
    sim = SimpleNamespace(groups={"support": SimpleNamespace(index=idx)}, p=SimpleNamespace(x=x),
                          force=np.zeros((4, 3)))
    sim.force[:, 1] = [-2.0, 1.0, 1.0, -2.0]  # symmetric: the outer particles pushed down, the inner pulled
    expected = 0.5 * ((-0.004 * -2.0 + -0.001 * 1.0) - (0.001 * 1.0 + 0.004 * -2.0))
    assert W.support_moment(sim, "support", 0.1) == pytest.approx(expected) and expected > 0
    sim.force[:, 1] = [-2.0, 1.0, -1.0, 2.0]  # antisymmetric
    assert W.support_moment(sim, "support", 0.1) == pytest.approx(0.0, abs=1e-15)


def test_plane_force_profile_balances_the_opening_force(packing):
    """profile_bins: the horizontal force across the crack plane, per bin of height, recorded along the run.
    In a slow DTT with whole-face grips (uniform opening) every bin pulls and the bins add up to F_h (the
    run is quasi-static); in the WST the halves rotate: the bottom of the ligament is compressed, the part
    below the tip pulls (the hinge the interface model of 4.4.3 describes), and the bins still add up to
    F_h once the halves are in motion. Measured on this specimen at 2 mm/s: DTT sum / F_h within 0.3 % after a
    tenth of the peak, WST within 1.1 % from delta_h = 35 um on."""
    g = InterfaceGeometry(**{**GEOM, "crack_length": 0.0})
    spec = build_dtt(packing.particles, g, grip="edges")
    res = W.run_cohesive(spec, AC, ITF, test="dtt", v_h=0.002, record_every=50, delta_max=2e-5, profile_bins=4,
                         progress=False, **SIZED)
    f, fh = res.plane_force, res.force_h
    assert f.shape == (fh.size, 4) and res.plane_count.shape == f.shape and res.plane_edges.size == 5
    assert res.plane_edges[0] == 0.0 and res.plane_edges[-1] == pytest.approx(spec.ligament)
    k = int(np.argmax(fh))
    assert np.all(f[k] > 0) and np.all(res.plane_count[k] > 0)
    late = fh > 0.1 * fh.max()
    np.testing.assert_allclose(f[late].sum(1), fh[late], rtol=0.02)
    spec = build_wst_interface(packing.particles, InterfaceGeometry(**GEOM))
    res = W.run_cohesive(spec, AC, ITF, v_h=0.002, record_every=50, delta_max=4.5e-5, profile_bins=4,
                         progress=False, **SIZED)
    f, fh = res.plane_force, res.force_h
    assert f[-1, 0] < 0 < f[-1, -1]
    late = res.delta_h > 3.5e-5  # before, the halves are still being set in motion (plane sum 0.6-0.95 F_h)
    assert late.sum() > 10
    np.testing.assert_allclose(f[late].sum(1), fh[late], rtol=0.02)
    with pytest.raises(Exception, match="profile_bins"):
        W.run_cohesive(spec, AC, ITF, profile_bins=-1, progress=False)


def test_energy_account_of_an_interface_wst(packing):
    """The solver's accounts close the energy balance: the plates' work (summed step by step) = fracture
    (the contacts' damage) + friction + dashpots + local damping + stored (elastic + kinetic) to the time
    integration's error, with and without local damping and dashpots. The records' trapezoid of the
    work agrees with the step-by-step sum; the interface's fracture energy is positive, never decreases,
    and stays below the U_c of all its contacts."""
    g = InterfaceGeometry(**GEOM)
    weak = W.CohesiveMaterial(1e6, 1.0, 1.4e4, 1.4e4, 1.0)
    out = {}
    for alpha, beta in ((0.0, 0.0), (0.7, 0.0), (0.0, 0.05)):
        spec = build_wst_interface(packing.particles, g)
        res = W.run_cohesive(spec, AC, weak, v_h=0.02, record_every=50, stop_opening_factor=1.5,
                             window_force_fraction=0.3, delta_max=1e-3, alpha=alpha, beta_visc=beta, progress=False,
                             **SIZED)
        e = W.energy_budget(res)
        p = spec.particles
        ci, cj = spec.pairs
        u_c = weak.g_c * p.thickness * np.minimum(p.r[ci], p.r[cj])
        itf = spec.interface_contact
        assert res.n_ruptured > 0
        assert 0.0 < e["fracture_interface"] <= u_c[itf].sum()
        assert e["fracture_ac"] == 0.0  # the AC stays intact
        assert np.all(np.diff(res.fracture_energy[:, 1]) >= 0.0)  # damage never heals
        # measured residual -0.6 %, -0.1 %, -0.2 % of the work; before the friction account, "other"
        # (work - fracture - stored) was 4.7 % of it without damping
        assert abs(e["residual"]) < 0.01 * e["boundary_work"]
        assert e["boundary_work"] == pytest.approx(e["work"], rel=0.03)  # measured 1.5 % apart without damping
        assert e["friction"] > 0.0  # the ruptured contacts and the plates slide
        # the band opens in tension, one mode: each ruptured contact dissipated its U_c (measured 0.01 %
        # apart), and the damaged ones that hold dissipated the rest
        assert e["fracture_ruptured_interface"] == pytest.approx(e["u_c_ruptured_interface"], rel=0.01)
        assert e["fracture_holding_interface"] > 0.0
        assert e["fracture_ruptured_interface"] + e["fracture_holding_interface"] == pytest.approx(
            e["fracture_interface"], rel=1e-12)
        out[(alpha, beta)] = e
    assert out[(0.0, 0.0)]["damping"] == out[(0.0, 0.0)]["dashpot"] == 0.0
    assert out[(0.7, 0.0)]["damping"] > 0.3 * out[(0.7, 0.0)]["boundary_work"]  # measured 49 % at 20 mm/s
    assert out[(0.0, 0.05)]["dashpot"] > 0.0 and out[(0.0, 0.05)]["damping"] == 0.0


def test_plate_friction_is_its_own_key(packing):
    """plate_mu: the contacts between the loading plates and the specimen take it, every other contact
    keeps the materials' mu; the default is 0 (the thesis's PFC walls), None gives the plates the AC's mu."""
    from dem.laws import LINEAR

    g = InterfaceGeometry(**GEOM)
    weak = W.CohesiveMaterial(1e6, 1.0, 1.4e4, 1.4e4, 1.0, mu=0.5)
    kw = dict(v_h=0.02, record_every=50, delta_max=2e-5, progress=False)
    spec = build_wst_interface(packing.particles, g)
    x0, material0 = spec.particles.x.copy(), spec.particles.material.copy()
    base = W.run_cohesive(spec, AC, weak, plate_mu=None, **kw)
    free = W.run_cohesive(spec, AC, weak, **kw)
    # a run moves and re-labels a copy: the specimen is left as built, so it can be run again from its start
    np.testing.assert_array_equal(spec.particles.x, x0)
    np.testing.assert_array_equal(spec.particles.material, material0)
    assert not np.array_equal(free.particles.x, x0)
    assert base.plate_mu == 0.5 and free.plate_mu == 0.0
    p = free.particles
    plate = np.zeros(p.n, bool)
    plate[spec.left] = True
    plate[spec.right] = True
    assert np.all(p.material[plate] == 2) and not np.any(p.material[~plate] == 2)
    same = W.run_cohesive(spec, AC, weak, plate_mu=0.5, **kw)  # the AC's mu given explicitly
    np.testing.assert_array_equal(same.force_h, base.force_h)
    assert not np.array_equal(free.force_h, base.force_h)  # the plates slide without friction
    with pytest.raises(Exception, match="plate_mu"):
        W.run_cohesive(build_wst_interface(packing.particles, g), AC, weak, plate_mu=-1.0, progress=False)


@pytest.mark.parametrize("kw", [dict(servo_every=1, delta_max=6e-5),
                                dict(servo_every=3, servo_k="contact", delta_max=6e-5),
                                dict(servo_every=1, stop_opening_factor=1.5, delta_max=1e-3)])
def test_compiled_servo_is_the_python_servo(packing, kw):
    """The held plates' ramp and eq 4.15 compiled inside the chunks of steps (the default) give the run of
    the Python servo after every step, bit for bit: curves, energy records, breaks, where and why the run
    ends, the final state."""
    spec = build_wst_interface(packing.particles, InterfaceGeometry(**GEOM))
    weak = W.CohesiveMaterial(1e6, 1.0, 1.4e4, 1.4e4, 1.0)
    common = dict(v_h=0.02, record_every=50, progress=False, **SIZED, **kw)
    ref = W.run_cohesive(spec, AC, weak, servo_in_kernel=False, **common)
    fast = W.run_cohesive(spec, AC, weak, **common)
    assert ref.n_steps == fast.n_steps and ref.stop_reason == fast.stop_reason
    assert ref.n_ruptured > 0 or kw["delta_max"] < 1e-4
    for name in ("step", "delta_h", "force_h", "force_v", "uy_plates", "force_v_plates", "fracture_energy",
                 "stored_energy", "y_load", "m_support", "plate_moment"):
        np.testing.assert_array_equal(getattr(fast, name), getattr(ref, name), err_msg=name)
    assert fast.breaks == ref.breaks
    for name in ("x", "y", "vx", "vy", "omega"):
        np.testing.assert_array_equal(getattr(fast.particles, name), getattr(ref.particles, name), err_msg=name)


def test_the_wedge_angle_option_is_the_servo_constant():
    """--wedge-angle-deg defaults to twice WEDGE_HALF_ANGLE (14 deg, eq 4.15) and its half is that constant
    exactly; the IM's default wedge is the same angle; a flat or reflex wedge is refused by name."""
    import argparse
    import math

    from dem.analysis.interface_model import DEFAULT_WEDGE_ANGLE
    from dem.commands.wst_cohesive import add_run_arguments, run_main
    from dem.errors import ConfigError

    p = argparse.ArgumentParser()
    add_run_arguments(p)
    args = p.parse_args(["--packing", "x.h5", "--out", "y.nc"])
    assert args.wedge_angle_deg == 14.0 and 0.5 * math.radians(args.wedge_angle_deg) == W.WEDGE_HALF_ANGLE
    assert DEFAULT_WEDGE_ANGLE == 2.0 * W.WEDGE_HALF_ANGLE == math.radians(14.0)
    for bad in ("0", "180"):
        with pytest.raises(ConfigError, match=f"--wedge-angle-deg = {float(bad)!r}"):
            run_main(p.parse_args(["--packing", "x.h5", "--out", "y.nc", "--wedge-angle-deg", bad]))
