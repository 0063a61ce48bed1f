#!/usr/bin/env bash
# The cluster path, run for real: the reduced workflow (config/ci.yaml) through workflow/profiles/slurm on a
# single-node SLURM started on this machine, then its results/scorecard.csv against a local run's.
#
#   benchmarks/slurm_local.sh [REFERENCE_SCORECARD]
#
# Steps: install Debian's slurmctld, slurmd, slurm-client and munge (when missing); clone this repository
# into a fresh work folder and install it with the `slurm` extra (snakemake-executor-plugin-slurm) into a
# venv there; write /etc/slurm/slurm.conf (one node: this machine's CPUs and memory from `slurmd -C`, one
# partition, proctrack/linuxproc, no cgroups, no accounting); start munged, slurmctld and slurmd; run
# Snakemake with the SLURM profile; stop what it started and remove the slurm.conf it wrote (trap on EXIT).
# Then it compares the `ours` and `status` columns, row by row, with REFERENCE_SCORECARD (a local run of
# the same commit and config); without one it makes it: the reduced workflow at -j1 in a second clone.
#
# Job status: sacct needs slurmdbd (and that a MySQL/MariaDB database); without accounting it answers
# "Slurm accounting storage is disabled". The plugin is told to use squeue (--slurm-status-command
# squeue), which sees finished jobs for MinJobAge (300 s here) after their end; the plugin falls back to
# sacct when MinJobAge is under three status intervals. Why /etc/slurm/slurm.conf and not SLURM_CONF: the
# plugin's job step drops SLURM_* variables before its inner srun, which then finds no configuration.
#
# Environment: WORK (work folder, default a new /tmp/slurm_local.XXXXXX), VENV (an existing venv to use
# instead of a new one; the plugin is installed into it when missing), KEEP=1 (leave the work folder).
# Runs as root (apt-get, the daemons). Processes run under nice -n 10; SLURM runs at most as many jobs at
# once as the node has CPUs (each job asks for its rule's threads).
set -euo pipefail

REPO=$(cd "$(dirname "$0")/.." && pwd)
REFERENCE=${1:-}
WORK=${WORK:-$(mktemp -d /tmp/slurm_local.XXXXXX)}
MARK="# written by benchmarks/slurm_local.sh"
CONF=/etc/slurm/slurm.conf
STATE="$WORK/slurm"
STARTED_MUNGE=0
WROTE_CONF=0

log() { echo "[slurm_local $(date -u +%H:%M:%S)] $*" >&2; }

stop_pidfile() {  # stop the daemon whose pid is in $1 (if it is still running), wait up to 30 s
    local pid
    [ -f "$1" ] || return 0
    pid=$(cat "$1" 2>/dev/null || true)
    [ -n "$pid" ] && kill -0 "$pid" 2>/dev/null || return 0
    kill "$pid" 2>/dev/null || true
    for _ in $(seq 30); do kill -0 "$pid" 2>/dev/null || return 0; sleep 1; done
    kill -9 "$pid" 2>/dev/null || true
}

