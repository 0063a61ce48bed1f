"""Fiber glass grids in 4PB (thesis Section 5.8): bars, interfaces, shear test, fatigue.

  python -m dem fiber-monotonic --packing P.h5 --e-cmod E --k-ratio K --delta-v 7.67e-5 9e-5 1e-4 --out M.nc
  python -m dem fiber-shear --packing P.h5 --e-cmod E --k-ratio K --kn-int 2e6 ... --setups S ... --out S.nc
  python -m dem fiber-fit --setup S --out fit.json SHEAR.nc ...
  python -m dem fiber-fv0 --packing P.h5 --fit fit.json --cases JSON --out F.nc
  python -m dem fiber-fatigue --packing P.h5 --fit fit.json --case NAME --cases JSON --out RUN.nc
  python -m dem fiber-aggregate --monotonic M.nc ... --fit fit.json --fv0 F.nc ... --fatigue RUN.nc ...
                                --out fiber.nc --metrics metrics.json
  python -m dem fiber-figures --data fiber.nc --outdir results/figures/fiber

Cases (``--cases``, the config's ``fiber.cases``): name -> {bars: none|grid|coupled, kt: Pa/m or null,
eps_max}. Every run of one case and seed is a separate file; ``fiber-aggregate`` writes the metrics of
the scorecard rows (config/reference.yaml, Section 5.8).
"""
from __future__ import annotations

import json
import math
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
    p.add_argument("--setups", nargs="+", default=["rigid_layers"], help="shear-test set-ups (first: the fitted one)")
    p.add_argument("--delta-s", type=float, default=0.4e-3, help="imposed relative displacement [m]")
    p.add_argument("--k-ratio-int", type=float, default=4.5)
    p.add_argument("--band", type=float, default=None, help="end band of the layer_ends/double_lap set-ups [m]")
    p.add_argument("--length", type=float, default=0.63, help="beam length L of eq 5.21 [m]")
    p.add_argument("--height", type=float, default=0.1, help="beam height [m]")
    p.add_argument("--quiet", action="store_true")
    p.add_argument("--out", required=True)


def shear_main(args) -> int:
    import xarray as xr

    from dem.experiments.fiber import shear_test
    from dem.io import write_netcdf
    from dem.packing import load_packing
    from dem.provenance import provenance

    require_positive(args, "e_cmod", "k_ratio", "delta_s", "k_ratio_int", "length", "height")
    kn = np.array(args.kn_int, dtype=np.float64)
    if not np.all(np.isfinite(kn) & (kn > 0)):
        raise ConfigError(f"fiber.shear_test.kn_int = {args.kn_int!r} N/m; each must be > 0")
    pk = load_packing(args.packing)
    seed = int(pk.params.get("seed", pk.stats.get("seed", -1)))
    kts, fss = [], []
    n_int = 0
    for setup in args.setups:
        kt, info = shear_test(pk.particles, kn, e_cmod=args.e_cmod, k_ratio=args.k_ratio, length=args.length,
                              height=args.height, delta_s=args.delta_s, setup=setup, band=args.band,
                              k_ratio_int=args.k_ratio_int)
        kts.append(kt)
        fss.append(info["f_s"])
        n_int = info["n_interface"]
    ds = xr.Dataset(
        {"kt": (("setup", "kn_int"), np.array(kts), {"units": "Pa/m", "long_name": "K_t (eq 5.21)"}),
         "f_s": (("setup", "kn_int"), np.array(fss), {"units": "N", "long_name": "shear force F_s"})},
        coords={"setup": list(args.setups), "kn_int": ("kn_int", kn, {"units": "N/m"})},
        attrs={"title": "Shear test of the interface layers (thesis 5.8.2, Figure 5.29b, eq 5.21)",
               "seed": seed, "n_interface": n_int, "delta_s": args.delta_s,
               **provenance(_config(args), seed=seed)})
    write_netcdf(ds, args.out)
    if not args.quiet:
        for s, kt in zip(args.setups, kts):
            print(f"seed {seed} {s}: K_t = {np.round(kt / 1e9, 4)} GPa/m", file=sys.stderr)
    return 0


