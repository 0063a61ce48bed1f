"""The F_v0(k_n,int) sweep of the fiber campaign (thesis 5.8.2.1, Table 5.1's ratio as a whole relation):
F_v0 of the interface and coupled beams with interface contacts of each k_n,int, over F_v0 of the bonded beam
without bars, per seed of the ``fiber-fv0 --kn-sweep`` runs, and its Markdown table."""
from __future__ import annotations

import json

import numpy as np

from dem.errors import ConfigError

_BEAM_LABEL = {"none": "interface", "coupled": "coupled (bars + interface)"}


def fv0_sweep(runs, data, attrs, metrics):
    """F_v0(k_n,int) / F_v0(bonded, no bars) per seed of the fiber-fv0 --kn-sweep runs (sorted by seed), into
    the aggregate's data and attrs and the (extra, unscored) metrics ``interface.Fv0_ratio_kn{k}`` and
    ``coupled.Fv0_ratio_kn{k}``."""
    from dem.ensemble import ensemble

    seeds = [int(d.attrs["seed"]) for d in runs]
    bars, kn = [str(b) for b in runs[0]["sweep_bars"].values], runs[0]["kn_sweep"].values
    for s, d in zip(seeds[1:], runs[1:]):
        b, k = [str(x) for x in d["sweep_bars"].values], d["kn_sweep"].values
        if b != bars or not np.array_equal(k, kn):
            raise ConfigError(f"fiber-fv0 seed {s}: its F_v0 sweep (bars {b}, k_n,int {list(k)}) differs "
                              f"from seed {seeds[0]}'s (bars {bars}, k_n,int {list(kn)})")
    nr = bars.index("none")
    ratio = np.array([d["fv0_sweep"].values / d["fv0_sweep_bonded"].values[nr] for d in runs])
    bonded = np.array([d["fv0_sweep_bonded"].values / d["fv0_sweep_bonded"].values[nr] for d in runs])
    data["fv0_sweep_ratio"] = (("fv0_seed", "sweep_bars", "kn_sweep"), ratio,
                               {"units": "1", "long_name": "F_v0(k_n,int) / F_v0(bonded, no bars)"})
    data["fv0_sweep_bonded_ratio"] = (("fv0_seed", "sweep_bars"), bonded,
                                      {"units": "1", "long_name": "F_v0(bonded) / F_v0(bonded, no bars)"})
    data["fv0_sweep_kn"] = (("kn_sweep",), kn, {"units": "N/m"})
    attrs["fv0_sweep_bars"] = json.dumps(bars)
    attrs["fv0_sweep_seeds"] = json.dumps(seeds)
    attrs["fv0_sweep_eps_max"] = float(runs[0].attrs["sweep_eps_max"])
    prefix = {"none": "interface", "coupled": "coupled"}
    for a, b in enumerate(bars):
        for k, x in enumerate(kn):
            metrics[f"{prefix.get(b, b)}.Fv0_ratio_kn{x:.0e}"] = ensemble(
                ratio[:, a, k], seeds=seeds, note="F_v0(k_n,int) / F_v0(bonded, no bars), one beam per seed")


def _std(vals):
    """The seed standard deviation (ddof = 1) as table text; '-' for one seed."""
    return f"{np.std(vals, ddof=1):.4f}" if len(vals) > 1 else "-"


def fv0_table(ds, fit):
    """The Markdown table of the F_v0 sweep of an aggregate dataset: one row per beam and k_n,int, the seeds'
    ratios, mean and std, and K_t of the fitted set-up's shear test at that k_n,int (mean over the seeds)."""
    if "fv0_sweep_ratio" not in ds:
        return "No F_v0(k_n,int) sweep (fiber.fv0_sweep.kn_int is empty).\n"
    seeds, bars = json.loads(ds.attrs["fv0_sweep_seeds"]), json.loads(ds.attrs["fv0_sweep_bars"])
    kn, ratio, bonded = (ds[k].values for k in ("fv0_sweep_kn", "fv0_sweep_ratio", "fv0_sweep_bonded_ratio"))
    kt = {}
    if "shear_kt" in ds:
        setups = json.loads(ds.attrs["shear_setups"])
        if fit["setup"] in setups:
            kts = ds["shear_kt"].values[:, setups.index(fit["setup"]), :].mean(axis=0)
            kt = {float(x): float(v) for x, v in zip(ds["shear_kn_int"].values, kts)}
    head = (f"# F_v0(k_n,int) / F_v0(bonded beam, no bars), eps_max = {ds.attrs['fv0_sweep_eps_max']:.4g} "
            f"(thesis 5.8.2.1, Table 5.1)\n\n"
            f"K_t: the `{fit['setup']}` shear test at that k_n,int (eq 5.21, mean of the shear runs' seeds).\n\n"
            "| beam | k_n,int [N/m] | K_t [GPa/m] | " + " | ".join(f"seed {s}" for s in seeds)
            + " | mean | std |\n|---|---|---|" + "---|" * (len(seeds) + 2) + "\n")
    lines = []
    for a, b in enumerate(bars):
        if b != "none":
            vals = bonded[:, a]
            lines.append(f"| {_BEAM_LABEL.get(b, b)} | bonded | - | " + " | ".join(f"{v:.4f}" for v in vals)
                         + f" | {vals.mean():.4f} | {_std(vals)} |")
        for k, x in enumerate(kn):
            vals = ratio[:, a, k]
            k_t = kt.get(float(x))
            lines.append(f"| {_BEAM_LABEL.get(b, b)} | {x:.3g} | {'-' if k_t is None else f'{k_t / 1e9:.3f}'} | "
                         + " | ".join(f"{v:.4f}" for v in vals)
                         + f" | {vals.mean():.4f} | {_std(vals)} |")
    return head + "\n".join(lines) + "\n"
