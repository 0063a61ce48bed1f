# Brittle wedge-splitting tests (thesis Section 3.6): bonded specimens with a groove and a starter crack a/b,
# opened by two rigid loading groups; compared with LEFM (eq 3.20, 3.21) using K_IC from eq 3.19 with the
# beta of the cracked-plate campaign (its fit.json is an input). One run at half the opening rate is the
# quasi-static check. Helpers (WSTB, wst_brittle_*): the brittle-WST section of common.smk.


rule wst_brittle_run:
    input:
        packing=packing_path("wst_brittle"),
    output:
        "results/wst_brittle/runs/ab{ab}_seed{seed}.nc",
    params:
        code=code_version("wst-brittle"),
        args=wst_brittle_args,
    log:
        "results/logs/wst_brittle/runs/ab{ab}_seed{seed}.log",
    benchmark:
        "results/benchmarks/wst_brittle/runs/ab{ab}_seed{seed}.tsv",
    threads: THREADS
    wildcard_constraints:
        ab=wildcard_regex(WSTB_AB),
        seed=r"\d+",
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem wst-brittle --packing {input.packing} {params.args} "
        "--out {output} > {log} 2>&1"


rule wst_brittle_half_rate:
    input:
        packing=packing_path("wst_brittle", WSTB["rate_check"]["seed"]),
    output:
        "results/wst_brittle/rate_check/half_rate.nc",
    params:
        code=code_version("wst-brittle"),
        args=wst_brittle_half_rate_args,
    log:
        "results/logs/wst_brittle/rate_check.log",
    benchmark:
        "results/benchmarks/wst_brittle/rate_check.tsv",
    threads: THREADS
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem wst-brittle --packing {input.packing} {params.args} "
        "--out {output} > {log} 2>&1"


rule wst_brittle_aggregate:
    input:
        runs=wst_brittle_runs,
        rate=wst_brittle_rate_pair,
        crack_fit="results/cracked_plate/fit.json",
    output:
        data="results/wst_brittle/wst_brittle.nc",
        metrics="results/wst_brittle/metrics.json",
    params:
        code=code_version("wst-brittle-aggregate"),
    log:
        "results/logs/wst_brittle/aggregate.log",
    benchmark:
        "results/benchmarks/wst_brittle/aggregate.tsv",
    threads: 1
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem wst-brittle-aggregate --crack-fit {input.crack_fit} "
        "--out {output.data} --metrics {output.metrics} --rate-check {input.rate} {input.runs} > {log} 2>&1"


rule wst_brittle_figures:
    input:
        data="results/wst_brittle/wst_brittle.nc",
    output:
        report(directory("results/figures/wst_brittle"), patterns=["{name}.png"],
               caption="../report/wst_brittle.rst", category="Chapter 3 - brittle WST", labels={"figure": "{name}"}),
    params:
        code=code_version("wst-brittle-figures"),
    log:
        "results/logs/wst_brittle/figures.log",
    benchmark:
        "results/benchmarks/wst_brittle/figures.tsv",
    threads: 1
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem wst-brittle-figures --data {input.data} --outdir {output} "
        "> {log} 2>&1"


register_campaign(
    "wst_brittle",
    targets=["results/wst_brittle/wst_brittle.nc", "results/figures/wst_brittle"],
    metrics="results/wst_brittle/metrics.json",
)
