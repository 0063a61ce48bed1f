"""Micro-to-macro stress of a particle assembly (Love-Weber average).

sigma_ab = (1 / A) * sum over particles p in the region, over their contacts c, of l_a f_b, where l is the
branch vector from the centre of p to the contact point (``a_p n`` for particle i of a contact, ``-a_j n``
for j) and f the contact force on p. Tension > 0. A: region area [m^2] (thickness t divides too, so the
result is in Pa). For an assembly in equilibrium the result over the whole sample equals the boundary
tractions' average; inside, it is the stress a continuum would carry there.
"""
from __future__ import annotations

import numpy as np


def love_weber_stress(particles, contacts, fn, fs, in_region, area, *, nx=None, ny=None):
    """Average stress (sxx, syy, sxy, syx) [Pa] of the particles selected by ``in_region`` (bool, n).

    fn, fs: contact forces on i [N] (sign convention of :mod:`dem.laws`); area [m^2]: region area.
    nx, ny: contact normals (default: from the current positions).
    """
    p, c = particles, contacts
    dx = p.x[c.j] - p.x[c.i]
    dy = p.y[c.j] - p.y[c.i]
    d = np.hypot(dx, dy)
    if nx is None:
        nx, ny = dx / d, dy / d
    delta_n = d - (p.r[c.i] + p.r[c.j])
    a_i = p.r[c.i] + 0.5 * delta_n
    a_j = p.r[c.j] + 0.5 * delta_n
    fx = fn * nx - fs * ny
    fy = fn * ny + fs * nx
    w = a_i * in_region[c.i] + a_j * in_region[c.j]  # both branch terms are along +n times F_i
    s = np.array([np.sum(w * nx * fx), np.sum(w * ny * fy), np.sum(w * nx * fy), np.sum(w * ny * fx)])
    return s / (area * p.thickness)
