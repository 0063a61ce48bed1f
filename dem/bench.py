"""Benchmarks: ``python -m dem bench [--case NAME] [--json]`` (cases below).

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
- ``fatigue4pb``: one thesis-scale 4PB fatigue beam (630 mm x 100 mm, mean radius 1.45 mm, seed 1, about
  8,000 particles; :mod:`dem.experiments.fatigue4pb` with its defaults: C = 1e9, alpha = -2, beta = 3,
  150 um/m) from N_C = 0 to F_v/F_v0 = 0.4 with each integrator of ``--integrators`` (default: adaptive,
  tol ``--tol`` 0.02, and forward, dN_C ``--dn-cycles`` 100). Figures per integrator: wall_s (the
  integration alone: packing generation and the first factorisation's setup are timed apart),
  n_solves, n_factorisations, cycles_to_0.4.
- ``wst_cohesive``: the homogeneous cohesive WST of thesis 4.3.2 (200 mm x 200 mm, mean radius 2 mm, seed 1,
  about 2,600 particles; E_cmod 10 GPa, k_ratio 4.5, sigma 5e4 Pa, G_c 0.3 N/m, frictional plates, the
  servo of eq 4.15 with the active gain at every step, 10 mm/s): ``--wst-steps`` steps (default 20,000:
  the peak and the start of the softening), JIT compilation excluded (200 steps first). Figures:
  steps_per_s, wall_s, F_h,max.
- ``rupture``: the thesis-scale cracked plate (96 mm x 288 mm, mean radius 0.6 mm, seed 1, about
  20,600 particles; the cracked-plate campaign's contacts, a = 10.5 mm, clamped bands, to 0.5 Sigma_max
  after the peak), by the sequentially linear solver (:mod:`dem.experiments.tension_quasi_static`) and by
  the explicit engine at ``--rupture-velocity`` (default the campaign's 0.01 m/s), side by side, JIT
  compilation excluded (a small plate is run first). ``--rupture-packing`` reuses a packing file (else it
  is generated, not timed); ``--rupture-skip-explicit`` times the quasi-static run only. Figures per solver:
  wall_s, sigma_max; quasi-static: n_events, n_solves, n_factorisations, cg_iterations,
  closure_iterations, n_detached; explicit: n_steps, n_breaks; and the ratio of the wall times. Then, under
  ``wst_interface``, the interface WST default point of thesis 4.4.4 (200 mm x 220 mm, mean radius 2 mm,
  seed 1, about 2,900 particles; :data:`RUPTURE_WST_CASE`: the AC at fixed contact values, the interface
  E_int 0.8 MPa through the thesis's eq 3.12, sigma 14 kPa, G_c 5.5 N/m, w_i 2 mm; frictionless held plates)
  by the quasi-static solver and by the explicit engine at ``--rupture-wst-v-h`` (default 0.01 m/s), both
  to the campaign's window (2 x the peak's opening and F_h <= 0.4 F_h,max): wall_s, f_max; quasi-static:
  n_events, n_solves, n_factorisations, cg_iterations, closure_stalls, stop_reason; explicit: n_steps.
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
    parser.add_argument("--integrators", default="adaptive,forward",
                        help="fatigue4pb: comma-separated integrators (default: adaptive,forward)")
    parser.add_argument("--tol", type=float, default=0.02,
                        help="fatigue4pb: largest damage increment per adaptive step (default 0.02)")
    parser.add_argument("--dn-cycles", type=float, default=100.0,
                        help="fatigue4pb: cycle jump of the forward integrator (default 100)")
    parser.add_argument("--wst-steps", type=int, default=20_000,
                        help="wst_cohesive: explicit steps per run (default 20,000)")
    parser.add_argument("--rupture-packing", default=None,
                        help="rupture: the thesis-scale plate's packing file (default: generate it, not timed)")
    parser.add_argument("--rupture-velocity", type=float, default=0.01,
                        help="rupture: explicit band velocity [m/s] (default 0.01, the campaign's)")
    parser.add_argument("--rupture-skip-explicit", action="store_true",
                        help="rupture: time the quasi-static solver only")
    parser.add_argument("--rupture-wst-v-h", type=float, default=0.01,
                        help="rupture: explicit opening rate of the interface WST [m/s] (default 0.01, the sweeps')")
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


# ---------------------------------------------------------------------------------------------- fatigue4pb
FATIGUE_CASE = {"length": 0.63, "height": 0.1, "r_mean": 0.00145, "seed": 1, "e_cmod": 20e9, "k_ratio": 4.5,
                "eps_max": 150e-6}


def case_fatigue4pb(args) -> dict:
    from dem.experiments.fatigue4pb import setup_4pb
    from dem.solver.fatigue_cycles import INTEGRATORS, FatigueParams, run_fatigue
    from dem.packing import generate_packing

    names = [s.strip() for s in args.integrators.split(",") if s.strip()]
    for n in names:
        if n not in INTEGRATORS:
            raise ConfigError(f"--integrators item {n!r}; allowed: {', '.join(INTEGRATORS)}")
    fc = FATIGUE_CASE
    t0 = time.perf_counter()
    packing = generate_packing(fc["length"], fc["height"], fc["r_mean"], seed=fc["seed"], progress=False)
    packing_s = time.perf_counter() - t0
    out = {"single_threaded": True, "params": dict(fc), "packing_s": packing_s,
           "command": f"python -m dem bench --case fatigue4pb --integrators {args.integrators} --tol {args.tol} "
                      f"--dn-cycles {args.dn_cycles}", "integrators": {}}
    for name in names:
        t0 = time.perf_counter()
        problem, info = setup_4pb(packing.particles, e_cmod=fc["e_cmod"], k_ratio=fc["k_ratio"],
                                  eps_max=fc["eps_max"])
        setup_s = time.perf_counter() - t0
        params = FatigueParams(integrator=name, tol=args.tol, dn_cycles=args.dn_cycles)
        res = run_fatigue(problem, params)
        out["integrators"][name] = {
            "wall_s": res.wall_s, "cpu_s": res.cpu_s, "setup_s": setup_s, "n_solves": res.n_solves,
            "n_factorisations": res.n_factorisations, "cg_iterations": res.cg_iterations,
            "cycles_to_0.4": res.cycles_to_stop, "stopped_by": res.stopped_by, "F_v0_N": float(res.force[0]),
            "n_broken_end": int(res.n_broken[-1]), "tol": args.tol if name == "adaptive" else None,
            "dn_cycles": args.dn_cycles if name == "forward" else None}
        out["n_particles"] = int(info["n_particles"])
        out["n_contacts"] = int(info["n_contacts"])
        out["support_counts"] = info["support_counts"]
    return out


# ---------------------------------------------------------------------------------------------- wst_cohesive
WST_CASE = {"width": 0.2, "height": 0.2, "r_mean": 0.002, "seed": 1, "e_cmod": 1e10, "k_ratio": 4.5,
            "sigma": 5e4, "g_c": 0.3, "v_h": 0.01, "crack_length": 0.056, "groove_width": 0.03,
            "groove_depth": 0.028, "support_width": 0.008}


def case_wst_cohesive(args) -> dict:
    from dem.experiments.wst_cohesive import CohesiveMaterial, run_cohesive
    from dem.packing import generate_packing
    from dem.specimens.wst_interface import InterfaceGeometry, build_wst_interface

    wc = WST_CASE
    if args.wst_steps < 1:
        raise ConfigError(f"--wst-steps must be >= 1, got {args.wst_steps}")
    packing = generate_packing(wc["width"], wc["height"], wc["r_mean"], seed=wc["seed"], progress=False)
    geom = InterfaceGeometry(width=wc["width"], height=wc["height"], w_i=0.0, crack_length=wc["crack_length"],
                             groove_width=wc["groove_width"], groove_depth=wc["groove_depth"],
                             support_width=wc["support_width"])
    ac = CohesiveMaterial(wc["e_cmod"], wc["k_ratio"], wc["sigma"], wc["sigma"], wc["g_c"])

    def once(n):
        spec = build_wst_interface(packing.particles, geom)
        try:
            return run_cohesive(spec, ac, None, v_h=wc["v_h"], max_steps=n, delta_max=1.0, progress=False)
        except RuntimeError:  # max_steps reached before any stop rule: the case times a fixed window
            return None

    once(200)  # JIT warm-up, not timed
    runs = []
    for _ in range(args.repeat):
        t0 = time.perf_counter()
        once(args.wst_steps)
        runs.append(time.perf_counter() - t0)
    wall = min(runs)
    spec = build_wst_interface(packing.particles, geom)
    return {"single_threaded": True, "params": dict(wc), "n_particles": int(spec.particles.n),
            "n_contacts": int(spec.pairs[0].size), "steps": args.wst_steps, "wall_s": wall, "wall_s_all": runs,
            "steps_per_s": args.wst_steps / wall,
            "command": f"python -m dem bench --case wst_cohesive --wst-steps {args.wst_steps} --repeat {args.repeat}"}


# ---------------------------------------------------------------------------------------------- rupture
RUPTURE_CASE = {"width": 0.096, "height": 0.288, "r_mean": 0.0006, "seed": 1, "half_crack": 0.0105,
                "e_cmod": 2.0e10, "k_ratio": 3.5, "fn_max": 7.2e3, "fs_max": 7.2e3}


def case_rupture(args) -> dict:
    from dem.experiments.tension import uniaxial_tension
    from dem.experiments.tension_quasi_static import uniaxial_tension_quasi_static
    from dem.packing import generate_packing, load_packing

    rc = RUPTURE_CASE
    if not args.rupture_velocity > 0:
        raise ConfigError(f"--rupture-velocity must be > 0 m/s, got {args.rupture_velocity}")
    contacts = {k: rc[k] for k in ("e_cmod", "k_ratio", "fn_max", "fs_max")}
    small = generate_packing(0.012, 0.036, 0.0008, seed=1, progress=False)  # JIT warm-up, not timed
    uniaxial_tension_quasi_static(small.particles, small.width, small.height, half_crack=0.002, **contacts)
    if not args.rupture_skip_explicit:
        uniaxial_tension(small.particles, small.width, small.height, half_crack=0.002, velocity=0.05,
                         progress=False, **contacts)
    if args.rupture_packing:
        pk = load_packing(args.rupture_packing)
    else:
        pk = generate_packing(rc["width"], rc["height"], rc["r_mean"], seed=rc["seed"], progress=False)
    out = {"single_threaded": True, "params": dict(rc), "n_particles": int(pk.particles.n),
           "command": "python -m dem bench --case rupture" + (f" --rupture-packing {args.rupture_packing}"
                                                               if args.rupture_packing else "")
           + f" --rupture-velocity {args.rupture_velocity} --rupture-wst-v-h {args.rupture_wst_v_h}"
           + (" --rupture-skip-explicit" if args.rupture_skip_explicit else "")}
    runs = []
    cpus = []
    for _ in range(args.repeat):
        t0 = time.perf_counter()
        c0 = time.process_time()
        qs = uniaxial_tension_quasi_static(pk.particles, pk.width, pk.height, half_crack=rc["half_crack"],
                                           **contacts)
        runs.append(time.perf_counter() - t0)
        cpus.append(time.process_time() - c0)
    r = qs.rupture
    out["quasi_static"] = {"wall_s": min(runs), "wall_s_all": runs, "cpu_s": min(cpus), "sigma_max": qs.sigma_max,
                           "n_events": r.n_events, "n_solves": r.n_solves, "n_factorisations": r.n_factorisations,
                           "cg_iterations": r.cg_iterations, "closure_iterations": r.closure_iterations,
                           "n_detached": int(r.detached_particles.size), "stopped_by": r.stopped_by}
    if not args.rupture_skip_explicit:
        t0 = time.perf_counter()
        c0 = time.process_time()
        ex = uniaxial_tension(pk.particles, pk.width, pk.height, half_crack=rc["half_crack"],
                              velocity=args.rupture_velocity, progress=False, **contacts)
        wall = time.perf_counter() - t0
        out["explicit"] = {"wall_s": wall, "cpu_s": time.process_time() - c0, "sigma_max": ex.sigma_max, "n_steps": int(ex.n_steps),
                           "n_breaks": len(ex.breaks["step"]), "velocity": args.rupture_velocity}
        out["explicit_over_quasi_static_wall"] = wall / out["quasi_static"]["wall_s"]
        out["sigma_max_difference"] = (qs.sigma_max - ex.sigma_max) / ex.sigma_max
    out["wst_interface"] = _rupture_wst_interface(args)
    out["wall_s"] = out["quasi_static"]["wall_s"]
    return out


#: the interface WST of the rupture case: the default point of thesis 4.4.4 with fixed AC contact values
RUPTURE_WST_CASE = {"width": 0.2, "height": 0.22, "r_mean": 0.002, "seed": 1, "crack_length": 0.056,
                    "groove_width": 0.03, "groove_depth": 0.028, "support_width": 0.008, "w_i": 0.002,
                    "ac_e_cmod": 2.0e10, "ac_k_ratio": 4.3, "ac_sigma": 4.0e6, "ac_g_c": 100.0, "mu": 0.5,
                    "int_E": 8.0e5, "int_k_ratio": 1.0, "int_sigma": 1.4e4, "int_g_c": 5.5, "stop_fraction": 0.02,
                    "stop_opening_factor": 2.0, "window_force_fraction": 0.4}


def _rupture_wst_interface(args) -> dict:
    """The interface WST of the rupture case, quasi-static and explicit (module docstring)."""
    from dem.analysis.elastic import THESIS
    from dem.analysis.wst_cohesive import e_over_ecmod
    from dem.experiments.wst_cohesive import CohesiveMaterial, run_cohesive
    from dem.experiments.wst_cohesive_quasi_static import run_wst_quasi_static
    from dem.packing import generate_packing
    from dem.specimens.wst_interface import InterfaceGeometry, build_wst_interface

    wc = RUPTURE_WST_CASE
    if not args.rupture_wst_v_h > 0:
        raise ConfigError(f"--rupture-wst-v-h must be > 0 m/s, got {args.rupture_wst_v_h}")
    ac = CohesiveMaterial(wc["ac_e_cmod"], wc["ac_k_ratio"], wc["ac_sigma"], wc["ac_sigma"], wc["ac_g_c"], wc["mu"])
    ratio = e_over_ecmod(wc["int_k_ratio"], THESIS)
    itf = CohesiveMaterial(wc["int_E"] / ratio, wc["int_k_ratio"], wc["int_sigma"], wc["int_sigma"], wc["int_g_c"],
                           wc["mu"])
    pk = generate_packing(wc["width"], wc["height"], wc["r_mean"], seed=wc["seed"], progress=False)
    geom = InterfaceGeometry(width=wc["width"], height=wc["height"], crack_length=wc["crack_length"], w_i=wc["w_i"],
                             groove_width=wc["groove_width"], groove_depth=wc["groove_depth"],
                             support_width=wc["support_width"])
    spec = build_wst_interface(pk.particles, geom)
    out = {"params": {**wc, "int_E_over_Ecmod": ratio}, "n_particles": int(pk.particles.n),
           "n_interface_contacts": int(np.count_nonzero(spec.interface_contact))}
    t0 = time.perf_counter()
    window = {"stop_fraction": wc["stop_fraction"], "stop_opening_factor": wc["stop_opening_factor"],
              "window_force_fraction": wc["window_force_fraction"]}
    qs = run_wst_quasi_static(spec, ac, itf, **window)
    r = qs.rupture
    out["quasi_static"] = {"wall_s": time.perf_counter() - t0, "f_max": qs.f_max, "n_events": r.n_events,
                           "n_solves": r.n_solves, "n_factorisations": r.n_factorisations,
                           "cg_iterations": r.cg_iterations, "closure_stalls": r.closure_stalls,
                           "stop_reason": qs.stop_reason}
    if not args.rupture_skip_explicit:
        t0 = time.perf_counter()
        ex = run_cohesive(build_wst_interface(pk.particles, geom), ac, itf, v_h=args.rupture_wst_v_h,
                          ramp_opening=4.0e-5, progress=False, **window)
        wall = time.perf_counter() - t0
        out["explicit"] = {"wall_s": wall, "f_max": ex.f_max, "n_steps": int(ex.n_steps), "v_h": args.rupture_wst_v_h}
        out["explicit_over_quasi_static_wall"] = wall / out["quasi_static"]["wall_s"]
        out["f_max_difference"] = (qs.f_max - ex.f_max) / ex.f_max
    return out


#: case name -> function(args) -> dict of figures
CASES = {"engine": case_engine, "packing": case_packing, "fatigue4pb": case_fatigue4pb,
         "wst_cohesive": case_wst_cohesive, "rupture": case_rupture}
#: timed runs per case when --repeat is not given
DEFAULT_REPEAT = {"engine": 3, "packing": 1}


def main(args) -> int:
    if args.repeat is None:
        args.repeat = DEFAULT_REPEAT.get(args.case, 1)
    if args.repeat < 1:
        raise ConfigError(f"--repeat must be >= 1, got {args.repeat}")
    from dem.provenance import provenance

    result = {"case": args.case, "machine": machine_info()}
    result.update(CASES[args.case](args))
    result["provenance"] = provenance({k: v for k, v in vars(args).items() if not k.startswith("_")})
    if args.json:
        print(json.dumps(result, indent=2))
    else:
        if "sizes" in result:
            for n, r in result["sizes"].items():
                print(f"{args.case} n={n}: {r['n_contacts']} contacts, {r['wall_s']:.3f} s, "
                      f"{r['contact_steps_per_s']:.3e} contact-steps/s, "
                      f"{r['particle_steps_per_s']:.3e} particle-steps/s")
        elif "integrators" in result:
            for n, r in result["integrators"].items():
                print(f"{args.case} {n}: {r['wall_s']:.2f} s, {r['n_solves']} solves, "
                      f"cycles_to_0.4 = {r['cycles_to_0.4']:.6g}")
        elif "steps_per_s" in result:
            print(f"{args.case}: {result['n_particles']} particles, {result['steps']} steps, "
                  f"{result['wall_s']:.2f} s, {result['steps_per_s']:.0f} steps/s")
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
