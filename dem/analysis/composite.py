"""Composite beam theory of the reinforced 4PB beam (thesis Section 5.8.1.1, eq 5.18-5.20).

    EI_bar = EI + E_f I_f                                                                        (5.18)
    I_f = 2 A_f (d_f / 2)^2        (two grid layers at the distance d_f/2 from the neutral axis)   (5.19)
    F_v = 384 EI_bar delta_v,mid / (6.81 L^3),   delta_v,mid = 1.15 delta_v                     (5.20)

*Reading of eq 5.20* (the thesis is ambiguous; config key ``fiber.eq520_reading``): eq 5.20 is the
Euler-Bernoulli midspan deflection of a simply supported span L_s loaded at its thirds by a total force P,
delta_mid = 23 P L_s^3 / (1296 EI) (1296/23 = 56.35 = 384/6.81), and 1.15 = 23/20 is exactly
delta_mid/delta_load of that beam. It holds with L = L_s = 3 A (the distance between the outer supports,
0.6 m) and F_v the *total* force of the two load points ("consistent", the default): then it is the same
formula as :func:`dem.specimens.beam.beam_theory_force`, 2 F_point = 2 * 6 EI delta_v / (5 A^3). The
text's literal reading ("L is the length of the beam", 0.63 m, and F_v the force per load point as in
Table 5.1) gives an EI 1.73 times smaller for the same force ("literal"). The identified EI of the
unreinforced beam, and so the predicted relative gain E_f I_f / EI, depend on this reading; the measured
forces do not. Units: N, m, Pa.
"""
from __future__ import annotations

from dem.errors import ConfigError

READINGS = ("consistent", "literal")


def fiber_inertia(a_f, d_f):
    """Eq 5.19: I_f = 2 A_f (d_f/2)^2 [m^4]; a_f: section of one layer [m^2]; d_f: distance between the
    two layers [m] (each at d_f/2 from the neutral axis)."""
    return 2.0 * a_f * (0.5 * d_f) ** 2


def composite_ei(ei, e_f, a_f, d_f):
    """Eq 5.18: EI_bar = EI + E_f I_f [N m^2]."""
    return ei + e_f * fiber_inertia(a_f, d_f)


def _constants(reading, span, length):
    """(force factor, length) of eq 5.20: F_eq520 = factor * F_point."""
    if reading not in READINGS:
        raise ConfigError(f"fiber.eq520_reading = {reading!r}; allowed: {', '.join(READINGS)}")
    if reading == "consistent":
        return 2.0, 3.0 * span
    return 1.0, length


def eq520_force(ei, delta_v, *, span=0.2, length=0.63, reading="consistent"):
    """Eq 5.20: the force per load point [N] of a beam of flexural stiffness ei [N m^2] at the load-point
    displacement delta_v [m] (module docstring for ``reading``; span: distance A between supports [m])."""
    factor, ell = _constants(reading, span, length)
    return 384.0 * ei * 1.15 * delta_v / (6.81 * ell**3) / factor


def eq520_ei(force_point, delta_v, *, span=0.2, length=0.63, reading="consistent"):
    """Eq 5.20 inverted: EI [N m^2] from the force per load point [N] at delta_v [m]."""
    factor, ell = _constants(reading, span, length)
    return factor * force_point * 6.81 * ell**3 / (384.0 * 1.15 * delta_v)
