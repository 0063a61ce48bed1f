"""Cracked plates in tension (thesis 3.5.3.1): one run, the aggregate over (seed, a), the fit, the figures.

Commands (each a function registered in dem.cli):
  python -m dem cracked-plate --packing P.h5 --half-crack A --e-cmod E --k-ratio K --fn-max F --fs-max F
                              [--solver quasi-static|explicit] [--velocity V] --out RUN.nc
  python -m dem cracked-plate-aggregate --out cracked_plate.nc RUN.nc [RUN.nc ...]
  python -m dem cracked-plate-fit --data cracked_plate.nc --out fit.json --metrics metrics.json
  python -m dem cracked-plate-figures --data cracked_plate.nc --fit fit.json --outdir results/figures

``--solver``: ``explicit`` (the reference, :func:`dem.experiments.tension.uniaxial_tension`, loaded at
``--velocity``) or ``quasi-static`` (the sequentially linear solver,
:mod:`dem.experiments.tension_quasi_static`: no time, no rate, no damping); both write the same variables
(:func:`dem.analysis.cracked_plate.run_dataset`). The analysis is :mod:`dem.analysis.cracked_plate`.
"""
from __future__ import annotations

import argparse
import sys

from dem.commands import add_damping_arguments, explicit_only, require_positive
from dem.errors import ConfigError

#: the options only the explicit engine has (time, rate, damping, records): name -> (default, why)
EXPLICIT_ONLY = {"velocity": (0.01, "a loading rate"), "alpha": (0.7, "velocity-dependent local damping"),
                 "beta_visc": (0.0, "velocity-dependent contact dashpots"), "record_every": (200, "time-step records"),
                 "start_fraction": (0.0, "the start of a time run")}


def add_solver_argument(p, default="explicit"):
    p.add_argument("--solver", choices=("quasi-static", "explicit"), default=default,
                   help="explicit engine (the reference; rates, damping) or the sequentially linear quasi-static "
                        "solver (no time)")


def add_start_argument(p, load):
    """--start-fraction of the explicit rupture runs (dem.solver.static_start); load: what the load factor is."""
    p.add_argument("--start-fraction", type=float, default=None, metavar="F",
                   help=f"explicit: start from the static state at F x the first break's {load} (0 <= F < 1; "
                        "default 0: from rest; dem.solver.static_start)")


