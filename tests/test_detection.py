"""Cell-grid detection finds exactly the pairs brute force finds, also after particles move."""
import numpy as np
import pytest

from dem import detection
from dem.solver.explicit import ContactMaterial, Simulation
from dem.state import Particles


def random_cloud(rng, n, box=0.05, rmin=7e-4, rmax=1.2e-3):
    return rng.uniform(0, box, n), rng.uniform(0, box * 0.6, n), rng.uniform(rmin, rmax, n)


@pytest.mark.parametrize("seed", [0, 1, 2])
@pytest.mark.parametrize("skin", [0.0, 1e-4, 5e-4])
def test_candidate_pairs_equal_brute_force(seed, skin):
    rng = np.random.default_rng(seed)
    x, y, r = random_cloud(rng, 600)
    got = detection.candidate_pairs(x, y, r, skin)
    ref = detection.brute_force_pairs(x, y, r, skin)
    assert got[0].size > 100
    np.testing.assert_array_equal(got[0], ref[0])
    np.testing.assert_array_equal(got[1], ref[1])


def test_candidate_pairs_after_motion_and_sparse_cloud():
    rng = np.random.default_rng(7)
    x, y, r = random_cloud(rng, 400)
    for _ in range(3):
        x = x + rng.normal(0, 2e-3, x.size)
        y = y + rng.normal(0, 2e-3, y.size)
        for a, b in zip(detection.candidate_pairs(x, y, r, 2e-4), detection.brute_force_pairs(x, y, r, 2e-4)):
            np.testing.assert_array_equal(a, b)
    # a few far-apart particles (a huge bounding box) still work
    x2 = np.concatenate([x, [10.0, -10.0]])
    y2 = np.concatenate([y, [5.0, -3.0]])
    r2 = np.concatenate([r, [1e-3, 1e-3]])
    for a, b in zip(detection.candidate_pairs(x2, y2, r2, 0.0), detection.brute_force_pairs(x2, y2, r2, 0.0)):
        np.testing.assert_array_equal(a, b)


def test_simulation_contact_list_tracks_moving_particles():
    """While a dense cloud relaxes and rearranges, every overlapping pair is in the contact list."""
    rng = np.random.default_rng(3)
    n = 300
    x, y, r = rng.uniform(0, 0.03, n), rng.uniform(0, 0.03, n), rng.uniform(8e-4, 1.2e-3, n)
    p = Particles(x, y, r)
    sim = Simulation(p, materials=ContactMaterial(1e9, 2.0, mu=0.3), skin=1e-4, alpha=0.3, progress=False)
    for _ in range(5):
        sim.run(200)
        ci, cj = detection.brute_force_pairs(p.x, p.y, p.r, 0.0)
        listed = set(zip(sim.c.i.tolist(), sim.c.j.tolist()))
        assert set(zip(ci.tolist(), cj.tolist())) <= listed
    assert sim.n_rebuilds > 1  # the cloud expanded: lists were rebuilt


def test_contact_list_is_rebuilt_in_one_step_chunks():
    """A servo asks after every step (check_every = 1, the WSTs of Chapter 4): the list is still rebuilt
    when a particle leaves its skin, so no overlapping pair is missed, and the run does not depend on
    how its steps are chunked (before 2026-12-18 one-step chunks never rebuilt the list)."""
    def cloud():
        rng = np.random.default_rng(3)
        n = 300
        p = Particles(rng.uniform(0, 0.03, n), rng.uniform(0, 0.03, n), rng.uniform(8e-4, 1.2e-3, n))
        return p, Simulation(p, materials=ContactMaterial(1e9, 2.0, mu=0.3), skin=1e-4, alpha=0.3, progress=False)

    p_a, a = cloud()
    a.run(1000)
    p_b, b = cloud()
    b.run_until(lambda s: False, 1000, check_every=1)
    assert b.n_rebuilds == a.n_rebuilds > 3
    np.testing.assert_array_equal(p_b.x, p_a.x)
    np.testing.assert_array_equal(p_b.y, p_a.y)
    ci, cj = detection.brute_force_pairs(p_b.x, p_b.y, p_b.r, 0.0)
    assert set(zip(ci.tolist(), cj.tolist())) <= set(zip(b.c.i.tolist(), b.c.j.tolist()))
