# Fatigue with the L2R contact damage law (thesis Sections 5.4-5.7; docs/fatigue.md): 4PB beams under
# results/fatigue/runs/, tension-compression bars under results/fatigue/tc/, one netCDF file per run; the
# aggregate collects them into results/fatigue/fatigue.nc and the scorecard metrics; the figures follow
# thesis 5.8-5.24. Which runs exist, their tags, arguments and roles: dem/campaigns/fatigue.py (tested
# without Snakemake).

import json

from dem.campaigns import fatigue as fatigue_campaign

try:
    FATIGUE_SPEC, FATIGUE_RUNS = fatigue_campaign.spec_and_runs(config)
except ConfigError as e:
    raise WorkflowError(str(e)) from None
FATIGUE_SPEC_JSON = json.dumps(FATIGUE_SPEC, sort_keys=True)
FATIGUE_RUN_FILES = fatigue_campaign.outputs(FATIGUE_RUNS)


def fatigue_run_files(wildcards=None):
    return FATIGUE_RUN_FILES


def fatigue_packing(wildcards):
    return FATIGUE_RUNS[wildcards.tag]["packing"]


def fatigue_run_args(wildcards):
    return FATIGUE_RUNS[wildcards.tag]["args"]


def fatigue_tags(kind):
    return [t for t, r in FATIGUE_RUNS.items() if r["kind"] == kind]


rule fatigue_4pb_run:
    input:
        packing=fatigue_packing,
    output:
        "results/fatigue/runs/{tag}.nc",
    params:
        code=code_version("fatigue-4pb"),
        args=fatigue_run_args,
    log:
        "results/logs/fatigue/runs/{tag}.log",
    benchmark:
        "results/benchmarks/fatigue/runs/{tag}.tsv",
    threads: THREADS
    wildcard_constraints:
        tag=wildcard_regex(fatigue_tags("4pb")),
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem fatigue-4pb --packing {input.packing} {params.args} "
        "--out {output} > {log} 2>&1"


rule fatigue_tc_run:
    input:
        packing=fatigue_packing,
    output:
        "results/fatigue/tc/{tag}.nc",
    params:
        code=code_version("fatigue-tc"),
        args=fatigue_run_args,
    log:
        "results/logs/fatigue/tc/{tag}.log",
    benchmark:
        "results/benchmarks/fatigue/tc/{tag}.tsv",
    threads: THREADS
    wildcard_constraints:
        tag=wildcard_regex(fatigue_tags("tc")),
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem fatigue-tc --packing {input.packing} {params.args} "
        "--out {output} > {log} 2>&1"


rule fatigue_aggregate:
    input:
        runs=fatigue_run_files,
    output:
        data="results/fatigue/fatigue.nc",
        metrics="results/fatigue/metrics.json",
    params:
        code=code_version("fatigue-aggregate"),
        spec=shlex.quote(FATIGUE_SPEC_JSON),
        young=config["fatigue"]["young"],
    log:
        "results/logs/fatigue/aggregate.log",
    benchmark:
        "results/benchmarks/fatigue/aggregate.tsv",
    threads: 1
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem fatigue-aggregate --spec {params.spec} --young {params.young} "
        "--out {output.data} --metrics {output.metrics} {input.runs} > {log} 2>&1"


rule fatigue_figures:
    input:
        runs=fatigue_run_files,
        data="results/fatigue/fatigue.nc",
    output:
        report(directory("results/figures/fatigue"), patterns=["{name}.png"],
               caption="../report/fatigue.rst", category="Chapter 5 - fatigue", labels={"figure": "{name}"}),
    params:
        code=code_version("fatigue-figures"),
        spec=shlex.quote(FATIGUE_SPEC_JSON),
    log:
        "results/logs/fatigue/figures.log",
    benchmark:
        "results/benchmarks/fatigue/figures.tsv",
    threads: 1
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem fatigue-figures --spec {params.spec} --outdir {output} "
        "{input.runs} > {log} 2>&1"


register_campaign(
    "fatigue",
    targets=["results/fatigue/fatigue.nc", "results/figures/fatigue"],
    metrics="results/fatigue/metrics.json",
)
