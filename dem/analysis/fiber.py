"""Fiber campaign analysis (thesis Section 5.8): the K_t(k_n,int) fit of the shear tests, and the campaign's
aggregate dataset with its scorecard metrics (config/reference.yaml ids ``fiber.*``, ``interface.*``,
``coupled.*``); the F_v0(k_n,int) sweep and its table: :mod:`dem.analysis.fiber_fv0_sweep`. Inputs are the
run datasets of :mod:`dem.analysis.fiber_runs`.
"""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from dem.errors import ConfigError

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


def read_fit(path):
    """The K_t fit (JSON of ``fiber-fit``) at ``path``, or None for None."""
    if path is None:
        return None
    try:
        return json.loads(Path(path).read_text())
    except (OSError, json.JSONDecodeError) as e:
        raise ConfigError(f"--fit {path}: cannot read the K_t fit: {e}") from None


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


def fit_kt(shear_runs, setup, degree=3, kt_range=(0.47e9, 1.63e9)):
    """The fit of the seeds' mean K_t [Pa/m] against k_n,int [N/m] for ``setup`` (the one the cases use), with
    every other set-up of the runs fitted under ``alternatives``. shear_runs: path -> shear-run dataset (the
    paths are recorded under ``runs``); kt_range: the thesis's K_t range [Pa/m]."""
    kts, kn, setups = {}, None, None
    for path, d in shear_runs.items():
        here = [str(s) for s in d["setup"].values]
        if setup not in here:
            raise ConfigError(f"fiber.shear_test.setup = {setup!r} is not in {path} (has {here})")
        if setups is not None and here != setups:
            raise ConfigError(f"{path}: its set-ups {here} differ from the other runs' {setups}")
        setups = here
        for s in here:
            kts.setdefault(s, []).append(d["kt"].sel(setup=s).values)
        if kn is not None and not np.array_equal(kn, d["kn_int"].values):
            raise ConfigError(f"{path}: its kn_int sweep differs from the other runs'")
        kn = d["kn_int"].values
    fit = _fit_setup(setup, kn, kts[setup], degree, kt_range)
    fit["alternatives"] = {s: _fit_setup(s, kn, kts[s], degree, kt_range) for s in setups if s != setup}
    fit["runs"] = [str(p) for p in shear_runs]
    return fit


def _by_seed(runs):
    return sorted(runs, key=lambda d: int(d.attrs["seed"]))


def _monotonic(runs, reading, data, attrs, metrics):
    """The monotonic check (5.8.1.1): EI by eq 5.20 with and without bars against EI + E_f I_f (eq 5.18)."""
    from dem.analysis.composite import composite_ei, eq520_ei

    runs = _by_seed(runs)
    dv = runs[0]["delta_v"].values
    a0 = dict(runs[0].attrs)
    kw = dict(span=float(a0["span"]), length=float(a0["length"]), reading=reading)
    f_nr = np.array([d["force_nr"].values for d in runs])
    f_r = np.array([d["force_r"].values for d in runs])
    ei_nr = eq520_ei(f_nr, dv, **kw)
    ei_r = eq520_ei(f_r, dv, **kw)
    d_f = 0.5 * float(a0["height"])          # grids at h/4 and 3h/4: d_f/2 = h/4
    ei_th = composite_ei(ei_nr, float(a0["e_f"]), float(a0["a_f"]), d_f)
    err = np.abs(ei_r - ei_th) / ei_th
    gain = (ei_r - ei_nr) / (ei_th - ei_nr)
    dims = ("mono_seed", "delta_v")
    data.update(
        mono_force_nr=(dims, f_nr, {"units": "N"}),
        mono_force_r=(dims, f_r, {"units": "N"}),
        mono_ei_nr=(dims, ei_nr, {"units": "N m2", "long_name": "EI identified by eq 5.20"}),
        mono_ei_r=(dims, ei_r, {"units": "N m2"}),
        mono_ei_theory=(dims, ei_th, {"units": "N m2", "long_name": "EI + E_f I_f (5.18)"}),
        mono_rel_error=(dims, err, {"units": "1"}),
        mono_gain_ratio=(dims, gain, {"units": "1", "long_name": "measured EI gain / E_f I_f"}))
    attrs["mono_seeds"] = json.dumps([int(d.attrs["seed"]) for d in runs])
    attrs["mono_delta_v"] = json.dumps([float(x) for x in dv])
    attrs["e_f"], attrs["a_f"], attrs["height"] = float(a0["e_f"]), float(a0["a_f"]), float(a0["height"])
    attrs["span"], attrs["length"], attrs["eq520_reading"] = kw["span"], kw["length"], kw["reading"]
    metrics["fiber.EI_vs_composite_theory"] = float(np.max(np.mean(err, axis=0)))
    metrics["fiber.EI_gain_over_theory"] = float(np.mean(gain))


