"""One-page summary of a material's 4PB fatigue prediction without grid, with a bonded grid and with the grid
on an interface of K_t (:mod:`dem.campaigns.own_material`; thesis 5.8).

The life N is the cycle count at which F_v/F_v0 first falls to the run's stop ratio (``cycles_to_stop`` of
``python -m dem fiber-fatigue``, thesis 5.5: 0.4); a run that stopped otherwise (``max_cycles``, a K_t out
of the shear test's reach) has no life, and the summary says why. Life ratios are the ratio of the seeds'
mean lives to the no-grid case's (as the fiber campaign's rows), with the per-seed ratios beside them.
"""
from __future__ import annotations

import math

import numpy as np

from dem.campaigns.own_material import CASES, REFERENCE_CASE
from dem.errors import ConfigError

_LABELS = {"no_grid": "no grid", "grid": "bonded grid", "grid_kt": "grid on an interface of K_t"}


def read_run(path) -> dict:
    """One fiber-fatigue run: case, seed, N [cycles] and F_v/F_v0 [-] per step, life [cycles] or NaN, F_v0 [N]."""
    import xarray as xr

    try:
        with xr.open_dataset(path, engine="h5netcdf") as d:
            at = dict(d.attrs)
            n, ratio = d["n_cycles"].values.astype(float), d["ratio"].values.astype(float)
    except (OSError, KeyError, ValueError) as e:
        raise ConfigError(f"run file {str(path)!r} is not a fiber-fatigue run: {e}") from None
    stopped = str(at.get("stopped_by", ""))
    life = float(at.get("cycles_to_stop", float("nan")))
    if stopped != "stop_ratio":
        life = float("nan")
    fv0 = float(at["fv0"]) if "fv0" in at else float("nan")
    return {"case": str(at.get("case", "")), "seed": int(at.get("seed", -1)), "n_cycles": n, "ratio": ratio,
            "life": life, "stopped_by": stopped, "fv0": fv0, "kn_int": float(at.get("kn_int", float("nan"))),
            "path": str(path)}


def summarize(runs: list[dict], calibration: dict, material: dict) -> dict:
    """Lives per case (per seed and their mean), life ratios to the no-grid case, and the contact parameters.

    runs: :func:`read_run` dicts (every case of :data:`CASES`, one per seed); calibration: the JSON of
    ``python -m dem calibrate``; material: the config's ``own_material`` section.
    """
    by_case = {c: sorted((r for r in runs if r["case"] == c), key=lambda r: r["seed"]) for c in CASES}
    missing = [c for c, rs in by_case.items() if not rs]
    if missing:
        raise ConfigError(f"no run of case {', '.join(missing)} given (cases: {', '.join(CASES)})")
    seeds = {c: [r["seed"] for r in rs] for c, rs in by_case.items()}
    if len({tuple(s) for s in seeds.values()}) != 1:
        raise ConfigError(f"the cases were run on different seeds: {seeds}")
    ref = by_case[REFERENCE_CASE]
    out = {"name": material.get("name"), "seeds": seeds[REFERENCE_CASE], "cases": {},
           "material": {k: material.get(k) for k in ("E", "nu", "tensile_strength", "G_IC", "interface_kt",
                                                     "eps_max")} | {"grid": material.get("grid")},
           "contact": {k: calibration.get(k) for k in ("e_cmod", "k_ratio", "sigma_n", "g_c")},
           "calibration_sources": {"elastic": calibration.get("source"), "ac": calibration.get("ac_source")},
           "extrapolated": bool(calibration.get("extrapolated", False))}
    ref_life = float(np.mean([r["life"] for r in ref]))
    for c, rs in by_case.items():
        lives = [r["life"] for r in rs]
        life = float(np.mean(lives))
        per_seed = [a / b for a, b in zip(lives, (r["life"] for r in ref))]
        out["cases"][c] = {
            "label": _LABELS[c], "bars": CASES[c], "lives": lives, "life": life,
            "life_ratio": life / ref_life if math.isfinite(life) and ref_life > 0 else float("nan"),
            "life_ratio_per_seed": per_seed, "stopped_by": [r["stopped_by"] for r in rs],
            "fv0": float(np.mean([r["fv0"] for r in rs])), "kn_int": rs[0]["kn_int"]}
    return out