def add_fit_arguments(p):
    p.add_argument("--setup", default="rigid_layers", help="the shear-test set-up whose curve is fitted")
    p.add_argument("--degree", type=int, default=3)
    p.add_argument("--kt-range", type=float, nargs=2, default=[0.47e9, 1.63e9], help="thesis K_t range [Pa/m]")
    p.add_argument("--out", required=True)
    p.add_argument("runs", nargs="+")


def fit_main(args) -> int:
    import xarray as xr

    from dem.experiments.fiber import fit_kt_curve, kn_for_kt, reach_fraction

    kts, kn = [], None
    for path in args.runs:
        with xr.open_dataset(path, engine="h5netcdf") as d:
            setups = [str(s) for s in d["setup"].values]
            if args.setup not in setups:
                raise ConfigError(f"fiber.shear_test.setup = {args.setup!r} is not in {path} (has {setups})")
            kts.append(d["kt"].sel(setup=args.setup).values)
            kn_here = d["kn_int"].values
        if kn is not None and not np.array_equal(kn, kn_here):
            raise ConfigError(f"{path}: its kn_int sweep differs from the other runs'")
        kn = kn_here
    kt_mean = np.mean(np.array(kts), axis=0)
    fit = fit_kt_curve(kn, kt_mean, args.degree)
    lo, hi = args.kt_range
    fit.update(setup=args.setup, kn_int=[float(k) for k in kn], kt_mean=[float(k) for k in kt_mean],
               kt_range_thesis=[lo, hi], reach_fraction=reach_fraction(fit["kt_min"], fit["kt_max"], lo, hi),
               n_seeds=len(kts), runs=list(args.runs))
    fit["kn_for_kt_thesis"] = {f"{k:g}": kn_for_kt(fit, k) for k in (lo, hi)}
    _write_json(args.out, fit)
    print(f"K_t fit ({args.setup}): {fit['kt_min'] / 1e9:.4g} to {fit['kt_max'] / 1e9:.4g} GPa/m, residual "
          f"{fit['max_rel_residual']:.2%}, reach {fit['reach_fraction']:.3f}", file=sys.stderr)
    return 0


# ---------------------------------------------------------------------------------------------- F_v0
def add_fv0_arguments(p):
    _material_args(p)
    p.add_argument("--fit", default=None, help="fit.json of fiber-fit (needed by cases with an interface)")
    p.add_argument("--cases", required=True, help="JSON: name -> {bars, kt, eps_max}")
    p.add_argument("--out", required=True)


def fv0_main(args) -> int:
    import xarray as xr

    from dem.experiments.fiber import initial_force, setup_case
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
    ds = xr.Dataset(
        {"fv0": ("case", f0, {"units": "N", "long_name": "initial force F_v0 per load point (nan: K_t unreachable)"}),
         "kn_int": ("case", kn, {"units": "N/m"}), "n_bars": ("case", nbars), "n_interface": ("case", nint)},
        coords={"case": names},
        attrs={"title": "Initial 4PB force of every fiber case (thesis 5.8, Table 5.1)", "seed": seed,
               "cases": json.dumps(cases), **provenance(_config(args), seed=seed)})
    write_netcdf(ds, args.out)
    if not args.quiet:
        for name, f in zip(names, f0):
            print(f"seed {seed} {name}: F_v0 = {f:.6g} N", file=sys.stderr)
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
    from dem.fatigue import FatigueParams, run_fatigue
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


