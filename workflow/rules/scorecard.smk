# The reproduction scorecard: every thesis number of config/reference.yaml against the metrics files of the
# campaigns (flat JSON, row id -> number). Rows whose campaign has not run yet show MISSING.
# Included last by the Snakefile, after every campaign has registered its metrics file.

from dem.scorecard import load_reference

# A malformed reference table fails now, not after hours of campaigns.
try:
    load_reference(config["scorecard"]["reference"])
except ConfigError as e:
    raise WorkflowError(f"scorecard.reference: {e}") from None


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
    benchmark:
        "results/benchmarks/scorecard.tsv",
    threads: 1
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem scorecard --reference {input.reference} "
        "--out-csv {output.csv} --out-md {output.md} {input.metrics} > {log} 2>&1"
