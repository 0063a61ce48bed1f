"""Benchmarks: ``python -m dem bench [--case engine|packing] [--json]`` (issue 2, section 5).

Cases are registered in :data:`CASES` (name -> function(args) -> dict of figures); a later case
(e.g. ``fatigue4pb``) adds one function and one entry.

- ``engine``: single-threaded explicit run of a bonded triangular lattice of equal disks (every
  neighbour contact bonded by :func:`dem.bonding.make_bonds`, bottom row fixed, top row pulled at a
  prescribed velocity), ``--steps`` steps through :meth:`Simulation.run` (Verlet-list detection,
  group recording and divergence checks at their defaults), JIT compilation excluded (a small
  lattice is run first). Figures per size: contact_steps_per_s = contacts x steps / wall time,
  particle_steps_per_s = particles x steps / wall time; the best of ``--repeat`` runs is reported.
- ``packing``: wall time of ``dem.packing.generate_packing(0.096, 0.288, 0.0006, seed=1)``, the
  thesis's cracked plate (about 20,800 particles).
"""
from __future__ import annotations

import json
import math
import os
import platform
import sys
import time

import numpy as np

from dem.errors import ConfigError

#: lattice sizes of the engine case: total particles -> (columns, rows)
ENGINE_SIZES = {10_000: (100, 100), 40_000: (200, 200)}


def add_arguments(parser):
    parser.add_argument("--case", default="engine", choices=sorted(CASES),
                        help="benchmark to run (default: engine)")
    parser.add_argument("--json", action="store_true", help="print one JSON object on stdout")
    parser.add_argument("--sizes", default=None,
                        help="engine: comma-separated lattice sizes 'COLSxROWS' (default: 100x100,200x200)")
    parser.add_argument("--steps", type=int, default=1000, help="engine: explicit steps per run (default 1000)")
    parser.add_argument("--repeat", type=int, default=None,
                        help="timed runs (per size); the best is reported (default: engine 3, packing 1)")


def machine_info() -> dict:
    """CPU model, core count, Python, numpy and numba versions, NUMBA_NUM_THREADS."""
    import numba

    cpu = platform.processor() or "unknown"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return {"cpu_model": cpu, "cpu_count": os.cpu_count(), "python": platform.python_version(),
            "numpy": np.__version__, "numba": numba.__version__,
            "numba_num_threads": int(numba.config.NUMBA_NUM_THREADS),
            "NUMBA_NUM_THREADS_env": os.environ.get("NUMBA_NUM_THREADS")}


# ---------------------------------------------------------------------------------------------- engine
def bonded_lattice(n_cols, n_rows, radius=0.5e-3, e_cmod=20e9, k_ratio=3.5, strain_rate_steps=1000):
    """Simulation of a bonded triangular lattice of n_cols x n_rows equal disks of the given radius [m].

    Every touching pair is bonded (make_bonds, strengths high enough that nothing breaks in the
    benchmark); the bottom row is fixed and the top row pulled upward at a velocity that moves it by
    0.1 radius in ``strain_rate_steps`` steps (so the Verlet list is rebuilt about twice per 1000 steps).
    """
    from dem.bonding import make_bonds
    from dem.solver.explicit import ContactMaterial, Simulation
    from dem.state import Particles

    col, row = np.meshgrid(np.arange(n_cols), np.arange(n_rows))
    x = (2.0 * radius * (col + 0.5 * (row % 2))).ravel()
    y = (math.sqrt(3.0) * radius * row).ravel()
    p = Particles(x, y, np.full(x.size, radius))
    fmax = 1e3 * e_cmod * radius  # far above any force of the benchmark: no break
    bonds = make_bonds(p, e_cmod, k_ratio, fn_max=fmax, fs_max=fmax)
    sim = Simulation(p, bonds, materials=ContactMaterial(e_cmod=e_cmod, k_ratio=k_ratio), progress=False)
    sim.add_group("bottom", np.nonzero(row.ravel() == 0)[0])
    sim.add_group("top", np.nonzero(row.ravel() == n_rows - 1)[0])
    sim.fix("bottom")
    sim.set_velocity("top", vx=0.0, vy=0.1 * radius / (strain_rate_steps * sim.dt), omega=0.0)
    return sim


def _time_lattice(n_cols, n_rows, steps):
    sim = bonded_lattice(n_cols, n_rows, strain_rate_steps=steps)
    m0 = sim.c.m
    rebuilds0 = sim.n_rebuilds
    t0 = time.perf_counter()
    sim.run(steps)
    wall = time.perf_counter() - t0
    return {"n_particles": int(sim.p.n), "n_contacts": int(m0), "n_bonds_end": int(np.count_nonzero(sim.c.law == 1)),
            "n_rebuilds": int(sim.n_rebuilds - rebuilds0), "steps": int(steps), "wall_s": wall,
            "contact_steps_per_s": m0 * steps / wall, "particle_steps_per_s": sim.p.n * steps / wall}


