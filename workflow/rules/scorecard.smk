# The reproduction scorecard: every thesis number of config/reference.yaml against the metrics files of the
# campaigns (flat JSON, row id -> number). Rows whose campaign has not run yet show MISSING.
# Included last by the Snakefile, after every campaign has registered its metrics file.


rule scorecard:
    input:
        reference=config["scorecard"]["reference"],
        metrics=metrics_files,
    output:
        csv="results/scorecard.csv",
        md="results/scorecard.md",
    params:
        code=code_version("scorecard"),
    log:
        "results/logs/scorecard.log",
    threads: 1
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem scorecard --reference {input.reference} "
        "--out-csv {output.csv} --out-md {output.md} {input.metrics} > {log} 2>&1"
