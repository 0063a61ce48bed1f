"""Analysis of the cracked-plate campaign (thesis 3.5.3.1): one run's dataset, the aggregate over (seed, a),
the fit (strength, toughness, energetic model, alpha, beta; eq 3.18, 3.19), the quasi-static check and
the figures (Figure 3.11 and a broken plate).

The run dataset has the same variables whichever solver made it (``dem.commands.cracked_plate``,
``--solver``): the explicit engine (:func:`dem.experiments.tension.uniaxial_tension`) or the sequentially
linear solver (:mod:`dem.experiments.tension_quasi_static`); its ``solver`` attribute names it, with the
solver's counters. :mod:`dem.commands.cracked_plate` reads and writes the files. Units: SI.
"""
from __future__ import annotations

import json

import numpy as np

from dem.errors import ConfigError

SOLVERS = ("quasi_static", "explicit")


# --------------------------------------------------------------------------- one run
def run_dataset(res, pk, cfg, *, half_crack, fn_max, e_cmod, k_ratio, solver, counters, e_ctt=float("nan"),
                nu_ctt=float("nan")):
    """The netCDF dataset of one plate. res: :class:`dem.experiments.tension.TensionResult` (the
    quasi-static run's ``as_tension_result()``); pk: its packing; cfg: the run's options (provenance);
    counters: the solver's counts (attributes ``n_<name>``); e_ctt, nu_ctt: the CTT constants (a = 0)."""
    import xarray as xr

    from dem.provenance import provenance
    from dem.states import variables as state_variables

    br = res.breaks
    mode = np.array([1 if m == "tension" else 2 for m in br["mode"]], dtype=np.int8)
    step_name = "step of the break" if solver == "explicit" else "event of the break (sequentially linear)"
    seed = int(pk.params.get("seed", pk.stats.get("seed", -1)))
    return xr.Dataset(
        {
            "strain": ("record", res.strain, {"units": "1", "long_name": "nominal axial strain"}),
            "stress": ("record", res.stress, {"units": "Pa", "long_name": "nominal stress Sigma"}),
            "lateral_strain": ("record", res.lateral_strain, {"units": "1", "long_name": "lateral strain"}),
            "sigma_max": ((), res.sigma_max, {"units": "Pa", "long_name": "peak nominal stress Sigma_max"}),
            "E_2d": ((), res.e_2d, {"units": "Pa", "long_name": "2D modulus dSigma/deps (elastic part)"}),
            "nu_2d": ((), res.nu_2d, {"units": "1", "long_name": "2D Poisson ratio -eps_xx/eps_yy"}),
            "E": ((), e_ctt, {"units": "Pa", "long_name": "Young's modulus of the uncracked plate (CTT, "
                                                       "eq 3.10, 2D plane-stress form)"}),
            "nu": ((), nu_ctt, {"units": "1", "long_name": "Poisson's ratio of the uncracked plate (CTT)"}),
            "break_x": ("break", np.asarray(br["x"], float), {"units": "m", "long_name": "break position x"}),
            "break_y": ("break", np.asarray(br["y"], float), {"units": "m", "long_name": "break position y"}),
            "break_i": ("break", np.asarray(br["contact_i"], np.int64), {"long_name": "particle i of the bond"}),
            "break_j": ("break", np.asarray(br["contact_j"], np.int64), {"long_name": "particle j of the bond"}),
            "break_step": ("break", np.asarray(br["step"], np.int64), {"long_name": step_name}),
            "break_mode": ("break", mode, {"long_name": "break mode", "flag_values": "1 2",
                                           "flag_meanings": "tension shear"}),
            **state_variables(res.states),
        },
        coords={"step": ("record", res.step)},
        attrs={"title": "Cracked plate in uniaxial tension (thesis 3.5.3.1)", "half_crack": half_crack,
               "width": pk.width, "height": pk.height, "r_mean": float(np.mean(pk.particles.r)),
               "thickness": pk.particles.thickness, "n_particles": pk.particles.n, "n_bonds": res.n_bonds,
               "n_cut": res.n_cut, "mean_coordination": res.mean_coordination, "dt": res.dt,
               "n_steps": res.n_steps, "fn_max": fn_max, "e_cmod": e_cmod, "k_ratio": k_ratio,
               "solver": solver, "start_strain": float(res.start_strain),
               **{f"n_{k}": v for k, v in counters.items()},
               **provenance(cfg, seed=seed)},
    )