def _parse_sizes(text):
    if text is None:
        return list(ENGINE_SIZES.values())
    sizes = []
    for item in text.split(","):
        try:
            a, b = (int(v) for v in item.lower().split("x"))
        except ValueError:
            raise ConfigError(f"--sizes item {item!r}: expected COLSxROWS, e.g. 100x100") from None
        if a < 2 or b < 2:
            raise ConfigError(f"--sizes item {item!r}: a lattice needs at least 2 columns and 2 rows")
        sizes.append((a, b))
    return sizes


def case_engine(args) -> dict:
    if args.steps < 1:
        raise ConfigError(f"--steps must be >= 1, got {args.steps}")
    sizes = _parse_sizes(args.sizes)
    _time_lattice(6, 6, 300)  # JIT warm-up (compile or load every kernel, detection included)
    out = {}
    for n_cols, n_rows in sizes:
        runs = [_time_lattice(n_cols, n_rows, args.steps) for _ in range(args.repeat)]
        best = min(runs, key=lambda r: r["wall_s"])
        best["wall_s_all"] = [r["wall_s"] for r in runs]
        out[str(n_cols * n_rows)] = best
    return {"single_threaded": True,  # the explicit kernels are serial (no prange), whatever NUMBA_NUM_THREADS
            "command": "python -m dem bench --case engine" + (f" --sizes {args.sizes}" if args.sizes else "")
            + f" --steps {args.steps} --repeat {args.repeat}",
            "sizes": out}


# ---------------------------------------------------------------------------------------------- packing
PACKING_CASE = {"width": 0.096, "height": 0.288, "r_mean": 0.0006, "seed": 1}  # thesis cracked plate


def case_packing(args) -> dict:
    try:
        from dem.packing import generate_packing
    except ImportError as e:
        raise ConfigError(f"bench --case packing needs dem.packing.generate_packing, which is not "
                          f"importable ({e})") from None
    generate_packing(0.01, 0.01, 0.001, seed=1, progress=False)  # JIT warm-up, not timed
    runs = []
    for _ in range(args.repeat):
        t0 = time.perf_counter()
        packing = generate_packing(PACKING_CASE["width"], PACKING_CASE["height"], PACKING_CASE["r_mean"],
                                   seed=PACKING_CASE["seed"], progress=False)
        wall = time.perf_counter() - t0
        runs.append({"wall_s": wall, "n_particles": int(packing.particles.n)})
    best = min(runs, key=lambda r: r["wall_s"])
    best["wall_s_all"] = [r["wall_s"] for r in runs]
    best["params"] = dict(PACKING_CASE)
    best["stats"] = {k: v for k, v in packing.stats.items() if isinstance(v, (int, float, str, bool))}
    return best


#: case name -> function(args) -> dict of figures
CASES = {"engine": case_engine, "packing": case_packing}
#: timed runs per case when --repeat is not given
DEFAULT_REPEAT = {"engine": 3, "packing": 1}


def main(args) -> int:
    if args.repeat is None:
        args.repeat = DEFAULT_REPEAT.get(args.case, 1)
    if args.repeat < 1:
        raise ConfigError(f"--repeat must be >= 1, got {args.repeat}")
    result = {"case": args.case, "machine": machine_info()}
    result.update(CASES[args.case](args))
    if args.json:
        print(json.dumps(result, indent=2))
    else:
        if "sizes" in result:
            for n, r in result["sizes"].items():
                print(f"{args.case} n={n}: {r['n_contacts']} contacts, {r['wall_s']:.3f} s, "
                      f"{r['contact_steps_per_s']:.3e} contact-steps/s, "
                      f"{r['particle_steps_per_s']:.3e} particle-steps/s")
        else:
            print(f"{args.case}: {result.get('n_particles')} particles, {result['wall_s']:.2f} s")
        print(f"machine: {result['machine']['cpu_model']}, numba {result['machine']['numba']}, "
              f"NUMBA_NUM_THREADS={result['machine']['numba_num_threads']}", file=sys.stderr)
    return 0


def _standalone(argv=None) -> int:
    """``python -m dem.bench ...``: the same command without the dispatcher."""
    import argparse

    parser = argparse.ArgumentParser(prog="python -m dem.bench", description=__doc__.splitlines()[0])
    add_arguments(parser)
    args = parser.parse_args(argv)
    try:
        return main(args)
    except ConfigError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(_standalone())
