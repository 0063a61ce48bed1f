"""The explicit rupture runs' start from the static state below the first break (dem.solver.static_start):
the started state is the static equilibrium of the explicit engine's own force law, its velocities are the
steady state of the loading, and a started run is the run from rest to the rate's quasi-static limit."""
import numpy as np
import pytest

from dem.bonding import make_bonds
from dem.errors import ConfigError
from dem.experiments.tension import uniaxial_tension
from dem.packing import generate_packing
from dem.solver.explicit import ContactMaterial, Simulation
from dem.solver.sequentially_linear import SequentiallyLinear
from dem.solver.static_start import apply, check_fraction, static_start
from dem.state import Particles

R, E_CMOD, K_RATIO = 1e-3, 2e10, 3.5


def triangle():
    """Three bonded disks: 0 held, 1 driven along (1, 0.3) with its rotation held, 2 free (its equilibrium
    needs both the bonds' normal and shear springs and a rotation); and disk 3 on top of 2, on a single bond
    (no load path holds it: the static solver removes it)."""
    h = np.sqrt(3) * R
    p = Particles(x=[0.0, 2 * R, R, R], y=[0.0, 0.0, h, h + 2 * R], r=[R, R, R, R])
    c = make_bonds(p, E_CMOD, K_RATIO, fn_max=7.2e3, fs_max=7.2e3, bond_gap=1e-12)
    assert c.m == 4
    return p, c


def test_the_started_state_is_the_static_equilibrium_of_the_explicit_force_law():
    p, c = triangle()
    sla = SequentiallyLinear(p.copy(), c.take(np.arange(c.m)))
    sla.add_group("held", [0])
    sla.add_group("driven", [1])
    sla.fix("held")
    sla.prescribe("driven", ux=1.0, uy=0.3, rotation=0.0)
    start = static_start(sla, lambda sol: sol.reaction("driven")[0], 0.5)
    sim = Simulation(p, c, materials=ContactMaterial(E_CMOD, K_RATIO, 0.5), alpha=0.0, progress=False)
    sim.add_group("held", [0])
    sim.add_group("driven", [1])
    sim.fix("held")
    rate = 1e-9  # [load factor per s]: the disks hardly move in the step below
    sim.set_velocity("driven", vx=rate, vy=0.3 * rate, omega=0.0)
    apply(sim, start, rate)
    lam = start.load_factor
    assert start.first_break > 0 and lam == pytest.approx(0.5 * start.first_break, rel=1e-15)
    # the driven disk is where the load factor puts it, the others where the static solution does
    assert (p.x[1] - 2 * R, p.y[1]) == pytest.approx((lam, 0.3 * lam), rel=1e-12)
    assert p.x[0] == 0.0 and p.y[0] == 0.0
    assert p.vx[2] == pytest.approx(rate * start.ux[2], rel=1e-12) and p.vx[1] == rate and p.vy[1] == 0.3 * rate
    sim.run(1)
    # the free disk is in equilibrium under the explicit law's forces (fn from the positions, fs incremental
    # from the started value): to the geometric nonlinearity (strains of 1e-4 here), not to O(1)
    scale = float(np.max(np.abs(sim.c.fn)))
    assert scale > 1e2 and np.max(np.abs(sim.c.fs)) > 1e-2 * scale
    assert np.all(np.abs(sim.force[2, :2]) < 1e-3 * scale) and abs(sim.force[2, 2]) < 1e-3 * scale * R
    # the bonds carry the static forces
    keys = sim.c.keys(p.n)
    on_3 = (sim.c.i == 3) | (sim.c.j == 3)
    order = np.argsort(keys[~on_3])
    np.testing.assert_allclose(sim.c.fs[~on_3][order], lam * start.fs_unit, rtol=1e-3, atol=1e-6 * scale)
    # the disk on a single bond moved rigidly with disk 2: its bond carries nothing (to the rigid rotation's
    # second order) and did not break
    assert start.keys.size == 3 and sim.c.law[on_3][0] == 1 and not sim.breaks["step"]
    assert np.all(np.abs(sim.c.fn[on_3]) < 1e-4 * scale) and np.all(np.abs(sim.c.fs[on_3]) < 1e-4 * scale)
    assert p.x[3] - R == pytest.approx(lam * (start.ux[2] - start.utheta[2] * 2 * R), rel=1e-9)


