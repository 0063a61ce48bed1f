"""Figures of the interface model (thesis Figures 4.18, 4.19-4.21 panel a, 4.26, D.1): drawn from the files of
``python -m dem im-convergence`` and ``im-experiments`` and a spec (dem.analysis.interface_model_experiments)."""
from __future__ import annotations

import json
import math
from dataclasses import replace
from pathlib import Path

import numpy as np


def _finish(fig, ax, path, xlabel, ylabel, title, fontsize=9):
    """Label, title and legend the axes, then write the figure."""
    from dem.plotting import finish_figure

    finish_figure(fig, ax, path, xlabel, ylabel, title, fontsize)


def figures(outdir, convergence, experiments, spec):
    """Write the IM's figures (PNG) into ``outdir``: convergence.nc and experiments.nc paths, the merged spec."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import xarray as xr

    from dem.analysis.interface_model import IM, im_curve
    from dem.plotting import save_figure

    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    # Figure 4.18: convergence in n
    with xr.open_dataset(convergence, engine="h5netcdf") as c:
        d, F, ns, ref = c["delta_h"].values, c["F_h"].values, c["n"].values, c["F_h_ref"].values
        l2, conv, nref = c["l2"].values, int(c.attrs["converged_n"]), int(c.attrs["n_ref"])
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(10, 4))
    show = [n for n in (2, 3, 5, 10, 15, 20, 25, 72) if n in ns]
    for k, n in enumerate(show):
        ax.plot(d * 1e3, F[list(ns).index(n)], lw=0.9, color=f"C{k}", label=f"n = {n}")
    ax.plot(d * 1e3, ref, "k--", lw=0.8, label=f"n = {nref} (reference)")
    ax.set_xlabel(r"$\delta_h$ [mm]")
    ax.set_ylabel(r"$F_h$ [N]")
    ax.set_title("IM, Figure 4.18 parameters", fontsize=9)
    ax.legend(fontsize=7)
    ax2.loglog(ns, l2, "o-", ms=3)
    ax2.axhline(float(spec["convergence"]["tolerance"]), color="k", lw=0.6)
    if conv > 0:
        ax2.axvline(conv, color="C3", lw=0.6, label=f"converged n = {conv}")
    ax2.axvline(20, color="0.5", ls=":", lw=0.8, label="thesis: above 20")
    ax2.set_xlabel("number of springs n")
    ax2.set_ylabel(r"$\|F_n - F_{ref}\|_2 / \|F_{ref}\|_2$")
    ax2.legend(fontsize=7)
    fig.tight_layout()
    save_figure(fig, outdir / "fig4_18_convergence.png")

    # Figures 4.19-4.21 (panel a, IM only): the IM parameters of Tables 4.1-4.3 in the geometry of 4.4.4
    base = IM(H=0.22, a=0.056, t=1.0, E_i_over_w_i=8e5 / 0.002, Sigma_i=1.16e4, G_i=6.6,
              n_springs=int(spec["n_springs"]), x_f=float(spec["x_f"]), vertical_force=spec["vertical_force"],
              wedge_angle=math.radians(float(spec["wedge_angle_deg"])),
              compression_factor=float(spec["compression_factor"]))
    d44 = np.linspace(0.0, 0.012, 600)
    sweeps = {
        "fig4_19_stiffness.png": ("E_i", [dict(E_i_over_w_i=e / 0.002) for e in (8e5, 8e6, 8e7)],
                                  ["8e5", "8e6", "8e7"], "Pa (Table 4.1, 2 w_i = 4 mm)"),
        "fig4_20_strength.png": ("Sigma_i", [dict(Sigma_i=s) for s in (0.70e4, 1.16e4, 1.62e4, 2.10e4, 2.56e4)],
                                 ["0.70e4", "1.16e4", "1.62e4", "2.10e4", "2.56e4"], "Pa (Table 4.2)"),
        "fig4_21_energy.png": ("G_i", [dict(Sigma_i=1.62e4, G_i=g) for g in (1.5, 6.0, 11.8, 17.5, 23.0)],
                               ["1.5", "6.0", "11.8", "17.5", "23.0"], "N/m (Table 4.3)"),
    }
    for fname, (sym, overs, labels, unit) in sweeps.items():
        fig, ax = plt.subplots(figsize=(5, 4))
        for k, (over, lab) in enumerate(zip(overs, labels)):
            c = im_curve(replace(base, **over), d44)
            ax.plot(d44 * 1e3, c.F_h, color=f"C{k}", lw=1, label=f"{sym} = {lab}")
        _finish(fig, ax, outdir / fname, r"$\delta_h$ [mm]", r"$F_h$ [N]",
                f"IM (n = {base.n_springs}) with the IM parameters of the thesis, {unit}", fontsize=8)

    with xr.open_dataset(experiments, engine="h5netcdf") as e:
        names = [str(v) for v in e["case"].values]
        dd, FF = e["delta_h"].values, e["F_h"].values
        gam, dl, fl = e["gamma"].values, e["delta_h_lefm"].values, e["F_h_lefm"].values
        summary = json.loads(e.attrs["summary"])
    # Figure 4.26: Gharbi's P6, P7, P8 (IM only: the thesis holds no experimental curves)
    fig, ax = plt.subplots(figsize=(5, 4))
    for k, n in enumerate(nm for nm in names if nm != "kim"):
        i = names.index(n)
        s = summary["cases"][n]
        ax.plot(dd[i] * 1e3, FF[i] / 1e3, color=f"C{k}", lw=1,
                label=f"{n}: peak {s['peak_F_h'] / 1e3:.2f} kN, {s['work_F_h']:.1f} J")
    ax.set_xlim(0, 10)
    _finish(fig, ax, outdir / "fig4_26_gharbi.png", r"$\delta_h$ [mm]", r"$F_h$ [kN]",
            "IM with Table 4.6 parameters (Gharbi's WST geometry, Table 4.5)", fontsize=8)
    # Figure D.1 (and 4.1b): Kim's WST, IM and LEFM with Gamma = 1, 6
    i = names.index("kim")
    fig, ax = plt.subplots(figsize=(5, 4))
    s = summary["cases"]["kim"]
    ax.plot(dd[i] * 1e3, FF[i] / 1e3, "k", lw=1.2, label=f"IM: peak {s['peak_F_h'] / 1e3:.2f} kN")
    for k, g in enumerate(gam):
        ax.plot(dl[k] * 1e3, fl[k] / 1e3, "--", color=f"C{k}", lw=1, label=f"LEFM, Gamma = {g:g}")
    ax.axhline(2.8, color="0.6", lw=0.6, ls=":", label=r"$F_h^{max}$ = 2.8 kN (Section 4.2)")
    ax.set_xlim(0, 1.0)
    _finish(fig, ax, outdir / "figD_1_kim.png", r"$\delta_h$ [mm]", r"$F_h$ [kN]",
            f"Kim's WST (App. D); K_IC = {summary['lefm']['K_IC'] / 1e6:.3f} MPa m^0.5, "
            f"E = {summary['lefm']['E'] / 1e9:g} GPa", fontsize=8)
