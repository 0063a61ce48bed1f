"""The solver's energy accounts close the balance (dem.solver.kernels.E_*).

A small bonded or cohesive block, clamped at the bottom, pulled up and then sheared by its top row until
contacts rupture, slide and open: the work the driven rows did on it, summed step by step, equals the
change of its kinetic and spring energy plus what the accounts booked (rupture of bonds, cohesive
damage, Coulomb slip and the shear springs of opening contacts, dashpots, local damping), to the time
integration's error. Without the laws' accounts the balance misses a large part of the work.
"""
import numpy as np
import pytest

from dem.bonding import make_bonds
from dem.laws import COHESIVE, LINEAR
from dem.packing import generate_packing
from dem.solver import kernels
from dem.solver.explicit import FREE, Simulation
from dem.state import Contacts

WIDTH = HEIGHT = 0.008
R_MEAN = 4e-4


@pytest.fixture(scope="module")
def block():
    return generate_packing(WIDTH, HEIGHT, R_MEAN, seed=1).particles


def free_kinetic_energy(sim, v_before=None):
    """Kinetic energy of the components the forces integrate [J] (a driven component's velocity is
    prescribed: the boundary changes its kinetic energy without doing the work the solver books). With
    the velocities of the step before, v_before = (vx, vy, omega), the leapfrog's own kinetic energy
    1/2 m v(n - 1/2) v(n + 1/2), the one its energy balance holds to (tests/test_explicit.py)."""
    p = sim.p
    free = sim.dof_mode == FREE
    a = (p.vx, p.vy, p.omega) if v_before is None else v_before
    return float(0.5 * np.sum(p.mass * (free[:, 0] * a[0] * p.vx + free[:, 1] * a[1] * p.vy))
                 + 0.5 * np.sum(p.inertia * free[:, 2] * a[2] * p.omega))


def run_block(particles, law, alpha, beta_visc, phases, dt_factor=1.0, sigma_n=2e6):
    """Clamp the block's bottom rows and drive its top rows through ``phases`` ((vx, vy, steps), ...);
    returns (simulation, work, stored, booked): the driven rows' work and what the accounts booked (the
    solver's sums) and the change of kinetic (the leapfrog's, at the last step) and spring energy [J]."""
    p = particles.copy()
    sim = Simulation(p, contacts(p, law, sigma_n), alpha=alpha, beta_visc=beta_visc, record_every=0)
    sim.dt *= dt_factor
    sim.add_group("bottom", np.nonzero(p.y - p.r < 0.1 * HEIGHT)[0])
    sim.add_group("top", np.nonzero(p.y + p.r > 0.9 * HEIGHT)[0])
    sim.fix("bottom")
    e0 = free_kinetic_energy(sim) + sim.strain_energy()
    for k, (vx, vy, n) in enumerate(phases):
        sim.set_velocity("top", vx=vx, vy=vy, omega=0.0)
        sim.run(int(n / dt_factor) - (k == len(phases) - 1))
    v_before = (p.vx.copy(), p.vy.copy(), p.omega.copy())
    sim.run(1)
    e = sim.energy
    stored = free_kinetic_energy(sim, v_before) + sim.strain_energy() - e0
    booked = sum(e[k] for k in (kernels.E_DAMPING, kernels.E_COHESIVE, kernels.E_COHESIVE_1, kernels.E_BOND,
                                kernels.E_FRICTION, kernels.E_DASHPOT))
    return sim, e[kernels.E_WORK], stored, booked


def contacts(particles, law, sigma_n=2e6):
    """Bonds (law (b)) or cohesive contacts of eq 4.6-4.14 between touching particles, strong enough
    that the block deforms before they rupture (sigma_n [Pa], sigma_s = 2 sigma_n)."""
    c = make_bonds(particles, 2e9, 2.5, sigma_n=sigma_n, sigma_s=2 * sigma_n)
    if law == COHESIVE:
        r = particles.r
        c = Contacts(c.i, c.j, COHESIVE, c.kn, c.ks, fn_max=c.fn_max, fs_max=c.fs_max, mu=0.5)
        c.param[:, 1] = 20.0 * particles.thickness * np.minimum(r[c.i], r[c.j])  # U_c, eq 4.13, G_c = 20 N/m
    return c


