"""Fiber glass grids of the 4PB beam: reinforcement bars and interface layers (thesis Section 5.8).

Beam build (Section 5.2): three layers of heights h/4, h/2, h/4; the grids lie between them, on the lines
y = h/4 and y = 3h/4 (beam box [0, L] x [0, h]).

Reinforcement bars (Section 5.8.1, eq 5.17, Figure 5.25): the yarns of one grid layer become elastic BAR
contacts (:mod:`dem.laws.bar`: tension and compression along the line of centres, no shear, never broken,
never damaged) linking *consecutive particles lying on the grid line*: the particles whose disk the line
y = y_f crosses (|y_i - y_f| <= R_i), sorted by x, each linked to the next one. Stiffness of segment i

    k_f,i = E_f A_f / l_i                                                                       (5.17)

with l_i the distance between the centres of the linked particles and A_f the total fiber cross-section of
one layer: ``a_f`` per metre of beam width times the disk thickness t (thesis: 30 x 4e-6 m^2 per metre).
E_f is not given by the thesis; the config default 73 GPa is a handbook value for E-glass, a choice.
Perfect adhesion: a bar acts on the particle centres, so cracks and defects can cross the grid line.

Interface layers (Section 5.8.2, Figure 5.29a): the bonded contacts whose line of centres crosses a grid
line ((y_i - y_f)(y_j - y_f) < 0) take the interface properties: normal stiffness k_n,int and
k_s,int = k_n,int / k_ratio_int (thesis: k_ratio 4.5), elastic and never damaged (their damage switch is
off). Bars are not counted among them (they are separate contacts).

Coupled model (Section 5.8.3, Figure 5.33): the bars lie "inside the middle layer close to the
interfaces"; the thesis gives no distance. *Choice* (config key ``fiber.coupled_bar_offset``): the bar
lines are moved into the middle layer by ``offset`` (default one mean particle diameter), y = h/4 + offset
and 3h/4 - offset, so that the bar particles are mostly not the particles cut by the interface lines.
Units: m, N, Pa.
"""
from __future__ import annotations

import math

import numpy as np

from dem.errors import ConfigError
from dem.laws import BAR
from dem.laws.bar import REST_LENGTH
from dem.state import N_PARAM, Contacts


def grid_lines(height, offset=0.0):
    """The two grid lines of the three-layer beam [m]: (h/4 + offset, 3h/4 - offset)."""
    if not (math.isfinite(height) and height > 0):
        raise ConfigError(f"height = {height!r} m; it must be > 0")
    if not (math.isfinite(offset) and 0.0 <= offset < 0.25 * height):
        raise ConfigError(f"bar offset = {offset!r} m; it must be >= 0 and < h/4 = {0.25 * height:.4g} m "
                          f"(inside the middle layer)")
    return (0.25 * height + offset, 0.75 * height - offset)


def line_particles(particles, y_line):
    """Indices of the particles whose disk the line y = y_line crosses (|y - y_line| <= R), sorted by x."""
    p = particles
    idx = np.nonzero(np.abs(p.y - y_line) <= p.r)[0]
    return idx[np.argsort(p.x[idx], kind="stable")]


def bar_contacts(particles, y_lines, e_f, a_f_per_m):
    """BAR contacts of the grid layers (module docstring, eq 5.17).

    y_lines: grid line heights [m]; e_f: fiber Young's modulus [Pa]; a_f_per_m: fiber cross-section of one
    layer per metre of beam width [m^2/m], scaled by the disk thickness t [m]. param[:, REST_LENGTH] holds the
    rest length l_i [m]. Returns Contacts (kn = E_f A_f / l_i [N/m], ks = 0).
    """
    if not (math.isfinite(e_f) and e_f > 0):
        raise ConfigError(f"fiber.e_f = {e_f!r} Pa; the fiber Young's modulus must be > 0")
    if not (math.isfinite(a_f_per_m) and a_f_per_m > 0):
        raise ConfigError(f"fiber.a_f = {a_f_per_m!r} m^2/m; the fiber section per metre must be > 0")
    a_f = a_f_per_m * particles.thickness
    ii, jj = [], []
    for y in y_lines:
        idx = line_particles(particles, y)
        if idx.size < 2:
            raise ConfigError(f"grid line y = {y:.5g} m crosses {idx.size} particle(s); a bar needs >= 2")
        ii.append(idx[:-1])
        jj.append(idx[1:])
    a = np.concatenate(ii)
    b = np.concatenate(jj)
    i, j = np.minimum(a, b), np.maximum(a, b)     # the Contacts convention i < j
    length = np.hypot(particles.x[j] - particles.x[i], particles.y[j] - particles.y[i])
    if not np.all(length > 0):
        raise ConfigError("grid line: two linked particles share a centre (segment length 0 m)")
    kn = e_f * a_f / length
    param = np.zeros((i.size, N_PARAM))
    param[:, REST_LENGTH] = length
    z = np.zeros(i.size)
    return Contacts(i, j, BAR, kn, z, fn_max=np.full(i.size, np.inf), fs_max=np.full(i.size, np.inf),
                    mu=z, param=param)


def crossing_mask(particles, contacts, y_lines):
    """Contacts whose line of centres crosses one of the lines y = y_lines [m] (interface contacts)."""
    yi = particles.y[contacts.i]
    yj = particles.y[contacts.j]
    m = np.zeros(contacts.m, bool)
    for y in y_lines:
        m |= (yi - y) * (yj - y) < 0.0
    return m


def with_interface(contacts, mask, kn_int, k_ratio_int):
    """A copy of ``contacts`` whose masked entries get kn = kn_int [N/m], ks = kn_int / k_ratio_int."""
    if not (math.isfinite(kn_int) and kn_int > 0):
        raise ConfigError(f"interface kn_int = {kn_int!r} N/m; it must be > 0")
    if not (math.isfinite(k_ratio_int) and k_ratio_int > 0):
        raise ConfigError(f"interface k_ratio = {k_ratio_int!r}; kn/ks must be > 0")
    c = Contacts(**{k: getattr(contacts, k).copy() for k in contacts.FIELDS})
    c.kn[mask] = kn_int
    c.ks[mask] = kn_int / k_ratio_int
    return c
