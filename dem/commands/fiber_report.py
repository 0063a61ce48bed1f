"""Fiber campaign reports: the aggregate dataset with the scorecard metrics, and the figures (thesis 5.8).

  python -m dem fiber-aggregate --monotonic M.nc ... --shear S.nc ... --fit fit.json --fv0 F.nc ...
                                --fatigue RUN.nc ... --out fiber.nc --metrics metrics.json
                                --fv0-table fv0_sweep.md
  python -m dem fiber-figures --data fiber.nc --outdir results/figures/fiber

Separate from :mod:`dem.commands.fiber` (the runs) so that editing a report does not change the code
version of the runs (workflow/rules/common.smk) and rerun them.
"""
from __future__ import annotations

import json
import math
import sys

import numpy as np

from dem.commands.fiber import _config, _fit, _write_json
from dem.errors import ConfigError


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
    p.add_argument("--fv0-table", default=None,
                   help="Markdown table of F_v0(k_n,int) / F_v0(bonded) per seed (the fiber-fv0 --kn-sweep)")


def _cycles_at(n, ratio, level):
    from dem.solver.fatigue_cycles import _crossing

    return _crossing(np.asarray(n), np.asarray(ratio), level)


def aggregate_main(args) -> int:
    import xarray as xr

    from dem.analysis.composite import composite_ei, eq520_ei
    from dem.io import write_netcdf
    from dem.provenance import provenance

    from dem.ensemble import ensemble

    fit = _fit(args.fit)
    data, attrs, metrics = {}, {}, {}
    fv0_seed, fv0_seeds = {}, []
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
        attrs["span"], attrs["length"], attrs["eq520_reading"] = kw["span"], kw["length"], kw["reading"]
        metrics["fiber.EI_vs_composite_theory"] = float(np.max(np.mean(err, axis=0)))
        metrics["fiber.EI_gain_over_theory"] = float(np.mean(gain))
    # --- shear test (5.8.2)
    if args.shear:
        kts, seeds, kt_int, kt_bar, kt_intact = [], [], [], [], []
        for path in args.shear:
            with xr.open_dataset(path, engine="h5netcdf") as d:
                kts.append(d["kt"].values)
                seeds.append(int(d.attrs["seed"]))
                kt_int.append(d["kt_interface"].values if "kt_interface" in d else np.full(d.sizes["kn_int"], np.nan))
                kt_bar.append(float(d.attrs.get("kt_bar_bound", np.nan)))
                kt_intact.append(d["kt_intact"].values if "kt_intact" in d else np.full(d.sizes["setup"], np.nan))
                setups = [str(s) for s in d["setup"].values]
                kn = d["kn_int"].values
        order = np.argsort(seeds)
        data["shear_kt"] = (("shear_seed", "setup", "kn_int"), np.array(kts)[order], {"units": "Pa/m"})
        data["shear_kn_int"] = (("kn_int",), kn, {"units": "N/m"})
        data["shear_kt_interface"] = (("shear_seed", "kn_int"), np.array(kt_int)[order],
                                      {"units": "Pa/m", "long_name": "the interfaces' own K_t (rigid layers)"})
        data["shear_kt_intact"] = (("shear_seed", "setup"), np.array(kt_intact)[order],
                                   {"units": "Pa/m", "long_name": "K_t of the intact beam (K_t,max)"})
        data["shear_kt_bar_bound"] = (("shear_seed",), np.array(kt_bar)[order],
                                      {"units": "Pa/m", "long_name": "bound of the double lap's K_t (homogeneous bar)"})
        if fit["setup"] in setups:
            metrics["interface.Kt_intact"] = ensemble(np.array(kt_intact)[order][:, setups.index(fit["setup"])],
                                                   seeds=sorted(seeds),
                                                   note=f"K_t of the intact beam, {fit['setup']} shear test, Pa/m")
        metrics["interface.Kt_bar_bound"] = ensemble(np.array(kt_bar)[order], seeds=sorted(seeds),
                                                     note="K_t bound of the double lap, intact bar, Pa/m")
        attrs["shear_setups"] = json.dumps(setups)
    attrs["kt_fit"] = json.dumps(fit)
    metrics["interface.Kt_range"] = float(fit["reach_fraction"])
    for setup, af in fit.get("alternatives", {}).items():
        metrics[f"interface.Kt_range.{setup}"] = float(af["reach_fraction"])
        metrics[f"interface.Kt_max.{setup}"] = float(af["kt_max"])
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
        fv0_seed = {n: fv0[:, k] for k, n in enumerate(names)}
        fv0_seeds = [t[0] for t in tabs]
        sweep = _fv0_sweep(sorted(args.fv0), data, attrs, metrics, ensemble)
        if args.fv0_table:
            from dem.io import atomic_path

            with atomic_path(args.fv0_table) as tmp:
                tmp.write_text(_fv0_table(sweep, data, attrs, fit))
        with xr.open_dataset(args.fv0[0], engine="h5netcdf") as d:
            alts = [str(a) for a in d["alt_setup"].values]
        if alts:
            alt = []
            for path in sorted(args.fv0):
                with xr.open_dataset(path, engine="h5netcdf") as d:
                    alt.append(d["fv0_alt"].values)
            alt_mean = np.mean(np.array(alt), axis=0)   # (alt_setup, case)
            data["fv0_alt"] = (("alt_setup", "case"), alt_mean, {"units": "N", "long_name": "mean over seeds"})
            attrs["alt_setups"] = json.dumps(alts)
            for a, setup in enumerate(alts):
                fa = dict(zip(names, alt_mean[a]))
                if "kt0.47_150" in fa and "NR_150" in fv0_case:   # NR: no interface, the same for every set-up
                    metrics[f"interface.Fv0_ratio_Kt0.47.{setup}"] = float(fa["kt0.47_150"] / fv0_case["NR_150"])
                for n in ("kt1.48_R_150", "kt1.38_R_150", "kt1.48_R_135", "kt1.38_R_135"):
                    if n in fa:
                        metrics[f"coupled.Fv0_{n}.{setup}"] = float(fa[n])
    # --- fatigue runs
    runs = {}
    for path in args.fatigue:
        with xr.open_dataset(path, engine="h5netcdf") as d:
            runs.setdefault(str(d.attrs["case"]), []).append(
                (int(d.attrs["seed"]), d["n_cycles"].values, d["ratio"].values, float(d.attrs["cycles_to_stop"]),
                 str(d.attrs["stopped_by"]), float(d["force"].values[0]) if d["force"].size else float("nan")))
    life, life_seed = {}, {}
    if runs:
        cnames = sorted(runs)
        seeds = sorted({r[0] for v in runs.values() for r in v})
        ncyc = np.full((len(cnames), len(seeds), LEVELS.size), np.nan)
        lives = np.full((len(cnames), len(seeds)), np.nan)
        mean_cycles = np.full((len(cnames), LEVELS.size), np.nan)
        n_seeds = np.zeros(len(cnames), np.int64)
        for a, name in enumerate(cnames):
            present = []
            for s, n, ratio, n_stop, _, _ in runs[name]:
                b = seeds.index(s)
                present.append(b)
                lives[a, b] = n_stop
                if n.size:
                    ncyc[a, b] = [_cycles_at(n, ratio, lv) for lv in LEVELS]
            # the mean over the seeds this case ran (nan where one of them did not reach the level)
            mean_cycles[a] = np.mean(ncyc[a, present], axis=0)
            life[name] = float(np.mean(lives[a, present]))
            life_seed[name] = {seeds[b]: float(lives[a, b]) for b in present}
            n_seeds[a] = len(present)
        data["fatigue_cycles"] = (("fatigue_case", "fatigue_seed", "level"), ncyc,
                                  {"units": "cycles", "long_name": "N_C at F_v/F_v0 = level"})
        data["fatigue_life"] = (("fatigue_case", "fatigue_seed"), lives,
                                {"units": "cycles", "long_name": "N_C at F_v/F_v0 = stop ratio (nan: not reached)"})
        data["fatigue_mean_cycles"] = (("fatigue_case", "level"), mean_cycles,
                                       {"units": "cycles", "long_name": "N_C averaged over the case's seeds"})
        data["fatigue_n_seeds"] = (("fatigue_case",), n_seeds)
        attrs["fatigue_cases"] = json.dumps(cnames)
        attrs["fatigue_seeds"] = json.dumps(seeds)
    # --- metrics of the rows

    def f(name):
        return fv0_case.get(name, float("nan"))

    def per_seed(name):
        return fv0_seed.get(name, np.full(max(len(fv0_seeds), 1), np.nan))

    def reach_note(name):
        """Why a case has no F_v0: its K_t lies outside the reach of the fitted shear-test curve."""
        if name not in fv0_seed or np.isfinite(fv0_seed[name]).any():
            return None
        return (f"{name}: its K_t lies outside the {fit['setup']} shear test's reach {fit['kt_min'] / 1e9:.3g}-"
                f"{fit['kt_max'] / 1e9:.3g} GPa/m (fiber.shear_test.kn_int); no beam")

    def seed_ensemble(values, name):
        seeds = fv0_seeds if len(fv0_seeds) == len(values) else None
        return ensemble(values, seeds=seeds, note=reach_note(name) or "one beam per packing seed")

    a, b = ROW_CASES["interface.Fv0_loss_Kt0.47"]
    metrics["interface.Fv0_loss_Kt0.47"] = seed_ensemble(1.0 - per_seed(a) / per_seed(b), a)
    metrics["interface.Fv0_ratio_Kt0.47"] = seed_ensemble(per_seed(a) / per_seed(b), a)
    for row in ("coupled.Fv0_R_150_Kt1.48", "coupled.Fv0_R_150_Kt1.38", "coupled.Fv0_R_135_Kt1.48",
                "coupled.Fv0_R_135_Kt1.38"):
        name = ROW_CASES[row]
        metrics[row] = seed_ensemble(per_seed(name), name)
        nr = "NR_150" if row.startswith("coupled.Fv0_R_150") else "NR_135"
        metrics[row.replace("Fv0_R", "Fv0_reduction")] = seed_ensemble(1.0 - per_seed(name) / per_seed(nr), name)
    for row in ("coupled.life_ratio_smooth", "fiber.life_ratio_stiff"):
        a, b = ROW_CASES[row]
        both = sorted(set(life_seed.get(a, {})) & set(life_seed.get(b, {})))
        ratio = life.get(a, float("nan")) / life.get(b, float("nan"))
        unreachable = [n for n in (a, b) if runs.get(n) and all(r[4] == "unreachable_kt" for r in runs[n])]
        note = (f"{', '.join(unreachable)}: K_t outside the {fit['setup']} shear test's reach; no beam" if unreachable
                else f"mean life of {a} / mean life of {b}; std of the per-beam ratios")
        if both:   # the row's value: the ratio of the mean lives; std and n: the per-beam ratios
            metrics[row] = ensemble([life_seed[a][s] / life_seed[b][s] for s in both], seeds=both, value=ratio,
                                    note=note)
        else:
            metrics[row] = ratio
    if "grid_150" in life and "NR_150" in life:
        metrics["fiber.life_ratio_bonded"] = life["grid_150"] / life["NR_150"]
    metrics = {k: (v if isinstance(v, dict) or (v is not None and math.isfinite(v)) else None)
               for k, v in metrics.items()}
    ds = xr.Dataset({k: xr.Variable(*v) for k, v in data.items()}, coords={"level": LEVELS},
                    attrs={"title": "Fiber glass grids in 4PB (thesis 5.8)", "metrics": json.dumps(metrics),
                           **attrs, **provenance(_config(args))})
    write_netcdf(ds, args.out)
    _write_json(args.metrics, metrics)
    for k, v in sorted(metrics.items()):
        print(f"{k} = {v}", file=sys.stderr)
    return 0


