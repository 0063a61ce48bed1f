"""Cracks and boundary bands on bonded packings (thesis 3.5.3.1, Figure 3.10c; 3.6, Figure 3.12).

A crack is a straight segment; every persistent contact whose centre-to-centre line crosses it is removed,
so the crack follows the granular structure (the crack faces are the particles on either side).
"""
from __future__ import annotations

import numpy as np

from dem.state import Contacts, Particles


def _segments_cross(ax, ay, bx, by, cx, cy, dx, dy):
    """Vectorised test: does segment A-B (arrays) cross segment C-D (scalars)?

    C and D must lie strictly on opposite sides of line AB (a bond parallel to, or collinear with, the crack
    does not cross it); an end of A-B lying on the crack line counts as crossing."""
    def orient(px, py, qx, qy, rx, ry):
        return (qx - px) * (ry - py) - (qy - py) * (rx - px)

    o1 = orient(ax, ay, bx, by, cx, cy)
    o2 = orient(ax, ay, bx, by, dx, dy)
    o3 = orient(cx, cy, dx, dy, ax, ay)
    o4 = orient(cx, cy, dx, dy, bx, by)
    return (o1 * o2 < 0) & (o3 * o4 <= 0)


def crossing_contacts(particles: Particles, contacts: Contacts, p0, p1) -> np.ndarray:
    """Boolean mask of the contacts whose line of centres crosses the segment p0-p1 [m]."""
    x, y = particles.x, particles.y
    i, j = contacts.i, contacts.j
    return _segments_cross(x[i], y[i], x[j], y[j], float(p0[0]), float(p0[1]), float(p1[0]), float(p1[1]))


def cut(particles: Particles, contacts: Contacts, p0, p1) -> tuple[Contacts, int]:
    """Remove the contacts crossing the segment p0-p1; returns (contacts, number removed)."""
    if np.allclose(p0, p1):
        return contacts, 0
    cross = crossing_contacts(particles, contacts, p0, p1)
    return contacts.take(np.nonzero(~cross)[0]), int(np.count_nonzero(cross))


def centre_crack(particles: Particles, contacts: Contacts, half_length, width, height, angle=0.0):
    """A central crack of length 2a (half_length a [m]) through the middle of a width x height plate.

    angle [rad] is measured from the x axis (0: a mode-I crack for loading along y).
    """
    if not 0 <= half_length < 0.5 * width:
        raise ValueError(f"half crack length a = {half_length!r} m must be >= 0 and < half the plate width "
                         f"{0.5 * width!r} m")
    c = np.array([0.5 * width, 0.5 * height])
    d = half_length * np.array([np.cos(angle), np.sin(angle)])
    return cut(particles, contacts, c - d, c + d)


def band(particles: Particles, axis: str, side: str, thickness) -> np.ndarray:
    """Indices of the particles whose centres lie within ``thickness`` [m] of the packing's extreme
    along axis 'x' or 'y', on side 'min' or 'max': those whose surface comes within ``thickness`` of the
    outermost particle surface on that side."""
    if axis not in ("x", "y") or side not in ("min", "max"):
        raise ValueError(f"band axis must be 'x' or 'y' and side 'min' or 'max', got {axis!r}, {side!r}")
    c = particles.x if axis == "x" else particles.y
    r = particles.r
    if side == "min":
        edge = float(np.min(c - r))
        return np.nonzero(c - r - edge <= thickness)[0]
    edge = float(np.max(c + r))
    return np.nonzero(edge - (c + r) <= thickness)[0]
