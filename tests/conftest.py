import numpy as np
import pytest

#: test files that run the reduced workflow end to end: collected first, so that under `pytest -n 2 --dist
#: loadfile --no-loadscope-reorder` (make test; xdist's default reorder puts files with many tests first)
#: one worker starts them at once while the other runs the rest
LONG_FILES = ("test_workflow.py",)


def pytest_collection_modifyitems(config, items):
    items.sort(key=lambda item: item.path.name not in LONG_FILES)  # stable: the rest keep their order

from dem.bonding import make_bonds
from dem.solver.explicit import ContactMaterial, Simulation
from dem.state import Particles


def bonded_pair(r=1e-3, e_cmod=20e9, k_ratio=3.5, fn_max=7.2e3, fs_max=7.2e3, gap=0.0, **kw):
    """Two equal disks on the x axis, touching (plus gap), bonded; returns the Simulation."""
    p = Particles(x=[0.0, 2 * r + gap], y=[0.0, 0.0], r=[r, r])
    c = make_bonds(p, e_cmod, k_ratio, fn_max=fn_max, fs_max=fs_max, bond_gap=max(gap, 0) + 1e-12)
    assert c.m == 1
    kw.setdefault("progress", False)
    sim = Simulation(p, c, materials=ContactMaterial(e_cmod, k_ratio), **kw)
    sim.add_group("i", [0])
    sim.add_group("j", [1])
    return sim


@pytest.fixture
def rng():
    return np.random.default_rng(12345)
