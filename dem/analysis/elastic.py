"""Elastic calibration analysis (thesis Section 3.4.2-3.4.4, eq 3.11-3.12, Figures 3.5-3.7).

* :func:`aggregate` collects CTT runs (``python -m dem ctt``) into one xarray Dataset with dimensions
  seed, e_cmod [Pa], k_ratio [-] and variables E [Pa], nu [-] (NaN where a combination was not run).
* :func:`fit` fits the thesis's forms ``nu = a ln(k_ratio) + b`` (eq 3.11) and
  ``E / E_cmod = c ln(k_ratio) + d`` (eq 3.12) at the E_cmod of the k_ratio sweep, once per seed; it
  reports the mean and the standard deviation (ddof = 1) of the per-seed coefficients.
* :func:`metrics` gives the scorecard numbers; :func:`figures` draws Figures 3.5-3.7.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from dem.errors import ConfigError

#: eq 3.11 and 3.12 of the thesis
THESIS = {"nu_a": 0.1645, "nu_b": 0.0913, "e_c": -0.1793, "e_d": 0.807}
#: the k_ratio range the thesis's fit covers (Figures 3.6, 3.7)
THESIS_K_RATIO_RANGE = (1.0, 4.5)

_VARS = {
    "E": ("Pa", "Young's modulus of the material (CTT, eq 3.10)"),
    "nu": ("1", "Poisson's ratio of the material (CTT, eq 3.10)"),
    "E_star": ("Pa", "2D modulus E* (eq 3.10)"),
    "nu_star": ("1", "2D Poisson's ratio nu* = sigma_xx / sigma_yy (eq 3.10)"),
    "mean_coordination": ("1", "mean number of bonds per particle"),
}


# ------------------------------------------------------------------------------------------ aggregate
def _scalar(v):
    """An HDF5 attribute as a Python scalar (h5netcdf stores numbers as 1-element arrays)."""
    if isinstance(v, bytes):
        return v.decode()
    a = np.asarray(v)
    return a.reshape(-1)[0].item() if a.size == 1 and a.dtype.kind in "biuf" else v


def aggregate(paths, *, command=None):
    """Dataset (seed, e_cmod, k_ratio) of E, nu, E_star, nu_star from CTT run files.

    Every run must use the same plane convention. A combination run twice must give the same E and nu.
    """
    import h5py
    import xarray as xr

    from dem.provenance import provenance

    paths = [str(p) for p in paths]
    if not paths:
        raise ConfigError("elastic-aggregate: no run file given")
    runs = []
    for p in paths:
        if not Path(p).is_file():
            raise ConfigError(f"run file {p!r}: no such file")
        try:
            with h5py.File(p, "r") as f:  # h5py directly: much faster than xarray for 1-number files
                at = {k: _scalar(v) for k, v in f.attrs.items()}
                rec = {"seed": int(at["seed"]), "e_cmod": float(at["e_cmod"]), "k_ratio": float(at["k_ratio"]),
                       "plane": str(at["plane"]), "solver": str(at["solver"]),
                       "mean_coordination": float(at["mean_coordination"])}
                for v in ("E", "nu", "E_star", "nu_star"):
                    rec[v] = float(f[v][()])
        except KeyError as e:
            raise ConfigError(f"run file {p!r} is not a CTT result (missing {e})") from None
        except OSError as e:
            raise ConfigError(f"run file {p!r} cannot be read as netCDF/HDF5: {e}") from None
        runs.append(rec)
    planes = sorted({r["plane"] for r in runs})
    if len(planes) > 1:
        raise ConfigError(f"runs mix plane conventions {planes}; aggregate runs of one convention")
    seeds = sorted({r["seed"] for r in runs})
    es = sorted({r["e_cmod"] for r in runs})
    ks = sorted({r["k_ratio"] for r in runs})
    shape = (len(seeds), len(es), len(ks))
    data = {v: np.full(shape, np.nan) for v in _VARS}
    for r, p in zip(runs, paths):
        idx = (seeds.index(r["seed"]), es.index(r["e_cmod"]), ks.index(r["k_ratio"]))
        for v in _VARS:
            old = data[v][idx]
            if not np.isnan(old) and not math.isclose(old, r[v], rel_tol=1e-9, abs_tol=1e-12):
                raise ConfigError(f"run file {p!r}: seed {r['seed']}, e_cmod {r['e_cmod']:g} Pa, k_ratio "
                                  f"{r['k_ratio']:g} was already given with {v} = {old!r} != {r[v]!r}")
            data[v][idx] = r[v]
    dims = ("seed", "e_cmod", "k_ratio")
    ds = xr.Dataset(
        {v: (dims, data[v], {"units": u, "long_name": ln}) for v, (u, ln) in _VARS.items()},
        coords={"seed": ("seed", np.array(seeds, np.int64), {"long_name": "packing seed"}),
                "e_cmod": ("e_cmod", np.array(es), {"units": "Pa", "long_name": "contact modulus E_cmod"}),
                "k_ratio": ("k_ratio", np.array(ks), {"units": "1", "long_name": "stiffness ratio kn/ks"})},
        attrs={"title": "Elastic calibration, constrained tensile tests (thesis Section 3.4)",
               "plane": planes[0], "solvers": ",".join(sorted({r["solver"] for r in runs})),
               "n_runs": len(runs)},
    )
    ds.attrs.update(provenance({"runs": [Path(p).name for p in paths]}, None, command))
    return ds


# ------------------------------------------------------------------------------------------ fit
def _linfit(x, y):
    """Least squares y = a x + b; returns (a, b, r2)."""
    a, b = np.polyfit(x, y, 1)
    res = y - (a * x + b)
    ss = np.sum((y - y.mean()) ** 2)
    r2 = 1.0 - np.sum(res**2) / ss if ss > 0 else 1.0
    return float(a), float(b), float(r2)


def sweep_e_cmod(ds, e_cmod=None) -> float:
    """The E_cmod of the k_ratio sweep: the given one, else the one with the most k_ratio values run."""
    if e_cmod is not None:
        hit = np.nonzero(np.isclose(ds.e_cmod.values, e_cmod, rtol=1e-9))[0]
        if hit.size == 0:
            raise ConfigError(f"e_cmod = {e_cmod!r} Pa is not in the data; available: "
                              f"{[float(v) for v in ds.e_cmod.values]}")
        return float(ds.e_cmod.values[hit[0]])
    counts = np.isfinite(ds["E"].values).any(axis=0).sum(axis=1)  # per e_cmod: k_ratios with any seed
    return float(ds.e_cmod.values[int(np.argmax(counts))])


def fit(ds, e_cmod=None) -> dict:
    """Eq 3.11 and 3.12 fitted per seed at the sweep's E_cmod; mean, std across seeds, thesis values."""
    e0 = sweep_e_cmod(ds, e_cmod)
    sub = ds.sel(e_cmod=e0)
    kr = sub.k_ratio.values
    per_seed = {}
    for s in sub.seed.values:
        nu = sub["nu"].sel(seed=s).values
        er = sub["E"].sel(seed=s).values / e0
        ok = np.isfinite(nu) & np.isfinite(er)
        if ok.sum() < 2:
            continue
        x = np.log(kr[ok])
        a, b, r2n = _linfit(x, nu[ok])
        c, d, r2e = _linfit(x, er[ok])
        per_seed[str(int(s))] = {"nu_a": a, "nu_b": b, "e_c": c, "e_d": d, "r2_nu": r2n, "r2_E": r2e,
                                 "k_ratios": [float(v) for v in kr[ok]]}
    if not per_seed:
        raise ConfigError(f"no seed has two or more k_ratio values at e_cmod = {e0:g} Pa; nothing to fit")
    out = {}
    for k in ("nu_a", "nu_b", "e_c", "e_d"):
        v = np.array([p[k] for p in per_seed.values()])
        out[k] = float(v.mean())
        out[f"{k}_std"] = float(v.std(ddof=1)) if v.size > 1 else 0.0
    # the same forms fitted to the seed means, with their R^2
    m_nu = sub["nu"].mean("seed", skipna=True).values
    m_er = sub["E"].mean("seed", skipna=True).values / e0
    ok = np.isfinite(m_nu) & np.isfinite(m_er)
    x = np.log(kr[ok])
    _, _, r2n = _linfit(x, m_nu[ok])
    _, _, r2e = _linfit(x, m_er[ok])
    out.update({
        "r2_nu": r2n, "r2_E": r2e, "n_seeds": len(per_seed), "seeds": [int(s) for s in per_seed],
        "e_cmod": e0, "k_ratios": [float(v) for v in kr[ok]],
        "k_ratio_min": float(kr[ok].min()), "k_ratio_max": float(kr[ok].max()),
        "plane": ds.attrs.get("plane", "stress"), "per_seed": per_seed, "thesis": dict(THESIS),
        "forms": "nu = nu_a * ln(k_ratio) + nu_b (eq 3.11); E / E_cmod = e_c * ln(k_ratio) + e_d (eq 3.12)",
    })
    return out