# --------------------------------------------------------------------------- aggregate
def aggregate(runs):
    """Dataset sigma_max, E_2d, nu_2d (seed, a) and E, nu (seed, the CTT of a = 0) of the run files."""
    import xarray as xr

    from dem.provenance import provenance

    rows, solvers = [], set()
    for path in runs:
        with xr.open_dataset(path, engine="h5netcdf") as d:
            rows.append((int(d.attrs["seed"]), float(d.attrs["half_crack"]), float(d["sigma_max"]),
                         float(d["E_2d"]), float(d["nu_2d"]), dict(d.attrs), float(d["E"]), float(d["nu"])))
            solvers.add(str(d.attrs.get("solver", "explicit")))
    seeds = sorted({r[0] for r in rows})
    a = sorted({r[1] for r in rows})
    smax = np.full((len(seeds), len(a)), np.nan)
    e2 = np.full_like(smax, np.nan)
    nu2 = np.full_like(smax, np.nan)
    e_ctt = np.full(len(seeds), np.nan)
    nu_ctt = np.full(len(seeds), np.nan)
    for s, aa, sm, e, nu, _, ec, nc in rows:
        k = (seeds.index(s), a.index(aa))
        smax[k], e2[k], nu2[k] = sm, e, nu
        if aa == 0.0:
            e_ctt[k[0]], nu_ctt[k[0]] = ec, nc
    first = rows[0][5]
    return xr.Dataset(
        {"sigma_max": (("seed", "a"), smax, {"units": "Pa", "long_name": "peak nominal stress"}),
         "E_2d": (("seed", "a"), e2, {"units": "Pa", "long_name": "2D modulus of the plate"}),
         "nu_2d": (("seed", "a"), nu2, {"units": "1", "long_name": "2D Poisson ratio of the plate"}),
         "E": ("seed", e_ctt, {"units": "Pa", "long_name": "Young's modulus of the uncracked plate (CTT)"}),
         "nu": ("seed", nu_ctt, {"units": "1", "long_name": "Poisson's ratio of the uncracked plate (CTT)"})},
        coords={"seed": ("seed", np.array(seeds)), "a": ("a", np.array(a), {"units": "m",
                                                                              "long_name": "half crack length"})},
        attrs={"title": "Cracked plates in tension (thesis 3.5.3.1)", "solver": " ".join(sorted(solvers)),
               **{k: first[k] for k in ("width", "height", "r_mean", "thickness", "fn_max", "e_cmod", "k_ratio")
                  if k in first},
               **provenance({"runs": list(runs)})},
    )


# --------------------------------------------------------------------------- quasi-static check
def _peak_and_solver(path, variable):
    import xarray as xr

    with xr.open_dataset(path, engine="h5netcdf") as d:
        return (float(d[variable]), str(d.attrs.get("solver", "explicit")),
                float(d.attrs.get("half_crack", float("nan"))), int(d.attrs.get("seed", -1)))


def rate_change(run_v, run_ref, variable):
    """The quasi-static check of one specimen: |peak(run) - peak(ref)| / peak(ref).

    run_v: the campaign's run; run_ref: the same specimen by the explicit engine at the check's rate (half
    the campaign's). An explicit campaign run makes it the change when the rate is halved; a quasi-static
    one (solver ``quasi_static``, no rate) its difference from that explicit run."""
    (p_v, s_v, _, _), (p_ref, s_ref, _, _) = (_peak_and_solver(run_v, variable), _peak_and_solver(run_ref,
                                                                                                  variable))
    if s_ref != "explicit":
        raise ConfigError(f"rate check reference {run_ref}: solver = {s_ref!r}; the check's second run must be "
                          f"explicit (the rate-converged reference)")
    kind = "halved rate" if s_v == "explicit" else "quasi-static vs explicit"
    return {"peak_v": p_v, "peak_half_v": p_ref, "relative_change": abs(p_ref - p_v) / abs(p_ref),
            "runs": [str(run_v), str(run_ref)], "solver": s_v, "check": kind}