def _fv0_sweep(paths, data, attrs, metrics, ensemble):
    """F_v0(k_n,int) / F_v0(bonded, no bars) per seed of the fiber-fv0 --kn-sweep runs, into the dataset and
    the (extra, unscored) metrics ``interface.Fv0_ratio_kn{k}`` and ``coupled.Fv0_ratio_kn{k}``. Returns
    (seeds, bars, kn [N/m], ratio (seed, bars, kn), bonded ratio (seed, bars)) or None without a sweep."""
    import xarray as xr

    rows = []
    for path in paths:
        with xr.open_dataset(path, engine="h5netcdf") as d:
            if "fv0_sweep" not in d or d.sizes.get("kn_sweep", 0) == 0:
                return None
            rows.append((int(d.attrs["seed"]), [str(b) for b in d["sweep_bars"].values], d["kn_sweep"].values,
                         d["fv0_sweep"].values, d["fv0_sweep_bonded"].values, float(d.attrs["sweep_eps_max"])))
    rows.sort(key=lambda r: r[0])
    seeds, bars, kn = [r[0] for r in rows], rows[0][1], rows[0][2]
    for r in rows[1:]:
        if r[1] != bars or not np.array_equal(r[2], kn):
            raise ConfigError(f"fiber-fv0 seed {r[0]}: its F_v0 sweep (bars {r[1]}, k_n,int {list(r[2])}) differs "
                              f"from seed {seeds[0]}'s (bars {bars}, k_n,int {list(kn)})")
    nr = bars.index("none")
    ratio = np.array([r[3] / r[4][nr] for r in rows])
    bonded = np.array([r[4] / r[4][nr] for r in rows])
    data["fv0_sweep_ratio"] = (("fv0_seed", "sweep_bars", "kn_sweep"), ratio,
                               {"units": "1", "long_name": "F_v0(k_n,int) / F_v0(bonded, no bars)"})
    data["fv0_sweep_bonded_ratio"] = (("fv0_seed", "sweep_bars"), bonded,
                                      {"units": "1", "long_name": "F_v0(bonded) / F_v0(bonded, no bars)"})
    data["fv0_sweep_kn"] = (("kn_sweep",), kn, {"units": "N/m"})
    attrs["fv0_sweep_bars"] = json.dumps(bars)
    attrs["fv0_sweep_seeds"] = json.dumps(seeds)
    attrs["fv0_sweep_eps_max"] = rows[0][5]
    prefix = {"none": "interface", "coupled": "coupled"}
    for a, b in enumerate(bars):
        for k, x in enumerate(kn):
            metrics[f"{prefix.get(b, b)}.Fv0_ratio_kn{x:.0e}"] = ensemble(
                ratio[:, a, k], seeds=seeds, note="F_v0(k_n,int) / F_v0(bonded, no bars), one beam per seed")
    return seeds, bars, kn, ratio, bonded


