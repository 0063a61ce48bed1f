"""Fiber campaign reports: the aggregate dataset with the scorecard metrics, and the figures (thesis 5.8).

  python -m dem fiber-aggregate --monotonic M.nc ... --shear S.nc ... --fit fit.json --fv0 F.nc ...
                                --fatigue RUN.nc ... --out fiber.nc --metrics metrics.json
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
        attrs["span"], attrs["length"], attrs["eq520_reading"] = kw["span"], kw["length"], kw["reading"]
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
    life = {}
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