def evaluate(coeffs, k_ratio):
    """(nu, E / E_cmod) of a fit dict at k_ratio (eq 3.11, 3.12)."""
    x = np.log(k_ratio)
    return coeffs["nu_a"] * x + coeffs["nu_b"], coeffs["e_c"] * x + coeffs["e_d"]


# ------------------------------------------------------------------------------------------ metrics
def metrics(ds, fitd) -> dict:
    """Scorecard rows (flat: numbers or seed ensembles; null where the data do not allow it).

    elastic.nu_kr3.5, elastic.E_over_Ecmod_kr3.5, elastic.nu_kr4.5, elastic.E_over_Ecmod_kr4.5: our fit at
    k_ratio 3.5 and 4.5. elastic.E_linear_in_Ecmod: R^2 of the straight line E = s E_cmod + i through the
    seed-mean E at each E_cmod, k_ratio = 1 (linearity; the seed scatter is the next metric). elastic.seed_spread_E: relative standard deviation of E across seeds
    (ddof = 1), averaged over every (E_cmod, k_ratio) run by two or more seeds, as a fraction.
    elastic.nu_independent_of_Ecmod: max over the E_cmod sweep (k_ratio = 1) of |nu(E_cmod) - mean nu|,
    nu being the seed mean [-]; 0 means independent.

    The four fitted rows are seed ensembles (dem.ensemble): the per-seed fits of eq 3.11, 3.12 evaluated at
    k_ratio, whose mean is the mean fit's value (the forms are linear in their coefficients). The other three
    are one number each: R^2 and the nu deviation are properties of the seed means, and the seed spread is
    itself the scatter.
    """
    from dem.ensemble import ensemble

    out = {}
    per_seed = fitd.get("per_seed") or {}
    seeds = [int(s) for s in per_seed]
    for kr in (3.5, 4.5):
        if per_seed:
            vals = [evaluate(p, kr) for p in per_seed.values()]
            out[f"elastic.nu_kr{kr}"] = ensemble([v[0] for v in vals], seeds, "per-seed fits of eq 3.11")
            out[f"elastic.E_over_Ecmod_kr{kr}"] = ensemble([v[1] for v in vals], seeds, "per-seed fits of eq 3.12")
        else:
            nu, er = evaluate(fitd, kr)
            out[f"elastic.nu_kr{kr}"] = float(nu)
            out[f"elastic.E_over_Ecmod_kr{kr}"] = float(er)
    k1 = np.nonzero(np.isclose(ds.k_ratio.values, 1.0))[0]
    r2 = None
    dev = None
    if k1.size:
        sub = ds.isel(k_ratio=int(k1[0]))
        e_m = sub["E"].mean("seed", skipna=True).values  # seed means: linearity, not seed scatter
        ec = sub.e_cmod.values
        ok = np.isfinite(e_m)
        if ok.sum() >= 2:
            r2 = _linfit(ec[ok], e_m[ok])[2]
        nu_m = sub["nu"].mean("seed", skipna=True).values
        nu_m = nu_m[np.isfinite(nu_m)]
        if nu_m.size >= 2:
            dev = float(np.max(np.abs(nu_m - nu_m.mean())))
    out["elastic.E_linear_in_Ecmod"] = r2
    e = ds["E"].values
    n = np.isfinite(e).sum(axis=0)
    two = n >= 2
    rel = np.array([np.nanstd(e[:, a, b], ddof=1) / np.nanmean(e[:, a, b]) for a, b in zip(*np.nonzero(two))])
    out["elastic.seed_spread_E"] = float(np.mean(rel)) if rel.size else None
    out["elastic.nu_independent_of_Ecmod"] = dev
    return out