@pytest.mark.parametrize("fraction", [-0.1, 1.0, 1.5, "0.5"])
def test_a_start_fraction_outside_0_1_is_refused_by_name(fraction):
    with pytest.raises(ConfigError, match="start_fraction"):
        check_fraction(fraction)


@pytest.fixture(scope="module")
def plate():
    return generate_packing(0.02, 0.06, 0.0006, 1, progress=False)


def test_a_started_plate_is_the_plate_from_rest_in_fewer_steps(plate):
    """A cracked plate pulled at 10 mm/s from the static state at 0.8 of its first break's strain, against
    the plate from rest at 2.5 mm/s (halving the rate from 5 mm/s moves its peak by < 0.1 %: the rate's
    quasi-static limit): the same peak (< 1 %), the same first breaks, the curve below the start the static
    line, E_2D the intact network's, and a fraction of the steps. (The run from rest at 10 mm/s is 1.3 %
    above that limit: its lag is the whole loading's, the started run's only that of its last fifth.)"""
    law = dict(e_cmod=2e10, k_ratio=3.5, fn_max=7.2e3, fs_max=7.2e3, half_crack=0.003, beta_visc=0.003,
               alpha=0.7, progress=False)
    slow = uniaxial_tension(plate.particles, plate.width, plate.height, velocity=0.0025, **law)
    started = uniaxial_tension(plate.particles, plate.width, plate.height, velocity=0.01, start_fraction=0.8, **law)
    assert started.sigma_max == pytest.approx(slow.sigma_max, rel=1e-2)
    assert started.n_steps < 0.15 * slow.n_steps and started.start_strain > 0
    first = lambda r: {tuple(sorted(ij)) for ij in zip(r.breaks["contact_i"][:3], r.breaks["contact_j"][:3])}
    assert first(started) == first(slow)
    # the curve: the origin, the start on the static line, then the explicit records
    assert started.strain[0] == started.stress[0] == 0.0 and started.strain[1] == started.start_strain
    assert started.stress[1] == pytest.approx(started.e_2d * started.strain[1], rel=1e-12)
    assert started.stress[2] == pytest.approx(started.e_2d * started.strain[2], rel=0.02)
    # the saved states index the curve with its static points: the peak state is the record of Sigma_max
    peak = started.states.states[int(np.nonzero(started.states.peak)[0][0])]
    assert started.stress[peak.record] == started.sigma_max
    # the static modulus is what the run from rest fits on its elastic part, to that fit's sampling
    assert started.e_2d == pytest.approx(slow.e_2d, rel=0.02) and started.nu_2d == pytest.approx(slow.nu_2d, abs=0.02)


def test_a_started_brittle_wst_is_the_wst_from_rest_in_fewer_steps():
    """A small brittle WST (load-line groups, y free) opened at 2 mm/s from rest and from the static state at
    0.8 of its first break's opening: the same peak (< 1 %), the static line below the start with F_v = 0 (the
    groups' y is free: their static reaction vanishes), fewer steps."""
    from dem.experiments.wst import run_brittle_wst
    from dem.specimens.wst import WSTGeometry

    pk = generate_packing(0.08, 0.08, 0.0012, 2, progress=False)
    g = WSTGeometry(width=pk.width, height=pk.height, groove_width=0.012, groove_depth=0.014, support_width=0.006,
                    loading="load_line", load_line_depth=0.007, plate_height=0.006)
    law = dict(e_cmod=2e10, k_ratio=3.5, fn_max=6e3, fs_max=6e3, v_h=0.002, beta_visc=0.003, alpha=0.7,
               stop_fraction=0.35, progress=False)
    rest = run_brittle_wst(pk.particles, g, 0.4, **law)
    started = run_brittle_wst(pk.particles, g, 0.4, start_fraction=0.8, **law)
    assert started.f_max == pytest.approx(rest.f_max, rel=1e-2)
    assert started.n_steps < 0.8 * rest.n_steps
    assert started.delta_h[0] == started.force_h[0] == 0.0 and started.delta_h[1] == started.start_opening > 0
    slope = started.force_h[1] / started.delta_h[1]  # the intact WST's static stiffness [N/m]
    # the explicit records continue the static line up to the first break (the start's transient has died)
    k = int(np.nonzero(started.step < started.breaks["step"][0])[0][-1])
    assert k > 2 and started.force_h[k] == pytest.approx(slope * started.delta_h[k], rel=0.02)
    assert abs(started.force_v[1]) < 1e-9 * started.force_h[1]
