"""Wedge-splitting specimen and brittle test (thesis 3.6)."""
import numpy as np
import pytest

from dem.bonding import make_bonds
from dem.errors import ConfigError
from dem.experiments.wst import run_brittle_wst
from dem.packing import generate_packing
from dem.specimens.wst import WSTGeometry, build_wst

L, R = 0.06, 0.0015
GEOM = WSTGeometry(width=L, height=L, groove_width=0.009, groove_depth=0.012, support_width=0.008)
LAW = dict(e_cmod=20e9, k_ratio=3.5, fn_max=6e3, fs_max=6e3)


@pytest.fixture(scope="module")
def packing():
    return generate_packing(L, L, R, 2, progress=False)


def test_specimen_geometry(packing):
    p = packing.particles
    bonds = make_bonds(p, 20e9, 3.5, fn_max=6e3, fs_max=6e3)
    s = build_wst(p, bonds, GEOM, 0.5)
    q = s.particles
    xc = 0.5 * L
    # the groove is empty, the plates sit on either side of it, the support under the ligament
    assert not np.any((np.abs(q.x - xc) < 0.5 * GEOM.groove_width) & (q.y > L - GEOM.groove_depth))
    assert np.all(q.x[s.left] < xc) and np.all(q.x[s.right] > xc)
    assert np.all(np.abs(q.x[s.support] - xc) <= 0.5 * GEOM.support_width)
    assert s.a == pytest.approx(0.5 * s.b) and s.n_cut > 0
    # no surviving bond crosses the starter crack
    i, j = s.contacts.i, s.contacts.j
    yc_low = s.load_line - s.a
    sides = (q.x[i] - xc) * (q.x[j] - xc) < 0
    t = (xc - q.x[i]) / np.where(q.x[j] != q.x[i], q.x[j] - q.x[i], 1.0)
    y_cross = q.y[i] + t * (q.y[j] - q.y[i])
    assert not np.any(sides & (y_cross > yc_low + 1e-12) & (y_cross < L))
    with pytest.raises(ConfigError, match="a_over_b"):
        build_wst(p, bonds, GEOM, 0.02)
    with pytest.raises(ConfigError, match="beta_visc"):
        run_brittle_wst(p, GEOM, 0.5, **LAW, beta_visc=-0.5, progress=False)
    # load-line loading (default): short groups around y = H - groove_depth/2; the rigid groove-face
    # variant spans the whole groove depth
    half = 0.5 * 6.0 * q.r.mean()
    for grp in (s.left, s.right):
        assert np.all(np.abs(q.y[grp] - (L - 0.5 * GEOM.groove_depth)) <= half + 1e-12)
    assert s.load_line == pytest.approx(L - 0.5 * GEOM.groove_depth, abs=R)
    from dataclasses import replace

    face = build_wst(p, bonds, replace(GEOM, loading="groove_face"), 0.5)
    assert face.left.size > s.left.size
    assert np.ptp(face.particles.y[face.left]) > 0.6 * GEOM.groove_depth
    with pytest.raises(ConfigError, match="wst.loading"):
        build_wst(p, bonds, replace(GEOM, loading="wedge"), 0.5)
    with pytest.raises(ConfigError, match="load_line_depth"):
        build_wst(p, bonds, replace(GEOM, load_line_depth=2 * GEOM.groove_depth), 0.5)


def test_brittle_split_breaks_the_ligament(packing):
    res = run_brittle_wst(packing.particles, GEOM, 0.5, v_h=0.02, progress=False, **LAW)
    assert res.f_max > 0 and res.force_h[-1] < 0.2 * res.f_max + 1e-9
    bx = np.asarray(res.breaks["x"])
    by = np.asarray(res.breaks["y"])
    assert bx.size > 3
    # the crack runs down the ligament: most breaks below the load line, near the centre line (a few
    # bonds also break at the corners of the rigid plates in so small a specimen)
    assert np.median(np.abs(bx - 0.5 * L)) < 4 * R
    assert np.mean(by < res.load_line) >= 0.6
    # the elastic part of F_h(delta_h) is linear and positive: a straight line through the rise from
    # 0.25 F_max to the peak (past the plates' start-up transient of the first records; elastic waves of
    # the small specimen ride on it) leaves an rms residual below 2 % of F_max (measured 0.9 %, 14 records)
    f, d = np.asarray(res.force_h), np.asarray(res.delta_h)
    k = np.argmax(f)
    assert np.all(f[1:k + 1] > 0)
    rise = (np.arange(f.size) <= k) & (f >= 0.25 * res.f_max)
    slope, icpt = np.polyfit(d[rise], f[rise], 1)
    rms = np.sqrt(np.mean((f[rise] - slope * d[rise] - icpt) ** 2))
    assert np.count_nonzero(rise) >= 8 and slope > 0 and rms < 0.02 * res.f_max
