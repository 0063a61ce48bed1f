"""Fatigue specimens: the 4-point-bending beam (thesis Section 5.5.1, Figure 5.10) and the
tension-compression bar (Section 5.4, Figure 5.7).

4PB beam, box [0, L] x [0, h] (L = 630 mm, h = 100 mm), neutral axis y = h/2:

* supports at x = overhang + k A, k = 0..3 (A = 200 mm, overhang 15 mm: 15, 215, 415, 615 mm); outer
  supports (1, 4) fixed, inner ones (2, 3) driven by the amplitude delta_v (eq 5.15).
* each support is a group of particles on the neutral axis spanning ``support_length`` (10 mm) along the
  beam: the particles whose centre lies within support_length/2 of the support's x and within
  ``support_band``/2 of the neutral axis. *Choice*: the thesis gives the length but not the height of the
  "vertical range of particles"; a single row holds only 3-4 particles of 1.45 mm (1 of 2.9 mm), which
  concentrates the load, so the band height is a config key, default 6 mm (the counts are reported,
  :func:`four_point_bending_layout`). Each particle of a group gets the support's vertical displacement;
  its horizontal displacement and rotation are free (a roller along the neutral axis).
* the horizontal rigid-body mode is removed by holding u_x of the one particle nearest to the centre of
  the beam (x = L/2 on the neutral axis), which carries no force by symmetry.
* damage is switched off for the contacts whose contact point lies in a ``zone_length`` x
  ``zone_height`` rectangle (10 mm along the beam x 15 mm across it: the thesis's "10 mm x 15 mm",
  read length first) centred on each support (symmetric about the neutral axis).
* F_v: the mean of the vertical support forces of the two driven supports (the force per load point of
  Table 5.1 and of the beam formula).

Tension-compression bar, box [0, L] x [0, w]: the particles whose edge lies within ``band`` (default half
the mean radius) of the left / right end form the two ends; the left end is held in x, the right end
moved by delta_h in x (u_y and rotations free); u_y of the particle nearest to the centre is held (the
vertical rigid-body mode). F_h: the horizontal support force on the right end.
"""
from __future__ import annotations

import math

import numpy as np

from dem.errors import ConfigError

SUPPORT_NAMES = ("support1", "support2", "support3", "support4")
DRIVEN = ("support2", "support3")


def delta_v_from_strain(eps_max, span, height):
    """Eq 5.15: delta_v = 5 A^2 eps_max / (3 h) [m] (A: distance between adjacent supports [m])."""
    return 5.0 * span**2 * eps_max / (3.0 * height)


def beam_theory_force(e_young, thickness, height, span, eps_max):
    """Euler-Bernoulli force per load point for eps_max at the outer fibre: F = 2 E I eps / (A h) [N],
    I = t h^3 / 12 (Section 5.5.1; 13,750 N for E = 11 GPa, t = 1 m, h = 0.1 m, A = 0.2 m, 150 um/m)."""
    inertia = thickness * height**3 / 12.0
    return 2.0 * e_young * inertia * eps_max / (span * height)


def timoshenko_force(e_young, nu, thickness, height, span, eps_max):
    """Force per load point that imposes eq 5.15's delta_v on a Timoshenko beam [N] (shear factor 5/6,
    G = E / (2 (1 + nu))): delta = F (5 A^3 / (6 E I) + A / (kappa G t h)). For comparison only."""
    inertia = thickness * height**3 / 12.0
    g = e_young / (2.0 * (1.0 + nu))
    compliance = 5.0 * span**3 / (6.0 * e_young * inertia) + span / (5.0 / 6.0 * g * thickness * height)
    return delta_v_from_strain(eps_max, span, height) / compliance


def fibre_strain(x, y, ux, *, x_centre, half_width, height):
    """Extreme-fibre strains eps_xx [-] at y = 0 and y = height of the beam section around x_centre [m],
    measured from particle displacements: least-squares fit u_x = a + b x + c y + d x y over the particles
    with |x - x_centre| < half_width, eps_xx(y) = b + d y. Returns (eps at y = 0, eps at y = height).

    Used to check that the imposed delta_v of eq 5.15 (Euler-Bernoulli) gives eps_max at mid-span
    (docs/fatigue.md, "Why our fatigue life differs"): shear deformation of the deep beam (h / A = 0.5)
    and the local deformation at the supports take part of delta_v.
    """
    x = np.asarray(x, float)
    y = np.asarray(y, float)
    ux = np.asarray(ux, float)
    sel = np.abs(x - x_centre) < half_width
    if sel.sum() < 4:
        raise ConfigError(f"fibre_strain: {int(sel.sum())} particles within half_width = {half_width!r} m of "
                          f"x = {x_centre!r} m; at least 4 are needed")
    a = np.column_stack([np.ones(sel.sum()), x[sel], y[sel], x[sel] * y[sel]])
    coef, *_ = np.linalg.lstsq(a, ux[sel], rcond=None)
    return float(coef[1]), float(coef[1] + coef[3] * height)


