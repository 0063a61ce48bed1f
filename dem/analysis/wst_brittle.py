"""Analysis of the brittle wedge-splitting campaign (thesis 3.6): one run's dataset, the aggregate against LEFM
(eq 3.20, 3.21) with K_IC from eq 3.19 and the beta of the cracked-plate fit, the quasi-static check and
the figures (Figure 3.13 and a broken specimen).

The run dataset has the same variables whichever solver made it (``dem.commands.wst_brittle``,
``--solver``): the explicit engine (:func:`dem.experiments.wst.run_brittle_wst`) or the sequentially linear
solver (:mod:`dem.experiments.wst_quasi_static`); its ``solver`` attribute names it, with the solver's
counters. Units: SI.
"""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np


# --------------------------------------------------------------------------- one run
def run_dataset(res, cfg, *, a_over_b, fn_max, seed, solver, counters):
    """The netCDF dataset of one WST. res: a run with delta_h, force_h, force_v [m, N], f_max [N], a, b,
    load_line [m], breaks, the specimen's particles and counts (:class:`dem.experiments.wst.WSTResult`, or
    the quasi-static run's ``as_wst_result()``); counters: the solver's counts (attributes n_<name>)."""
    import xarray as xr

    from dem.provenance import provenance

    br = res.breaks
    mode = np.array([1 if m == "tension" else 2 for m in br["mode"]], dtype=np.int8)
    step_name = "step of the break" if solver == "explicit" else "event of the break (sequentially linear)"
    p = res.particles
    return xr.Dataset(
        {
            "delta_h": ("record", res.delta_h, {"units": "m", "long_name": "load-line opening delta_h"}),
            "force_h": ("record", res.force_h, {"units": "N", "long_name": "splitting force F_h"}),
            "force_v": ("record", res.force_v, {"units": "N", "long_name": "vertical force on the plates"}),
            "f_max": ((), res.f_max, {"units": "N", "long_name": "peak splitting force"}),
            "break_x": ("break", np.asarray(br["x"], float), {"units": "m"}),
            "break_y": ("break", np.asarray(br["y"], float), {"units": "m"}),
            "break_i": ("break", np.asarray(br["contact_i"], np.int64), {"long_name": "particle i of the bond"}),
            "break_j": ("break", np.asarray(br["contact_j"], np.int64), {"long_name": "particle j of the bond"}),
            "break_step": ("break", np.asarray(br["step"], np.int64), {"long_name": step_name}),
            "break_mode": ("break", mode, {"flag_values": "1 2", "flag_meanings": "tension shear"}),
            "x": ("particle", p.x, {"units": "m"}), "y": ("particle", p.y, {"units": "m"}),
            "r": ("particle", p.r, {"units": "m"}),
        },
        coords={"step": ("record", res.step)},
        attrs={"title": "Brittle wedge-splitting test (thesis 3.6)", "a_over_b": a_over_b, "a": res.a,
               "b": res.b, "load_line": res.load_line, "n_particles": res.n_particles, "n_bonds": res.n_bonds,
               "n_cut": res.n_cut, "n_support": res.n_support, "n_plate_left": res.n_plate[0],
               "n_plate_right": res.n_plate[1], "dt": res.dt, "n_steps": res.n_steps, "fn_max": fn_max,
               "r_mean": float(np.mean(p.r)), "thickness": p.thickness, "solver": solver,
               "start_opening": float(res.start_opening),
               **{f"n_{k}": v for k, v in counters.items()}, **provenance(cfg, seed=seed)},
    )