def _shear(runs, fit, data, attrs, metrics):
    """The shear tests (5.8.2): K_t per seed, set-up and k_n,int, the intact beam's K_t and the bar bound."""
    from dem.ensemble import ensemble

    runs = _by_seed(runs)
    seeds = [int(d.attrs["seed"]) for d in runs]
    kt_int = np.array([d["kt_interface"].values if "kt_interface" in d else np.full(d.sizes["kn_int"], np.nan)
                       for d in runs])
    kt_bar = np.array([float(d.attrs.get("kt_bar_bound", np.nan)) for d in runs])
    kt_intact = np.array([d["kt_intact"].values if "kt_intact" in d else np.full(d.sizes["setup"], np.nan)
                          for d in runs])
    setups = [str(s) for s in runs[-1]["setup"].values]
    data["shear_kt"] = (("shear_seed", "setup", "kn_int"), np.array([d["kt"].values for d in runs]),
                        {"units": "Pa/m"})
    data["shear_kn_int"] = (("kn_int",), runs[-1]["kn_int"].values, {"units": "N/m"})
    data["shear_kt_interface"] = (("shear_seed", "kn_int"), kt_int,
                                  {"units": "Pa/m", "long_name": "the interfaces' own K_t (rigid layers)"})
    data["shear_kt_intact"] = (("shear_seed", "setup"), kt_intact,
                               {"units": "Pa/m", "long_name": "K_t of the intact beam (K_t,max)"})
    data["shear_kt_bar_bound"] = (("shear_seed",), kt_bar,
                                  {"units": "Pa/m", "long_name": "bound of the double lap's K_t (homogeneous bar)"})
    if fit["setup"] in setups:
        metrics["interface.Kt_intact"] = ensemble(kt_intact[:, setups.index(fit["setup"])], seeds=seeds,
                                                  note=f"K_t of the intact beam, {fit['setup']} shear test, Pa/m")
    metrics["interface.Kt_bar_bound"] = ensemble(kt_bar, seeds=seeds,
                                                 note="K_t bound of the double lap, intact bar, Pa/m")
    attrs["shear_setups"] = json.dumps(setups)


def _fv0(runs, data, attrs, metrics):
    """F_v0 of every case per seed, the F_v0(k_n,int) sweep and the alternative set-ups' F_v0. Returns
    (case -> per-seed F_v0 [N], seeds)."""
    from dem.analysis.fiber_fv0_sweep import fv0_sweep

    runs = _by_seed(runs)
    seeds = [int(d.attrs["seed"]) for d in runs]
    names = [str(c) for c in runs[0]["case"].values]
    fv0 = np.array([d["fv0"].values for d in runs])
    data["fv0"] = (("fv0_seed", "case"), fv0, {"units": "N", "long_name": "F_v0 per load point"})
    data["fv0_kn_int"] = (("case",), runs[0]["kn_int"].values, {"units": "N/m"})
    attrs["fv0_cases"] = json.dumps(names)
    attrs["fv0_seeds"] = json.dumps(seeds)
    fv0_case = {n: float(np.mean(fv0[:, k])) for k, n in enumerate(names)}
    fv0_seed = {n: fv0[:, k] for k, n in enumerate(names)}
    if all("fv0_sweep" in d and d.sizes.get("kn_sweep", 0) > 0 for d in runs):
        fv0_sweep(runs, data, attrs, metrics)
    alts = [str(a) for a in runs[0]["alt_setup"].values]
    if alts:
        alt_mean = np.mean(np.array([d["fv0_alt"].values for d in runs]), axis=0)   # (alt_setup, case)
        data["fv0_alt"] = (("alt_setup", "case"), alt_mean, {"units": "N", "long_name": "mean over seeds"})
        attrs["alt_setups"] = json.dumps(alts)
        for a, setup in enumerate(alts):
            fa = dict(zip(names, alt_mean[a]))
            if "kt0.47_150" in fa and "NR_150" in fv0_case:   # NR: no interface, the same for every set-up
                metrics[f"interface.Fv0_ratio_Kt0.47.{setup}"] = float(fa["kt0.47_150"] / fv0_case["NR_150"])
            for n in ("kt1.48_R_150", "kt1.38_R_150", "kt1.48_R_135", "kt1.38_R_135"):
                if n in fa:
                    metrics[f"coupled.Fv0_{n}.{setup}"] = float(fa[n])
    return fv0_seed, seeds