def rate_checks(paths, variable):
    """rate_change of every pair (campaign run, explicit run at the check's rate) of ``paths``; the worst
    change is the check's value."""
    if len(paths) % 2:
        raise ConfigError(f"--rate-check takes pairs RUN.nc RUN_CHECK.nc; got {len(paths)} files")
    pairs = []
    for run_v, run_ref in zip(paths[0::2], paths[1::2]):
        rc = rate_change(run_v, run_ref, variable)
        _, _, rc["half_crack"], rc["seed"] = _peak_and_solver(run_ref, variable)
        pairs.append(rc)
    worst = max(pairs, key=lambda rc: rc["relative_change"])
    return {"pairs": pairs, "worst_relative_change": worst["relative_change"],
            "worst_half_crack": worst["half_crack"], "worst_seed": worst["seed"], "check": worst["check"]}


# --------------------------------------------------------------------------- fit
def fit(data, *, short_max=None, long_min=None, rate_check=None):
    """(fit, metrics) of the aggregate dataset ``data`` (path): the pooled fit, the per-seed fits with the
    same short and long ranges (their std), the scorecard metrics and, with ``rate_check`` (pairs of run
    files), the quasi-static check (``crack.rate_change``: the worst pair)."""
    import xarray as xr

    from dem.analysis import lefm
    from dem.ensemble import ensemble

    if rate_check and len(rate_check) % 2:
        raise ConfigError(f"--rate-check takes pairs RUN.nc RUN_CHECK.nc; got {len(rate_check)} files")
    with xr.open_dataset(data, engine="h5netcdf") as d:
        a = d["a"].values
        smax = d["sigma_max"].values
        e2 = d["E_2d"].sel(a=a.min()).values
        nu2 = d["nu_2d"].sel(a=a.min()).values
        e_ctt = d["E"].values
        nu_ctt = d["nu"].values
        seeds_all = d["seed"].values
        width = float(d.attrs["width"])
        r_mean = float(d.attrs["r_mean"])
        t = float(d.attrs["thickness"])
        fn_max = float(d.attrs["fn_max"])
    b = 0.5 * width
    mean = lefm.fit_cracked_plate(np.broadcast_to(a, smax.shape), smax, b, short_max=short_max, long_min=long_min)
    per_seed, per_seed_ok = [], []
    for k in range(smax.shape[0]):
        try:
            per_seed.append(lefm.fit_cracked_plate(a, smax[k], b, short_max=mean["short_max"],
                                                   long_min=mean["long_min"]))
            per_seed_ok.append(True)
        except (ValueError, RuntimeError):
            per_seed_ok.append(False)
    out = dict(mean)
    out["alpha"] = float(lefm.alpha_from_strength(mean["sigma_t"], fn_max, r_mean, t))
    out["beta"] = float(lefm.beta_from_toughness(mean["K_IC"], fn_max, r_mean, t))
    for key in ("sigma_t", "K_IC", "r", "a_t"):
        vals = np.array([f[key] for f in per_seed])
        out[f"{key}_std"] = float(np.std(vals, ddof=1)) if vals.size > 1 else float("nan")
    out["E_2d_tension"] = _nanmean(e2)
    out["nu_2d_tension"] = _nanmean(nu2)
    out["E"] = _nanmean(e_ctt)
    out["nu"] = _nanmean(nu_ctt)
    out["E_std"] = float(np.nanstd(e_ctt, ddof=1)) if np.isfinite(e_ctt).sum() > 1 else float("nan")
    # E' of the LEFM comparisons (brittle WST): the CTT modulus, else the tension slope
    out["E_2d"] = out["E"] if np.isfinite(out["E"]) else out["E_2d_tension"]
    out["n_seeds"] = int(smax.shape[0])
    out["units"] = {"sigma_t": "Pa", "K_IC": "Pa m^0.5", "a_t": "m", "alpha": "1", "beta": "1", "r": "1"}
    seeds = [int(s) for s in seeds_all]
    fitted = [k for k in range(smax.shape[0]) if per_seed_ok[k]]
    per = {key: [f[key] for f in per_seed] for key in ("sigma_t", "K_IC", "r", "a_t")}
    per["alpha"] = [float(lefm.alpha_from_strength(v, fn_max, r_mean, t)) for v in per["sigma_t"]]
    per["beta"] = [float(lefm.beta_from_toughness(v, fn_max, r_mean, t)) for v in per["K_IC"]]
    note = ("the fit to every seed's plates (the thesis fits the mean of its plates); std over the per-seed "
            "fits with the same short and long ranges")
    metrics = {f"crack.{key}": ensemble(per[key], [seeds[k] for k in fitted], note, value=out[key])
               for key in ("sigma_t", "K_IC", "alpha", "beta", "r", "a_t")}
    ok = np.isfinite(e_ctt)
    metrics["crack.E"] = ensemble(e_ctt, seeds, "CTT of each uncracked plate") if ok.any() else out["E"]
    metrics["crack.nu"] = ensemble(nu_ctt, seeds, "CTT of each uncracked plate") if ok.any() else out["nu"]
    if rate_check:
        out["rate_check"] = rate_checks(rate_check, "sigma_max")
        metrics["crack.rate_change"] = out["rate_check"]["worst_relative_change"]
    return out, metrics


