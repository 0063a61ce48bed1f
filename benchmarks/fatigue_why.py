"""Why our 4PB fatigue life differs from the thesis's (docs/fatigue.md, "Why our fatigue life differs").

A measurement script, not a test: one variant per call, printed as one JSON line.

    python benchmarks/fatigue_why.py --packing results/packings/fatigue4pb_r2.9/seed1.h5 --variant base

Variants (each changes one thing against the default run of config/config.yaml `fatigue`):

* ``base``: the default run (adaptive tol 0.02, C 1e9, alpha -2, beta 3, 150 um/m, 6 mm support band).
* ``theta_normal``: theta of eq 5.10 measured from the normal instead of the tangential direction
  (cos theta = fn/|f|, sin theta = fs/|f|), |eps| taken.
* ``magnitude``: eps = |(delta_n, delta_s)| / (R_i + R_j) (the relative displacement's length, not its
  projection on the force direction).
* ``normal_only``: eps = |delta_n| / (R_i + R_j).
* ``band3.2``, ``block10``: support groups 10 mm x 3.2 mm (one row) and 10 mm x 10 mm.
* ``clamped``: the support disks also held in u_x and rotation (a PFC-style "fix" of the support balls).
* ``nozone``, ``zone20x30``: no damage-free zone; 20 mm x 30 mm zones.
* ``double_rate``: two damaging half-cycles per cycle (|eps| rises from 0 to eps_a twice per cycle):
  C doubled.

Options: ``--intact-only`` (one solve: strains only, no fatigue run), ``--bond-gap`` (bond pairs closer than
this gap [m]), ``--eps-max``, ``--tol``. Run it from the repository root with ``PYTHONPATH=$PWD`` so that
it imports this worktree's ``dem``.

Each run also reports the mid-span extreme-fibre strain measured from the particle displacements of the
intact beam (least-squares fit u_x = a + b x + c y + d x y over the disks with |x - L/2| < 50 mm;
eps_xx = b + d y at y = 0 and y = h) and statistics of the intact contact strains eps0 in the constant-
moment zone.
"""
from __future__ import annotations

import argparse
import json
import math
import time

import numpy as np

from dem.experiments import fatigue4pb as f4
from dem.solver.fatigue_cycles import FatigueParams, run_fatigue
from dem.packing import load_packing
from dem.laws import l2r
from dem.specimens.beam import SUPPORT_NAMES, fibre_strain

_ORIG = l2r.equivalent_strains


def _strains_theta_normal(dn, ds, kn, ks, ri, rj, out):
    fn = kn * dn
    fs = ks * ds
    f = np.hypot(fn, fs)
    with np.errstate(invalid="ignore", divide="ignore"):
        e = np.abs(dn * fs + ds * fn) / (f * (ri + rj))
    out[:] = np.where(f > 0, e, 0.0)
    return out


def _strains_magnitude(dn, ds, kn, ks, ri, rj, out):
    out[:] = np.hypot(dn, ds) / (ri + rj)
    return out


def _strains_normal(dn, ds, kn, ks, ri, rj, out):
    out[:] = np.abs(dn) / (ri + rj)
    return out


STRAINS = {"theta_normal": _strains_theta_normal, "magnitude": _strains_magnitude,
           "normal_only": _strains_normal}


def midspan_strain(particles, u, length, height, half_width=0.05):
    """Extreme-fibre eps_xx [-] at y = 0 and y = h (:func:`dem.specimens.beam.fibre_strain`)."""
    return fibre_strain(particles.x, particles.y, u[:, 0], x_centre=0.5 * length, half_width=half_width,
                        height=height)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--packing", required=True)
    ap.add_argument("--variant", default="base")
    ap.add_argument("--eps-max", type=float, default=150e-6)
    ap.add_argument("--tol", type=float, default=0.02)
    ap.add_argument("--intact-only", action="store_true", help="measure the intact beam only (one solve)")
    ap.add_argument("--bond-gap", type=float, default=None, help="bond pairs closer than this gap [m]")
    a = ap.parse_args()
    v = a.variant
    particles = load_packing(a.packing).particles
    particles.thickness = 1.0
    layout = dict(span=0.2, overhang=0.015, support_length=0.01, support_band=0.006, zone_length=0.01,
                  zone_height=0.015)
    if v == "band3.2":
        layout["support_band"] = 0.0032
    elif v == "block10":
        layout["support_band"] = 0.010
    elif v == "nozone":
        layout["zone_length"] = layout["zone_height"] = 1e-9
    elif v == "zone20x30":
        layout["zone_length"], layout["zone_height"] = 0.02, 0.03
    problem, info = f4.setup_4pb(particles, e_cmod=2e10, k_ratio=4.5, eps_max=a.eps_max, layout=layout,
                                 bond_gap=a.bond_gap)
    if v == "clamped":
        for name in SUPPORT_NAMES:
            problem.solver.prescribe(name, ux=0.0, rotation=0.0)
    c = 2e9 if v == "double_rate" else 1e9
    if v in STRAINS:
        l2r.equivalent_strains = STRAINS[v]
    params = FatigueParams(c=c, alpha=-2.0, beta=3.0, integrator="adaptive", tol=a.tol, stop_ratio=0.4)
    # intact solution: mid-span strain and contact strains
    sol = problem.solver.solve(np.ones(problem.m))
    p = info["particles"]
    e_bot, e_top = midspan_strain(p, sol.u, info["length"], info["height"])
    dn, ds = problem.solver.relative_displacements(sol)
    eps0 = np.zeros(problem.m)
    l2r.equivalent_strains(dn, ds, problem.kn, problem.ks, problem.r_i, problem.r_j, eps0)
    lay = info["layout"]
    cx, cy = lay["contact_x"], lay["contact_y"]
    mid = (np.abs(cx - 0.315) < 0.1) & lay["active"]
    fibre = mid & ((cy < 0.01) | (cy > 0.09))
    f0 = float(problem.measure(sol))
    t0 = time.process_time()
    if a.intact_only:
        res = None
    else:
        res = run_fatigue(problem, params)
    l2r.equivalent_strains = _ORIG
    out = {"variant": v, "packing": a.packing, "eps_max": a.eps_max, "n_particles": info["n_particles"],
           "support_counts": info["support_counts"], "F_v0": f0,
           "eps_fibre_bottom": e_bot, "eps_fibre_top": e_top,
           "eps0_mid_p99_over_epsmax": float(np.percentile(eps0[mid], 99) / a.eps_max),
           "eps0_mid_max_over_epsmax": float(eps0[mid].max() / a.eps_max),
           "eps0_fibre_mean_over_epsmax": float(eps0[fibre].mean() / a.eps_max),
           "eps0_fibre_L4_over_epsmax": float(np.mean(eps0[fibre] ** 4) ** 0.25 / a.eps_max),
           "eps0_all_max_active_over_epsmax": float(eps0[lay["active"]].max() / a.eps_max),
           "n_contacts": info["n_contacts"], "bond_gap": a.bond_gap,
           "life": res.cycles_to_stop if res else None, "n_solves": res.n_solves if res else 0,
           "cpu_s": time.process_time() - t0}
    print(json.dumps(out))


if __name__ == "__main__":
    main()
