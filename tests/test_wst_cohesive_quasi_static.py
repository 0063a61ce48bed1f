"""The cohesive WST by the sequentially linear solver (dem.experiments.wst_cohesive_quasi_static) and its
saw-tooth (dem.laws.sawtooth): load ratio, energy identities, plate contacts, unsupported options."""
import math

import numpy as np
import pytest

from dem.errors import ConfigError
from dem.experiments.wst_cohesive import WEDGE_HALF_ANGLE, CohesiveMaterial
from dem.experiments.wst_cohesive_quasi_static import run_cohesive_quasi_static
from dem.laws import COHESIVE
from dem.solver.sequentially_linear import SequentiallyLinear
from dem.state import Contacts, Particles

AC = CohesiveMaterial(1e10, 4.5, 5e4, 5e4, 0.3, 0.5)   # the 4.3.2 contact values (config wst_cohesive.material)


def _lattice(width, height, r):
    """Particles of a triangular lattice of equal disks of radius r [m] filling width x height [m]."""
    xs, ys = [], []
    for row in range(int(height / (math.sqrt(3) * r)) + 1):
        y = r + row * math.sqrt(3) * r
        if y > height - r + 1e-12:
            break
        x = r + (row % 2) * r
        while x <= width - r + 1e-12:
            xs.append(x)
            ys.append(y)
            x += 2 * r
    return Particles(x=xs, y=ys, r=np.full(len(xs), r))


@pytest.fixture(scope="module")
def small_wst():
    """A 40 mm square WST on a triangular lattice of 2 mm disks (a = 14 mm, groove 8 x 8 mm), to rupture."""
    from dem.specimens.wst_interface import InterfaceGeometry, build_wst_interface

    p = _lattice(0.04, 0.04, 0.002)
    g = InterfaceGeometry(width=0.04, height=0.04, crack_length=0.014, w_i=0.0, groove_width=0.008,
                          groove_depth=0.008)
    spec = build_wst_interface(p, g)
    return spec, run_cohesive_quasi_static(spec, AC, None, n_teeth=4, max_events=50)


def test_load_ratio_is_exact_at_every_point(small_wst):
    _, res = small_wst
    t = math.tan(WEDGE_HALF_ANGLE)
    assert res.rupture.n_events >= 10 and res.n_plate_contacts > 0
    np.testing.assert_allclose(res.path_force_v, t * res.path_force_h, rtol=0, atol=1e-12 * res.f_max)
    # the envelope's points (the drops included, down to F_h ~ 0 at the end): to 1e-12 of the peak
    np.testing.assert_allclose(res.force_v, t * res.force_h, rtol=0, atol=1e-12 * res.f_max)
    # the plates move vertically (the weight of the vertical pattern is not 0): the ratio is held, not found
    assert np.all(np.abs(res.rupture.mix_before) > 0)


def test_released_energy_is_the_u_c_of_the_teeth_passed(small_wst):
    spec, _ = small_wst
    res = run_cohesive_quasi_static(spec, AC, None, n_teeth=4, max_events=50, tooth_criterion="energy")
    broken = res.event_contact[res.event_damage >= 1.0]
    assert broken.size >= 1
    # energy criterion: a ruptured contact has released exactly its U_c, a damaged one less (the default
    # "law" criterion releases sum Y dD at the current direction: U_c at the design direction only)
    np.testing.assert_allclose(res.contact_dissipation[broken], res.u_c[broken], rtol=1e-9)
    damaged = np.setdiff1d(res.event_contact, broken)
    assert damaged.size and np.all(res.contact_dissipation[damaged] < res.u_c[damaged])
    assert np.all(res.energy_released > 0)
    assert res.fracture_energy == pytest.approx(res.contact_dissipation.sum(), rel=1e-12)
    # the work of F_h along the envelope holds the released energy and more (the drops at fixed opening
    # also release the elastic energy around the contact, and the plates' vertical work is not in it)
    ru = res.rupture
    assert np.all(ru.energy_drop(envelope=True) >= ru.energy_released * (1 - 1e-9) * ru.envelope_factor**2
                  / np.maximum(ru.load_factor, 1e-300)**2)


def test_plate_contacts_push_and_never_pull(small_wst):
    _, res = small_wst
    # no closed plate contact in tension (beyond the rounding the switches ignore, SWITCH_TOL)
    assert np.all(res.plate_fn_max <= 1e-9 * np.abs(res.plate_fn_min).max())
    assert np.all(res.plate_fn_min < 0.0)             # and some carry the load in compression
    # the plates push the halves apart: F_h > 0 until the crack runs
    assert np.all(res.path_force_h > 0)


@pytest.mark.parametrize("plate_mu", [0.3, None])
def test_plate_friction_is_refused_with_its_key(small_wst, plate_mu):
    spec, _ = small_wst
    with pytest.raises(ConfigError, match=r"cohesive_law\.plate_mu.*explicit"):
        run_cohesive_quasi_static(spec, AC, None, plate_mu=plate_mu)


