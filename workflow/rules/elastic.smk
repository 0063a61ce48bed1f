# Elastic calibration campaign (thesis Section 3.4): constrained tensile tests (CTT) on square packings,
#   - E versus E_cmod at k_ratio = k_fixed (Figure 3.5),
#   - E and nu versus k_ratio at E_cmod = E_fixed (Figures 3.6, 3.7; eq 3.11, 3.12),
# one run per (E_cmod, k_ratio, seed); aggregated to results/elastic/elastic.nc, fitted (fit.json and the
# scorecard metrics), drawn (results/figures/elastic/), and inverted for the asphalt concrete of the later
# chapters (results/elastic/calibration.json, an input of every campaign specified by material properties).
# Helpers (ELASTIC_POINTS, elastic_runs, ctt_args, calibration_*, ELASTIC_CALIBRATION): the elastic
# section of common.smk.


rule elastic_ctt:
    input:
        packing=packing_path("elastic"),
    output:
        "results/elastic/runs/{point}_seed{seed}.nc",
    params:
        code=code_version("ctt"),
        args=ctt_args,
    log:
        "results/logs/elastic/runs/{point}_seed{seed}.log",
    benchmark:
        "results/benchmarks/elastic/runs/{point}_seed{seed}.tsv",
    threads: THREADS
    priority: PRIORITY_CALIBRATION
    wildcard_constraints:
        point=wildcard_regex(ELASTIC_POINTS),
        seed=r"\d+",
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem ctt --packing {input.packing} {params.args} "
        "--out {output} > {log} 2>&1"


rule elastic_aggregate:
    input:
        runs=elastic_runs,
    output:
        "results/elastic/elastic.nc",
    params:
        code=code_version("elastic-aggregate"),
    log:
        "results/logs/elastic/aggregate.log",
    benchmark:
        "results/benchmarks/elastic/aggregate.tsv",
    threads: 1
    priority: PRIORITY_CALIBRATION
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem elastic-aggregate --out {output} {input.runs} > {log} 2>&1"


rule elastic_fit:
    input:
        data="results/elastic/elastic.nc",
    output:
        fit=ELASTIC_FIT,
        metrics="results/elastic/metrics.json",
    params:
        code=code_version("elastic-fit"),
    log:
        "results/logs/elastic/fit.log",
    benchmark:
        "results/benchmarks/elastic/fit.tsv",
    threads: 1
    priority: PRIORITY_CALIBRATION
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem elastic-fit --data {input.data} --out {output.fit} "
        "--metrics {output.metrics} > {log} 2>&1"


rule elastic_figures:
    input:
        data="results/elastic/elastic.nc",
        fit=ELASTIC_FIT,
    output:
        report(directory("results/figures/elastic"), patterns=["{name}.png"],
               caption="../report/elastic.rst", category="Chapter 3 - elastic calibration", labels={"figure": "{name}"}),
    params:
        code=code_version("elastic-figures"),
    log:
        "results/logs/elastic/figures.log",
    benchmark:
        "results/benchmarks/elastic/figures.tsv",
    threads: 1
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem elastic-figures --data {input.data} --fit {input.fit} "
        "--outdir {output} > {log} 2>&1"


rule elastic_calibration:
    input:
        unpack(calibration_input),
    output:
        ELASTIC_CALIBRATION,
    params:
        code=code_version("calibrate"),
        args=calibration_args,
    log:
        "results/logs/elastic/calibration.log",
    benchmark:
        "results/benchmarks/elastic/calibration.tsv",
    threads: 1
    priority: PRIORITY_CALIBRATION
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem calibrate {params.args} --json > {output}.tmp 2> {log} "
        "&& mv {output}.tmp {output}"


register_campaign(
    "elastic",
    targets=["results/elastic/elastic.nc", ELASTIC_FIT, "results/figures/elastic",
             ELASTIC_CALIBRATION],
    metrics="results/elastic/metrics.json",
)
