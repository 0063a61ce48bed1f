"""Explicit solver: energy conservation, damping, boundary groups, time-step safety (thesis Appendix A)."""
import numpy as np
import pytest

from conftest import bonded_pair
from dem.bonding import make_bonds
from dem.errors import DivergenceError
from dem.solver.explicit import ContactMaterial, Simulation
from dem.state import Particles

R = 1e-3
KN = 20e9 * 2 * R / (2 * R)


def shadow_energy_run(sim, n_steps, fn=None):
    """Run one step at a time; return the leapfrog invariant E_n = 1/2 m v(n-1/2).v(n+1/2) + U(x_n).

    For a linear system this quantity is exactly conserved by central differences; the plain
    (half-step) kinetic plus strain energy oscillates by O((omega dt)^2). ``fn``: a list that receives the
    first contact's normal force after every step.
    """
    p = sim.p
    m, inertia = p.mass, p.inertia
    out = []
    for _ in range(n_steps):
        v0 = (p.vx.copy(), p.vy.copy(), p.omega.copy())
        sim.run(1)
        u = sim.strain_energy()
        ke = 0.5 * np.sum(m * (v0[0] * p.vx + v0[1] * p.vy)) + 0.5 * np.sum(inertia * v0[2] * p.omega)
        out.append(ke + u)
        if fn is not None:
            fn.append(float(sim.c.fn[0]))
    return np.array(out)


def test_undamped_bonded_pair_conserves_energy():
    sim = bonded_pair(alpha=0.0, record_every=0)
    sim.p.vx[:] = [-0.01, 0.01]  # axial vibration of a free pair
    fn = []
    e = shadow_energy_run(sim, 10_000, fn)
    assert np.ptp(e) / e.mean() < 1e-6
    assert sim.c.law[0] != 0  # still bonded
    # the pair really vibrated, at the two-body frequency omega = sqrt(k_n / (m/2)) as central differences
    # integrate it, sin(omega_h dt / 2) = omega dt / 2 (omega dt = 1.0 here: omega_h 4.7 % above omega);
    # the normal force changes sign twice per period
    fn = np.asarray(fn)
    crossings = np.count_nonzero(np.sign(fn[1:]) != np.sign(fn[:-1]))
    omega = np.sqrt(KN / (0.5 * sim.p.mass[0]))
    omega_h = 2.0 / sim.dt * np.arcsin(0.5 * omega * sim.dt)
    assert crossings == pytest.approx(10_000 * sim.dt * omega_h / np.pi, abs=2)
    assert crossings > 20
    # amplitude: the kinetic energy 2 (1/2 m v^2) stored at the turning points, 1/2 k_n d^2 = m v^2, in the
    # leapfrog's discrete solution d_n = A sin(omega_h n dt), A = v dt / sin(omega_h dt): 1/sqrt(1 - (omega
    # dt/2)^2) = 1.154 x the continuous amplitude (its samples come within 1e-3 of the turning points)
    amplitude = 0.01 * np.sqrt(2 * KN * sim.p.mass[0]) / np.sqrt(1.0 - (0.5 * omega * sim.dt) ** 2)
    assert np.abs(fn).max() == pytest.approx(amplitude, rel=1e-3)


def test_undamped_pair_with_shear_and_rotation_conserves_energy():
    sim = bonded_pair(alpha=0.0, record_every=0)
    sim.p.vx[:] = [-1e-3, 1e-3]
    sim.p.vy[:] = [2e-3, -2e-3]
    sim.p.omega[:] = [3.0, 1.0]
    e = shadow_energy_run(sim, 10_000)
    # the spinning pair turns its contact normal and lever arms (a geometrically nonlinear system), so the
    # leapfrog invariant is only approximately conserved here: measured 1.6e-6 over 1e4 steps
    assert np.ptp(e) / e.mean() < 1e-5


def test_local_damping_brings_pair_to_rest():
    sim = bonded_pair(alpha=0.7)
    sim.p.vx[:] = [-0.01, 0.01]
    ke0 = sim.kinetic_energy()
    sim.run(3000)
    assert sim.kinetic_energy() < 1e-8 * ke0
    d = sim.p.x[1] - sim.p.x[0]
    assert abs(d - 2 * R) < 1e-9 * R  # back at the unloaded length


def test_viscous_damping_dissipates():
    sim = bonded_pair(alpha=0.0, beta_visc=0.05)
    sim.p.vx[:] = [-0.01, 0.01]
    ke0 = sim.kinetic_energy()
    sim.run(5000)
    assert sim.kinetic_energy() + sim.strain_energy() < 1e-2 * ke0