def _fatigue(runs, data, attrs):
    """N_C at each F_v/F_v0 level per case and seed, the lives and their means over each case's seeds.
    Returns (case -> runs' (seed, stopped_by), case -> mean life, case -> {seed: life})."""
    from dem.analysis.beam import cycles_at

    by_case = {}
    for d in runs:
        by_case.setdefault(str(d.attrs["case"]), []).append(d)
    stops = {c: [(int(d.attrs["seed"]), str(d.attrs["stopped_by"])) for d in v] for c, v in by_case.items()}
    life, life_seed = {}, {}
    if not by_case:
        return stops, life, life_seed
    cnames = sorted(by_case)
    seeds = sorted({s for v in stops.values() for s, _ in v})
    ncyc = np.full((len(cnames), len(seeds), LEVELS.size), np.nan)
    lives = np.full((len(cnames), len(seeds)), np.nan)
    mean_cycles = np.full((len(cnames), LEVELS.size), np.nan)
    n_seeds = np.zeros(len(cnames), np.int64)
    for a, name in enumerate(cnames):
        present = []
        for d in by_case[name]:
            b = seeds.index(int(d.attrs["seed"]))
            present.append(b)
            lives[a, b] = float(d.attrs["cycles_to_stop"])
            n, ratio = d["n_cycles"].values, d["ratio"].values
            if n.size:
                ncyc[a, b] = [cycles_at(n, ratio, lv) for lv in LEVELS]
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
    return stops, life, life_seed


def _row_metrics(fit, fv0_seed, fv0_seeds, stops, life, life_seed, metrics):
    """The scorecard rows of ROW_CASES (seed ensembles of F_v0 ratios, ratios of mean lives)."""
    from dem.ensemble import ensemble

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
        unreachable = [n for n in (a, b) if stops.get(n) and all(s == "unreachable_kt" for _, s in stops[n])]
        note = (f"{', '.join(unreachable)}: K_t outside the {fit['setup']} shear test's reach; no beam" if unreachable
                else f"mean life of {a} / mean life of {b}; std of the per-beam ratios")
        if both:   # the row's value: the ratio of the mean lives; std and n: the per-beam ratios
            metrics[row] = ensemble([life_seed[a][s] / life_seed[b][s] for s in both], seeds=both, value=ratio,
                                    note=note)
        else:
            metrics[row] = ratio
    if "grid_150" in life and "NR_150" in life:
        metrics["fiber.life_ratio_bonded"] = life["grid_150"] / life["NR_150"]


def aggregate(fit, monotonic=(), shear=(), fv0=(), fatigue=(), eq520_reading="consistent"):
    """(dataset, metrics) of the fiber campaign from its run datasets (each group in any order; seeds sort
    them): the monotonic check, the shear tests, F_v0 of every case with its k_n,int sweep, the fatigue
    curves at equal F_v/F_v0 (LEVELS) and the rows of ROW_CASES. fit: the K_t fit of ``fiber-fit``;
    eq520_reading: consistent | literal (:mod:`dem.analysis.composite`). Non-finite metrics are None."""
    import xarray as xr

    data, attrs, metrics = {}, {}, {}
    if monotonic:
        _monotonic(monotonic, eq520_reading, data, attrs, metrics)
    if shear:
        _shear(shear, fit, data, attrs, metrics)
    attrs["kt_fit"] = json.dumps(fit)
    metrics["interface.Kt_range"] = float(fit["reach_fraction"])
    for setup, af in fit.get("alternatives", {}).items():
        metrics[f"interface.Kt_range.{setup}"] = float(af["reach_fraction"])
        metrics[f"interface.Kt_max.{setup}"] = float(af["kt_max"])
    fv0_seed, fv0_seeds = {}, []
    if fv0:
        fv0_seed, fv0_seeds = _fv0(fv0, data, attrs, metrics)
    stops, life, life_seed = _fatigue(fatigue, data, attrs)
    _row_metrics(fit, fv0_seed, fv0_seeds, stops, life, life_seed, metrics)
    metrics = {k: (v if isinstance(v, dict) or (v is not None and math.isfinite(v)) else None)
               for k, v in metrics.items()}
    ds = xr.Dataset({k: xr.Variable(*v) for k, v in data.items()}, coords={"level": LEVELS},
                    attrs={"title": "Fiber glass grids in 4PB (thesis 5.8)", "metrics": json.dumps(metrics),
                           **attrs})
    return ds, metrics