def test_unsupported_explicit_options_are_refused(small_wst):
    spec, _ = small_wst
    with pytest.raises(ConfigError, match="free.*explicit"):
        run_cohesive_quasi_static(spec, AC, None, plate_rotation="free")
    with pytest.raises(ConfigError, match="test = 'tension'.*allowed: wst, dtt"):
        run_cohesive_quasi_static(spec, AC, None, test="tension")


def test_mixed_mode_pair_follows_the_law_at_its_direction():
    # one cohesive contact opened at 30 deg from its normal: every tooth criterion traces the law's saw-tooth at
    # that direction (k_e, f_max of eq 4.9, 4.10) and releases U_c
    from dem.laws import cohesive
    from dem.laws.sawtooth import teeth

    r, kn, u_c = 1e-3, 2e10, 6e-4
    ks = kn / 3.5
    angle = math.radians(30.0)
    for criterion, peaks in (("energy", "band"), ("displacement", "band"), ("law", "line"), ("energy", "line")):
        p = Particles(x=[0.0, 2 * r], y=[0.0, 0.0], r=[r, r])
        param = np.zeros((1, 4))
        param[0, 1] = u_c
        c = Contacts([0], [1], COHESIVE, [kn], [ks], fn_max=[100.0], fs_max=[60.0], param=param)
        sla = SequentiallyLinear(p, c, n_teeth=8, tooth_criterion=criterion, tooth_peaks=peaks)
        sla.add_group("i", [0])
        sla.add_group("j", [1])
        sla.fix("i")
        sla.prescribe("j", ux=1e-6 * math.cos(angle), uy=1e-6 * math.sin(angle), rotation=0.0)
        res = sla.run(lambda sol: -sol.reaction("j")[0], stop_fraction=1e-9)
        dn, ds = math.cos(angle), math.sin(angle)
        k_e, f_max, _ = cohesive._mode_values(kn, ks, 100.0, 60.0, kn * dn, ks * ds)
        t = teeth(k_e, f_max, u_c, 8, peaks=peaks)
        assert res.n_events == 8 and res.is_break[-1]
        assert res.energy_released.sum() == pytest.approx(u_c, rel=1e-9)
        np.testing.assert_allclose(np.hypot(res.break_fn, res.break_fs), t.force_peak, rtol=1e-9)


def test_line_sawtooth_conserves_u_c_with_its_peaks_on_the_softening_line():
    from dem.laws.sawtooth import envelope_error, teeth

    k_e, f_max, u_c = 2e10, 100.0, 6e-4          # delta_e = 5 nm, delta_max = 12 um
    stretch = []
    for n in (8, 16, 32, 64):
        t = teeth(k_e, f_max, u_c, n, peaks="line")
        d, f = t.path()
        assert float(np.sum(0.5 * (f[1:] + f[:-1]) * np.diff(d))) == pytest.approx(u_c, rel=1e-10)
        line = f_max * (t.delta_u - t.delta_peak) / (t.delta_u - t.delta_peak[0])
        np.testing.assert_allclose(t.force_peak, line, rtol=1e-12)
        stretch.append(t.delta_u / (2 * u_c / f_max) - 1)
        assert envelope_error(t) <= stretch[-1]      # the peaks' line differs from the law by its end only
    # the teeth lie under the law, so the line's end stretches past delta_max, at first order in 1 / N
    # (measured 2.04, 0.68, 0.29, 0.13 of delta_max)
    assert all(s > 0 for s in stretch)
    for a, b in zip(stretch, stretch[1:]):
        assert b < 0.6 * a
    assert stretch[-1] > 0.4 * stretch[-2]


def test_the_window_is_a_prefix_of_the_path_that_meets_the_explicit_rule():
    """stop_opening_factor / window_force_fraction end the traced path where the explicit run's window would:
    the windowed path is the full path's first events, bit for bit, and its last event is the first one after
    the peak (and a rupture) with the opening >= factor x the peak's and the force after the drop <= the
    fraction of the peak."""
    from dem.experiments.wst_cohesive_quasi_static import window

    lattice = _lattice(0.04, 0.04, 0.002)
    from dem.specimens.wst_interface import InterfaceGeometry, build_wst_interface

    g = InterfaceGeometry(width=0.04, height=0.04, crack_length=0.014, w_i=0.0, groove_width=0.008,
                          groove_depth=0.008)
    full = run_cohesive_quasi_static(build_wst_interface(lattice, g), AC, None, n_teeth=4, max_events=400)
    ru = full.rupture
    factor, fraction = 1.5, 0.5
    cut = window(ru, factor, fraction)
    n = cut.n_events
    assert cut.stopped_by == "opening" and 0 < n < ru.n_events
    for name in ("load_factor", "envelope_factor", "envelope_force_after", "break_contact", "energy_released"):
        assert np.array_equal(getattr(cut, name), getattr(ru, name)[:n])
    d, f, k = ru.envelope_factor, ru.envelope_force_after, ru.peak_index
    meets = (np.arange(ru.n_events) > k) & (d >= factor * d[k]) & (f <= fraction * ru.peak_force)
    meets &= np.cumsum(ru.is_break) > 0
    assert meets[n - 1] and not meets[:n - 1].any()
    # through the experiment, the solver stops at that event: the same prefix, the stop named as the explicit
    # run names it
    res = run_cohesive_quasi_static(build_wst_interface(lattice, g), AC, None, n_teeth=4, max_events=400,
                                    stop_opening_factor=factor, window_force_fraction=fraction)
    assert res.stop_reason == "opening" and res.rupture.n_events == n
    assert np.array_equal(res.rupture.load_factor, ru.load_factor[:n])
    assert np.array_equal(res.delta_h[:2 * n + 1], np.concatenate([[0.0], np.repeat(d[:n], 2)]))
    with pytest.raises(ConfigError, match="window_force_fraction"):
        run_cohesive_quasi_static(build_wst_interface(lattice, g), AC, None, window_force_fraction=0.5)