def _num(v, fmt=".3g"):
    return "-" if v is None or (isinstance(v, float) and not math.isfinite(v)) else format(v, fmt)


def markdown(s: dict) -> str:
    """The summary as one Markdown page."""
    m, c = s["material"], s["contact"]
    lines = [f"# {s['name']}: 4PB fatigue with and without a fiber glass grid", "",
             f"Material: E = {_num(m['E'])} Pa, nu = {_num(m['nu'])}, Sigma^t = {_num(m['tensile_strength'])} Pa, "
             f"G_IC = {_num(m['G_IC'])} N/m. Grid: E_f = {_num(m['grid']['e_f'])} Pa, "
             f"A_f = {_num(m['grid']['a_f'])} m^2/m per layer; interface K_t = {_num(m['interface_kt'])} Pa/m. "
             f"Strain amplitude eps_max = {_num(m['eps_max'])}; seeds {s['seeds']}.", "",
             f"Contact parameters (`python -m dem calibrate`): E_cmod = {_num(c['e_cmod'], '.4g')} Pa, "
             f"k_ratio = {_num(c['k_ratio'], '.4g')}, sigma = {_num(c['sigma_n'], '.4g')} Pa, "
             f"G_c = {_num(c['g_c'], '.4g')} N/m (elastic fit: {s['calibration_sources']['elastic']}; "
             f"AC calibration: {s['calibration_sources']['ac'] or 'none, sigma and G_c not mapped'}). "
             "The L2R fatigue law uses E_cmod and k_ratio; sigma and G_c are for the cohesive runs.", ""]
    if s["extrapolated"]:
        lines += ["**k_ratio is extrapolated beyond the elastic fit's range.**", ""]
    lines += ["| case | F_v0 [N] | life N(F/F_0 = stop ratio) [cycles] | per seed | life ratio to no grid |",
              "|---|---|---|---|---|"]
    for case in s["cases"].values():
        per = ", ".join(_num(v, ".4g") if math.isfinite(v) else f"- ({why})"
                        for v, why in zip(case["lives"], case["stopped_by"]))
        lines.append(f"| {case['label']} | {_num(case['fv0'], '.4g')} | {_num(case['life'], '.4g')} | {per} | "
                     f"{_num(case['life_ratio'], '.3f')} |")
    lines += ["", "The three beams are driven at the same strain amplitude (eq 5.15): a beam with a lower F_v0 "
              "carries a lower force, so the lives compare equal deflections, not equal loads.", "",
              "Figure: `summary.png` (F/F_0 against N for the three cases).", ""]
    return "\n".join(lines)


def figure(runs: list[dict], s: dict):
    """F_v/F_v0 against N (log axis) for every case and seed, the lives in the legend; returns the figure."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    colours = dict(zip(CASES, ("tab:gray", "tab:blue", "tab:orange")))
    for case, d in s["cases"].items():
        first = True
        for r in (r for r in runs if r["case"] == case):
            ok = r["n_cycles"] > 0
            label = (f"{d['label']}: N = {_num(d['life'], '.3g')}, ratio {_num(d['life_ratio'], '.2f')}"
                     if first else None)
            ax.plot(r["n_cycles"][ok], r["ratio"][ok], color=colours[case], label=label)
            first = False
    ax.set_xscale("log")
    ax.set_xlabel("N [cycles]")
    ax.set_ylabel("F / F_0 [-]")
    ax.set_title(f"{s['name']}: 4PB fatigue, eps_max = {_num(s['material']['eps_max'])}")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    return fig
