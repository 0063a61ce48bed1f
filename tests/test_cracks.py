"""Cracks cut exactly the bonds whose line of centres crosses them."""
import numpy as np

from dem.bonding import make_bonds
from dem.laws import BOND
from dem.specimens import cracks
from dem.state import Particles


def lattice(nx, ny, r=1e-3):
    x, y = [], []
    for row in range(ny):
        for col in range(nx):
            x.append(r + 2 * r * col + (r if row % 2 else 0.0))
            y.append(r + row * np.sqrt(3) * r)
    return Particles(np.array(x), np.array(y), np.full(len(x), r))


def test_centre_crack_cuts_bonds_crossing_the_segment():
    p = lattice(20, 21)
    c = make_bonds(p, 1e9, 2.0, fn_max=1.0, fs_max=1.0, bond_gap=1e-9)
    assert np.all(c.law == BOND)
    w, h = 41e-3, float(p.y.max() + 1e-3) + 0.5e-3  # crack line between two rows
    c2, n = cracks.centre_crack(p, c, 5e-3, w, h)
    assert n > 0 and c2.m == c.m - n
    # brute force: a removed bond has its two centres on opposite sides of y = h/2 within |x - w/2| <= a
    yc = 0.5 * h
    removed = set(zip(c.i.tolist(), c.j.tolist())) - set(zip(c2.i.tolist(), c2.j.tolist()))
    for i, j in removed:
        assert (p.y[i] - yc) * (p.y[j] - yc) <= 0
        t = (yc - p.y[i]) / (p.y[j] - p.y[i])
        assert abs(p.x[i] + t * (p.x[j] - p.x[i]) - 0.5 * w) <= 5e-3 + 1e-12
    # a zero-length crack removes nothing
    assert cracks.centre_crack(p, c, 0.0, w, h)[1] == 0


def test_bands():
    p = lattice(10, 10)
    bot = cracks.band(p, "y", "min", 0.5e-3)
    top = cracks.band(p, "y", "max", 0.5e-3)
    assert bot.size == 10 and top.size == 10
    assert np.all(p.y[bot] < p.y[top].min())
