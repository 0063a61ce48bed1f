# Fiber glass grids in 4-point bending (thesis Section 5.8): reinforcement bars (eq 5.17), interface layers
# (K_t from the shear test, eq 5.21), and their effect on F_v0 and on the L2R fatigue life. Geometry and
# choices: docs/fiber.md. Which runs exist and their arguments: dem/campaigns/fiber.py (tested without
# Snakemake).

from dem.campaigns import fiber as fiber_campaign

FIBER = config["fiber"]
try:
    fiber_campaign.check(FIBER)
    FIBER_FILES = fiber_campaign.outputs(FIBER)
except ConfigError as e:
    raise WorkflowError(str(e)) from None


def fiber_monotonic_args(wildcards):
    return fiber_campaign.monotonic_args(FIBER)


def fiber_shear_args(wildcards):
    return fiber_campaign.shear_args(FIBER)


def fiber_fit_args(wildcards):
    return fiber_campaign.fit_args(FIBER)


def fiber_fv0_args(wildcards):
    return fiber_campaign.fv0_args(FIBER)


def fiber_fatigue_args(wildcards):
    return fiber_campaign.fatigue_args(FIBER, wildcards.case)


def fiber_monotonic_runs(wildcards=None):
    return FIBER_FILES["monotonic"]


def fiber_shear_runs(wildcards=None):
    return FIBER_FILES["shear"]


def fiber_fv0_runs(wildcards=None):
    return FIBER_FILES["fv0"]


def fiber_fatigue_runs(wildcards=None):
    return FIBER_FILES["fatigue"]


rule fiber_monotonic:
    input:
        packing=packing_path(FIBER["packing"]),
    output:
        "results/fiber/monotonic/seed{seed}.nc",
    params:
        code=code_version("fiber-monotonic"),
        args=fiber_monotonic_args,
    log:
        "results/logs/fiber/monotonic/seed{seed}.log",
    benchmark:
        "results/benchmarks/fiber/monotonic/seed{seed}.tsv",
    threads: THREADS
    wildcard_constraints:
        seed=r"\d+",
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem fiber-monotonic --packing {input.packing} {params.args} "
        "--out {output} > {log} 2>&1"


rule fiber_shear:
    input:
        packing=packing_path(FIBER["packing"]),
    output:
        "results/fiber/shear/seed{seed}.nc",
    params:
        code=code_version("fiber-shear"),
        args=fiber_shear_args,
    log:
        "results/logs/fiber/shear/seed{seed}.log",
    benchmark:
        "results/benchmarks/fiber/shear/seed{seed}.tsv",
    threads: THREADS
    wildcard_constraints:
        seed=r"\d+",
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem fiber-shear --packing {input.packing} {params.args} "
        "--out {output} > {log} 2>&1"


rule fiber_fit:
    input:
        fiber_shear_runs,
    output:
        "results/fiber/kt_fit.json",
    params:
        code=code_version("fiber-fit"),
        args=fiber_fit_args,
    log:
        "results/logs/fiber/fit.log",
    benchmark:
        "results/benchmarks/fiber/fit.tsv",
    threads: 1
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem fiber-fit {params.args} --out {output} {input} > {log} 2>&1"


rule fiber_fv0:
    input:
        packing=packing_path(FIBER["packing"]),
        fit="results/fiber/kt_fit.json",
    output:
        "results/fiber/fv0/seed{seed}.nc",
    params:
        code=code_version("fiber-fv0"),
        args=fiber_fv0_args,
    log:
        "results/logs/fiber/fv0/seed{seed}.log",
    benchmark:
        "results/benchmarks/fiber/fv0/seed{seed}.tsv",
    threads: THREADS
    wildcard_constraints:
        seed=r"\d+",
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem fiber-fv0 --packing {input.packing} --fit {input.fit} "
        "{params.args} --out {output} > {log} 2>&1"


rule fiber_fatigue:
    input:
        packing=packing_path(FIBER["packing"]),
        fit="results/fiber/kt_fit.json",
    output:
        "results/fiber/fatigue/{case}_seed{seed}.nc",
    params:
        code=code_version("fiber-fatigue"),
        args=fiber_fatigue_args,
    log:
        "results/logs/fiber/fatigue/{case}_seed{seed}.log",
    benchmark:
        "results/benchmarks/fiber/fatigue/{case}_seed{seed}.tsv",
    threads: THREADS
    wildcard_constraints:
        case=wildcard_regex(FIBER["cases"]),
        seed=r"\d+",
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem fiber-fatigue --packing {input.packing} --fit {input.fit} "
        "{params.args} --out {output} > {log} 2>&1"


rule fiber_aggregate:
    input:
        monotonic=fiber_monotonic_runs,
        shear=fiber_shear_runs,
        fit="results/fiber/kt_fit.json",
        fv0=fiber_fv0_runs,
        fatigue=fiber_fatigue_runs,
    output:
        data="results/fiber/fiber.nc",
        metrics="results/fiber/metrics.json",
        fv0_table="results/fiber/fv0_sweep.md",
    params:
        code=code_version("fiber-aggregate"),
        reading=FIBER["eq520_reading"],
    log:
        "results/logs/fiber/aggregate.log",
    benchmark:
        "results/benchmarks/fiber/aggregate.tsv",
    threads: 1
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem fiber-aggregate --monotonic {input.monotonic} "
        "--shear {input.shear} --fit {input.fit} --fv0 {input.fv0} --fatigue {input.fatigue} "
        "--eq520-reading {params.reading} --out {output.data} --metrics {output.metrics} "
        "--fv0-table {output.fv0_table} > {log} 2>&1"


rule fiber_figures:
    input:
        data="results/fiber/fiber.nc",
    output:
        report(directory("results/figures/fiber"), patterns=["{name}.png"],
               caption="../report/fiber.rst", category="Chapter 5 - fiber-glass grid", labels={"figure": "{name}"}),
    params:
        code=code_version("fiber-figures"),
    log:
        "results/logs/fiber/figures.log",
    benchmark:
        "results/benchmarks/fiber/figures.tsv",
    threads: 1
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem fiber-figures --data {input.data} --outdir {output} "
        "> {log} 2>&1"


register_campaign(
    "fiber",
    targets=["results/fiber/fiber.nc", "results/fiber/fv0_sweep.md", "results/figures/fiber"],
    metrics="results/fiber/metrics.json",
)
