"""Figures of the fiber campaign (thesis Figures 5.26-5.35 equivalents), drawn from the aggregate dataset
(:func:`dem.analysis.fiber.aggregate`) and the fatigue runs it names."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np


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



def figures(ds, outdir):
    """Write the PNG figures of the aggregate dataset ``ds`` into ``outdir`` (the fatigue runs' damage maps are
    read from the run files its provenance names)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import xarray as xr

    from dem.analysis.composite import composite_ei, eq520_force
    from dem.plotting import save_figure

    out = Path(outdir)
    out.mkdir(parents=True, exist_ok=True)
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
        save_figure(fig, out / name, dpi=150)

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
        return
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
        save_figure(fig, out / "fig5_32_damage_maps.png", dpi=150)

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
