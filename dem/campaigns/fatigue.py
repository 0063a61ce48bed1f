"""Run matrix of the fatigue campaign (thesis Sections 5.4-5.7): 4PB beams (``python -m dem fatigue-4pb``,
results/fatigue/runs/) and tension-compression bars (``fatigue-tc``, results/fatigue/tc/) with the L2R law.

A run is named by a tag that spells every parameter (packing, seed, integrator step, C, alpha, beta, eps_max
in um/m, ``_minus`` for the reversed amplitude), so the sweeps share their common points: the default run is
the C = C_default point of the C sweep, the alpha = alpha_default point of the alpha sweep, and so on. The
role spec (:mod:`dem.analysis.fatigue`) says which run plays which role in the aggregate and the figures.
A run is a dict: ``kind`` (4pb | tc), ``packing`` (its packing file), ``seed``, ``params`` (the L2R and
integrator settings and ``direction``) and ``args`` (the rest of its command line, ``--packing`` and
``--out`` aside). Pure functions of the validated config (workflow/schemas).
"""
from __future__ import annotations

from dem.campaigns.args import cli_args, number_tag, packing_path

#: the keys of config section fatigue that every run carries, overridden per sweep point
LAW_KEYS = ("c", "alpha", "beta", "eps_max", "integrator", "tol", "dn_cycles", "forward_start")
#: packing (a key of config section packings) of each kind of specimen
PACKINGS = {"4pb": "fatigue4pb", "tc": "fatigue_tc"}
#: the output folder under results/fatigue/ of each kind of specimen
FOLDERS = {"4pb": "runs", "tc": "tc"}


def run_tag(packing, seed, p) -> str:
    """The tag of a run on packing ``packing`` (a name) and ``seed`` with parameters p (LAW_KEYS, direction):
    fatigue4pb_s1_tol0.02_c1e+09_a-2_b3_e150 (adaptive), ..._fw100j_... (forward from eq 5.7), ..._fw100_...
    (forward from eq 5.9 at N = 1)."""
    if p["integrator"] == "adaptive":
        step = f"tol{number_tag(p['tol'])}"
    else:
        step = f"fw{number_tag(p['dn_cycles'])}" + ("" if p["forward_start"] == "cycle1" else "j")
    tag = (f"{packing}_s{seed}_{step}_c{number_tag(p['c'])}_a{number_tag(p['alpha'])}_b{number_tag(p['beta'])}"
           f"_e{number_tag(p['eps_max'] * 1e6)}")
    return tag + ("_minus" if p["direction"] < 0 else "")


def _law_args(config, p) -> str:
    fat = config["fatigue"]
    return cli_args({"e_cmod": fat["e_cmod"], "k_ratio": fat["k_ratio"], "eps_max": p["eps_max"],
                     "direction": p["direction"], "c": p["c"], "alpha": p["alpha"], "beta": p["beta"],
                     "integrator": p["integrator"], "dn_cycles": p["dn_cycles"], "tol": p["tol"],
                     "forward_start": p["forward_start"], "stop_ratio": fat["stop_ratio"],
                     "residual_stiffness": fat["residual_stiffness"], "thickness": config["engine"]["thickness"]})


def _args(config, kind, p) -> str:
    if kind == "tc":
        return _law_args(config, p)
    fat = config["fatigue"]
    return " ".join([_law_args(config, p), cli_args(dict(fat["beam"])), cli_args({"young": fat["young"]})])


def spec_and_runs(config):
    """(role spec, tag -> run) of the campaign (module docstring); a run common to several roles is one run."""
    fat = config["fatigue"]
    runs = {}

    def run(kind="4pb", packing=None, seed=None, **over):
        p = {k: fat[k] for k in LAW_KEYS}
        p["direction"] = 1.0
        p.update(over)
        packing = PACKINGS[kind] if packing is None else packing
        seed = fat["seed"] if seed is None else seed
        tag = run_tag(packing, seed, p)
        runs.setdefault(tag, {"kind": kind, "packing": packing_path(config, packing, seed), "seed": seed,
                              "params": p, "args": _args(config, kind, p)})
        return tag

    sw = fat["sweeps"]
    spec = {"default": run()}
    if fat["symmetry"]:
        spec["minus"] = run(direction=-1.0)
    if fat["coarse_packing"]:
        spec["r29"] = run(packing=fat["coarse_packing"])
    spec["dnc"] = {repr(float(d)): run(integrator="forward", dn_cycles=float(d)) for d in sw["dn_cycles"]}
    spec["dnc_cycle1"] = {repr(float(d)): run(integrator="forward", forward_start="cycle1", dn_cycles=float(d))
                          for d in sw["dn_cycles_cycle1"]}
    spec["c"] = {repr(float(c)): run(c=float(c)) for c in sw["c"]}
    spec["c_forward"] = {repr(float(c)): run(c=float(c), integrator="forward") for c in sw["c_forward"]}
    spec["alpha"] = {repr(float(a)): run(alpha=float(a)) for a in sw["alpha"]}
    spec["beta"] = {repr(float(b)): run(beta=float(b)) for b in sw["beta"]}
    spec["eps"] = {repr(float(e)): run(eps_max=float(e)) for e in sw["eps_max"]}
    e115 = [(float(e), t) for e, t in spec["eps"].items() if abs(float(e) - 115e-6) < 1e-12]
    if e115:
        spec["eps115"] = e115[0][1]
    # the scorecard's ensembles: the same beams on every packing of ensemble_seeds
    ens = fat["ensemble_seeds"]
    spec["default_seeds"] = [run(seed=s) for s in ens]
    if e115:
        spec["eps115_seeds"] = [run(eps_max=e115[0][0], seed=s) for s in ens]
    if fat["coarse_packing"]:
        spec["r29_seeds"] = [run(packing=fat["coarse_packing"], seed=s) for s in ens]
    cal = fat["calibration"]
    spec["calibration"] = {repr(float(e)): [run(c=float(cal["c"]), eps_max=float(e), seed=s) for s in cal["seeds"]]
                           for e in cal["eps_max"]}
    spec["tc"] = [run(kind="tc", seed=s) for s in fat["tc"]["seeds"]]
    return spec, runs


def output(tag, run) -> str:
    """The netCDF file of a run: results/fatigue/runs/{tag}.nc (4PB) or results/fatigue/tc/{tag}.nc."""
    return f"results/fatigue/{FOLDERS[run['kind']]}/{tag}.nc"


def outputs(runs) -> list:
    """Every run's file: the 4PB runs, then the bars, each sorted by tag (the aggregate's input order)."""
    return [output(t, runs[t]) for kind in FOLDERS for t in sorted(runs) if runs[t]["kind"] == kind]