def test_group_force_and_reaction_chain_in_series():
    """A chain of 3 bonded disks, left fixed, right pulled by F: each bond stretches by F/kn."""
    p = Particles(x=[0.0, 2 * R, 4 * R], y=[0.0, 0.0, 0.0], r=[R, R, R])
    c = make_bonds(p, 20e9, 3.5, fn_max=1e9, fs_max=1e9)
    sim = Simulation(p, c, materials=ContactMaterial(20e9, 3.5), progress=False, record_every=50)
    sim.add_group("left", [0])
    sim.add_group("right", [2])
    sim.fix("left")
    sim.fix("right", x=False, y=True, rotation=True)
    F = 100.0
    sim.set_force("right", fx=F)
    sim.run_until_equilibrium(1e-9, max_steps=200_000)
    ux, uy = sim.displacement("right")
    assert ux == pytest.approx(2 * F / KN, rel=1e-6)
    assert sim.reaction("left")[0] == pytest.approx(F, rel=1e-6)  # bonds pull the fixed disk towards +x
    h = sim.history_arrays()
    assert h["left.fx"].size == len(h["step"]) > 0


def test_prescribed_velocity_moves_group_exactly():
    sim = bonded_pair()
    sim.fix("i")
    sim.set_velocity("j", vx=1e-3, vy=0.0, omega=0.0)
    sim.run(100)
    ux, uy = sim.displacement("j")
    assert ux == pytest.approx(100 * sim.dt * 1e-3, rel=1e-12) and uy == 0.0
    fn = sim.c.fn[0]
    assert fn == pytest.approx(KN * 99 * sim.dt * 1e-3, rel=1e-9)  # forces of the last step use x before it
    assert sim.reaction("j")[0] == pytest.approx(-fn, rel=1e-12)


def test_critical_time_step_formula():
    sim = bonded_pair(k_ratio=2.0)
    m = 2400 * np.pi * R**2
    assert sim.critical_time_step() == pytest.approx(np.sqrt(m / (KN + KN / 2)), rel=1e-12)
    assert sim.dt == pytest.approx(0.8 * sim.critical_time_step())


def test_too_large_time_step_stops_with_error():
    sim = bonded_pair(alpha=0.0)
    sim.dt = 10 * sim.critical_time_step()
    sim.p.vx[:] = [-0.01, 0.01]
    with pytest.raises(DivergenceError, match="time step") as err:
        sim.run(20_000)
    assert "10 times the critical" in str(err.value)
    assert sim.step < 20_000


def test_divergence_is_caught_when_a_servo_asks_every_step():
    """check_every = 1 (a servo): the divergence checks run every divergence_every steps, and a stop
    callback that would end the run on a diverged state gets the divergence error instead."""
    for divergence_every, stop_at in ((100, None), (10_000, 50)):
        sim = bonded_pair(alpha=0.0)
        sim.divergence_every = divergence_every
        sim.dt = 10 * sim.critical_time_step()
        sim.p.vx[:] = [-0.01, 0.01]
        sim.skin = 1.0  # a skin the pair never leaves: no list rebuild, whose own check would raise first
        calls = []

        def stop(s):
            calls.append(s.step)
            return stop_at is not None and s.step >= stop_at

        with pytest.raises(DivergenceError, match="time step"):
            sim.run_until(stop, 20_000, check_every=1)
        if stop_at is None:  # asked at every step until a divergence check raised
            assert calls == list(range(1, sim.step)) and sim.step <= divergence_every
        else:  # no periodic check yet: the check before ending the run raised
            assert calls[-1] == stop_at == sim.step
    with pytest.raises(ValueError, match="divergence_every"):
        type(sim)(sim.p, sim.c, divergence_every=0)


def test_bond_breaks_under_pull_and_is_recorded():
    sim = bonded_pair(fn_max=100.0)
    sim.fix("i")
    sim.set_velocity("j", vx=1e-2, vy=0.0, omega=0.0)
    sim.run(2000)
    assert sim.breaks["mode"] == ["tension"]
    assert sim.c.fn[0] == 0.0
    assert sim.coordination_number(bonded_only=True) == 0.0


def test_compiled_group_helpers_match_numpy():
    """kernels.group_sum (Simulation.reaction) adds the rows as NumPy's force[idx].sum(axis=0) does
    (bit-equal), and kernels.set_dof (Simulation.set_velocity) drives exactly the group's components."""
    from dem.solver import kernels

    rng = np.random.default_rng(5)
    force = rng.normal(size=(500, 3)) * 10.0 ** rng.integers(-6, 6, size=(500, 1))
    idx = np.unique(rng.integers(0, 500, 120))
    assert kernels.group_sum(force, idx) == tuple(force[idx].sum(axis=0))
    mode = np.zeros((500, 3), np.int8)
    value = np.zeros((500, 3))
    vy = np.zeros(500)
    kernels.set_dof(idx, 1, kernels.VELOCITY, 0.25, mode, value, vy)
    on = np.zeros(500, bool)
    on[idx] = True
    assert np.all(mode[on, 1] == kernels.VELOCITY) and np.all(mode[~on] == 0) and np.all(mode[:, [0, 2]] == 0)
    assert np.all(value[on, 1] == 0.25) and np.all(value[~on] == 0) and np.all(vy[on] == 0.25) and np.all(vy[~on] == 0)