V = 0.05  # m/s: fast, so that the block vibrates (kinetic energy, dashpots) as it is torn
#: pulled up, then sheared and closed (ruptured contacts slide)
PHASES = ((0.0, V, 4000), (2 * V, -0.5 * V, 4000))


@pytest.mark.parametrize("law, alpha, beta_visc", [("bond", 0.0, 0.0), ("bond", 0.3, 0.02),
                                                   ("cohesive", 0.0, 0.0), ("cohesive", 0.0, 0.05)])
def test_work_equals_energy_plus_dissipation(block, law, alpha, beta_visc):
    lw = COHESIVE if law == "cohesive" else None
    sim, work, stored, booked = run_block(block, lw, alpha, beta_visc, PHASES)
    e = sim.energy
    assert len(sim.breaks["step"]) > 10 and np.any(sim.c.law == LINEAR)
    assert work > 0
    # the residual is the time integration's error at the ruptures (next test): measured 0.5 - 2.7 % of
    # the work here, where the undamped block's contacts snap within a few hundred steps
    assert stored + booked == pytest.approx(work, rel=0.04)
    # each account holds what the run exercised, and only that
    rupture = e[kernels.E_COHESIVE] if law == "cohesive" else e[kernels.E_BOND]
    assert rupture > 0.05 * work and e[kernels.E_FRICTION] > 0.0
    assert e[kernels.E_COHESIVE_1] == 0.0  # one material
    assert (e[kernels.E_BOND] == 0.0) if law == "cohesive" else (e[kernels.E_COHESIVE] == 0.0)
    assert (e[kernels.E_DASHPOT] > 0.0) == (beta_visc > 0.0)
    assert (e[kernels.E_DAMPING] > 0.0) == (alpha > 0.0)
    # without the laws' accounts the balance would be off by far more than its error
    assert abs(work - stored - e[kernels.E_DAMPING] - e[kernels.E_DASHPOT]) > 0.1 * work  # measured >= 24 %


def test_the_residual_is_the_time_steps_error(block):
    """The residual is first order in the time step. Strong bonds (none breaks): the boundary's work is
    booked with the force at the start of each step (a left-point rule), a residual of 0.083 % of the work
    at the default dt that halves with dt (measured 0.0833 / 0.0417 / 0.0208 % at dt, dt/2, dt/4). Bonds
    that snap add the error of their rupture within a step: -1.74 / -1.19 / -0.54 % at dt, dt/2, dt/4."""
    _, work, stored, booked = run_block(block, None, 0.0, 0.0, ((0.0, V, 1200),))
    res = [work - stored - booked]
    _, work4, stored4, booked4 = run_block(block, None, 0.0, 0.0, ((0.0, V, 1200),), dt_factor=0.25)
    res.append(work4 - stored4 - booked4)
    assert abs(res[0]) > 0.005 * work  # snapping bonds: a visible error ...
    assert abs(res[1]) < 0.5 * abs(res[0])  # ... that falls with the time step
    strong = []
    for dt_factor in (1.0, 0.5):
        sim, w, stored, booked = run_block(block, None, 0.0, 0.0, ((0.0, V, 1200),), dt_factor, sigma_n=2e9)
        assert not sim.breaks["step"] and booked == 0.0
        strong.append((w - stored) / w)
    assert abs(strong[0]) < 2e-3  # an intact block closes 20 x better than a torn one ...
    assert strong[1] / strong[0] == pytest.approx(0.5, abs=0.02)  # ... and exactly at first order
