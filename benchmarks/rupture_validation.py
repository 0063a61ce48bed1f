"""The sequentially linear solver against the explicit engine on cracked plates (issue 25, validation).

For each (packing, half crack a): the explicit run of :func:`dem.experiments.tension.uniaxial_tension` at
each velocity of ``--velocities`` (the campaign's loading; halving the velocity shows whether the rate is
converged) and the sequentially linear run (:mod:`dem.experiments.tension_quasi_static`) of the same plate,
both to 0.5 Sigma_max after the peak. Reported per plate: Sigma_max of each run, the relative differences,
the Jaccard index |A & B| / |A | B| of the first 80 % broken bonds (80 % of the smaller of the two counts,
in each run's own order; also between the explicit runs at successive rates, the metric's own spread),
how many breaks both runs share at the start of their lists in the same order, the distance from each
quasi-static break to the nearest explicit one (median, 90 %, max), the break counts, the solver counters
and the wall times. (The Jaccard index by order is low where the crack runs unstably after the peak:
the quasi-static sequence takes the weaker tip to the end first, the explicit run drives both at once.)

  nice python benchmarks/rupture_validation.py --packing P.h5 --half-crack 0 0.006 \
      --velocities 0.01 0.005 0.0025 --json out.json
"""
from __future__ import annotations

import argparse
import json
import sys
import time

import numpy as np

#: the cracked-plate campaign's contact values (config/config.yaml, cracked_plate)
PLATE = {"e_cmod": 2.0e10, "k_ratio": 3.5, "fn_max": 7.2e3, "fs_max": 7.2e3}


def first_broken(breaks_i, breaks_j, n):
    """Set of the first n broken bonds, each as the pair (i, j) with i < j."""
    i = np.asarray(breaks_i[:n], np.int64)
    j = np.asarray(breaks_j[:n], np.int64)
    return set(zip(np.minimum(i, j).tolist(), np.maximum(i, j).tolist()))


def jaccard_first(breaks_a, breaks_b, fraction=0.8):
    """Jaccard index of the first ``fraction`` of the broken bonds of two runs (their own orders)."""
    n = int(fraction * min(len(breaks_a["contact_i"]), len(breaks_b["contact_i"])))
    a = first_broken(breaks_a["contact_i"], breaks_a["contact_j"], n)
    b = first_broken(breaks_b["contact_i"], breaks_b["contact_j"], n)
    return len(a & b) / max(len(a | b), 1), n


def leading_identical(breaks_a, breaks_b):
    """How many breaks the two runs share at the start of their lists, in the same order."""
    k = 0
    ia, ja, ib, jb = breaks_a["contact_i"], breaks_a["contact_j"], breaks_b["contact_i"], breaks_b["contact_j"]
    while k < min(len(ia), len(ib)) and sorted((ia[k], ja[k])) == sorted((ib[k], jb[k])):
        k += 1
    return k


def path_distance(breaks_a, breaks_b):
    """Distance [m] from each break of run a to the nearest break of run b: (median, 90 % quantile, max)."""
    ax, ay = np.asarray(breaks_a["x"]), np.asarray(breaks_a["y"])
    bx, by = np.asarray(breaks_b["x"]), np.asarray(breaks_b["y"])
    if ax.size == 0 or bx.size == 0:
        return float("nan"), float("nan"), float("nan")
    d = np.sqrt((ax[:, None] - bx[None, :]) ** 2 + (ay[:, None] - by[None, :]) ** 2).min(axis=1)
    return float(np.median(d)), float(np.quantile(d, 0.9)), float(d.max())


def compare_plate(particles, width, height, half_crack, velocities, closure="normal", refactor_iters=40):
    from dem.experiments.tension import uniaxial_tension
    from dem.experiments.tension_quasi_static import uniaxial_tension_quasi_static

    t0 = time.perf_counter()
    qs = uniaxial_tension_quasi_static(particles, width, height, half_crack=half_crack, closure=closure,
                                       refactor_iters=refactor_iters, **PLATE)
    qs_wall = time.perf_counter() - t0
    r = qs.rupture
    out = {"half_crack": half_crack, "n_particles": int(particles.n),
           "quasi_static": {"sigma_max": qs.sigma_max, "n_breaks": r.n_events, "n_solves": r.n_solves,
                            "n_factorisations": r.n_factorisations, "cg_iterations": r.cg_iterations,
                            "closure_iterations": r.closure_iterations, "n_detached": int(r.detached_particles.size),
                            "stopped_by": r.stopped_by, "wall_s": qs_wall, "closure": closure,
                            "energy_released": float(r.energy_released.sum())},
           "explicit": {}}
    qb = r.breaks()
    ex_breaks = {}
    for v in velocities:
        t0 = time.perf_counter()
        ex = uniaxial_tension(particles, width, height, half_crack=half_crack, velocity=v, progress=False, **PLATE)
        wall = time.perf_counter() - t0
        jac, n80 = jaccard_first(ex.breaks, qb)
        ex_breaks[v] = ex.breaks
        out["explicit"][str(v)] = {"sigma_max": ex.sigma_max, "n_breaks": len(ex.breaks["step"]),
                                   "n_steps": ex.n_steps, "wall_s": wall,
                                   "qs_minus_explicit": (qs.sigma_max - ex.sigma_max) / ex.sigma_max,
                                   "jaccard_first80": jac, "n_compared": n80,
                                   "leading_identical": leading_identical(qb, ex.breaks),
                                   "qs_to_explicit_distance_m": path_distance(qb, ex.breaks)}
    vs = sorted(velocities, reverse=True)
    for a, b in zip(vs, vs[1:]):
        sa, sb = out["explicit"][str(a)]["sigma_max"], out["explicit"][str(b)]["sigma_max"]
        out.setdefault("rate_change", {})[f"{a}->{b}"] = (sb - sa) / sa
        # the metric's own noise: the same explicit plate at two rates
        out.setdefault("explicit_vs_explicit_jaccard_first80", {})[f"{a}-{b}"] = jaccard_first(ex_breaks[a],
                                                                                               ex_breaks[b])[0]
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--packing", nargs="+", required=True)
    ap.add_argument("--half-crack", nargs="+", type=float, default=[0.0])
    ap.add_argument("--velocities", nargs="+", type=float, default=[0.01, 0.005])
    ap.add_argument("--closure", default="normal")
    ap.add_argument("--refactor-iters", type=int, default=40)
    ap.add_argument("--json", default=None, help="write the figures to this file too")
    args = ap.parse_args(argv)
    from dem.packing import load_packing

    rows = []
    for path in args.packing:
        pk = load_packing(path)
        for a in args.half_crack:
            row = compare_plate(pk.particles, pk.width, pk.height, a, args.velocities, args.closure,
                                args.refactor_iters)
            row["packing"] = path
            rows.append(row)
            print(json.dumps(row), flush=True)
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