# --------------------------------------------------------------------------- one run
def add_run_arguments(p: argparse.ArgumentParser):
    p.add_argument("--packing", required=True, help="packing HDF5 file (python -m dem pack)")
    p.add_argument("--half-crack", type=float, required=True, help="half crack length a [m]")
    p.add_argument("--e-cmod", type=float, required=True, help="contact modulus E_cmod [Pa]")
    p.add_argument("--k-ratio", type=float, required=True, help="kn/ks [-]")
    p.add_argument("--fn-max", type=float, required=True, help="normal bond strength [N]")
    p.add_argument("--fs-max", type=float, required=True, help="shear bond strength [N]")
    add_solver_argument(p)
    p.add_argument("--velocity", type=float, default=None,
                   help="explicit: relative velocity of the clamped bands [m/s] (default 0.01)")
    add_damping_arguments(p)
    p.set_defaults(alpha=None, beta_visc=None)   # explicit defaults 0.7 and 0 (EXPLICIT_ONLY)
    p.add_argument("--mu", type=float, default=0.5, help="friction of broken contacts [-]")
    p.add_argument("--stop-fraction", type=float, default=0.5, help="stop when Sigma < this x Sigma_max")
    p.add_argument("--ends", choices=("clamped", "free"), default="clamped",
                   help="loaded bands: clamped (x, rotation held) or free (only y prescribed)")
    p.add_argument("--record-every", type=int, default=None, help="explicit: steps between records (default 200)")
    add_start_argument(p, "strain")
    p.add_argument("--save-states-every", type=int, default=None, metavar="N",
                   help="also save the state (positions, contacts, forces, damage, broken flags) every N records "
                        "(explicit) or events (quasi-static); default: the peak and the end (python -m dem "
                        "export-vtk, docs/paraview.md)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument("--out", required=True, help="output netCDF")


def run_main(args) -> int:
    from dem.analysis.cracked_plate import run_dataset
    from dem.io import write_netcdf
    from dem.packing import load_packing

    explicit_only(args, "cracked_plate.solver", EXPLICIT_ONLY)
    require_positive(args, "e_cmod", "k_ratio", "fn_max", "fs_max")
    law = dict(e_cmod=args.e_cmod, k_ratio=args.k_ratio, fn_max=args.fn_max, fs_max=args.fs_max,
               half_crack=args.half_crack, mu=args.mu, stop_fraction=args.stop_fraction, ends=args.ends)
    pk = load_packing(args.packing)
    if args.solver == "explicit":
        from dem.experiments.tension import uniaxial_tension

        require_positive(args, "velocity")
        res = uniaxial_tension(pk.particles, pk.width, pk.height, velocity=args.velocity, alpha=args.alpha,
                               beta_visc=args.beta_visc, record_every=args.record_every,
                               progress=False if args.quiet else None, save_states_every=args.save_states_every,
                               start_fraction=args.start_fraction,
                               **law)
        counters = {"steps": int(res.n_steps), "breaks": len(res.breaks["step"])}
    else:
        from dem.experiments.tension_quasi_static import uniaxial_tension_quasi_static

        qs = uniaxial_tension_quasi_static(pk.particles, pk.width, pk.height,
                                           save_states_every=args.save_states_every, **law)
        res = qs.as_tension_result()
        counters = {"breaks": len(res.breaks["step"]), **qs.rupture.counters()}
    # elastic constants of the uncracked plate by the CTT identification (eq 3.10, implicit solve, 2D
    # plane-stress form as in the elastic campaign): the thesis's "samples without cracks confirm eq 3.9"
    e_ctt = nu_ctt = float("nan")
    if args.half_crack == 0.0:
        from dem.experiments.ctt import constrained_tensile_test

        ctt = constrained_tensile_test(pk.particles, args.e_cmod, args.k_ratio, solver="implicit")
        e_ctt, nu_ctt = ctt.E, ctt.nu
    cfg = {k: v for k, v in vars(args).items() if not k.startswith("_")}
    ds = run_dataset(res, pk, cfg, half_crack=args.half_crack, fn_max=args.fn_max, e_cmod=args.e_cmod,
                     k_ratio=args.k_ratio, solver=args.solver.replace("-", "_"), counters=counters,
                     e_ctt=e_ctt, nu_ctt=nu_ctt)
    write_netcdf(ds, args.out)
    print(f"a = {args.half_crack:g} m  Sigma_max = {res.sigma_max:.4g} Pa  solver = {args.solver}  "
          + "  ".join(f"{k} = {v}" for k, v in counters.items()) + f"  wall = {res.wall_s:.1f} s", file=sys.stderr)
    return 0


# --------------------------------------------------------------------------- aggregate
def add_aggregate_arguments(p):
    p.add_argument("--out", required=True)
    p.add_argument("runs", nargs="+")


def aggregate_main(args) -> int:
    from dem.analysis.cracked_plate import aggregate
    from dem.io import write_netcdf

    write_netcdf(aggregate(args.runs), args.out)
    return 0


# --------------------------------------------------------------------------- fit
def add_fit_arguments(p):
    p.add_argument("--data", required=True)
    p.add_argument("--out", required=True, help="fit.json")
    p.add_argument("--metrics", required=True, help="scorecard metrics JSON")
    p.add_argument("--short-max", type=float, default=None, help="largest 'short' half crack [m]")
    p.add_argument("--long-min", type=float, default=None, help="smallest 'long' half crack [m]")
    p.add_argument("--rate-check", nargs="+", metavar="RUN.nc", default=None,
                   help="pairs RUN.nc RUN_CHECK.nc, one per (crack length, seed): the campaign's plate and the same "
                        "plate by the explicit engine at half the campaign's rate (the quasi-static check: the "
                        "rate halved, or quasi-static against explicit); the metric is the worst")


def fit_main(args) -> int:
    from dem.analysis.cracked_plate import fit
    from dem.io import write_json

    out, metrics = fit(args.data, short_max=args.short_max, long_min=args.long_min, rate_check=args.rate_check)
    write_json(args.out, out)
    write_json(args.metrics, metrics)
    return 0


# --------------------------------------------------------------------------- figures
def add_figures_arguments(p):
    p.add_argument("--data", required=True)
    p.add_argument("--fit", required=True)
    p.add_argument("--outdir", required=True)
    p.add_argument("--picture", default=None, help="a run (netCDF) whose broken bonds to draw")
    p.add_argument("--packing", default=None, help="the packing of that run")


def figures_main(args) -> int:
    from pathlib import Path

    from dem.analysis.cracked_plate import broken_figure, read_fit, strength_figure

    strength_figure(args.data, read_fit(args.fit), Path(args.outdir) / "cracked_plate_strength.png")
    if args.picture:
        if not args.packing:
            raise ConfigError("--picture needs --packing (the run's packing file)")
        broken_figure(args.picture, args.packing, Path(args.outdir) / "cracked_plate_broken.png")
    return 0