# ---------------------------------------------------------------------------------------------- aggregate
#: the cases the scorecard rows read (config/reference.yaml, Section 5.8); absent cases give null metrics
ROW_CASES = {
    "interface.Fv0_loss_Kt0.47": ("kt0.47_150", "NR_150"),
    "coupled.Fv0_R_150_Kt1.48": "kt1.48_R_150",
    "coupled.Fv0_R_150_Kt1.38": "kt1.38_R_150",
    "coupled.Fv0_R_135_Kt1.48": "kt1.48_R_135",
    "coupled.Fv0_R_135_Kt1.38": "kt1.38_R_135",
    "coupled.life_ratio_smooth": ("kt0.47_R_150", "kt0.47_150"),
    "fiber.life_ratio_stiff": ("kt1.63_R_150", "kt1.63_150"),
}
#: F_v/F_v0 levels at which the cycles of the seeds are averaged (thesis 5.7: "N_C averaged for equal
#: levels of F_v/F_v0")
LEVELS = np.round(np.arange(1.0, 0.3999, -0.02), 4)


def add_aggregate_arguments(p):
    p.add_argument("--monotonic", nargs="*", default=[])
    p.add_argument("--shear", nargs="*", default=[])
    p.add_argument("--fit", required=True)
    p.add_argument("--fv0", nargs="*", default=[])
    p.add_argument("--fatigue", nargs="*", default=[])
    p.add_argument("--eq520-reading", default="consistent", help="consistent | literal (dem.analysis.composite)")
    p.add_argument("--out", required=True)
    p.add_argument("--metrics", required=True)


def _cycles_at(n, ratio, level):
    from dem.fatigue import _crossing

    return _crossing(np.asarray(n), np.asarray(ratio), level)


