# Snakemake profile for SLURM clusters (snakemake-executor-plugin-slurm 2.x, Snakemake >= 8).
#
#   .venv/bin/pip install -e ".[slurm]"                 # on the login node: the plugin into the project's .venv
#   .venv/bin/snakemake --workflow-profile workflow/profiles/slurm
#
# Local runs do not use this file and need no plugin. Keys are Snakemake command-line options without the
# leading dashes; resources are the plugin's (slurm_account, slurm_partition, runtime [min], mem_mb,
# cpus_per_task, slurm_extra). Set the account and the partition below, not with --default-resources on
# the command line: that option replaces this whole list (runtime and mem_mb included). Without them the
# plugin tries to guess the account with sacct, goes on without one, and takes the cluster's default
# partition. The job on the node runs Snakemake with the interpreter that runs Snakemake here (an absolute
# path), and each rule's `python -m dem ...` with that same interpreter (common.smk puts it first on PATH),
# so the repository and its .venv must sit on a file system the compute nodes share.
# benchmarks/slurm_local.sh runs the reduced workflow through this profile on a single-node SLURM.

executor: slurm
jobs: 100                 # at most 100 jobs queued or running at once
latency-wait: 60          # s to wait for outputs to appear on the shared file system
retries: 1                # resubmit a failed job once (node failures), then stop
rerun-incomplete: true
keep-going: true          # independent runs go on when one fails
printshellcmds: true

default-resources:
  # slurm_account: "<your account>"
  # slurm_partition: "<your partition>"
  runtime: 30             # min per job; a thesis-scale CTT (about 7,000 particles) needs far less
  mem_mb: 4000
  # No cpus_per_task: the plugin asks for the rule's threads (engine.threads); a default here would win.

set-resources:
  packing:
    runtime: 60           # thesis-scale packings (up to about 20,800 particles, Section 3.5.3.1)
  elastic_ctt:
    runtime: 30
    mem_mb: 4000
  scorecard:
    runtime: 5
    mem_mb: 1000

# The Snakefile's `localrules` (all, scorecard: seconds of bookkeeping) run where Snakemake runs, not queued.
