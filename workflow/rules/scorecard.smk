# The reproduction scorecard: every thesis number of config/reference.yaml against the metrics files of the
# campaigns (flat JSON, row id -> number). Rows whose campaign has not run yet show MISSING.
# Included last by the Snakefile, after every campaign has registered its metrics file.

import json

from dem.scorecard import load_reference

# A malformed reference table fails now, not after hours of campaigns.
try:
    load_reference(config["scorecard"]["reference"])
except ConfigError as e:
    raise WorkflowError(f"scorecard.reference: {e}") from None


# Snakemake's report (`make report`, docs/workflow.md): this page opens it; the figures' captions are beside it.
report: "../report/workflow.rst"

REPORT_RUN = "At a glance - scorecard, provenance, cost"
# the run's configuration as canonical JSON, hashed: its provenance page names it
CONFIG_SHA256 = hashlib.sha256(json.dumps(config, sort_keys=True, default=str).encode()).hexdigest()


rule scorecard:
    input:
        reference=config["scorecard"]["reference"],
        metrics=metrics_files,
    output:
        csv="results/scorecard.csv",
        md="results/scorecard.md",
        html=report("results/report/scorecard.html", caption="../report/scorecard_table.rst", category=REPORT_RUN),
        figure=report("results/report/scorecard.png", caption="../report/scorecard_figure.rst", category=REPORT_RUN),
        provenance=report("results/report/provenance.html", caption="../report/provenance.rst", category=REPORT_RUN),
    params:
        code=f"{code_version('scorecard')} {code_version('scorecard-report')}",
        config_sha256=CONFIG_SHA256,
    log:
        "results/logs/scorecard.log",
    benchmark:
        "results/benchmarks/scorecard.tsv",
    threads: 1
    shell:
        "NUMBA_NUM_THREADS={threads} python -m dem scorecard --reference {input.reference} "
        "--out-csv {output.csv} --out-md {output.md} {input.metrics} > {log} 2>&1 && "
        "NUMBA_NUM_THREADS={threads} python -m dem scorecard-report --reference {input.reference} "
        "--out-html {output.html} --out-png {output.figure} --out-provenance {output.provenance} "
        "--config-sha256 {params.config_sha256} {input.metrics} >> {log} 2>&1"


# The report items are targets of `rule all` too: Snakemake checks only the requested outputs of a job that is
# no target, so a run made before they existed would not make them.
register_campaign("report", targets=["results/report/scorecard.html", "results/report/scorecard.png",
                                     "results/report/provenance.html"])


# results/timing.md is written after each successful invocation (the Snakefile's onsuccess), after every job,
# so no job can make it: this rule, named only by `make report`, takes it into the report when it is there.
rule report_timing:
    input:
        [report("results/timing.md", caption="../report/timing.rst", category=REPORT_RUN)]
        if os.path.isfile("results/timing.md") else [],