def aggregate_main(args) -> int:
    import xarray as xr

    from dem.analysis.composite import composite_ei, eq520_ei
    from dem.io import write_netcdf
    from dem.provenance import provenance

    fit = _fit(args.fit)
    data, attrs, metrics = {}, {}, {}
    # --- monotonic check (5.8.1.1)
    if args.monotonic:
        rows = []
        for path in args.monotonic:
            with xr.open_dataset(path, engine="h5netcdf") as d:
                rows.append((int(d.attrs["seed"]), d["delta_v"].values, d["force_nr"].values, d["force_r"].values,
                             dict(d.attrs)))
        rows.sort(key=lambda r: r[0])
        dv = rows[0][1]
        a0 = rows[0][4]
        kw = dict(span=float(a0["span"]), length=float(a0["length"]), reading=args.eq520_reading)
        f_nr = np.array([r[2] for r in rows])
        f_r = np.array([r[3] for r in rows])
        ei_nr = eq520_ei(f_nr, dv, **kw)
        ei_r = eq520_ei(f_r, dv, **kw)
        d_f = 0.5 * float(a0["height"])          # grids at h/4 and 3h/4: d_f/2 = h/4
        ei_th = composite_ei(ei_nr, float(a0["e_f"]), float(a0["a_f"]), d_f)
        err = np.abs(ei_r - ei_th) / ei_th
        gain = (ei_r - ei_nr) / (ei_th - ei_nr)
        mseeds = [r[0] for r in rows]
        data.update(
            mono_force_nr=(("mono_seed", "delta_v"), f_nr, {"units": "N"}),
            mono_force_r=(("mono_seed", "delta_v"), f_r, {"units": "N"}),
            mono_ei_nr=(("mono_seed", "delta_v"), ei_nr, {"units": "N m2", "long_name": "EI identified by eq 5.20"}),
            mono_ei_r=(("mono_seed", "delta_v"), ei_r, {"units": "N m2"}),
            mono_ei_theory=(("mono_seed", "delta_v"), ei_th, {"units": "N m2", "long_name": "EI + E_f I_f (5.18)"}),
            mono_rel_error=(("mono_seed", "delta_v"), err, {"units": "1"}),
            mono_gain_ratio=(("mono_seed", "delta_v"), gain,
                             {"units": "1", "long_name": "measured EI gain / E_f I_f"}))
        attrs["mono_seeds"] = json.dumps(mseeds)
        attrs["mono_delta_v"] = json.dumps([float(x) for x in dv])
        attrs["e_f"], attrs["a_f"], attrs["height"] = float(a0["e_f"]), float(a0["a_f"]), float(a0["height"])
        metrics["fiber.EI_vs_composite_theory"] = float(np.max(np.mean(err, axis=0)))
        metrics["fiber.EI_gain_over_theory"] = float(np.mean(gain))
    # --- shear test (5.8.2)
    if args.shear:
        kts, seeds = [], []
        for path in args.shear:
            with xr.open_dataset(path, engine="h5netcdf") as d:
                kts.append(d["kt"].values)
                seeds.append(int(d.attrs["seed"]))
                setups = [str(s) for s in d["setup"].values]
                kn = d["kn_int"].values
        order = np.argsort(seeds)
        data["shear_kt"] = (("shear_seed", "setup", "kn_int"), np.array(kts)[order], {"units": "Pa/m"})
        data["shear_kn_int"] = (("kn_int",), kn, {"units": "N/m"})
        attrs["shear_setups"] = json.dumps(setups)
    attrs["kt_fit"] = json.dumps(fit)
    metrics["interface.Kt_range"] = float(fit["reach_fraction"])
    # --- F_v0 of every case
    fv0_case = {}
    if args.fv0:
        tabs = []
        for path in args.fv0:
            with xr.open_dataset(path, engine="h5netcdf") as d:
                tabs.append((int(d.attrs["seed"]), [str(c) for c in d["case"].values], d["fv0"].values,
                             d["kn_int"].values))
        tabs.sort(key=lambda t: t[0])
        names = tabs[0][1]
        fv0 = np.array([t[2] for t in tabs])
        data["fv0"] = (("fv0_seed", "case"), fv0, {"units": "N", "long_name": "F_v0 per load point"})
        data["fv0_kn_int"] = (("case",), tabs[0][3], {"units": "N/m"})
        attrs["fv0_cases"] = json.dumps(names)
        attrs["fv0_seeds"] = json.dumps([t[0] for t in tabs])
        fv0_case = {n: float(np.mean(fv0[:, k])) for k, n in enumerate(names)}
    # --- fatigue runs
    runs = {}
    for path in args.fatigue:
        with xr.open_dataset(path, engine="h5netcdf") as d:
            runs.setdefault(str(d.attrs["case"]), []).append(
                (int(d.attrs["seed"]), d["n_cycles"].values, d["ratio"].values, float(d.attrs["cycles_to_stop"]),
                 str(d.attrs["stopped_by"]), float(d["force"].values[0]) if d["force"].size else float("nan")))
    life = {}
    if runs:
        cnames = sorted(runs)
        seeds = sorted({r[0] for v in runs.values() for r in v})
        ncyc = np.full((len(cnames), len(seeds), LEVELS.size), np.nan)
        lives = np.full((len(cnames), len(seeds)), np.nan)
        for a, name in enumerate(cnames):
            for s, n, ratio, n_stop, _, _ in runs[name]:
                b = seeds.index(s)
                lives[a, b] = n_stop
                if n.size:
                    ncyc[a, b] = [_cycles_at(n, ratio, lv) for lv in LEVELS]
            ok = np.isfinite(lives[a])
            life[name] = float(np.mean(lives[a][ok])) if ok.all() and ok.any() else float("nan")
        data["fatigue_cycles"] = (("fatigue_case", "fatigue_seed", "level"), ncyc,
                                  {"units": "cycles", "long_name": "N_C at F_v/F_v0 = level"})
        data["fatigue_life"] = (("fatigue_case", "fatigue_seed"), lives,
                                {"units": "cycles", "long_name": "N_C at F_v/F_v0 = stop ratio (nan: not reached)"})
        data["fatigue_mean_cycles"] = (("fatigue_case", "level"), np.mean(ncyc, axis=1), {"units": "cycles"})
        attrs["fatigue_cases"] = json.dumps(cnames)
        attrs["fatigue_seeds"] = json.dumps(seeds)
    # --- metrics of the rows

    def f(name):
        return fv0_case.get(name, float("nan"))

    a, b = ROW_CASES["interface.Fv0_loss_Kt0.47"]
    metrics["interface.Fv0_loss_Kt0.47"] = 1.0 - f(a) / f(b)
    metrics["interface.Fv0_ratio_Kt0.47"] = f(a) / f(b)
    for row in ("coupled.Fv0_R_150_Kt1.48", "coupled.Fv0_R_150_Kt1.38", "coupled.Fv0_R_135_Kt1.48",
                "coupled.Fv0_R_135_Kt1.38"):
        metrics[row] = f(ROW_CASES[row])
        nr = "NR_150" if row.startswith("coupled.Fv0_R_150") else "NR_135"
        metrics[row.replace("Fv0_R", "Fv0_reduction")] = 1.0 - f(ROW_CASES[row]) / f(nr)
    for row in ("coupled.life_ratio_smooth", "fiber.life_ratio_stiff"):
        a, b = ROW_CASES[row]
        metrics[row] = life.get(a, float("nan")) / life.get(b, float("nan"))
    if "grid_150" in life and "NR_150" in life:
        metrics["fiber.life_ratio_bonded"] = life["grid_150"] / life["NR_150"]
    metrics = {k: (v if v is not None and math.isfinite(v) else None) for k, v in metrics.items()}
    ds = xr.Dataset({k: xr.Variable(*v) for k, v in data.items()}, coords={"level": LEVELS},
                    attrs={"title": "Fiber glass grids in 4PB (thesis 5.8)", "metrics": json.dumps(metrics),
                           **attrs, **provenance(_config(args))})
    write_netcdf(ds, args.out)
    _write_json(args.metrics, metrics)
    for k, v in sorted(metrics.items()):
        print(f"{k} = {v}", file=sys.stderr)
    return 0