def _nanmean(v):
    v = np.asarray(v, float)
    return float(np.nanmean(v)) if np.isfinite(v).any() else float("nan")


# --------------------------------------------------------------------------- figures
def strength_figure(data, fit_result, out):
    """Figure 3.11: Sigma_max(a) of every seed, their mean, the fitted strength, LEFM and energetic model."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import xarray as xr

    from dem.analysis import lefm
    from dem.plotting import save_figure

    with xr.open_dataset(data, engine="h5netcdf") as d:
        a = d["a"].values
        smax = d["sigma_max"].values
        b = 0.5 * float(d.attrs["width"])
    fig, ax = plt.subplots(figsize=(6, 4.2))
    for k in range(smax.shape[0]):
        ax.plot(a * 1e3, smax[k] / 1e6, "o", ms=3, color="0.6", label="DEM, each seed" if k == 0 else None)
    ax.errorbar(a * 1e3, np.nanmean(smax, 0) / 1e6, yerr=np.nanstd(smax, 0) / 1e6, fmt="ks", ms=4,
                label="DEM, mean and std")
    aa = np.linspace(max(a.min(), 1e-5), a.max(), 200)
    f = fit_result
    ax.axhline(f["sigma_t"] / 1e6, ls="--", color="C0", label=r"strength $\Sigma^t$")
    ax.plot(aa * 1e3, lefm.lefm_strength(f["K_IC"], aa, b) / 1e6, "--", color="C1", label=r"LEFM $K_{IC}$")
    ax.plot(aa * 1e3, lefm.energetic_strength(f["sigma_t"], f["K_IC"], f["r"], aa, b) / 1e6, "-",
            color="C3", label=f"energetic model, r = {f['r']:.2f}")
    ax.plot(aa * 1e3, lefm.energetic_strength(2.4e6, 0.4e6, 2.5, aa, b) / 1e6, ":", color="0.3",
            label="thesis fit (2.4 MPa, 0.4 MPa m$^{0.5}$, r = 2.5)")
    ax.set_ylim(0, 1.3 * np.nanmax(smax) / 1e6)
    ax.set_xlabel("half crack length a [mm]")
    ax.set_ylabel(r"nominal strength $\Sigma_{max}$ [MPa]")
    ax.legend(fontsize=7)
    ax.set_title("Cracked plates in tension (thesis Fig. 3.11)", fontsize=9)
    fig.tight_layout()
    save_figure(fig, out)


def broken_figure(run, packing, out):
    """The broken bonds of one run over its packing."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import xarray as xr

    from dem.packing import load_packing
    from dem.plotting import draw_breaks, save_figure

    pk = load_packing(packing)
    with xr.open_dataset(run, engine="h5netcdf") as r:
        bx, by, bm = r["break_x"].values, r["break_y"].values, r["break_mode"].values
        a_run = float(r.attrs["half_crack"])
        solver = str(r.attrs.get("solver", "explicit")).replace("_", "-")
    p = pk.particles
    fig, ax = plt.subplots(figsize=(3.6, 8.5))
    draw_breaks(ax, p.x, p.y, p.r, bx, by, bm, title=f"broken plate, 2a = {2e3 * a_run:.1f} mm ({solver})")
    fig.tight_layout()
    save_figure(fig, out, dpi=150)


def read_fit(path):
    from pathlib import Path

    return json.loads(Path(path).read_text())
