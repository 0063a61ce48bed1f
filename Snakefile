"""Reproduction of the thesis's DEM campaigns (see docs/workflow.md).

    snakemake -j2                                   # everything at thesis scale (config/config.yaml)
    snakemake -j2 --configfile config/ci.yaml       # reduced, for CI (merged over config/config.yaml)
    snakemake -j1 results/elastic/fit.json          # one output and what it needs

Every rule calls `python -m dem <command>`, so each output can be rebuilt without Snakemake (the exact
command is in `snakemake -n -p`). Outputs, logs and the scorecard land under results/.
"""
import os
from datetime import datetime
from pathlib import Path

from snakemake.exceptions import WorkflowError
from snakemake.utils import min_version, validate

try:
    from dem.config import check_config
    from dem.errors import ConfigError
except ImportError as e:
    raise WorkflowError(f"the dem package is not importable ({e}); run `make install`, or set PYTHONPATH "
                        "to the repository root") from None

min_version("8.20")


configfile: "config/config.yaml"


# Validate before any rule is defined: a bad value stops here, naming the key, the value and what is
# allowed (dem.config); snakemake's own validator runs on the same schema as a second check.
SCHEMA = os.path.join(workflow.basedir, "workflow", "schemas", "config.schema.yaml")
try:
    check_config(config, SCHEMA)
except ConfigError as e:
    raise WorkflowError(str(e)) from None
validate(config, SCHEMA)


# common.smk first (helpers and the campaign registry), then one file per campaign, the scorecard last.
include: "workflow/rules/common.smk"
include: "workflow/rules/packing.smk"
include: "workflow/rules/elastic.smk"
include: "workflow/rules/cracked_plate.smk"
include: "workflow/rules/wst_brittle.smk"
include: "workflow/rules/interface_model.smk"
include: "workflow/rules/fatigue.smk"
include: "workflow/rules/wst_interface.smk"
include: "workflow/rules/fiber.smk"
if "own_material" in config:  # your own asphalt: config/examples/my_mix.yaml (README)
    include: "workflow/rules/own_material.smk"
include: "workflow/rules/scorecard.smk"


# Seconds of bookkeeping: on a cluster (workflow/profiles/slurm) they run where Snakemake runs.
localrules:
    all,
    scorecard,


rule all:
    default_target: True
    input:
        all_targets,


# The cost of each campaign: every rule writes a benchmark table (results/benchmarks/); after a successful
# invocation `python -m dem timing` sums them per campaign into results/timing.md and .csv, with this
# invocation's wall time since Snakemake started (its "Elapsed time"). A record of the machine, not a
# result: it never fails the workflow.
onsuccess:
    if Path("results/benchmarks").is_dir():
        Path("results/logs").mkdir(parents=True, exist_ok=True)
        start = getattr(workflow, "start_time", None)  # Snakemake >= 8
        wall = f"--invocation-wall-s {(datetime.now() - start).total_seconds():.1f} " if start else ""
        try:
            jobs = f"--jobs {int(workflow.cores)} "
        except Exception:  # a cluster executor (workflow/profiles/slurm) has no local core count
            jobs = ""
        try:
            shell("python -m dem timing --benchmarks results/benchmarks --out-csv results/timing.csv "
                  "--out-md results/timing.md {wall}{jobs}> results/logs/timing.log 2>&1")
        except Exception as e:  # the results are made; only their cost record is missing
            print(f"warning: results/timing.md not written ({e}); see results/logs/timing.log")
