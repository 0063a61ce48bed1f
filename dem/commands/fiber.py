"""Fiber glass grids in 4PB (thesis Section 5.8): bars, interfaces, shear test, fatigue.

  python -m dem fiber-monotonic --packing P.h5 --e-cmod E --k-ratio K --delta-v 7.67e-5 9e-5 1e-4 --out M.nc
  python -m dem fiber-shear --packing P.h5 --e-cmod E --k-ratio K --kn-int 2e6 ... --setups S ... --out S.nc
  python -m dem fiber-fit --setup S --out fit.json SHEAR.nc ...
  python -m dem fiber-fv0 --packing P.h5 --fit fit.json --cases JSON [--kn-sweep 2e6 ...] --out F.nc
  python -m dem fiber-fatigue --packing P.h5 --fit fit.json --case NAME --cases JSON --out RUN.nc

The runs' datasets: :mod:`dem.analysis.fiber_runs`; the K_t fit: :mod:`dem.analysis.fiber`; reports
(aggregate, figures): :mod:`dem.commands.fiber_report`.

Cases (``--cases``, the config's ``fiber.cases``): name -> {bars: none|grid|coupled, kt: Pa/m or null,
eps_max}. Every run of one case and seed is a separate file.
"""
from __future__ import annotations

import json
import sys

import numpy as np

from dem.commands import require_positive
from dem.errors import ConfigError

LAYOUT_KEYS = ("length", "height", "span", "overhang", "support_length", "support_band", "zone_length",
               "zone_height")


# ---------------------------------------------------------------------------------------------- shared
def _material_args(p):
    p.add_argument("--packing", required=True)
    p.add_argument("--e-cmod", type=float, required=True, help="contact modulus [Pa]")
    p.add_argument("--k-ratio", type=float, required=True, help="kn/ks of the asphalt bonds [-]")
    p.add_argument("--e-f", type=float, default=73e9, help="fiber Young's modulus [Pa] (E-glass; not in the thesis)")
    p.add_argument("--a-f", type=float, default=1.2e-4, help="fiber section per layer per metre width [m^2/m]")
    p.add_argument("--coupled-bar-offset", type=float, default=0.0029,
                   help="distance of the coupled bars from the interface lines into the middle layer [m]")
    p.add_argument("--k-ratio-int", type=float, default=4.5, help="kn/ks of the interface contacts [-]")
    p.add_argument("--layout", default="{}", help="JSON: 4PB layout lengths [m] (" + ", ".join(LAYOUT_KEYS) + ")")
    p.add_argument("--quiet", action="store_true")


def _layout(args):
    try:
        lay = json.loads(args.layout)
    except json.JSONDecodeError as e:
        raise ConfigError(f"--layout is not valid JSON: {e}") from None
    bad = sorted(set(lay) - set(LAYOUT_KEYS))
    if bad:
        raise ConfigError(f"fiber.layout.{bad[0]}: unknown key; allowed: {', '.join(LAYOUT_KEYS)}")
    return {k: float(v) for k, v in lay.items()}


def _cases(text):
    from dem.experiments.fiber import check_case

    try:
        cases = json.loads(text)
    except json.JSONDecodeError as e:
        raise ConfigError(f"--cases is not valid JSON: {e}") from None
    if not isinstance(cases, dict) or not cases:
        raise ConfigError("fiber.cases must be a non-empty mapping name -> {bars, kt, eps_max}")
    return {k: check_case(k, v) for k, v in cases.items()}


def _load(args):
    from dem.packing import load_packing

    require_positive(args, "e_cmod", "k_ratio", "e_f", "a_f", "k_ratio_int")
    pk = load_packing(args.packing)
    seed = int(pk.params.get("seed", pk.stats.get("seed", -1)))
    return pk.particles, seed


def _case_kw(args):
    return dict(e_cmod=args.e_cmod, k_ratio=args.k_ratio, layout=_layout(args), e_f=args.e_f, a_f=args.a_f,
                coupled_bar_offset=args.coupled_bar_offset, k_ratio_int=args.k_ratio_int)


def _settings(args):
    """The run's CLI options (recorded in its provenance)."""
    return {k: v for k, v in vars(args).items() if not k.startswith("_")}


# ---------------------------------------------------------------------------------------------- monotonic
def add_monotonic_arguments(p):
    _material_args(p)
    p.add_argument("--delta-v", type=float, nargs="+", default=[76.7e-6, 90e-6, 100e-6],
                   help="load-point displacements [m]")
    p.add_argument("--out", required=True)


