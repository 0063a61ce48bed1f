# Snakemake's default workflow profile: every `snakemake` run from this directory reads it (unless it names
# another one with --workflow-profile, as the SLURM profile in workflow/profiles/slurm does). Keys are
# Snakemake command-line options without the leading dashes.
#
# max-jobs-per-timespan: Snakemake's default, 100/1s, makes its scheduler re-check the job queue one second
# after every scheduling pass, through a new timer thread each time; every finished job starts one more such
# chain of timers, and in this workflow they pile up (Snakemake 9.27: after 173 finished jobs of a full
# reproduction, 145 pending 1-s timers in the main process use 30 % of a core on thread churn,
# docs/workflow.md). Local runs of this workflow start a few hundred jobs in hours, so the limit never binds;
# a ten-second span keeps the chains but lets each wake ten times less often. Not longer: the timers are
# non-daemon threads, so Snakemake cannot exit before the last one fires (with 1 h it finishes the reduced
# workflow in 2.5 min, then hangs).
max-jobs-per-timespan: "1000/10s"