# ---------------------------------------------------------------------------------------------- figures
def add_figures_arguments(p):
    p.add_argument("--data", required=True, help="fiber.nc of fiber-aggregate")
    p.add_argument("--outdir", required=True)


def _damage_map(ax, run, key, title):
    """Contact damage D of one run at a snapshot, drawn at the contact points (bars and interfaces marked)."""
    import xarray as xr

    with xr.open_dataset(run, engine="h5netcdf") as d:
        x, y = d["contact_x"].values, d["contact_y"].values
        dmg, kind = d[key].values, d["contact_kind"].values
    asphalt = kind == 0
    sc = ax.scatter(x[asphalt] * 1e3, y[asphalt] * 1e3, c=np.nan_to_num(dmg[asphalt]), s=1.0, cmap="inferno_r",
                    vmin=0, vmax=1, rasterized=True)
    ax.plot(x[kind == 2] * 1e3, y[kind == 2] * 1e3, ".", ms=0.8, color="tab:blue", label="bars")
    ax.plot(x[kind == 1] * 1e3, y[kind == 1] * 1e3, ".", ms=0.8, color="tab:green", label="interface")
    ax.set_aspect("equal")
    ax.set_title(title, fontsize=8)
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    return sc


def figures_main(args) -> int:
    from pathlib import Path

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import xarray as xr

    from dem.analysis.composite import composite_ei, eq520_force

    out = Path(args.outdir)
    out.mkdir(parents=True, exist_ok=True)
    with xr.open_dataset(args.data, engine="h5netcdf") as d:
        ds = d.load()
    cfg = json.loads(ds.attrs["config"])
    fit = json.loads(ds.attrs["kt_fit"])
    runs_by_case = {}
    for path in cfg.get("fatigue", []):
        with xr.open_dataset(path, engine="h5netcdf") as r:
            runs_by_case.setdefault(str(r.attrs["case"]), []).append((int(r.attrs["seed"]), path))
    for v in runs_by_case.values():
        v.sort()

    def save(fig, name):
        fig.tight_layout()
        fig.savefig(out / name, dpi=150)
        plt.close(fig)

    # Figure 5.26: F_v(delta_v) with and without bars, and eq 5.20
    if "mono_force_nr" in ds:
        dv = np.array(json.loads(ds.attrs["mono_delta_v"]))
        fig, (ax, ax2) = plt.subplots(1, 2, figsize=(10, 4))
        f_nr = ds["mono_force_nr"].values.mean(axis=0)
        f_r = ds["mono_force_r"].values.mean(axis=0)
        ei_nr = ds["mono_ei_nr"].values.mean()
        ei_th = composite_ei(ei_nr, float(ds.attrs["e_f"]), float(ds.attrs["a_f"]), 0.5 * float(ds.attrs["height"]))
        kw = dict(span=float(cfg.get("span", 0.2)) if "span" in cfg else 0.2, reading=cfg["eq520_reading"])
        dd = np.linspace(0, dv.max() * 1.05, 20)
        ax.plot(dv * 1e6, f_nr / 1e3, "o", label="DEM NR")
        ax.plot(dv * 1e6, f_r / 1e3, "s", label="DEM R (bars)")
        ax.plot(dd * 1e6, eq520_force(ei_nr, dd, **kw) / 1e3, "-", lw=0.8, label="eq 5.20, EI of NR")
        ax.plot(dd * 1e6, eq520_force(ei_th, dd, **kw) / 1e3, "--", lw=0.8, label="eq 5.20, EI + E_f I_f")
        ax.set_xlabel(r"$\delta_v$ [$\mu$m]")
        ax.set_ylabel(r"$F_v$ [kN]")
        ax.legend(fontsize=8)
        ax.set_title("Figure 5.26 equivalent")
        err = ds["mono_rel_error"].values
        ax2.plot(dv * 1e6, 100 * err.T, "o-")
        ax2.set_xlabel(r"$\delta_v$ [$\mu$m]")
        ax2.set_ylabel(r"$|EI_R - (EI + E_f I_f)| / (EI + E_f I_f)$ [%]")
        ax2.set_title(f"measured gain / E_f I_f = {float(ds['mono_gain_ratio'].mean()):.3f}", fontsize=9)
        save(fig, "fig5_26_monotonic.png")

    # Figure 5.30: K_t(k_n,int), every set-up, and our fit
    if "shear_kt" in ds:
        setups = json.loads(ds.attrs["shear_setups"])
        kn = ds["shear_kn_int"].values
        fig, ax = plt.subplots(figsize=(6, 4.5))
        for k, s in enumerate(setups):
            kt = ds["shear_kt"].values[:, k, :]
            ax.plot(kn, kt.mean(axis=0) / 1e9, "o-" if s == fit["setup"] else "o:", label=s)
        xx = np.linspace(fit["log10_kn_min"], fit["log10_kn_max"], 100)
        ax.plot(10 ** xx, 10 ** np.polyval(fit["coef_log10"], xx) / 1e9, "k--", lw=0.8, label=f"fit ({fit['setup']})")
        ax.axhspan(0.47, 1.63, color="0.9", label="thesis K_t range")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(r"$k_{n,int}$ [N/m]")
        ax.set_ylabel(r"$K_t$ [GPa/m]")
        ax.legend(fontsize=8)
        ax.set_title("Figure 5.30 equivalent (eq 5.21)")
        save(fig, "fig5_30_shear_test.png")

    if "fatigue_life" not in ds:
        return 0
    cases = json.loads(ds.attrs["fatigue_cases"])
    mean_n = ds["fatigue_mean_cycles"].values
    lv = ds["level"].values

    def curve(ax, name, **kw):
        if name in cases:
            ax.plot(mean_n[cases.index(name)], lv, label=name, **kw)

    def first_run(name):
        v = runs_by_case.get(name)
        return v[0][1] if v else None

    # Figures 5.27, 5.28: bars in the bonded beam
    if "grid_150" in cases:
        fig, axs = plt.subplots(1, 3, figsize=(15, 3.6), gridspec_kw={"width_ratios": [1, 1.5, 1.5]})
        curve(axs[0], "NR_150")
        curve(axs[0], "grid_150")
        axs[0].set_xscale("log")
        axs[0].set_xlabel(r"$N_C$")
        axs[0].set_ylabel(r"$F_v/F_{v0}$")
        axs[0].legend(fontsize=8)
        run = first_run("grid_150")
        for ax, key, t in ((axs[1], "damage_07", "with bars, F/F0 = 0.7"), (axs[2], "damage_04", "F/F0 = 0.4")):
            sc = _damage_map(ax, run, key, t)
        fig.colorbar(sc, ax=axs[2], label="D")
        save(fig, "fig5_27_28_bars_fatigue.png")

    # Figure 5.31: K_t sweep
    sweep = [c for c in cases if c.startswith("kt") and c.endswith("_150") and "_R_" not in c]
    if sweep:
        fig, (ax, ax2) = plt.subplots(1, 2, figsize=(10, 4))
        for name in sorted(sweep, key=lambda c: float(c[2:].split("_")[0])):
            curve(ax, name)
            for s, path in runs_by_case.get(name, [])[:1]:
                with xr.open_dataset(path, engine="h5netcdf") as r:
                    ax2.plot(r["n_cycles"].values, r["force"].values / 1e3, label=f"{name} (seed {s})")
        curve(ax, "NR_150", color="k", ls="--")
        for a in (ax, ax2):
            a.set_xscale("log")
            a.set_xlabel(r"$N_C$")
            a.legend(fontsize=7)
        ax.set_ylabel(r"$F_v/F_{v0}$")
        ax2.set_ylabel(r"$F_v$ [kN]")
        ax.set_title("Figure 5.31 equivalent")
        save(fig, "fig5_31_kt_sweep.png")

    # Figure 5.32: damage maps at 0.4, stiff, intermediate, smooth
    maps = [(n, t) for n, t in (("kt1.63_150", "stiff"), ("kt1.14_150", "intermediate"), ("kt0.47_150", "smooth"))
            if first_run(n)]
    if maps:
        fig, axs = plt.subplots(len(maps), 1, figsize=(9, 2.2 * len(maps)), squeeze=False)
        for ax, (n, t) in zip(axs[:, 0], maps):
            sc = _damage_map(ax, first_run(n), "damage_04", f"{t} interface ({n}), F/F0 = 0.4")
        fig.colorbar(sc, ax=axs[:, 0].tolist(), label="D")
        fig.savefig(out / "fig5_32_damage_maps.png", dpi=150)
        plt.close(fig)

    # Figure 5.34: coupled bars and interface
    if any(c in cases for c in ("kt0.47_R_150", "kt1.63_R_150")):
        fig, ax = plt.subplots(figsize=(6, 4.5))
        for n, st in (("kt1.63_150", "C0--"), ("kt1.63_R_150", "C0-"), ("kt0.47_150", "C1--"), ("kt0.47_R_150", "C1-")):
            if n in cases:
                ax.plot(mean_n[cases.index(n)], lv, st, label=n)
        ax.set_xscale("log")
        ax.set_xlabel(r"$N_C$")
        ax.set_ylabel(r"$F_v/F_{v0}$")
        ax.legend(fontsize=8)
        ax.set_title("Figure 5.34 equivalent (R: bars in the middle layer)")
        save(fig, "fig5_34_coupled.png")

    # Figure 5.35: the model of 5.8.4
    fig, axs = plt.subplots(1, 2, figsize=(10, 4))
    drawn = False
    for ax, eps in zip(axs, ("150", "135")):
        for n in (f"NR_{eps}", f"kt1.48_R_{eps}", f"kt1.38_R_{eps}"):
            if n in cases:
                curve(ax, n)
                drawn = True
        ax.set_xscale("log")
        ax.set_xlabel(r"$N_C$")
        ax.set_ylabel(r"$F_v/F_{v0}$")
        ax.set_title(f"Figure 5.35 equivalent, {eps} um/m")
        ax.legend(fontsize=8)
    if drawn:
        save(fig, "fig5_35_model.png")
    else:
        plt.close(fig)
    return 0