def monotonic_main(args) -> int:
    from dem.analysis.fiber_runs import monotonic_run
    from dem.io import write_netcdf

    p, seed = _load(args)
    dv = np.array(args.delta_v, dtype=np.float64)
    if not np.all(np.isfinite(dv) & (dv != 0)):
        raise ConfigError(f"--delta-v = {args.delta_v!r} m; each must be finite and non-zero")
    ds = monotonic_run(p, seed, dv, e_cmod=args.e_cmod, k_ratio=args.k_ratio, layout=_layout(args), e_f=args.e_f,
                       a_f=args.a_f, settings=_settings(args))
    write_netcdf(ds, args.out)
    if not args.quiet:
        print(f"seed {seed}: F_NR = {ds['force_nr'].values} N, F_R = {ds['force_r'].values} N, "
              f"{ds.attrs['n_bars']} bars", file=sys.stderr)
    return 0


# ---------------------------------------------------------------------------------------------- shear test
def add_shear_arguments(p):
    p.add_argument("--packing", required=True)
    p.add_argument("--e-cmod", type=float, required=True)
    p.add_argument("--k-ratio", type=float, required=True)
    p.add_argument("--kn-int", type=float, nargs="+", required=True, help="interface normal stiffnesses [N/m]")
    p.add_argument("--setups", nargs="+", default=["double_lap"], help="shear-test set-ups (dem.experiments.fiber)")
    p.add_argument("--delta-s", type=float, default=0.4e-3, help="imposed relative displacement [m]")
    p.add_argument("--k-ratio-int", type=float, default=4.5)
    p.add_argument("--band", type=float, default=None,
                   help="end band of the layer_ends/double_lap set-ups [m] (default: the mean radius)")
    p.add_argument("--length", type=float, default=0.63, help="beam length L of eq 5.21 [m]")
    p.add_argument("--height", type=float, default=0.1, help="beam height [m]")
    p.add_argument("--quiet", action="store_true")
    p.add_argument("--out", required=True)


def shear_main(args) -> int:
    from dem.analysis.fiber_runs import shear_run
    from dem.io import write_netcdf
    from dem.packing import load_packing

    require_positive(args, "e_cmod", "k_ratio", "delta_s", "k_ratio_int", "length", "height")
    kn = np.array(args.kn_int, dtype=np.float64)
    if not np.all(np.isfinite(kn) & (kn > 0)):
        raise ConfigError(f"fiber.shear_test.kn_int = {args.kn_int!r} N/m; each must be > 0")
    pk = load_packing(args.packing)
    seed = int(pk.params.get("seed", pk.stats.get("seed", -1)))
    ds = shear_run(pk.particles, seed, kn, args.setups, e_cmod=args.e_cmod, k_ratio=args.k_ratio,
                   length=args.length, height=args.height, delta_s=args.delta_s, band=args.band,
                   k_ratio_int=args.k_ratio_int, settings=_settings(args))
    write_netcdf(ds, args.out)
    if not args.quiet:
        kts, kt_intact = ds["kt"].values, ds["kt_intact"].values
        for s, kt in zip(args.setups, kts):
            print(f"seed {seed} {s}: K_t = {np.round(kt / 1e9, 4)} GPa/m", file=sys.stderr)
        print(f"seed {seed}: K_t of the intact beam {dict(zip(args.setups, np.round(kt_intact / 1e9, 4)))} "
              "GPa/m", file=sys.stderr)
        print(f"seed {seed}: bar bound of the double lap {ds.attrs['kt_bar_bound'] / 1e9:.4f} GPa/m", file=sys.stderr)
    return 0


def add_fit_arguments(p):
    p.add_argument("--setup", default="double_lap", help="the shear-test set-up whose curve is fitted")
    p.add_argument("--degree", type=int, default=3)
    p.add_argument("--kt-range", type=float, nargs=2, default=[0.47e9, 1.63e9], help="thesis K_t range [Pa/m]")
    p.add_argument("--out", required=True)
    p.add_argument("runs", nargs="+")


def fit_main(args) -> int:
    """Fit the ``--setup`` curve (used by the cases) and, under ``alternatives``, every other set-up that the
    shear runs hold (reported, not used by the fatigue runs)."""
    import xarray as xr

    from dem.analysis.fiber import fit_kt
    from dem.io import write_json

    runs = {}
    for path in args.runs:
        with xr.open_dataset(path, engine="h5netcdf") as d:
            runs[path] = d.load()
    fit = fit_kt(runs, args.setup, args.degree, args.kt_range)
    write_json(args.out, fit)
    for f in [fit] + list(fit["alternatives"].values()):
        print(f"K_t fit ({f['setup']}): {f['kt_min'] / 1e9:.4g} to {f['kt_max'] / 1e9:.4g} GPa/m, residual "
              f"{f['max_rel_residual']:.2%}, reach {f['reach_fraction']:.3f}", file=sys.stderr)
    return 0