cleanup() {
    local rc=$?
    set +e
    if [ -f "$STATE/slurmctld.pid" ]; then
        scancel --user="$(id -un)" 2>/dev/null   # every job of this private cluster is ours
        sleep 2
    fi
    stop_pidfile "$STATE/slurmd.pid"
    stop_pidfile "$STATE/slurmctld.pid"
    [ "$STARTED_MUNGE" = 1 ] && stop_pidfile /run/munge/munged.pid
    [ "$WROTE_CONF" = 1 ] && rm -f "$CONF"
    if [ "${KEEP:-0}" != 1 ] && [ $rc -eq 0 ]; then rm -rf "$WORK"; else log "work folder kept: $WORK"; fi
    exit $rc
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# --- install ------------------------------------------------------------------------------------------
if ! command -v slurmctld >/dev/null || ! command -v slurmd >/dev/null || ! command -v squeue >/dev/null \
        || ! command -v munged >/dev/null; then
    log "installing slurmctld slurmd slurm-client munge"
    apt-get update -q >/dev/null
    DEBIAN_FRONTEND=noninteractive apt-get install -y -q slurmctld slurmd slurm-client munge >/dev/null
fi

log "cloning $REPO into $WORK/repo"
git clone -q "$REPO" "$WORK/repo"
RUN="$WORK/repo"
if [ -z "${VENV:-}" ]; then
    VENV="$WORK/venv"
    log "installing the project with the slurm extra into $VENV"
    python3 -m venv "$VENV"
    nice -n 10 "$VENV/bin/pip" install -q -e "$RUN[slurm]"
elif ! "$VENV/bin/python" -c "import snakemake_executor_plugin_slurm" 2>/dev/null; then
    nice -n 10 "$VENV/bin/pip" install -q "snakemake-executor-plugin-slurm>=2.6,<3"
fi
export PYTHONPATH="$RUN${PYTHONPATH:+:$PYTHONPATH}"   # dem from the clone, whichever venv
export NUMBA_CACHE_DIR="$WORK/numba_cache"

# --- configure and start SLURM ---------------------------------------------------------------------
if [ -e "$CONF" ] && ! grep -qF "$MARK" "$CONF"; then
    log "$CONF exists and was not written by this script: not touching a real cluster's configuration"
    exit 1
fi
if pgrep -x slurmctld >/dev/null || pgrep -x slurmd >/dev/null; then
    log "a slurmctld or slurmd is already running here; stop it first"
    exit 1
fi
mkdir -p "$STATE/ctld" "$STATE/spool"
NODE=$(hostname -s)
read -r CPUS MEMORY_MB < <(slurmd -C | sed -n 's/.*CPUs=\([0-9]*\).*RealMemory=\([0-9]*\).*/\1 \2/p')
cat > "$CONF" <<EOF
$MARK: a single-node cluster on this machine, removed when it ends
ClusterName=local
SlurmctldHost=$NODE(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
StateSaveLocation=$STATE/ctld
SlurmdSpoolDir=$STATE/spool
SlurmctldPidFile=$STATE/slurmctld.pid
SlurmdPidFile=$STATE/slurmd.pid
SlurmctldLogFile=$STATE/slurmctld.log
SlurmdLogFile=$STATE/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU_Memory
MinJobAge=300
ReturnToService=2
MpiDefault=none
NodeName=$NODE NodeAddr=127.0.0.1 CPUs=$CPUS RealMemory=$MEMORY_MB State=UNKNOWN
PartitionName=local Nodes=$NODE Default=YES MaxTime=INFINITE State=UP
EOF
WROTE_CONF=1
log "slurm.conf: node $NODE, $CPUS CPUs, $MEMORY_MB MB, partition local"

if ! munge -n 2>/dev/null | unmunge >/dev/null 2>&1; then
    mkdir -p /run/munge && chown munge:munge /run/munge && chmod 755 /run/munge
    runuser -u munge -- /usr/sbin/munged
    STARTED_MUNGE=1
    sleep 1
fi
munge -n | unmunge >/dev/null
nice -n 10 slurmctld
nice -n 10 slurmd        # jobs inherit the niceness of slurmd
for _ in $(seq 30); do
    sinfo -h -N -o %t 2>/dev/null | grep -q idle && break
    sleep 1
done
sinfo -h -N -o "%N %t %c CPUs %m MB" | grep -q idle || { log "the node did not come up"; sinfo -N >&2; exit 1; }
log "SLURM up: $(sinfo -h -N -o '%N %t %c CPUs %m MB')"

# --- the reduced workflow through the profile ------------------------------------------------------
cd "$RUN"
log "snakemake --workflow-profile workflow/profiles/slurm --configfile config/ci.yaml"
t0=$(date +%s)
set +e
nice -n 10 "$VENV/bin/snakemake" --workflow-profile workflow/profiles/slurm --configfile config/ci.yaml \
    --slurm-status-command squeue --slurm-init-seconds-before-status-checks 5 > "$WORK/snakemake.log" 2>&1
SM_RC=$?
set -e
t1=$(date +%s)
tail -n 5 "$WORK/snakemake.log" >&2
SUBMITTED=$(grep -c "has been submitted with SLURM jobid" "$WORK/snakemake.log" || true)
log "snakemake exit $SM_RC after $((t1 - t0)) s; $SUBMITTED SLURM jobs submitted; $(grep -E '^[0-9]+ of [0-9]+ steps' "$WORK/snakemake.log" | tail -n 1)"
grep -E "^Error in rule|failed, SLURM status" "$WORK/snakemake.log" >&2 || true
cp "$WORK/snakemake.log" "$STATE/slurmctld.log" "$STATE/slurmd.log" "$RUN/results/logs/" 2>/dev/null || true
[ "$SM_RC" -eq 0 ] || { log "the SLURM run failed: $WORK/snakemake.log"; exit 1; }

# --- the scorecard against a local run -----------------------------------------------------------
if [ -z "$REFERENCE" ]; then
    log "no reference scorecard given: the reduced workflow locally at -j1 in $WORK/local"
    git clone -q "$REPO" "$WORK/local"
    (cd "$WORK/local" && PYTHONPATH="$WORK/local" NUMBA_CACHE_DIR="$WORK/numba_cache_local" \
        nice -n 10 "$VENV/bin/snakemake" -j1 --configfile config/ci.yaml > "$WORK/local.log" 2>&1) \
        || { log "the local run failed: $WORK/local.log"; exit 1; }
    REFERENCE="$WORK/local/results/scorecard.csv"
fi
log "comparing $RUN/results/scorecard.csv with $REFERENCE"
"$VENV/bin/python" - "$RUN/results/scorecard.csv" "$REFERENCE" <<'PY'
import csv
import sys


def rows(path):
    with open(path, newline="") as f:
        return {r["id"]: (r["ours"], r["status"]) for r in csv.DictReader(f)}


slurm, local = rows(sys.argv[1]), rows(sys.argv[2])
diff = [(k, slurm.get(k), local.get(k)) for k in sorted(set(slurm) | set(local)) if slurm.get(k) != local.get(k)]
for k, a, b in diff:
    print(f"  {k}: SLURM {a}, local {b}")
print(f"{len(slurm)} rows; {len(diff)} differ in ours/status")
sys.exit(1 if diff else 0)
PY
log "the scorecards agree"
