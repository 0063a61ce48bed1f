# Shared helpers of every rule file: code versions, the campaign registry (target lists, metrics files),
# CLI argument builders from the validated config. No physics here, and no lambdas in rules: a rule names
# one of these functions (or a function of its own campaign file built from them).

import os
import re
import shlex
import sys
from pathlib import Path

from snakemake.exceptions import WorkflowError


# --- the interpreter -----------------------------------------------------------------------------------
# Rules call `python -m dem ...`. Put the interpreter that runs Snakemake first on PATH so that `python` is
# the one that has `dem` installed (the project's .venv), even when the venv is not activated.
PYTHON_BIN = shlex.quote(os.path.dirname(sys.executable))
# BLAS threads: one per job (Snakemake parallelises across jobs; a multi-threaded OpenBLAS on a busy machine
# slows the sparse solvers' vector operations by orders of magnitude). Override by exporting them.
shell.prefix(f"set -euo pipefail; export PATH={PYTHON_BIN}:$PATH; "
             "export OPENBLAS_NUM_THREADS=${{OPENBLAS_NUM_THREADS:-1}} OMP_NUM_THREADS=${{OMP_NUM_THREADS:-1}}; ")


# --- scheduling -------------------------------------------------------------------------------------------
# Priorities change the order of jobs, never their results. The elastic calibration and the AC
# calibration gate the whole interface campaign (about a third of the reproduction), and the servo check
# and the explicit size check's WSTs are its longest jobs: started first, they keep the last hour of a -j2
# run from waiting on one chain.
PRIORITY_CALIBRATION = 50
PRIORITY_LONGEST = 40


# --- code version ----------------------------------------------------------------------------------------
# Each rule has `params: code=code_version("<command>")`: a hash of the dem sources that the command can run
# (dem.code_version says which); a rupture run's, run_code_version(command, solver, static_start), leaves out
# the solver it does not use. Snakemake reruns a job when its params change (rerun trigger "params").

try:
    from dem.campaigns.args import cli_args, number_tag, packing_path as _packing_path
    from dem.campaigns import run_code_version
    from dem.code_version import code_version
except ImportError as err:
    raise WorkflowError(f"the dem package is not importable ({err}); install it (make install) or set PYTHONPATH")


# --- campaign registry ----------------------------------------------------------------------------------
# Each campaign file registers its final targets and its metrics file (flat JSON: scorecard row id ->
# number). `rule all` builds every target; the scorecard reads every metrics file.

CAMPAIGNS = {}


def register_campaign(name, targets, metrics=None):
    if name in CAMPAIGNS:
        raise WorkflowError(f"campaign {name!r} registered twice")
    CAMPAIGNS[name] = {"targets": list(targets), "metrics": metrics}


def all_targets(wildcards=None):
    out = [t for c in CAMPAIGNS.values() for t in c["targets"]]
    return out + ["results/scorecard.csv", "results/scorecard.md"]


def metrics_files(wildcards=None):
    return [c["metrics"] for c in CAMPAIGNS.values() if c["metrics"]]


# --- paths ----------------------------------------------------------------------------------------------

def packing_path(name, seed="{seed}"):
    """results/packings/{name}/seed{seed}.h5; `name` must be a key of config['packings']."""
    try:
        return _packing_path(config, name, seed)
    except ConfigError as e:
        raise WorkflowError(str(e)) from None


def wildcard_regex(values):
    """A wildcard constraint that matches exactly the given strings."""
    return "|".join(re.escape(str(v)) for v in sorted(values)) or "(?!)"


# --- CLI argument builders -------------------------------------------------------------------------------

def engine_args(*keys):
    """CLI flags of the shared engine section, e.g. engine_args('thickness', 'solver')."""
    return cli_args({k: config["engine"][k] for k in keys})


