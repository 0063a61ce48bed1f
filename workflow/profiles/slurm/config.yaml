# Snakemake profile for SLURM clusters (snakemake-executor-plugin-slurm, Snakemake >= 8).
#
#   pip install snakemake-executor-plugin-slurm          # on the login node, into the project's .venv
#   snakemake --workflow-profile workflow/profiles/slurm \
#             --default-resources slurm_account=<account> slurm_partition=<partition>
#
# Local runs do not use this file and need no plugin. Keys are Snakemake command-line options without the
# leading dashes; resources are the plugin's (slurm_account, slurm_partition, runtime [min], mem_mb,
# cpus_per_task, slurm_extra). Each job runs `python -m dem ...` with the interpreter that runs Snakemake
# (the Snakefile puts it first on PATH), so the project's .venv must sit on a file system the compute
# nodes share.

executor: slurm
jobs: 100                 # at most 100 jobs queued or running at once
latency-wait: 60          # s to wait for outputs to appear on the shared file system
retries: 1                # resubmit a failed job once (node failures), then stop
rerun-incomplete: true
keep-going: true          # independent runs go on when one fails
printshellcmds: true

default-resources:
  # slurm_account: "<your account>"      # or give both on the command line (see above)
  # slurm_partition: "<your partition>"
  runtime: 30             # min per job; a thesis-scale CTT (about 7,000 particles) needs far less
  mem_mb: 4000
  cpus_per_task: 1        # the rules' threads (engine.threads) override this per rule

set-resources:
  packing:
    runtime: 60           # thesis-scale packings (up to about 20,800 particles, Section 3.5.3.1)
  elastic_ctt:
    runtime: 30
    mem_mb: 4000
  scorecard:
    runtime: 5
    mem_mb: 1000

# The Snakefile's `localrules` (all, scorecard: seconds of bookkeeping) run on the login node, not queued.
