"""Fiber glass grids in 4PB (thesis Section 5.8): bars, interfaces, shear test, fatigue.

  python -m dem fiber-monotonic --packing P.h5 --e-cmod E --k-ratio K --delta-v 7.67e-5 9e-5 1e-4 --out M.nc
  python -m dem fiber-shear --packing P.h5 --e-cmod E --k-ratio K --kn-int 2e6 ... --setups S ... --out S.nc
  python -m dem fiber-fit --setup S --out fit.json SHEAR.nc ...
  python -m dem fiber-fv0 --packing P.h5 --fit fit.json --cases JSON [--kn-sweep 2e6 ...] --out F.nc
  python -m dem fiber-fatigue --packing P.h5 --fit fit.json --case NAME --cases JSON --out RUN.nc

Reports (aggregate, figures): :mod:`dem.commands.fiber_report`.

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


def _fit(path):
    if path is None:
        return None
    from pathlib import Path

    try:
        return json.loads(Path(path).read_text())
    except (OSError, json.JSONDecodeError) as e:
        raise ConfigError(f"--fit {path}: cannot read the K_t fit: {e}") from None


def _case_kw(args):
    return dict(e_cmod=args.e_cmod, k_ratio=args.k_ratio, layout=_layout(args), e_f=args.e_f, a_f=args.a_f,
                coupled_bar_offset=args.coupled_bar_offset, k_ratio_int=args.k_ratio_int)


def _config(args):
    return {k: v for k, v in vars(args).items() if not k.startswith("_")}


def _write_json(path, obj):
    from dem.io import atomic_path

    with atomic_path(path) as tmp:
        tmp.write_text(json.dumps(obj, indent=2, sort_keys=True) + "\n")


# ---------------------------------------------------------------------------------------------- monotonic
def add_monotonic_arguments(p):
    _material_args(p)
    p.add_argument("--delta-v", type=float, nargs="+", default=[76.7e-6, 90e-6, 100e-6],
                   help="load-point displacements [m]")
    p.add_argument("--out", required=True)


def monotonic_main(args) -> int:
    import xarray as xr

    from dem.experiments.fiber import monotonic_forces
    from dem.io import write_netcdf
    from dem.provenance import provenance
    from dem.specimens.fiber import grid_lines

    p, seed = _load(args)
    dv = np.array(args.delta_v, dtype=np.float64)
    if not np.all(np.isfinite(dv) & (dv != 0)):
        raise ConfigError(f"--delta-v = {args.delta_v!r} m; each must be finite and non-zero")
    lay = _layout(args)
    height = lay.get("height", 0.1)
    kw = dict(e_cmod=args.e_cmod, k_ratio=args.k_ratio, layout=lay)
    f_nr, info0 = monotonic_forces(p, dv, **kw)
    f_r, info1 = monotonic_forces(p, dv, bars=grid_lines(height), e_f=args.e_f, a_f=args.a_f, **kw)
    bar = info1["bar"]
    c, q = info1["contacts"], info1["particles"]
    ybar = 0.5 * (q.y[c.i[bar]] + q.y[c.j[bar]])
    ds = xr.Dataset(
        {"force_nr": ("delta_v", f_nr, {"units": "N", "long_name": "F_v per load point, no reinforcement"}),
         "force_r": ("delta_v", f_r, {"units": "N", "long_name": "F_v per load point, bars at h/4 and 3h/4"})},
        coords={"delta_v": ("delta_v", dv, {"units": "m"})},
        attrs={"title": "4PB monotonic test with and without bars (thesis 5.8.1.1)", "seed": seed,
               "n_particles": info0["n_particles"], "n_bars": info1["n_bars"], "e_f": args.e_f,
               "a_f": args.a_f * q.thickness, "thickness": q.thickness, "height": height,
               "span": lay.get("span", 0.2), "length": lay.get("length", 0.63),
               "bar_y_rms_offset": float(np.sqrt(np.mean((np.abs(ybar - 0.5 * height) - 0.25 * height) ** 2))),
               **provenance(_config(args), seed=seed)})
    write_netcdf(ds, args.out)
    if not args.quiet:
        print(f"seed {seed}: F_NR = {f_nr} N, F_R = {f_r} N, {info1['n_bars']} bars", file=sys.stderr)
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
    import xarray as xr

    from dem.experiments.fiber import bar_kt_bound, shear_test
    from dem.io import write_netcdf
    from dem.packing import load_packing
    from dem.provenance import provenance

    require_positive(args, "e_cmod", "k_ratio", "delta_s", "k_ratio_int", "length", "height")
    kn = np.array(args.kn_int, dtype=np.float64)
    if not np.all(np.isfinite(kn) & (kn > 0)):
        raise ConfigError(f"fiber.shear_test.kn_int = {args.kn_int!r} N/m; each must be > 0")
    pk = load_packing(args.packing)
    seed = int(pk.params.get("seed", pk.stats.get("seed", -1)))
    kts, fss, kt_intact = [], [], []
    n_int, kt_int = 0, None
    for setup in args.setups:
        kt, info = shear_test(pk.particles, kn, e_cmod=args.e_cmod, k_ratio=args.k_ratio, length=args.length,
                              height=args.height, delta_s=args.delta_s, setup=setup, band=args.band,
                              k_ratio_int=args.k_ratio_int)
        kts.append(kt)
        fss.append(info["f_s"])
        kt_intact.append(info["kt_intact"])
        n_int, kt_int = info["n_interface"], info["kt_interface"]
    kt_bar = bar_kt_bound(pk.particles, e_cmod=args.e_cmod, k_ratio=args.k_ratio, length=args.length,
                          delta_s=args.delta_s, band=args.band)
    ds = xr.Dataset(
        {"kt": (("setup", "kn_int"), np.array(kts), {"units": "Pa/m", "long_name": "K_t (eq 5.21)"}),
         "f_s": (("setup", "kn_int"), np.array(fss), {"units": "N", "long_name": "shear force F_s"}),
         "kt_intact": ("setup", np.array(kt_intact), {"units": "Pa/m", "long_name": "K_t of the intact beam "
                                                      "(interface contacts = bonds): K_t,max"}),
         "kt_interface": ("kn_int", kt_int, {"units": "Pa/m", "long_name": "the interfaces' own K_t "
                                             "(rigid layers; the bound of every set-up)"})},
        coords={"setup": list(args.setups), "kn_int": ("kn_int", kn, {"units": "N/m"})},
        attrs={"title": "Shear test of the interface layers (thesis 5.8.2, Figure 5.29b, eq 5.21)",
               "seed": seed, "n_interface": n_int, "delta_s": args.delta_s, "kt_bar_bound": kt_bar,
               **provenance(_config(args), seed=seed)})
    write_netcdf(ds, args.out)
    if not args.quiet:
        for s, kt in zip(args.setups, kts):
            print(f"seed {seed} {s}: K_t = {np.round(kt / 1e9, 4)} GPa/m", file=sys.stderr)
        print(f"seed {seed}: K_t of the intact beam {dict(zip(args.setups, np.round(np.array(kt_intact) / 1e9, 4)))} "
              "GPa/m", file=sys.stderr)
        print(f"seed {seed}: bar bound of the double lap {kt_bar / 1e9:.4f} GPa/m", file=sys.stderr)
    return 0


def add_fit_arguments(p):
    p.add_argument("--setup", default="double_lap", help="the shear-test set-up whose curve is fitted")
    p.add_argument("--degree", type=int, default=3)
    p.add_argument("--kt-range", type=float, nargs=2, default=[0.47e9, 1.63e9], help="thesis K_t range [Pa/m]")
    p.add_argument("--out", required=True)
    p.add_argument("runs", nargs="+")


def _fit_setup(setup, kn, kts, degree, kt_range):
    from dem.experiments.fiber import fit_kt_curve, kn_for_kt, reach_fraction

    kt_mean = np.mean(np.array(kts), axis=0)
    fit = fit_kt_curve(kn, kt_mean, degree)
    lo, hi = kt_range
    fit.update(setup=setup, kn_int=[float(k) for k in kn], kt_mean=[float(k) for k in kt_mean],
               kt_range_thesis=[lo, hi], reach_fraction=reach_fraction(fit["kt_min"], fit["kt_max"], lo, hi),
               n_seeds=len(kts))
    fit["kn_for_kt_thesis"] = {f"{k:g}": kn_for_kt(fit, k) for k in (lo, hi)}
    return fit


def fit_main(args) -> int:
    """Fit the ``--setup`` curve (used by the cases) and, under ``alternatives``, every other set-up that the
    shear runs hold (reported, not used by the fatigue runs)."""
    import xarray as xr

    kts, kn, setups = {}, None, None
    for path in args.runs:
        with xr.open_dataset(path, engine="h5netcdf") as d:
            here = [str(s) for s in d["setup"].values]
            if args.setup not in here:
                raise ConfigError(f"fiber.shear_test.setup = {args.setup!r} is not in {path} (has {here})")
            if setups is not None and here != setups:
                raise ConfigError(f"{path}: its set-ups {here} differ from the other runs' {setups}")
            setups = here
            for s in here:
                kts.setdefault(s, []).append(d["kt"].sel(setup=s).values)
            kn_here = d["kn_int"].values
        if kn is not None and not np.array_equal(kn, kn_here):
            raise ConfigError(f"{path}: its kn_int sweep differs from the other runs'")
        kn = kn_here
    fit = _fit_setup(args.setup, kn, kts[args.setup], args.degree, args.kt_range)
    fit["alternatives"] = {s: _fit_setup(s, kn, kts[s], args.degree, args.kt_range) for s in setups
                           if s != args.setup}
    fit["runs"] = list(args.runs)
    _write_json(args.out, fit)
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
    import xarray as xr

    from dem.experiments.fiber import SWEEP_BARS, fv0_kn_sweep, initial_force, setup_case
    from dem.io import write_netcdf
    from dem.provenance import provenance

    p, seed = _load(args)
    cases = _cases(args.cases)
    fit = _fit(args.fit)
    names = list(cases)
    f0 = np.full(len(names), np.nan)
    kn = np.full(len(names), np.nan)
    nbars = np.zeros(len(names), np.int64)
    nint = np.zeros(len(names), np.int64)
    for k, name in enumerate(names):
        problem, info = setup_case(p, cases[name], fit=fit, **_case_kw(args))
        kn[k] = info["kn_int"]
        if problem is None:
            continue
        f0[k] = initial_force(problem)
        nbars[k], nint[k] = info["n_bars"], info["n_interface"]
    # the same cases with the K_t curves of the other shear-test set-ups (reported, not used by fatigue)
    alts = sorted((fit or {}).get("alternatives", {}))
    f0_alt = np.full((len(alts), len(names)), np.nan)
    for a, setup in enumerate(alts):
        for k, name in enumerate(names):
            if cases[name].get("kt") is None:
                continue
            problem, _ = setup_case(p, cases[name], fit=fit["alternatives"][setup], **_case_kw(args))
            if problem is not None:
                f0_alt[a, k] = initial_force(problem)
    # F_v0(k_n,int) of the interface and coupled beams, and of both bonded (Table 5.1's ratio, whole relation)
    kn_sweep = np.array(args.kn_sweep, dtype=np.float64)
    if not np.all(np.isfinite(kn_sweep) & (kn_sweep > 0)):
        raise ConfigError(f"fiber.fv0_sweep.kn_int = {args.kn_sweep!r} N/m; each must be > 0")
    if not (np.isfinite(args.sweep_eps_max) and args.sweep_eps_max > 0):
        raise ConfigError(f"fiber.fv0_sweep.eps_max = {args.sweep_eps_max!r}; it must be > 0 (a strain)")
    sweep = {"bonded": np.zeros(len(SWEEP_BARS)), "interface": np.zeros((len(SWEEP_BARS), 0))}
    if kn_sweep.size:
        kw = _case_kw(args)
        sweep = fv0_kn_sweep(p, kn_sweep, eps_max=args.sweep_eps_max, **kw)
    ds = xr.Dataset(
        {"fv0": ("case", f0, {"units": "N", "long_name": "initial force F_v0 per load point (nan: K_t unreachable)"}),
         "kn_int": ("case", kn, {"units": "N/m"}), "n_bars": ("case", nbars), "n_interface": ("case", nint),
         "fv0_alt": (("alt_setup", "case"), f0_alt,
                     {"units": "N", "long_name": "F_v0 with the K_t curve of another shear-test set-up"}),
         "fv0_sweep": (("sweep_bars", "kn_sweep"), sweep["interface"],
                       {"units": "N", "long_name": "F_v0 per load point with interface contacts of k_n,int"}),
         "fv0_sweep_bonded": ("sweep_bars", sweep["bonded"],
                              {"units": "N", "long_name": "F_v0 per load point, bonded (no interface)"})},
        coords={"case": names, "alt_setup": alts, "sweep_bars": list(SWEEP_BARS),
                "kn_sweep": ("kn_sweep", kn_sweep, {"units": "N/m"})},
        attrs={"title": "Initial 4PB force of every fiber case (thesis 5.8, Table 5.1)", "seed": seed,
               "cases": json.dumps(cases), "sweep_eps_max": args.sweep_eps_max,
               **provenance(_config(args), seed=seed)})
    write_netcdf(ds, args.out)
    if not args.quiet:
        for name, f in zip(names, f0):
            print(f"seed {seed} {name}: F_v0 = {f:.6g} N", file=sys.stderr)
    for a, bars in enumerate(SWEEP_BARS):
        if kn_sweep.size:
            ratio = " ".join(f"{r:.4f}" for r in sweep["interface"][a] / sweep["bonded"][0])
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
    import xarray as xr

    from dem.experiments.fiber import setup_case
    from dem.solver.fatigue_cycles import FatigueParams, run_fatigue
    from dem.io import write_netcdf
    from dem.provenance import provenance

    p, seed = _load(args)
    cases = _cases(args.cases)
    if args.case not in cases:
        raise ConfigError(f"--case {args.case!r} is not in fiber.cases ({', '.join(cases)})")
    params = FatigueParams(c=args.c, alpha=args.alpha, beta=args.beta, integrator=args.integrator, tol=args.tol,
                           dn_cycles=args.dn_cycles, stop_ratio=args.stop_ratio, max_cycles=args.max_cycles,
                           max_steps=args.max_steps, snapshot_ratios=(0.7, 0.4)).validate()
    problem, info = setup_case(p, cases[args.case], fit=_fit(args.fit), **_case_kw(args))
    attrs = {"title": f"4PB fatigue with fiber grids, case {args.case} (thesis 5.8)", "seed": seed,
             "case": args.case, "case_json": json.dumps(cases[args.case]), "kn_int": info["kn_int"],
             "unreachable": int(info["unreachable"]), **provenance(_config(args), seed=seed)}
    if problem is None:   # K_t outside the fitted reach: an empty run, flagged
        ds = xr.Dataset({"n_cycles": ("step", np.zeros(0)), "ratio": ("step", np.zeros(0)),
                         "force": ("step", np.zeros(0))},
                        attrs=dict(attrs, cycles_to_stop=float("nan"), stopped_by="unreachable_kt"))
        write_netcdf(ds, args.out)
        print(f"case {args.case}: K_t outside the fitted reach; nothing run", file=sys.stderr)
        return 0
    res = run_fatigue(problem, params)
    snaps = {}
    for r in (0.7, 0.4):
        n, d = res.snapshots.get(r, (float("nan"), np.full(problem.m, np.nan)))
        snaps[r] = (n, d)
    c = info["contacts"]
    ds = xr.Dataset(
        {"n_cycles": ("step", res.n_cycles, {"units": "cycles"}),
         "force": ("step", res.force, {"units": "N", "long_name": "F_v per load point"}),
         "ratio": ("step", res.ratio, {"units": "1", "long_name": "F_v/F_v0"}),
         "d_max": ("step", res.d_max), "d_mean": ("step", res.d_mean),
         "damage_07": ("contact", snaps[0.7][1], {"long_name": "D at F_v/F_v0 = 0.7"}),
         "damage_04": ("contact", snaps[0.4][1], {"long_name": "D at F_v/F_v0 = 0.4"}),
         "damage_final": ("contact", res.damage),
         "contact_x": ("contact", info["contact_x"], {"units": "m"}),
         "contact_y": ("contact", info["contact_y"], {"units": "m"}),
         "contact_kind": ("contact", (info["bar"] * 2 + info["interface"] * 1).astype(np.int8),
                          {"flag_values": "0 1 2", "flag_meanings": "asphalt interface bar"}),
         "active": ("contact", problem.active.astype(np.int8))},
        attrs=dict(attrs, cycles_to_stop=res.cycles_to_stop, stopped_by=res.stopped_by,
                   n_07=float(snaps[0.7][0]), n_04=float(snaps[0.4][0]), n_solves=res.n_solves,
                   n_factorisations=res.n_factorisations, cg_iterations=res.cg_iterations,
                   n_particles=info["n_particles"], n_contacts=int(c.m), n_bars=info["n_bars"],
                   n_interface=info["n_interface"], fv0=float(res.force[0]), height=info["height"],
                   length=info["length"]))
    write_netcdf(ds, args.out)
    print(f"case {args.case} seed {seed}: N(0.4) = {res.cycles_to_stop:.4g} cycles ({res.stopped_by}), "
          f"F_v0 = {res.force[0]:.6g} N, {res.n_solves} solves, {res.cpu_s:.1f} s CPU, {res.wall_s:.1f} s wall "
          f"(times only here: outputs stay bit-identical)", file=sys.stderr)
    return 0