def packing_args(wildcards):
    """Arguments of `dem pack` for results/packings/{campaign}/seed{seed}.h5."""
    p = config["packings"][wildcards.campaign]
    return cli_args({"width": p["width"], "height": p["height"], "rmean": p["rmean"], "seed": int(wildcards.seed),
                     "ratio": p["ratio"], "target_overlap": p["target_overlap"], "quiet": True})


THREADS = config["engine"]["threads"]


# --- elastic campaign (elastic.smk) -----------------------------------------------------------------------
# Later campaigns add their section below: paths, target lists and argument builders of their rules.

ELASTIC = config["elastic"]

#: the contact parameters of the asphalt concrete (dem calibrate): an input of every later campaign that the
#: thesis specifies by material properties (E = 11 GPa, nu = 0.34)
ELASTIC_CALIBRATION = "results/elastic/calibration.json"


def _elastic_points():
    """Run tag -> (E_cmod [Pa], k_ratio): the union of both sweeps (their common point runs once)."""
    pts = {}
    k_fixed = ELASTIC["e_cmod_sweep"]["k_ratio"]
    for e in ELASTIC["e_cmod_sweep"]["e_cmod"]:
        pts.setdefault(f"ecmod{number_tag(e / 1e9)}GPa_kr{number_tag(k_fixed)}", (e, k_fixed))
    e_fixed = ELASTIC["k_ratio_sweep"]["e_cmod"]
    for k in ELASTIC["k_ratio_sweep"]["k_ratio"]:
        pts.setdefault(f"ecmod{number_tag(e_fixed / 1e9)}GPa_kr{number_tag(k)}", (e_fixed, k))
    return pts


ELASTIC_POINTS = _elastic_points()


def elastic_runs(wildcards=None):
    return [f"results/elastic/runs/{tag}_seed{seed}.nc" for tag in ELASTIC_POINTS for seed in ELASTIC["seeds"]]


def ctt_args(wildcards):
    e_cmod, k_ratio = ELASTIC_POINTS[wildcards.point]
    return " ".join([cli_args({"e_cmod": e_cmod, "k_ratio": k_ratio, "sigma_yy": ELASTIC["sigma_yy"]}),
                     engine_args("solver", "thickness")])


ELASTIC_FIT = "results/elastic/fit.json"
# Params functions take wildcards only: Snakemake records (and compares, rerun trigger "params") the params
# of a job only when they do not depend on its input files; a function of (wildcards, input) is left out
# of the record, and a change of the config values it formats would rerun nothing (Snakemake 9.27
# reports "before: <nothing exclusive>"). So input paths that a params string names are written
# from the same constants as the input functions.


def calibration_input(wildcards):
    return {"fit": ELASTIC_FIT} if config["calibration"]["source"] == "fit" else {}


def calibration_args(wildcards):
    c = config["calibration"]
    source = f"--fit {ELASTIC_FIT}" if c["source"] == "fit" else "--thesis"
    return f"{cli_args({'E': c['E'], 'nu': c['nu']})} {source}"




# --- cracked plates (cracked_plate.smk), thesis 3.5.3.1 --------------------------------------------------

CRACK = config["cracked_plate"]
CRACK_A = {number_tag(a * 1e3): a for a in CRACK["half_crack"]}   # tag in mm -> half crack length [m]


def cracked_plate_runs(wildcards=None):
    return [f"results/cracked_plate/runs/a{tag}mm_seed{seed}.nc" for tag in CRACK_A for seed in CRACK["seeds"]]


def _crack_law():
    return {k: CRACK[k] for k in ("e_cmod", "k_ratio", "fn_max", "fs_max")}


def _start(section):
    """--start-fraction of an explicit run (none for 0: the run from rest)."""
    return {"start_fraction": section["start_fraction"] or None}


def cracked_plate_args(wildcards):
    return " ".join([cli_args({"half_crack": CRACK_A[wildcards.a], **_crack_law(), "velocity": CRACK["velocity"],
                               **_start(CRACK), "ends": CRACK["ends"], "stop_fraction": CRACK["stop_fraction"],
                               "quiet": True}),
                     engine_args("beta_visc", "alpha")])


