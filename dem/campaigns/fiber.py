"""Run matrix of the fiber campaign (thesis Section 5.8): per seed of ``fiber.seeds`` a monotonic check
(``python -m dem fiber-monotonic``), a shear test (``fiber-shear``) and the F_v0 of every case
(``fiber-fv0``), one K_t fit over the shear tests (``fiber-fit``), and the fatigue runs (``fiber-fatigue``)
of ``fiber.fatigue_runs``, one per case and seed.

The ``*_args`` functions give the text of each command's arguments (``--packing``, ``--fit`` and ``--out``
aside). Pure functions of the validated config section ``fiber``.
"""
from __future__ import annotations

import json

from dem.campaigns.args import cli_args
from dem.errors import ConfigError

#: the material keys of every beam run (asphalt bonds, bars, interface contacts)
MATERIAL_KEYS = ("e_cmod", "k_ratio", "e_f", "a_f", "coupled_bar_offset", "k_ratio_int")
#: the L2R law and integrator keys of fiber.fatigue passed to every fatigue run
FATIGUE_KEYS = ("c", "alpha", "beta", "integrator", "tol", "stop_ratio", "max_cycles")


def _numbers(values) -> str:
    return " ".join(repr(float(v)) for v in values)


def fatigue_runs(fiber) -> list:
    """(case, seed) of every fatigue run, in the order of fiber.fatigue_runs; ConfigError for a case not in
    fiber.cases or a seed not in fiber.seeds."""
    runs = [(r["case"], s) for r in fiber["fatigue_runs"] for s in r["seeds"]]
    for case, seed in runs:
        if case not in fiber["cases"]:
            raise ConfigError(f"config error: fiber.fatigue_runs names case {case!r}; known cases: "
                              f"{', '.join(fiber['cases'])}")
        if seed not in fiber["seeds"]:
            raise ConfigError(f"config error: fiber.fatigue_runs: seed {seed} of case {case!r} is not in "
                              f"fiber.seeds = {fiber['seeds']}")
    return runs


def check(fiber) -> None:
    """ConfigError where two keys of the section contradict each other."""
    fatigue_runs(fiber)
    st = fiber["shear_test"]
    if st["setup"] not in st["setups"]:
        raise ConfigError(f"config error: fiber.shear_test.setup = {st['setup']!r} must be one of "
                          f"fiber.shear_test.setups = {st['setups']}")


def material_args(fiber) -> str:
    """The beam's material and layout options of fiber-monotonic, -fv0 and -fatigue."""
    return cli_args({k: fiber[k] for k in MATERIAL_KEYS}
                    | {"layout": json.dumps(fiber["layout"], sort_keys=True), "quiet": True})


def _cases_args(fiber) -> str:
    return cli_args({"cases": json.dumps(fiber["cases"], sort_keys=True)})


def monotonic_args(fiber) -> str:
    """fiber-monotonic: the material and the load-point displacements fiber.monotonic.delta_v [m]."""
    return f"{material_args(fiber)} --delta-v {_numbers(fiber['monotonic']['delta_v'])}"


def shear_args(fiber) -> str:
    """fiber-shear: the asphalt bonds, the imposed displacement, the beam's size, the k_n,int sweep and the
    set-ups of fiber.shear_test."""
    st = fiber["shear_test"]
    return (cli_args({"e_cmod": fiber["e_cmod"], "k_ratio": fiber["k_ratio"], "delta_s": st["delta_s"],
                      "k_ratio_int": fiber["k_ratio_int"], "length": fiber["layout"]["length"],
                      "height": fiber["layout"]["height"], "quiet": True})
            + f" --kn-int {_numbers(st['kn_int'])} --setups {' '.join(st['setups'])}")


def fit_args(fiber) -> str:
    """fiber-fit: the fitted set-up and the polynomial degree."""
    st = fiber["shear_test"]
    return cli_args({"setup": st["setup"], "degree": st["degree"]})


def fv0_args(fiber) -> str:
    """fiber-fv0: the material, the cases and the F_v0(k_n,int) sweep of fiber.fv0_sweep."""
    sw = fiber["fv0_sweep"]
    return (f"{material_args(fiber)} {_cases_args(fiber)} {cli_args({'sweep_eps_max': sw['eps_max']})} "
            f"--kn-sweep {_numbers(sw['kn_int'])}")


def fatigue_args(fiber, case) -> str:
    """fiber-fatigue of one case: the material, the cases and the L2R law of fiber.fatigue."""
    if case not in fiber["cases"]:
        raise ConfigError(f"fiber case {case!r}; known: {', '.join(fiber['cases'])}")
    fa = fiber["fatigue"]
    return (f"{material_args(fiber)} {_cases_args(fiber)} "
            + cli_args({"case": case, **{k: fa[k] for k in FATIGUE_KEYS}}))


def outputs(fiber) -> dict:
    """The run files of every kind (monotonic, shear, fv0, fatigue) and the K_t fit, under results/fiber/."""
    seeds = fiber["seeds"]
    return {"monotonic": [f"results/fiber/monotonic/seed{s}.nc" for s in seeds],
            "shear": [f"results/fiber/shear/seed{s}.nc" for s in seeds],
            "fit": "results/fiber/kt_fit.json",
            "fv0": [f"results/fiber/fv0/seed{s}.nc" for s in seeds],
            "fatigue": [f"results/fiber/fatigue/{c}_seed{s}.nc" for c, s in fatigue_runs(fiber)]}
