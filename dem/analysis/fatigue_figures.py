"""Figures of the fatigue campaign (thesis Figures 5.8-5.24), drawn from run datasets
(:func:`dem.analysis.fatigue.run_dataset`) and the role spec of :mod:`dem.analysis.fatigue`."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from dem.analysis.fatigue import curve


def draw_damage_network(ax, ds, damage, title=""):
    """Damage map as a coloured contact network (Figures 5.9, 5.21, 5.23): each bond a segment between the
    two centres, coloured by D (0 light grey to 1 black-red), damage-free contacts dotted blue. Lengths mm."""
    from matplotlib.collections import LineCollection

    x, y = ds["x"].values * 1e3, ds["y"].values * 1e3
    i, j = ds["contact_i"].values, ds["contact_j"].values
    seg = np.stack([np.column_stack([x[i], y[i]]), np.column_stack([x[j], y[j]])], axis=1)
    d = np.nan_to_num(np.asarray(damage, float))
    order = np.argsort(d)
    lc = LineCollection(seg[order], array=d[order], cmap="inferno_r", norm=None, linewidths=0.3 + 1.2 * d[order])
    lc.set_clim(0.0, 1.0)
    ax.add_collection(lc)
    if "active" in ds:
        off = ds["active"].values == 0
        ax.plot(ds["contact_x"].values[off] * 1e3, ds["contact_y"].values[off] * 1e3, ".", ms=1, color="C0")
    ax.set_xlim(x.min() - 2, x.max() + 2)
    ax.set_ylim(y.min() - 2, y.max() + 2)
    ax.set_aspect("equal")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    if title:
        ax.set_title(title, fontsize=8)
    return lc



def figures(runs, spec, outdir):
    """Write the PNG figures into ``outdir``; return their names. runs: tag -> run dataset; spec: the role
    spec (roles whose runs are absent are not drawn)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from dem.analysis.beam import mean_at_equal_ratio, normalised_cycles
    from dem.laws import l2r
    from dem.plotting import save_figure

    out = Path(outdir)
    written = []

    def save(fig, name, dpi=130, tight=True):
        if tight:
            fig.tight_layout()
        save_figure(fig, out / name, dpi=dpi)
        written.append(name)

    def group(key):
        return {float(k): runs[v] for k, v in (spec.get(key) or {}).items() if v in runs}

    def law_curve(ax, c, a, b, eps, n_max, **kw):
        n = np.linspace(0, n_max, 400)
        ax.plot(n, [1 - l2r.damage_constant_strain(v, eps, c, a, b) for v in n], **kw)

    # Figures 5.13, 5.14: dN_C and C
    dnc, cs = group("dnc"), group("c")
    if dnc or cs:
        fig, axs = plt.subplots(1, 3, figsize=(13, 3.8))
        for k, d in sorted(dnc.items()):
            axs[0].plot(d["n_cycles"], d["ratio"], label=f"forward, $\\Delta N_C$ = {k:g}")
        for k, d in sorted(group("dnc_cycle1").items()):
            axs[0].plot(d["n_cycles"], d["ratio"], ":",
                        label=f"forward (start eq 5.9 at N = 1), $\\Delta N_C$ = {k:g}")
        if spec.get("default") in runs:
            d = runs[spec["default"]]
            axs[0].plot(d["n_cycles"], d["ratio"], "k--", label=f"adaptive, tol {d.attrs['tol']:g}")
        for k, d in sorted(cs.items()):
            axs[1].plot(d["n_cycles"], d["ratio"], label=f"C = {k:g}")
            axs[2].plot(d["n_cycles"] * k, d["ratio"], label=f"C = {k:g}")
        for k, d in sorted(group("c_forward").items()):
            axs[2].plot(d["n_cycles"] * k, d["ratio"], ":", label=f"C = {k:g}, forward")
        for ax, xl, t in zip(axs, ("$N_C$", "$N_C$", "$N_C C$"), ("5.13a", "5.13b", "5.14a")):
            ax.set_xlabel(xl)
            ax.set_ylabel("$F_v/F_{v0}$")
            ax.set_title(f"cf. thesis Figure {t}", fontsize=8)
            ax.legend(fontsize=7)
        save(fig, "fatigue_dnc_c.png")
    # Figures 5.15-5.20: alpha, beta, eps with the constant-strain law and N_C,norm
    for key, name, figs in (("alpha", "alpha", "5.15/5.16"), ("beta", "beta", "5.17/5.18"),
                            ("eps", "eps_max", "5.19/5.20")):
        g = group(key)
        if not g:
            continue
        fig, axs = plt.subplots(1, 3, figsize=(13, 3.8))
        for k, d in sorted(g.items()):
            c, a, b = float(d.attrs["c"]), float(d.attrs["alpha"]), float(d.attrs["beta"])
            eps_law = 1e-4 if key != "eps" else k
            n_law = (1 + b) / ((1 - a) * c * eps_law ** (1 + b))
            law_curve(axs[0], c, a, b, eps_law, n_law, label=f"{name} = {k:g}")
            n, r = d["n_cycles"].values, d["ratio"].values
            axs[1].plot(n, r, label=f"{name} = {k:g}")
            if key == "eps":
                axs[2].plot(n * k ** (1 + b), r, label=f"{name} = {k:g}")
            else:
                axs[2].plot(normalised_cycles(n, r), r, label=f"{name} = {k:g}")
        axs[0].set_ylabel("$1 - D$ (single contact, eq 5.7)")
        eps_lab = "1e-4" if key != "eps" else "$\\varepsilon_{max}$"
        axs[0].set_title("constant strain $\\varepsilon_a$ = " + eps_lab, fontsize=8)
        axs[1].set_ylabel("$F_v/F_{v0}$")
        axs[2].set_ylabel("$F_v/F_{v0}$")
        axs[0].set_xlabel("$N_C$")
        axs[1].set_xlabel("$N_C$")
        axs[2].set_xlabel("$\\varepsilon_{max}^{1+\\beta} N_C$" if key == "eps" else "$N_{C,norm}$ (eq 5.16)")
        axs[1].set_title(f"4PB, cf. thesis Figures {figs}", fontsize=8)
        for ax in axs:
            ax.legend(fontsize=7)
        save(fig, f"fatigue_{key}.png")
    # Figure 5.11: symmetry
    if spec.get("default") in runs and spec.get("minus") in runs:
        fig, ax = plt.subplots(figsize=(5, 3.8))
        for tag, lab, st in ((spec["default"], "$+\\delta_v$", "-"), (spec["minus"], "$-\\delta_v$", "--")):
            ax.plot(runs[tag]["n_cycles"], runs[tag]["ratio"], st, label=lab)
        ax.set_xlabel("$N_C$")
        ax.set_ylabel("$F_v/F_{v0}$")
        ax.set_title("cf. thesis Figure 5.11", fontsize=8)
        ax.legend()
        save(fig, "fatigue_symmetry.png")
    # Figures 5.8, 5.9: tension-compression
    tcs = [runs[t] for t in (spec.get("tc") or []) if t in runs]
    if tcs:
        fig, axs = plt.subplots(1, 2, figsize=(10, 3.8))
        d0 = tcs[0]
        c, a, b, e = (float(d0.attrs[k]) for k in ("c", "alpha", "beta", "eps_max"))
        law_curve(axs[0], c, a, b, e, (1 + b) / ((1 - a) * c * e ** (1 + b)), color="k")
        axs[0].set_xlabel("$N_C$")
        axs[0].set_ylabel("$1 - D$ (eq 5.7)")
        axs[0].set_title("cf. thesis Figure 5.8a", fontsize=8)
        for k, d in enumerate(tcs):
            axs[1].plot(d["n_cycles"], d["ratio"], label=f"sample {k + 1} ({int(d['n_phases'])} phases)")
        axs[1].set_xlabel("$N_C$")
        axs[1].set_ylabel("$F_h/F_{h0}$")
        axs[1].set_title("cf. thesis Figure 5.8b", fontsize=8)
        axs[1].legend(fontsize=7)
        save(fig, "fatigue_tc.png")
        fig, axs = plt.subplots(3, 1, figsize=(8, 7))
        for ax, (lab, dmg) in zip(axs, (("intact", np.zeros(d0.sizes["contact"])),
                                        ("F/F0 = 0.7", d0["damage_0.7"].values),
                                        ("F/F0 = 0.4", d0["damage_0.4"].values))):
            lc = draw_damage_network(ax, d0, dmg, f"sample 1, {lab}")
        fig.colorbar(lc, ax=axs, label="D", shrink=0.6)
        save(fig, "fatigue_tc_damage.png", dpi=150, tight=False)
    # Figures 5.12, 5.21, 5.23: damage maps of beams
    maps = [(spec.get("default"), "0.7"), (spec.get("default"), "0.4"), (spec.get("eps115"), "0.4"),
            (spec.get("r29"), "0.4")]
    maps = [(t, lv) for t, lv in maps if t in runs]
    if maps:
        fig, axs = plt.subplots(len(maps), 1, figsize=(10, 2.6 * len(maps)))
        axs = np.atleast_1d(axs)
        for ax, (t, lv) in zip(axs, maps):
            d = runs[t]
            lc = draw_damage_network(ax, d, d[f"damage_{lv}"].values,
                                     f"{t}: F_v/F_v0 = {lv} at N_C = {float(d['cycles_' + lv]):.4g}, "
                                     f"eps_max = {float(d.attrs['eps_max']) * 1e6:g} um/m")
        fig.colorbar(lc, ax=list(axs), label="D", shrink=0.6)
        save(fig, "fatigue_damage_maps.png", dpi=150, tight=False)
    # Figures 5.22, 5.24: calibration, mean curves at equal F/F0
    cal = spec.get("calibration") or {}
    if cal:
        fig, axs = plt.subplots(1, 2, figsize=(10, 3.8))
        levels = np.linspace(0.99, 0.4, 60)
        for k, (eps, tags) in enumerate(sorted(cal.items(), key=lambda kv: float(kv[0]))):
            curves = [curve(runs[t]) for t in tags if t in runs]
            if not curves:
                continue
            for n, r in curves:
                axs[0].plot(n, r, color=f"C{k}", lw=0.5, alpha=0.5)
            nm = mean_at_equal_ratio(curves, levels)
            e = float(eps)
            b = float(runs[tags[0]].attrs["beta"])
            axs[0].plot(nm, levels, color=f"C{k}", lw=2, label=f"{e * 1e6:g} um/m (mean of {len(curves)})")
            axs[1].plot(nm * e ** (1 + b), levels, color=f"C{k}", lw=2, label=f"{e * 1e6:g} um/m")
        axs[0].set_xlabel("$N_C$")
        axs[1].set_xlabel("$\\varepsilon_{max}^{1+\\beta} N_C$")
        for ax in axs:
            ax.set_ylabel("$F_v/F_{v0}$")
            ax.legend(fontsize=7)
        axs[0].set_title("calibration C = 8.7e8, cf. thesis Figures 5.22, 5.24 (DEM only)", fontsize=8)
        save(fig, "fatigue_calibration.png")
    return written