_CRACK_RC = CRACK["rate_check"]
_crack_rc_off = [a for a in _CRACK_RC["half_crack"] if number_tag(a * 1e3) not in CRACK_A]
if _crack_rc_off:
    raise WorkflowError(f"config error: cracked_plate.rate_check.half_crack {_crack_rc_off} m; each must be one of "
                        f"cracked_plate.half_crack {CRACK['half_crack']} (the check reruns campaign plates)")


def cracked_plate_half_rate_args(wildcards):
    return " ".join([cli_args({"half_crack": CRACK_A[wildcards.a], **_crack_law(),
                               "velocity": 0.5 * CRACK["velocity"], **_start(CRACK), "ends": CRACK["ends"],
                               "stop_fraction": CRACK["stop_fraction"], "quiet": True}),
                     engine_args("beta_visc", "alpha")])


def cracked_plate_rate_pairs(wildcards=None):
    """Per (crack length, seed) of the rate check: the campaign's run and the same plate at half the rate."""
    out = []
    for a in _CRACK_RC["half_crack"]:
        tag = number_tag(a * 1e3)
        for seed in _CRACK_RC["seeds"]:
            out += [f"results/cracked_plate/runs/a{tag}mm_seed{seed}.nc",
                    f"results/cracked_plate/rate_check/a{tag}mm_seed{seed}.nc"]
    return out


def cracked_plate_picture(wildcards=None):
    """The run drawn as a broken plate (the largest crack of the first seed) and its packing."""
    tag = max(CRACK_A, key=CRACK_A.get)
    seed = CRACK["seeds"][0]
    return {"run": f"results/cracked_plate/runs/a{tag}mm_seed{seed}.nc",
            "packing": packing_path("cracked_plate", seed)}


# --- brittle wedge-splitting tests (wst_brittle.smk), thesis 3.6 ------------------------------------------

WSTB = config["wst_brittle"]
WSTB_AB = {number_tag(x): x for x in WSTB["a_over_b"]}


def wst_brittle_runs(wildcards=None):
    return [f"results/wst_brittle/runs/ab{tag}_seed{seed}.nc" for tag in WSTB_AB for seed in WSTB["seeds"]]


def _wst_brittle_common(v_h):
    return cli_args({k: WSTB[k] for k in ("e_cmod", "k_ratio", "fn_max", "fs_max", "groove_width",
                                          "groove_depth", "support_width", "loading", "load_line_depth",
                                          "plate_height", "stop_fraction")}
                    | {"v_h": v_h, **_start(WSTB), "beta_visc": config["engine"]["beta_visc"],
                       "alpha": config["engine"]["alpha"], "quiet": True})


def wst_brittle_args(wildcards):
    return f"--a-over-b {WSTB_AB[wildcards.ab]!r} {_wst_brittle_common(WSTB['v_h'])}"


# --- interface model (interface_model.smk), thesis 4.4.3, 4.2, 4.5, 4.6, App. D ------------------------------

if "interface_model" not in config:
    raise WorkflowError("config key interface_model is missing (see config/config.yaml)")
IM_CFG = config["interface_model"]
IM_DIR = "results/interface_model"


def im_spec_args(wildcards=None):
    """--spec with the JSON of the config section interface_model (a change of any key reruns the IM rules)."""
    import json

    return f"--spec {shlex.quote(json.dumps(IM_CFG, sort_keys=True))}"


def im_fit_args(wildcards=None):
    """Arguments of `dem im-fit` from the config: the IM's resolution and load-point choices."""
    return cli_args({"n_springs": IM_CFG["n_springs"], "x_f": float(IM_CFG["x_f"]),
                     "vertical_force": IM_CFG["vertical_force"], "wedge_angle_deg": float(IM_CFG["wedge_angle_deg"]),
                     "compression_factor": float(IM_CFG["compression_factor"])})
