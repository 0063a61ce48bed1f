# Cracked plates in tension (thesis Section 3.5.3.1): 2b x 3(2b) plates with a central crack 2a, pulled by
# clamped bands; Sigma_max(seed, a) aggregated to results/cracked_plate/cracked_plate.nc, fitted
# (strength, toughness, energetic model, alpha, beta: fit.json and the scorecard metrics) and drawn
# (Figure 3.11 and a broken plate). cracked_plate.solver runs the plates by the quasi-static solver or the
# explicit engine; the plates of rate_check (a = 0, a near a_t and a long crack, at its seeds) run again by
# the explicit engine at half the velocity: the quasi-static check over the range the fits use (the rate
# halved, or the quasi-static solver against it), its metric the worst change. Helpers (CRACK,
# cracked_plate_*): the cracked-plate section of common.smk and the two below.


def cracked_plate_run_args(wildcards):
    """The campaign's plate: the quasi-static solver (no velocity, no damping) or the explicit engine."""
    if CRACK["solver"] == "explicit":
        return "--solver explicit " + cracked_plate_args(wildcards)
    return "--solver quasi-static " + cli_args({"half_crack": CRACK_A[wildcards.a], **_crack_law(),
                                                "ends": CRACK["ends"], "stop_fraction": CRACK["stop_fraction"],
                                                "quiet": True})


def cracked_plate_check_args(wildcards):
    """The rate check's plate: the explicit engine at half the campaign's velocity, whichever the solver."""
    return "--solver explicit " + cracked_plate_half_rate_args(wildcards)


rule cracked_plate_run:
    input:
        packing=packing_path("cracked_plate"),
    output:
        "results/cracked_plate/runs/a{a}mm_seed{seed}.nc",
    params:
        code=run_code_version("cracked-plate", CRACK["solver"], CRACK["start_fraction"] > 0),
        args=cracked_plate_run_args,
    log:
        "results/logs/cracked_plate/runs/a{a}mm_seed{seed}.log",
    benchmark:
        "results/benchmarks/cracked_plate/runs/a{a}mm_seed{seed}.tsv",
    threads: THREADS
    wildcard_constraints:
        a=wildcard_regex(CRACK_A),
        seed=r"\d+",
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem cracked-plate --packing {input.packing} {params.args} "
        "--out {output} > {log} 2>&1"


rule cracked_plate_half_rate:
    input:
        packing=packing_path("cracked_plate"),
    output:
        "results/cracked_plate/rate_check/a{a}mm_seed{seed}.nc",
    params:
        code=run_code_version("cracked-plate", "explicit", CRACK["start_fraction"] > 0),
        args=cracked_plate_check_args,
    log:
        "results/logs/cracked_plate/rate_check/a{a}mm_seed{seed}.log",
    benchmark:
        "results/benchmarks/cracked_plate/rate_check/a{a}mm_seed{seed}.tsv",
    threads: THREADS
    wildcard_constraints:
        a=wildcard_regex(CRACK_A),
        seed=r"\d+",
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem cracked-plate --packing {input.packing} {params.args} "
        "--out {output} > {log} 2>&1"


rule cracked_plate_aggregate:
    input:
        runs=cracked_plate_runs,
    output:
        "results/cracked_plate/cracked_plate.nc",
    params:
        code=code_version("cracked-plate-aggregate"),
    log:
        "results/logs/cracked_plate/aggregate.log",
    benchmark:
        "results/benchmarks/cracked_plate/aggregate.tsv",
    threads: 1
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem cracked-plate-aggregate --out {output} {input.runs} "
        "> {log} 2>&1"


rule cracked_plate_fit:
    input:
        data="results/cracked_plate/cracked_plate.nc",
        rate=cracked_plate_rate_pairs,
    output:
        fit="results/cracked_plate/fit.json",
        metrics="results/cracked_plate/metrics.json",
    params:
        code=code_version("cracked-plate-fit"),
    log:
        "results/logs/cracked_plate/fit.log",
    benchmark:
        "results/benchmarks/cracked_plate/fit.tsv",
    threads: 1
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem cracked-plate-fit --data {input.data} --out {output.fit} "
        "--metrics {output.metrics} --rate-check {input.rate} > {log} 2>&1"


rule cracked_plate_figures:
    input:
        unpack(cracked_plate_picture),
        data="results/cracked_plate/cracked_plate.nc",
        fit="results/cracked_plate/fit.json",
    output:
        report(directory("results/figures/cracked_plate"), patterns=["{name}.png"],
               caption="../report/cracked_plate.rst", category="Chapter 3 - cracked plates", labels={"figure": "{name}"}),
    params:
        code=code_version("cracked-plate-figures"),
    log:
        "results/logs/cracked_plate/figures.log",
    benchmark:
        "results/benchmarks/cracked_plate/figures.tsv",
    threads: 1
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem cracked-plate-figures --data {input.data} --fit {input.fit} "
        "--picture {input.run} --packing {input.packing} --outdir {output} > {log} 2>&1"


register_campaign(
    "cracked_plate",
    targets=["results/cracked_plate/cracked_plate.nc", "results/cracked_plate/fit.json",
             "results/figures/cracked_plate"],
    metrics="results/cracked_plate/metrics.json",
)