# --------------------------------------------------------------------------- aggregate
def aggregate(runs, crack_fit, rate_check=None):
    """(dataset, metrics) of the run files against LEFM. crack_fit: the cracked-plate fit.json (beta, E_2d);
    rate_check: (campaign run, the same specimen by the explicit engine at half the campaign's rate), the
    quasi-static check :func:`dem.analysis.cracked_plate.rate_change` (``wst_brittle.rate_change``)."""
    import xarray as xr

    from dem.analysis import lefm
    from dem.ensemble import ensemble
    from dem.provenance import provenance

    fit = json.loads(Path(crack_fit).read_text())
    rows, solvers = [], set()
    for path in runs:
        with xr.open_dataset(path, engine="h5netcdf") as d:
            rows.append(dict(seed=int(d.attrs["seed"]), ab=float(d.attrs["a_over_b"]), a=float(d.attrs["a"]),
                             b=float(d.attrs["b"]), fmax=float(d["f_max"]), fn_max=float(d.attrs["fn_max"]),
                             r_mean=float(d.attrs["r_mean"]), t=float(d.attrs["thickness"])))
            solvers.add(str(d.attrs.get("solver", "explicit")))
    seeds = sorted({r["seed"] for r in rows})
    abs_ = sorted({r["ab"] for r in rows})
    fmax = np.full((len(seeds), len(abs_)), np.nan)
    a_m = np.full_like(fmax, np.nan)
    b_m = np.full_like(fmax, np.nan)
    for r in rows:
        k = (seeds.index(r["seed"]), abs_.index(r["ab"]))
        fmax[k], a_m[k], b_m[k] = r["fmax"], r["a"], r["b"]
    r0 = rows[0]
    k_ic = float(lefm.toughness_from_beta(fit["beta"], r0["fn_max"], r0["r_mean"], r0["t"]))
    e_prime = float(fit["E_2d"])
    f_lefm = lefm.wst_peak_force(k_ic, a_m, b_m, r0["t"])
    ratio = fmax / f_lefm
    mean_ratio = np.nanmean(ratio, axis=0)
    ds = xr.Dataset(
        {"f_max": (("seed", "a_over_b"), fmax, {"units": "N", "long_name": "DEM peak splitting force"}),
         "f_lefm": (("seed", "a_over_b"), f_lefm, {"units": "N", "long_name": "LEFM peak force (eq 3.20)"}),
         "peak_over_lefm": (("seed", "a_over_b"), ratio, {"units": "1"}),
         "a": (("seed", "a_over_b"), a_m, {"units": "m"}), "b": (("seed", "a_over_b"), b_m, {"units": "m"})},
        coords={"seed": np.array(seeds), "a_over_b": ("a_over_b", np.array(abs_), {"units": "1"})},
        attrs={"title": "Brittle WST against LEFM (thesis 3.6)", "K_IC": k_ic, "K_IC_units": "Pa m^0.5",
               "E_prime": e_prime, "beta": fit["beta"], "solver": " ".join(sorted(solvers)),
               "note": "K_IC from eq 3.19 with this repository's beta; the thesis's printed 2.0-2.1 MPa m^0.5 "
                       "does not follow from its own eq 3.19 (about 0.2 MPa m^0.5)",
               **provenance({"runs": list(runs), "crack_fit": str(crack_fit)})},
    )
    k_worst = int(np.nanargmax(np.abs(mean_ratio - 1.0)))
    # the a/b whose seed-mean ratio is farthest from 1; the ensemble of its seeds (mean = that seed mean)
    worst = ensemble(ratio[:, k_worst], seeds, f"F_max/F_LEFM of each seed at a/b = {abs_[k_worst]:g}")
    metrics = {"wst_brittle.peak_over_lefm": worst, "wst_brittle.K_IC": k_ic,
               "wst_brittle.worst_a_over_b": float(abs_[k_worst])}
    if rate_check:
        from dem.analysis.cracked_plate import rate_checks

        rc = rate_checks(list(rate_check), "f_max")
        metrics["wst_brittle.rate_change"] = rc["worst_relative_change"]
        ds.attrs["rate_check"] = json.dumps(rc)
    return ds, metrics


# --------------------------------------------------------------------------- figures
def lefm_figure(data, out):
    """Figure 3.13: F_h(delta_h) of every run with the LEFM curve (+-20 %), and F_max / F_LEFM against a/b."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import xarray as xr

    from dem.analysis import lefm
    from dem.plotting import save_figure

    with xr.open_dataset(data, engine="h5netcdf") as d:
        runs = json.loads(d.attrs["config"])["runs"]
        k_ic, e_prime = float(d.attrs["K_IC"]), float(d.attrs["E_prime"])
        abs_ = d["a_over_b"].values
        ratio = d["peak_over_lefm"].values
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(10, 4))
    colors = {ab: f"C{k}" for k, ab in enumerate(abs_)}
    seen = set()
    for path in runs:
        with xr.open_dataset(path, engine="h5netcdf") as r:
            ab = float(r.attrs["a_over_b"])
            ax.plot(r["delta_h"].values * 1e3, r["force_h"].values / 1e3, color=colors[ab], lw=0.8, alpha=0.7,
                    label=f"DEM a/b = {ab:g}" if ab not in seen else None)
            if ab not in seen:
                t = float(r.attrs["thickness"])
                dl, fl = lefm.wst_lefm_curve(k_ic, e_prime, float(r.attrs["b"]), float(r.attrs["a"]), thickness=t)
                ax.plot(dl * 1e3, fl / 1e3, "--", color=colors[ab], lw=1)
                ax.fill_between(dl * 1e3, 0.8 * fl / 1e3, 1.2 * fl / 1e3, color=colors[ab], alpha=0.08)
            seen.add(ab)
    ax.set_xlabel(r"opening $\delta_h$ [mm]")
    ax.set_ylabel(r"$F_h$ [kN]")
    ax.set_title("Brittle WST: DEM (solid) and LEFM +-20 % (dashed, band)", fontsize=9)
    ax.legend(fontsize=7)
    ax2.axhspan(0.8, 1.2, color="0.9")
    for k in range(ratio.shape[0]):
        ax2.plot(abs_, ratio[k], "o", color="0.5", ms=3)
    ax2.plot(abs_, np.nanmean(ratio, 0), "ks-", label="mean over seeds")
    ax2.axhline(1.0, color="k", lw=0.5)
    ax2.set_xlabel("a/b")
    ax2.set_ylabel(r"$F_{h,max}^{DEM} / F_{h,max}^{LEFM}$")
    ax2.legend(fontsize=7)
    fig.tight_layout()
    save_figure(fig, out)
    return runs


def broken_figure(run, out):
    """The broken bonds of one run over its specimen."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import xarray as xr

    from dem.plotting import draw_breaks, save_figure

    with xr.open_dataset(run, engine="h5netcdf") as r:
        fig, ax = plt.subplots(figsize=(5, 5))
        solver = str(r.attrs.get("solver", "explicit")).replace("_", "-")
        draw_breaks(ax, r["x"].values, r["y"].values, r["r"].values, r["break_x"].values, r["break_y"].values,
                    r["break_mode"].values,
                    title=f"broken WST, a/b = {float(r.attrs['a_over_b']):g} ({solver})")
        fig.tight_layout()
    save_figure(fig, out, dpi=150)
