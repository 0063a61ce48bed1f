"""Your own asphalt (README, "Your own asphalt"): the runs that predict the 4PB fatigue life of a material
given by E, nu, Sigma^t and G_IC without a grid, with a bonded grid, and with the grid on an interface of a
given K_t (thesis 5.8: bars of eq 5.17 on the interface lines; bars coupled to interface layers whose K_t,
eq 5.21, the shear test maps to k_n,int).

Pure functions of the validated config sections ``own_material`` and ``fiber`` (the beam layout, the L2R law
and the shear test are the fiber campaign's); workflow/rules/own_material.smk only asks for them. The
contact modulus and k_ratio come from ``python -m dem calibrate`` at run time (``own-material-args``), so
they are not in these argument strings.
"""
from __future__ import annotations

import json

from dem.campaigns import fiber as fiber_campaign
from dem.campaigns.args import cli_args
from dem.errors import ConfigError

#: case -> the bars of fiber.cases (dem.experiments.fiber.check_case): none, grid (bonded, on the interface
#: lines), coupled (beside the interface lines, on interfaces of K_t)
CASES = {"no_grid": "none", "grid": "grid", "grid_kt": "coupled"}
#: the case every life ratio is taken against
REFERENCE_CASE = "no_grid"
#: folders of results/ that the campaigns and the workflow's records write: not a material's name
RESERVED = ("packings", "logs", "benchmarks", "figures", "elastic", "cracked_plate", "wst_brittle",
            "interface_model", "fatigue", "wst_cohesive", "wst_interface", "fiber", "report")


def out_dir(own: dict) -> str:
    """results/<name>: every output of this material."""
    name = str(own["name"])
    if not name or name in (".", "..") or "/" in name:
        raise ConfigError(f"own_material.name = {name!r}; it must be one folder name (letters, digits, _ . -)")
    if name in RESERVED:
        raise ConfigError(f"own_material.name = {name!r} is a folder of the campaigns; not one of "
                          f"{', '.join(RESERVED)}")
    return f"results/{name}"


def cases(own: dict) -> dict[str, dict]:
    """Case name -> {bars, kt [Pa/m] or None, eps_max}, the ``--cases`` of ``python -m dem fiber-fatigue``."""
    kt = float(own["interface_kt"])
    if not kt > 0:
        raise ConfigError(f"own_material.interface_kt = {kt!r} Pa/m; it must be > 0")
    eps = float(own["eps_max"])
    return {c: {"bars": bars, "kt": kt if bars == "coupled" else None, "eps_max": eps} for c, bars in CASES.items()}


def runs(own: dict) -> dict[str, dict]:
    """Run id -> {case, seed}: every case on every seed of ``own_material.seeds``."""
    return {f"{c}_seed{int(s)}": {"case": c, "seed": int(s)} for c in CASES for s in own["seeds"]}


def paths(own: dict) -> dict:
    """The files of this material's runs, relative to the workflow's directory."""
    d = out_dir(own)
    return {"calibration": f"{d}/calibration.json", "kt_fit": f"{d}/kt_fit.json",
            "shear": [f"{d}/shear/seed{int(s)}.nc" for s in own["seeds"]],
            "runs": [f"{d}/fatigue/{r}.nc" for r in runs(own)],
            "summary": f"{d}/summary.md", "figure": f"{d}/summary.png", "data": f"{d}/summary.json"}


def fit_inputs(own: dict) -> dict:
    """The fit files calibrate reads (input name -> path): the elastic fit unless ``thesis``, the AC fit if any."""
    out = {}
    if own["elastic_fit"] != "thesis":
        out["fit"] = str(own["elastic_fit"])
    if own.get("ac_fit"):
        out["ac"] = str(own["ac_fit"])
    return out


def calibrate_args(own: dict) -> str:
    """Arguments of ``python -m dem calibrate`` (without --out): the material and the fits it is mapped by."""
    args = {"E": float(own["E"]), "nu": float(own["nu"])}
    fits = fit_inputs(own)
    if "ac" in fits:   # Sigma^t and G_IC are mapped only with an AC calibration (the L2R runs do not use them)
        args |= {"tensile_strength": float(own["tensile_strength"]), "G_IC": float(own["G_IC"]),
                 "ac_fit": fits["ac"]}
    args |= {"fit": fits["fit"]} if "fit" in fits else {"thesis": True}
    return cli_args(args)


def shear_args(own: dict, fiber: dict) -> str:
    """Arguments of ``python -m dem fiber-shear`` (the fitted set-up only) without --e-cmod, --k-ratio."""
    st = fiber["shear_test"]
    return (cli_args({"delta_s": float(st["delta_s"]), "k_ratio_int": float(fiber["k_ratio_int"]),
                      "length": float(fiber["layout"]["length"]), "height": float(fiber["layout"]["height"]),
                      "setups": st["setup"], "quiet": True})
            + " --kn-int " + " ".join(repr(float(k)) for k in st["kn_int"]))


def fit_args(fiber: dict) -> str:
    """Arguments of ``python -m dem fiber-fit``: K_t(k_n,int) of the fitted set-up (the fiber campaign's)."""
    return fiber_campaign.fit_args(fiber)


def fatigue_args(own: dict, fiber: dict, case: str) -> str:
    """Arguments of ``python -m dem fiber-fatigue`` for one case, without --e-cmod, --k-ratio."""
    if case not in CASES:
        raise ConfigError(f"own_material case {case!r}; known: {', '.join(CASES)}")
    beam = {**fiber, **own["grid"]}   # the fiber campaign's beam with this material's grid
    material = {k: beam[k] for k in fiber_campaign.MATERIAL_KEYS if k not in ("e_cmod", "k_ratio")}
    return cli_args(material | {"layout": json.dumps(fiber["layout"], sort_keys=True), "quiet": True,
                                "cases": json.dumps(cases(own), sort_keys=True), "case": case}
                    | {k: fiber["fatigue"][k] for k in fiber_campaign.FATIGUE_KEYS})
