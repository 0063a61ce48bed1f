"""Install linear contact bonds (thesis Section 3.2) between touching particles."""
from __future__ import annotations

import numpy as np

from dem import detection
from dem.laws import BOND
from dem.state import Contacts, Particles


def bond_strengths(particles: Particles, ci, cj, *, fn_max=None, fs_max=None, sigma_n=None, sigma_s=None):
    """Per-contact strengths [N]: given as forces, or as stresses sigma = f / (2 t min(R_i, R_j)) (eq 4.11)."""
    if (fn_max is None) == (sigma_n is None):
        raise ValueError("give exactly one of fn_max [N] and sigma_n [Pa]")
    if (fs_max is None) == (sigma_s is None):
        raise ValueError("give exactly one of fs_max [N] and sigma_s [Pa]")
    area = 2.0 * particles.thickness * np.minimum(particles.r[ci], particles.r[cj])
    fn = np.full(ci.size, float(fn_max)) if fn_max is not None else float(sigma_n) * area
    fs = np.full(ci.size, float(fs_max)) if fs_max is not None else float(sigma_s) * area
    for name, v in (("fn_max", fn), ("fs_max", fs)):
        if v.size and not np.all(v > 0):
            raise ValueError(f"{name} must be > 0 N, got {float(v.min())!r}")
    return fn, fs


def make_bonds(particles: Particles, e_cmod, k_ratio, *, fn_max=None, fs_max=None, sigma_n=None, sigma_s=None,
               bond_gap=None, mu=0.5, material=0) -> Contacts:
    """Bonded contacts (law BOND) between every pair whose gap is <= bond_gap [m].

    bond_gap defaults to 1e-6 * mean radius (touching). kn, ks follow eq 3.5.
    """
    if not e_cmod > 0:
        raise ValueError(f"e_cmod must be > 0 Pa, got {e_cmod!r}")
    if not k_ratio > 0:
        raise ValueError(f"k_ratio = kn/ks must be > 0, got {k_ratio!r}")
    if bond_gap is None:
        bond_gap = 1e-6 * float(np.mean(particles.r))
    if not bond_gap >= 0:
        raise ValueError(f"bond_gap must be >= 0 m, got {bond_gap!r}")
    ci, cj = detection.candidate_pairs(particles.x, particles.y, particles.r, bond_gap)
    r = particles.r
    kn = e_cmod * particles.thickness * 2.0 * np.minimum(r[ci], r[cj]) / (r[ci] + r[cj])
    fn, fs = bond_strengths(particles, ci, cj, fn_max=fn_max, fs_max=fs_max, sigma_n=sigma_n, sigma_s=sigma_s)
    return Contacts(ci, cj, BOND, kn, kn / k_ratio, fn_max=fn, fs_max=fs, mu=mu, material=material)