# ---------------------------------------------------------------------------------------------- F_v0
def add_fv0_arguments(p):
    _material_args(p)
    p.add_argument("--fit", default=None, help="fit.json of fiber-fit (needed by cases with an interface)")
    p.add_argument("--cases", required=True, help="JSON: name -> {bars, kt, eps_max}")
    p.add_argument("--kn-sweep", type=float, nargs="*", default=[],
                   help="interface stiffnesses k_n,int of the F_v0(k_n,int) sweep [N/m] (none: no sweep)")
    p.add_argument("--sweep-eps-max", type=float, default=150e-6, help="eps_max of the F_v0 sweep [-]")
    p.add_argument("--out", required=True)


def fv0_main(args) -> int:
    from dem.analysis.fiber import read_fit
    from dem.analysis.fiber_runs import fv0_run
    from dem.io import write_netcdf

    p, seed = _load(args)
    cases = _cases(args.cases)
    fit = read_fit(args.fit)
    kn_sweep = np.array(args.kn_sweep, dtype=np.float64)
    if not np.all(np.isfinite(kn_sweep) & (kn_sweep > 0)):
        raise ConfigError(f"fiber.fv0_sweep.kn_int = {args.kn_sweep!r} N/m; each must be > 0")
    if not (np.isfinite(args.sweep_eps_max) and args.sweep_eps_max > 0):
        raise ConfigError(f"fiber.fv0_sweep.eps_max = {args.sweep_eps_max!r}; it must be > 0 (a strain)")
    ds = fv0_run(p, seed, cases, fit, _case_kw(args), kn_sweep, args.sweep_eps_max, _settings(args))
    write_netcdf(ds, args.out)
    if not args.quiet:
        for name, f in zip(ds["case"].values, ds["fv0"].values):
            print(f"seed {seed} {name}: F_v0 = {f:.6g} N", file=sys.stderr)
    if kn_sweep.size:
        for a, bars in enumerate(ds["sweep_bars"].values):
            ratio = " ".join(f"{r:.4f}" for r in ds["fv0_sweep"].values[a] / ds["fv0_sweep_bonded"].values[0])
            print(f"seed {seed} bars {bars}: F_v0(k_n,int = {args.kn_sweep}) / F_v0(bonded) = {ratio}",
                  file=sys.stderr)
    return 0


# ---------------------------------------------------------------------------------------------- fatigue
def add_fatigue_arguments(p):
    _material_args(p)
    p.add_argument("--fit", default=None)
    p.add_argument("--cases", required=True, help="JSON: name -> {bars, kt, eps_max}")
    p.add_argument("--case", required=True, help="the case to run")
    p.add_argument("--c", type=float, default=8.7e8, help="L2R C [-]")
    p.add_argument("--alpha", type=float, default=-2.0)
    p.add_argument("--beta", type=float, default=3.0)
    p.add_argument("--integrator", default="adaptive")
    p.add_argument("--tol", type=float, default=0.05)
    p.add_argument("--dn-cycles", type=float, default=100.0)
    p.add_argument("--stop-ratio", type=float, default=0.4)
    p.add_argument("--max-cycles", type=float, default=1e9)
    p.add_argument("--max-steps", type=int, default=200_000)
    p.add_argument("--out", required=True)


def fatigue_main(args) -> int:
    from dem.analysis.fatigue import SNAPSHOT_LEVELS
    from dem.analysis.fiber import read_fit
    from dem.analysis.fiber_runs import fatigue_run
    from dem.io import write_netcdf
    from dem.solver.fatigue_cycles import FatigueParams

    p, seed = _load(args)
    cases = _cases(args.cases)
    if args.case not in cases:
        raise ConfigError(f"--case {args.case!r} is not in fiber.cases ({', '.join(cases)})")
    params = FatigueParams(c=args.c, alpha=args.alpha, beta=args.beta, integrator=args.integrator, tol=args.tol,
                           dn_cycles=args.dn_cycles, stop_ratio=args.stop_ratio, max_cycles=args.max_cycles,
                           max_steps=args.max_steps, snapshot_ratios=SNAPSHOT_LEVELS).validate()
    ds, res = fatigue_run(p, seed, args.case, cases[args.case], read_fit(args.fit), _case_kw(args), params,
                          _settings(args))
    write_netcdf(ds, args.out)
    if res is None:
        print(f"case {args.case}: K_t outside the fitted reach; nothing run", file=sys.stderr)
        return 0
    print(f"case {args.case} seed {seed}: N(0.4) = {res.cycles_to_stop:.4g} cycles ({res.stopped_by}), "
          f"F_v0 = {res.force[0]:.6g} N, {res.n_solves} solves, {res.cpu_s:.1f} s CPU, {res.wall_s:.1f} s wall "
          f"(times only here: outputs stay bit-identical)", file=sys.stderr)
    return 0
