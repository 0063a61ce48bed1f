"""Figures of the cohesive and interface WST campaigns, DEM side (thesis Figures 4.6, 4.7, 4.12, 4.13, 4.14b,
4.19a-4.21a, 4.23, 4.25), drawn from run and mean-curve files (dem.analysis.wst_cohesive.read_curve)."""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from dem.analysis.wst_cohesive import BAND_MIN_FRACTION, group_by_radius, mean_curve, read_curve
from dem.experiments.wst_cohesive import WEDGE_HALF_ANGLE


def _finish(fig, ax, path, xlabel, ylabel, title, fontsize=9):
    """Label, title and legend the axes, then write the figure."""
    from dem.plotting import finish_figure

    finish_figure(fig, ax, path, xlabel, ylabel, title, fontsize)


def figures(outdir, rate=(), size=(), default_runs=(), sweep=(), dtt=(), dtt_reference=None,
            wedge_half_angle=WEDGE_HALF_ANGLE):
    """Write the figures (PNG) into ``outdir`` from the runs given: rate-check runs (Figure 4.6), size-check
    runs (4.7), the default interface point's runs (4.12, 4.13, 4.14b), the sweeps' mean curves as
    ``NAME=MEAN.nc`` with NAME in E, Sigma, G, w (4.19a-4.21a, 4.23), DTT runs (4.25) with the IM fit
    (im_fit.json) of the WST point of their interface (its homogeneous IM); wedge_half_angle [rad]: the F_v/F_h
    of eq 4.15 drawn with the servo's band."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import xarray as xr

    from dem.analysis.interface_model import homogeneous_curve
    from dem.plotting import draw_breaks, save_figure

    out = Path(outdir)
    out.mkdir(parents=True, exist_ok=True)
    if rate:
        fig, ax = plt.subplots(figsize=(5, 4))
        for c in sorted((read_curve(r) for r in rate), key=lambda c: -float(c["attrs"]["v_h"])):
            ax.plot(c["delta_h"] * 1e3, c["F_h"] / 1e3, lw=1, label=f"v_h = {float(c['attrs']['v_h']) * 1e3:g} mm/s")
        _finish(fig, ax, out / "fig4_6_rate.png", r"$\delta_h$ [mm]", r"$F_h$ [kN]",
                "Loading-rate effect (thesis Figure 4.6)")
    if size:
        curves = [read_curve(r) for r in size]
        by_r = group_by_radius(curves, lambda c: float(c["attrs"]["r_mean"]))
        fig, ax = plt.subplots(figsize=(5, 4))
        for r in sorted(by_r):
            grid, fh, _, _ = mean_curve(by_r[r])
            ax.plot(grid * 1e3, fh / 1e3, lw=1, label=f"R = {r * 1e3:.3g} mm (mean of {len(by_r[r])})")
        _finish(fig, ax, out / "fig4_7_size.png", r"$\delta_h$ [mm]", r"$F_h$ [kN]",
                "Particle-size effect (thesis Figure 4.7)")
    if default_runs:
        curves = [read_curve(r) for r in default_runs]
        fig, ax = plt.subplots(figsize=(5, 4))
        for c in curves:
            keep = c["F_h"] >= BAND_MIN_FRACTION * c["F_h"].max()
            ax.plot(c["delta_h"][keep] * 1e3, c["F_v"][keep] / c["F_h"][keep], lw=0.8)
        ax.axhspan(0.11, 0.13, color="0.9", label="thesis band 0.11-0.13")
        ax.axhline(math.tan(wedge_half_angle), color="k", lw=0.5,
                   label=f"tan {math.degrees(wedge_half_angle):.3g} deg")
        _finish(fig, ax, out / "fig4_12_fv_over_fh.png", r"$\delta_h$ [mm]", r"$F_v / F_h$",
                f"Servo of eq 4.15 (thesis Figure 4.12); F_h >= {BAND_MIN_FRACTION:g} F_max")
        fig, ax = plt.subplots(figsize=(5, 4))
        grid, fh, _, _ = mean_curve(curves)
        for c in curves:
            ax.plot(c["delta_h"] * 1e3, c["F_h"], color="0.6", lw=0.7)
        ax.plot(grid * 1e3, fh, "k", lw=1.5, label=f"DEM mean of {len(curves)}")
        _finish(fig, ax, out / "fig4_13_interface_default.png", r"$\delta_h$ [mm]", r"$F_h$ [N]",
                "Interface WST, default point (thesis Figure 4.13, DEM only)")
        with xr.open_dataset(default_runs[0], engine="h5netcdf") as r:
            fig, ax = plt.subplots(figsize=(5, 5.5))
            draw_breaks(ax, r["x"].values, r["y"].values, r["r"].values, r["break_x"].values, r["break_y"].values,
                        r["break_mode"].values, title="interface WST after the test (thesis Figure 4.14b)")
            itf = r["material"].values == 1
            ax.plot(r["x"].values[itf] * 1e3, r["y"].values[itf] * 1e3, "o", color="C2", ms=1.5,
                    label="interface particles")
            ax.legend(fontsize=7, loc="lower right")
            fig.tight_layout()
            save_figure(fig, out / "fig4_14b_broken.png")
    sweeps = {}
    for item in sweep:
        name, _, path = item.partition("=")
        sweeps.setdefault(name, []).append(read_curve(path))
    labels = {"E": ("int_E", "E_int = {:.3g} Pa", "fig4_19a_stiffness.png", "Figure 4.19a"),
              "Sigma": ("int_sigma", "Sigma_int = {:.3g} Pa", "fig4_20a_strength.png", "Figure 4.20a"),
              "G": ("int_g_c", "G_int = {:.3g} N/m", "fig4_21a_energy.png", "Figure 4.21a"),
              "w": ("w_i", "2 w_i = {:.3g} m", "fig4_23_thickness.png", "Figure 4.23")}
    for name, curves in sweeps.items():
        key, fmt, fname, title = labels[name]
        fig, ax = plt.subplots(figsize=(5, 4))
        for c in sorted(curves, key=lambda c: float(c["attrs"][key])):
            v = float(c["attrs"][key]) * (2.0 if name == "w" else 1.0)
            ax.plot(c["delta_h"] * 1e3, c["F_h"], lw=1, label=fmt.format(v))
        _finish(fig, ax, out / fname, r"$\delta_h$ [mm]", r"$F_h$ [N] (mean of the specimens)",
                f"Interface WST sweep (thesis {title}, DEM side)")
    if dtt:
        curves = [read_curve(r) for r in dtt]
        by_a = {}
        for c in curves:
            by_a.setdefault(float(c["attrs"]["a"]), []).append(c)
        fig, ax = plt.subplots(figsize=(5, 4))
        for a in sorted(by_a):
            grid, fh, _, _ = mean_curve(by_a[a])
            h, t = float(by_a[a][0]["attrs"]["H"]), float(by_a[a][0]["attrs"]["t"])
            ax.plot(grid * 1e3, fh / (h * t), lw=1, label=f"DEM a = {a * 1e3:g} mm (mean of {len(by_a[a])})")
        title = "Direct tension test (thesis Figure 4.25, DEM side)"
        if dtt_reference:
            # the homogeneous IM of Section 4.5 (all springs open together): per unit ligament area, the law itself
            fit = json.loads(Path(dtt_reference).read_text())
            s_i, k_i, g_i = float(fit["Sigma_i"]), float(fit["E_i_over_w_i"]), float(fit["G_i"])
            d_im = np.array([0.0, s_i / k_i, 2.0 * g_i / s_i])  # its corners: 0, delta_e, delta_max
            ax.plot(d_im * 1e3, homogeneous_curve(d_im, 1.0, 1.0, k_i, s_i, g_i), "k--", lw=1,
                    label=f"homogeneous IM of the WST fit ($\\Sigma_i$ = {s_i:.3g} Pa, $G_i$ = {g_i:.3g} N/m)")
            title = "DTT: DEM and the homogeneous IM (thesis Figure 4.25)"
        _finish(fig, ax, out / "fig4_25_dtt.png", r"$\delta_h$ [mm]", r"$F_h / (H t)$ [Pa]", title)