# ------------------------------------------------------------------------------------------ figures
def figures(ds, fitd, outdir) -> list:
    """Figures 3.5 (E vs E_cmod at k_ratio 1), 3.6 (E vs k_ratio), 3.7 (nu vs k_ratio) as PNG files:
    seed mean with the seed standard deviation as error bars, our fit and the thesis's (eq 3.11-3.12)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from dem.io import atomic_path

    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    written = []

    def save(fig, name):
        out = outdir / name
        with atomic_path(out) as tmp:
            fig.savefig(tmp, dpi=130, format="png", metadata={"Software": None})
        plt.close(fig)
        written.append(str(out))

    def stats(da):
        n = np.isfinite(da.values).sum(axis=0)
        mean = da.mean("seed", skipna=True).values
        std = np.where(n >= 2, da.std("seed", skipna=True, ddof=1).values if da.sizes["seed"] >= 2 else 0.0, 0.0)
        return mean, np.nan_to_num(std)

    # Figure 3.5
    k1 = np.nonzero(np.isclose(ds.k_ratio.values, 1.0))[0]
    fig, ax = plt.subplots(figsize=(5, 4))
    if k1.size:
        sub = ds.isel(k_ratio=int(k1[0]))
        mean, std = stats(sub["E"])
        ec = sub.e_cmod.values
        ok = np.isfinite(mean)
        ax.errorbar(ec[ok] / 1e9, mean[ok] / 1e9, yerr=std[ok] / 1e9, fmt="o", capsize=3,
                    label=f"DEM, mean ± std of {ds.sizes['seed']} seeds")
        if ok.sum() >= 2:
            s, i, r2 = _linfit(ec[ok], mean[ok])
            xx = np.linspace(0, ec[ok].max(), 50)
            ax.plot(xx / 1e9, (s * xx + i) / 1e9, "-", label=f"our fit E = {s:.3f} E_cmod (R² = {r2:.4f})")
            xx = np.linspace(0, ec[ok].max(), 50)
            ax.plot(xx / 1e9, THESIS["e_d"] * xx / 1e9, "--", label=f"thesis eq 3.12: E = {THESIS['e_d']} E_cmod")
    ax.set_xlabel("contact modulus E_cmod [GPa]")
    ax.set_ylabel("Young's modulus E [GPa]")
    ax.set_title("Figure 3.5: E vs E_cmod, kn/ks = 1")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    save(fig, "fig3_5_E_vs_Ecmod.png")

    e0 = fitd["e_cmod"]
    sub = ds.sel(e_cmod=e0)
    kr = sub.k_ratio.values
    xx = np.linspace(1.0, max(4.5, kr.max()), 100)
    for name, var, ylabel, title, key in (
            ("fig3_6_E_vs_kratio.png", "E", "Young's modulus E [GPa]", f"Figure 3.6: E vs kn/ks, E_cmod = {e0/1e9:g} GPa", "E"),
            ("fig3_7_nu_vs_kratio.png", "nu", "Poisson's ratio ν [-]", f"Figure 3.7: ν vs kn/ks, E_cmod = {e0/1e9:g} GPa", "nu")):
        mean, std = stats(sub[var])
        ok = np.isfinite(mean)
        f = 1e-9 if key == "E" else 1.0
        fig, ax = plt.subplots(figsize=(5, 4))
        ax.errorbar(kr[ok], mean[ok] * f, yerr=std[ok] * f, fmt="o", capsize=3,
                    label=f"DEM, mean ± std of {ds.sizes['seed']} seeds ({fitd.get('plane', 'stress')})")
        ours = evaluate(fitd, xx)
        th = evaluate(THESIS, xx)
        if key == "E":
            ax.plot(xx, ours[1] * e0 * f, "-", label=f"our fit ({fitd['e_c']:.4f} ln k + {fitd['e_d']:.4f}) E_cmod")
            ax.plot(xx, th[1] * e0 * f, "--", label="thesis eq 3.12 (-0.1793 ln k + 0.807) E_cmod")
        else:
            ax.plot(xx, ours[0], "-", label=f"our fit {fitd['nu_a']:.4f} ln k + {fitd['nu_b']:.4f}")
            ax.plot(xx, th[0], "--", label="thesis eq 3.11: 0.1645 ln k + 0.0913")
        ax.set_xlabel("stiffness ratio kn/ks [-]")
        ax.set_ylabel(ylabel)
        ax.set_title(title)
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
        save(fig, name)
    return written