def _std(vals):
    """The seed standard deviation (ddof = 1) as table text; '-' for one seed."""
    return f"{np.std(vals, ddof=1):.4f}" if len(vals) > 1 else "-"


def _fv0_table(sweep, data, attrs, fit):
    """The Markdown table of the F_v0 sweep: one row per beam and k_n,int, the seeds' ratios, mean and std,
    and K_t of the fitted set-up's shear test at that k_n,int (mean over the shear runs' seeds)."""
    if sweep is None:
        return "No F_v0(k_n,int) sweep (fiber.fv0_sweep.kn_int is empty).\n"
    seeds, bars, kn, ratio, bonded = sweep
    kt = {}
    if "shear_kt" in data:
        setups = json.loads(attrs["shear_setups"])
        if fit["setup"] in setups:
            kts = data["shear_kt"][1][:, setups.index(fit["setup"]), :].mean(axis=0)
            kt = {float(x): float(v) for x, v in zip(data["shear_kn_int"][1], kts)}
    label = {"none": "interface", "coupled": "coupled (bars + interface)"}
    head = (f"# F_v0(k_n,int) / F_v0(bonded beam, no bars), eps_max = {attrs['fv0_sweep_eps_max']:.4g} "
            f"(thesis 5.8.2.1, Table 5.1)\n\n"
            f"K_t: the `{fit['setup']}` shear test at that k_n,int (eq 5.21, mean of the shear runs' seeds).\n\n"
            "| beam | k_n,int [N/m] | K_t [GPa/m] | " + " | ".join(f"seed {s}" for s in seeds)
            + " | mean | std |\n|---|---|---|" + "---|" * (len(seeds) + 2) + "\n")
    lines = []
    for a, b in enumerate(bars):
        if b != "none":
            vals = bonded[:, a]
            lines.append(f"| {label.get(b, b)} | bonded | - | " + " | ".join(f"{v:.4f}" for v in vals)
                         + f" | {vals.mean():.4f} | {_std(vals)} |")
        for k, x in enumerate(kn):
            vals = ratio[:, a, k]
            k_t = kt.get(float(x))
            lines.append(f"| {label.get(b, b)} | {x:.3g} | {'-' if k_t is None else f'{k_t / 1e9:.3f}'} | "
                         + " | ".join(f"{v:.4f}" for v in vals)
                         + f" | {vals.mean():.4f} | {_std(vals)} |")
    return head + "\n".join(lines) + "\n"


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
            if str(r.attrs["stopped_by"]) == "unreachable_kt":   # K_t outside the shear test's reach: no run
                continue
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
        kw = dict(span=float(ds.attrs["span"]), length=float(ds.attrs["length"]), reading=ds.attrs["eq520_reading"])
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
        for k, sd in enumerate(json.loads(ds.attrs["mono_seeds"])):
            ax2.plot(dv * 1e6, 100 * err[k], "o-", label=f"seed {sd}")
        ax2.legend(fontsize=8)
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
        if "shear_kt_interface" in ds and np.isfinite(ds["shear_kt_interface"].values).all():
            ax.plot(kn, ds["shear_kt_interface"].values.mean(axis=0) / 1e9, "k:", lw=0.8,
                    label="interfaces' own K_t (bound of every set-up)")
        if "shear_kt_bar_bound" in ds and np.isfinite(ds["shear_kt_bar_bound"].values).all():
            ax.axhline(ds["shear_kt_bar_bound"].values.mean() / 1e9, color="k", lw=0.8, ls="-.",
                       label="intact bar (bound of double_lap)")
        ax.axhspan(0.47, 1.63, color="0.9", label="thesis K_t range")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(r"$k_{n,int}$ [N/m]")
        ax.set_ylabel(r"$K_t$ [GPa/m]")
        ax.legend(fontsize=8)
        ax.set_title("Figure 5.30 equivalent (eq 5.21)")
        save(fig, "fig5_30_shear_test.png")

    # F_v0(k_n,int) / F_v0(bonded): the interface and coupled beams over the thesis's k_n,int sweep
    if "fv0_sweep_ratio" in ds:
        bars = json.loads(ds.attrs["fv0_sweep_bars"])
        seeds = json.loads(ds.attrs["fv0_sweep_seeds"])
        kn = ds["fv0_sweep_kn"].values
        ratio = ds["fv0_sweep_ratio"].values
        fig, ax = plt.subplots(figsize=(6, 4.5))
        label = {"none": "interface", "coupled": "coupled (bars + interface)"}
        for a, b in enumerate(bars):
            col = f"C{a}"
            for k in range(len(seeds)):
                ax.plot(kn, ratio[k, a], "o", ms=3, color=col, alpha=0.5)
            ax.errorbar(kn, ratio[:, a].mean(axis=0), yerr=ratio[:, a].std(axis=0, ddof=1) if len(seeds) > 1 else None,
                        fmt="-", color=col, capsize=3, label=f"{label.get(b, b)}, mean of {len(seeds)} seeds")
            if b != "none":
                ax.axhline(ds["fv0_sweep_bonded_ratio"].values[:, a].mean(), color=col, ls=":", lw=0.8,
                           label=f"{label.get(b, b)}, bonded")
        if "shear_kt" in ds and fit["setup"] in json.loads(ds.attrs["shear_setups"]):   # K_t of each point
            kt_of = dict(zip(ds["shear_kn_int"].values.tolist(), ds["shear_kt"].values[
                :, json.loads(ds.attrs["shear_setups"]).index(fit["setup"])].mean(axis=0)))
            for x, y in zip(kn, ratio[:, bars.index("none")].mean(axis=0) if "none" in bars else []):
                if float(x) in kt_of:
                    ax.annotate(f"K_t = {kt_of[float(x)] / 1e9:.2f}", (x, y), textcoords="offset points",
                                xytext=(4, -12), fontsize=7)
            ax.text(0.02, 0.97, f"K_t [GPa/m]: {fit['setup']} shear test", transform=ax.transAxes, fontsize=7,
                    va="top")
        ax.axhline(1.0, color="k", lw=0.5)
        ax.axhline(5 / 32, color="0.5", ls="--", lw=0.8, label="I_min/I_max = 5/32")
        ax.set_xscale("log")
        ax.set_xlabel(r"$k_{n,int}$ [N/m]")
        ax.set_ylabel(r"$F_{v0}(k_{n,int}) / F_{v0}$(bonded, no bars)")
        ax.set_ylim(0, 1.1)
        ax.legend(fontsize=7)
        ax.set_title(f"F_v0 against the interface stiffness, eps_max = {ds.attrs['fv0_sweep_eps_max'] * 1e6:.0f} um/m",
                     fontsize=9)
        save(fig, "fv0_kn_int.png")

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

    # Figures 5.25c, 5.29a, 5.33: where the bars and the interface contacts are (a coupled run)
    run = first_run("kt1.63_R_150") or first_run("kt0.47_R_150")
    if run:
        with xr.open_dataset(run, engine="h5netcdf") as r:
            x, y, kind = r["contact_x"].values, r["contact_y"].values, r["contact_kind"].values
            hh = float(r.attrs["height"])
        fig, ax = plt.subplots(figsize=(9, 3))
        for k, (col, lab) in enumerate((("0.8", "asphalt bonds"), ("tab:green", "interface contacts"),
                                         ("tab:blue", "bars"))):
            sel = kind == k
            ax.plot(x[sel] * 1e3, y[sel] * 1e3, ".", ms=1.5 if k else 0.6, color=col, label=lab)
        for yl in (0.25 * hh, 0.75 * hh):
            ax.axhline(yl * 1e3, color="k", lw=0.5, ls=":")
        ax.set_xlim(0, 60)
        ax.set_aspect("equal")
        ax.set_xlabel("x [mm]")
        ax.set_ylabel("y [mm]")
        ax.legend(fontsize=7, loc="upper right")
        ax.set_title("Figures 5.25c/5.29a/5.33 equivalent: bars in the middle layer, interface lines dotted",
                     fontsize=9)
        save(fig, "fig5_33_grid_layout.png")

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