def _interface_wst(seed):
    """Half the interface WST of the rupture bench's case (dem.bench.RUPTURE_WST_CASE, the default point of 4.4.4:
    100 x 110 mm, a = 28 mm, 2 mm disks of a seeded packing, about 740; its band and its AC contact values)."""
    from dem.analysis.elastic import THESIS
    from dem.analysis.wst_cohesive import e_over_ecmod
    from dem.bench import RUPTURE_WST_CASE as wc
    from dem.packing import generate_packing
    from dem.specimens.wst_interface import InterfaceGeometry, build_wst_interface

    pk = generate_packing(0.5 * wc["width"], 0.5 * wc["height"], wc["r_mean"], seed=seed, progress=False)
    g = InterfaceGeometry(**{k: 0.5 * wc[k] for k in ("width", "height", "crack_length", "groove_width",
                                                      "groove_depth", "support_width")}, w_i=wc["w_i"])
    ac = CohesiveMaterial(wc["ac_e_cmod"], wc["ac_k_ratio"], wc["ac_sigma"], wc["ac_sigma"], wc["ac_g_c"], wc["mu"])
    itf = CohesiveMaterial(wc["int_E"] / e_over_ecmod(wc["int_k_ratio"], THESIS), wc["int_k_ratio"], wc["int_sigma"],
                           wc["int_sigma"], wc["int_g_c"], wc["mu"])
    return build_wst_interface(pk.particles, g), ac, itf


def test_closure_stalls_keep_the_load_ratio_the_plates_and_the_energy_accounts():
    """Where the closure's descent stalls on a kink (a closed contact at delta_n = 0 that holds a nearly loose
    particle), the solver accepts the stalled step's Newton point. Those states are consistent to within the
    switch tolerance, not to rounding: the path keeps the load ratio, the plates' compression-only contacts
    and Clapeyron's identity to about 1e-6, and the fracture account exactly. The stalls arise from errors
    near SWITCH_TOL in the solves: a coarser preconditioner and tolerance (1e-10, not the defaults) make them
    here."""
    spec, ac, itf = _interface_wst(seed=2)
    res = run_cohesive_quasi_static(spec, ac, itf, n_teeth=8, stop_fraction=0.02, stop_opening_factor=2.0,
                                    window_force_fraction=0.4, regularisation=1e-10, cg_rtol=1e-10)
    ru = res.rupture
    assert ru.closure_stalls >= 5 and ru.n_events > 50 and res.stop_reason == "opening"
    t = math.tan(WEDGE_HALF_ANGLE)
    assert np.max(np.abs(res.path_force_v - t * res.path_force_h)) <= 1e-6 * res.f_max
    assert np.max(np.abs(res.force_v - t * res.force_h)) <= 1e-6 * res.f_max
    assert res.plate_fn_max.max() <= 1e-6 * np.abs(res.plate_fn_min).max()  # plates push, never pull
    np.testing.assert_allclose(ru.energy_unit_before, ru.work_unit_before, rtol=1e-5)
    assert res.fracture_energy == pytest.approx(res.contact_dissipation.sum(), rel=1e-12)


def test_plates_that_do_not_press_on_the_groove_faces_end_with_an_error():
    """On this packing the plates' starting contacts do not press on the groove faces (the unit opening gives
    F_h of order 1e-2 N/m, against some 1e7 N/m on the other seeds): the run stops with an error that says why
    and which solver forms the contacts, instead of a run with F_h,max = 0."""
    from dem.solver.implicit import SingularSystemError

    spec, ac, itf = _interface_wst(seed=3)
    with pytest.raises(SingularSystemError, match=r"does not load the intact WST: F_h = \S+ N per metre of opening "
                                                  r"\(its contacts' median k_n: \S+ N/m\).*solver: explicit"):
        run_cohesive_quasi_static(spec, ac, itf, n_teeth=8)