def _positive(name, v):
    if not (isinstance(v, (int, float, np.floating)) and math.isfinite(v) and v > 0):
        raise ConfigError(f"{name} = {v!r} m; it must be > 0")


def four_point_bending_layout(particles, contacts, *, length=0.63, height=0.1, span=0.2, overhang=0.015,
                              support_length=0.010, support_band=0.006, zone_length=0.010,
                              zone_height=0.015):
    """Groups and damage switch of the 4PB beam (module docstring). Lengths [m].

    Returns a dict: support1..4 -> particle indices, x_support [m] (4), pin -> index of the particle whose
    u_x is held, active -> per-contact damage switch (False inside the zones), counts -> particles per
    support group.
    """
    for k, v in (("length", length), ("height", height), ("span", span), ("support_length", support_length),
                 ("support_band", support_band), ("zone_length", zone_length), ("zone_height", zone_height)):
        _positive(k, v)
    if not (overhang >= 0 and overhang + 3 * span <= length):
        raise ConfigError(f"overhang = {overhang!r} m with span = {span!r} m: the supports (overhang + 3 span) "
                          f"must lie inside the beam length {length!r} m")
    p = particles
    y0 = 0.5 * height
    xs = overhang + span * np.arange(4)
    out = {"x_support": xs}
    counts = []
    for name, x in zip(SUPPORT_NAMES, xs):
        idx = np.nonzero((np.abs(p.x - x) <= 0.5 * support_length) & (np.abs(p.y - y0) <= 0.5 * support_band))[0]
        if idx.size == 0:
            raise ConfigError(f"4PB {name} at x = {x:.4f} m holds no particle: support_length = "
                              f"{support_length!r} m x support_band = {support_band!r} m is smaller than a "
                              f"particle (mean radius {float(np.mean(p.r)):.4g} m); enlarge support_band")
        out[name] = idx
        counts.append(int(idx.size))
    out["counts"] = counts
    out["pin"] = int(np.argmin((p.x - 0.5 * length) ** 2 + (p.y - y0) ** 2))
    c = contacts
    # contact point: on the line of centres at R_i + delta_n / 2 from centre i
    d = np.hypot(p.x[c.j] - p.x[c.i], p.y[c.j] - p.y[c.i])
    a_i = p.r[c.i] + 0.5 * (d - p.r[c.i] - p.r[c.j])
    cx = p.x[c.i] + a_i * (p.x[c.j] - p.x[c.i]) / d
    cy = p.y[c.i] + a_i * (p.y[c.j] - p.y[c.i]) / d
    in_zone = np.zeros(c.m, bool)
    for x in xs:
        in_zone |= (np.abs(cx - x) <= 0.5 * zone_length) & (np.abs(cy - y0) <= 0.5 * zone_height)
    out["active"] = ~in_zone
    out["contact_x"] = cx
    out["contact_y"] = cy
    return out


def tension_compression_layout(particles, contacts, *, band=None):
    """Ends and pin of the tension-compression bar (module docstring). Returns a dict left, right (indices),
    pin, length, width [m], contact_x, contact_y [m]."""
    p = particles
    if band is None:
        band = 0.5 * float(np.mean(p.r))
    _positive("band", band)
    ext = {"x_min": float(np.min(p.x - p.r)), "x_max": float(np.max(p.x + p.r)),
           "y_min": float(np.min(p.y - p.r)), "y_max": float(np.max(p.y + p.r))}
    groups = {"left": np.nonzero(p.x - p.r <= ext["x_min"] + band)[0],
              "right": np.nonzero(p.x + p.r >= ext["x_max"] - band)[0]}
    xm = 0.5 * (ext["x_min"] + ext["x_max"])
    ym = 0.5 * (ext["y_min"] + ext["y_max"])
    c = contacts
    d = np.hypot(p.x[c.j] - p.x[c.i], p.y[c.j] - p.y[c.i])
    a_i = p.r[c.i] + 0.5 * (d - p.r[c.i] - p.r[c.j])
    return {"left": groups["left"], "right": groups["right"],
            "pin": int(np.argmin((p.x - xm) ** 2 + (p.y - ym) ** 2)),
            "length": ext["x_max"] - ext["x_min"], "width": ext["y_max"] - ext["y_min"],
            "contact_x": p.x[c.i] + a_i * (p.x[c.j] - p.x[c.i]) / d,
            "contact_y": p.y[c.i] + a_i * (p.y[c.j] - p.y[c.i]) / d}
