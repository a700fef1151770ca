#!/usr/bin/env bash
# Integration test of `crushbox sweep --slurm` against a real Slurm, not a mock: installs Debian's
# slurm-wlm and munge when missing, starts munged, slurmctld and slurmd for a one-node cluster on
# localhost (configuration, state, spool, logs and munge key in a temporary folder), submits the sweep
# tests/scenario/files/tiny_sweep.yaml (2 bed runs, then 4 drives that depend on them), waits for the
# jobs, gathers, checks the table, and stops the daemons it started.
#   bash tests/slurm/test_slurm.sh [path/to/crushbox]     (make test-slurm builds first)
# Needs root (or sudo) for apt-get and to run the Slurm daemons as SlurmUser=root.
set -euo pipefail

root=$(cd "$(dirname "$0")/../.." && pwd)
crushbox=$(realpath "${1:-$root/build/crushbox}")
timeout_s=${SLURM_TEST_TIMEOUT:-300}   # for the jobs to end
SUDO=$([ "$(id -u)" = 0 ] || echo sudo)
say() { echo "test-slurm: $*"; }
fail() { echo "test-slurm: FAILED: $*" >&2; exit 1; }

[ -x "$crushbox" ] || fail "no crushbox binary at $crushbox (build first: make build)"

# the packages (Debian 12: slurm-wlm 22.05, munge 0.5.15)
if ! command -v slurmctld >/dev/null || ! command -v slurmd >/dev/null || ! command -v sbatch >/dev/null ||
   ! command -v munged >/dev/null; then
    say "installing slurm-wlm and munge"
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends slurm-wlm munge >/dev/null
fi
munged=$(command -v munged || echo /usr/sbin/munged)

# everything of this cluster lives here; daemons are stopped and the folder removed on exit
tmp=$(mktemp -d /tmp/crushbox-slurm.XXXXXX)
chmod 700 "$tmp"
mkdir -p "$tmp/state" "$tmp/spool" "$tmp/munge"
pids=()
cleanup() {
    local status=$?
    [ -f "$tmp/slurm.conf" ] && SLURM_CONF="$tmp/slurm.conf" scancel --quiet --user="$(id -un)" 2>/dev/null || true
    for ((i = ${#pids[@]} - 1; i >= 0; i--)); do $SUDO kill "${pids[i]}" 2>/dev/null || true; done
    for pid in "${pids[@]}"; do
        for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    done
    if [ "$status" != 0 ]; then
        for log in slurmctld.log slurmd.log munged.log; do
            [ -f "$tmp/$log" ] && { echo "--- $log (last lines)"; tail -n 15 "$tmp/$log"; }
        done
        for f in "$tmp"/sweep/slurm/*.out; do [ -f "$f" ] && { echo "--- $f"; tail -n 5 "$f"; }; done
    fi
    $SUDO rm -rf "$tmp"
    exit "$status"
}
trap cleanup EXIT INT TERM

# munge with its own key and socket, so that a munged of the machine (if any) is left alone
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$tmp/munge/munge.key"
$SUDO "$munged" --foreground --force --key-file="$tmp/munge/munge.key" --socket="$tmp/munge/munge.socket" \
    --pid-file="$tmp/munge/munged.pid" --seed-file="$tmp/munge/munged.seed" > "$tmp/munged.log" 2>&1 &
pids+=($!)

# free ports, so that another Slurm on the machine is left alone
port=$(( 20000 + RANDOM % 20000 ))
cat > "$tmp/slurm.conf" <<CONF
ClusterName=crushboxtest
SlurmctldHost=localhost
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$tmp/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
SlurmdParameters=config_overrides
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
NodeName=localhost CPUs=2 State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$tmp/slurm.conf"
for _ in $(seq 50); do [ -S "$tmp/munge/munge.socket" ] && break; sleep 0.1; done
[ -S "$tmp/munge/munge.socket" ] || fail "munged did not start"

$SUDO env SLURM_CONF="$SLURM_CONF" slurmctld -D -i >/dev/null 2>&1 &
pids+=($!)
$SUDO env SLURM_CONF="$SLURM_CONF" slurmd -D >/dev/null 2>&1 &
pids+=($!)
say "waiting for the node"
state=
for _ in $(seq 120); do
    state=$(sinfo -h -n localhost -o %T 2>/dev/null || true)
    [ "$state" = idle ] && break
    sleep 0.5
done
[ "$state" = idle ] || fail "the node is '$state', not idle, after 60 s"

# the sweep, submitted
sweep="$tmp/sweep"
submitted=$("$crushbox" sweep "$root/tests/scenario/files/tiny_sweep.yaml" --out "$sweep" --slurm --slurm-option=--time=10)
echo "$submitted"
bed_job=$(sed -n 's/^bed job \([0-9]*\):.*/\1/p' <<< "$submitted")
runs_job=$(sed -n 's/^runs job \([0-9]*\):.*/\1/p' <<< "$submitted")
gather_job=$(sed -n 's/^gather job \([0-9]*\):.*/\1/p' <<< "$submitted")
[ -n "$bed_job" ] && [ -n "$runs_job" ] && [ -n "$gather_job" ] || fail "no job ids in: $submitted"
grep -q "^#SBATCH --array=0-1$" "$sweep/bed.sbatch" || fail "bed.sbatch is not an array of 2"
grep -q "^#SBATCH --array=0-3$" "$sweep/runs.sbatch" || fail "runs.sbatch is not an array of 4"
grep -q "^#SBATCH --time=10$" "$sweep/runs.sbatch" || fail "--slurm-option did not reach runs.sbatch"
job=$(scontrol show job "$runs_job" | head -n 20)
if grep -q "JobState=PENDING" <<< "$job"; then
    grep -q "Dependency=afterok:${bed_job}" <<< "$job" || fail "the drives do not depend on job $bed_job: $job"
fi

say "waiting for jobs $bed_job $runs_job $gather_job"
for ((waited = 0; ; waited += 2)); do
    left=$(squeue -h -j "$bed_job,$runs_job,$gather_job" -o %i 2>/dev/null | wc -l)
    [ "$left" = 0 ] && break
    [ "$waited" -lt "$timeout_s" ] || fail "jobs still queued or running after $timeout_s s: $(squeue -h)"
    sleep 2
done
say "the jobs ended after about $waited s"

# the gather job's tables; then gather again here, as a user would
[ -f "$sweep/groups.csv" ] || fail "the gather job wrote no groups.csv"
"$crushbox" gather "$sweep" --quiet

# sweep.csv: 4 rows, exit status 0, each final_total_N that of its run's summary.yaml
# (the folder, in quotes, holds commas: dropped before splitting)
header=$(head -n 1 "$sweep/sweep.csv" | sed 's/^index,folder,/index,/')
column() { tr ',' '\n' <<< "$header" | grep -n -x "$1" | cut -d: -f1; }
status_col=$(column exit_status)
total_col=$(column final_total_N)
[ -n "$status_col" ] && [ -n "$total_col" ] || fail "sweep.csv lacks exit_status or final_total_N: $header"
rows=0
while IFS= read -r line; do
    folder=$(sed -E 's/^[0-9]+,"([^"]*)",.*/\1/' <<< "$line")
    cells=$(sed -E 's/^([0-9]+),"[^"]*",/\1,/' <<< "$line")
    status=$(cut -d, -f"$status_col" <<< "$cells")
    total=$(cut -d, -f"$total_col" <<< "$cells")
    [ "$status" = 0 ] || fail "run $folder: exit status '$status'"
    [ "$(cat "$sweep/$folder/exit_status")" = 0 ] || fail "run $folder: its exit_status file"
    expected=$(grep -m1 'final_total_N:' "$sweep/$folder/summary.yaml" | awk '{print $2}')
    [ -n "$total" ] && [ "$total" = "$expected" ] || fail "run $folder: final_total_N '$total' in sweep.csv, '$expected' in summary.yaml"
    rows=$((rows + 1))
done < <(tail -n +2 "$sweep/sweep.csv")
[ "$rows" = 4 ] || fail "sweep.csv has $rows rows, not 4"
# each job ran its own grid point: the resolved scenario of its run.yaml (not the command line in
# its comment) holds its seed, its shape and its seed's bed; each bed job made its own bed
resolved() { grep -v '^#' "$1"; }
for dir in "$sweep"/seed=*; do
    folder=$(basename "$dir")
    seed=${folder#seed=}; seed=${seed%%,*}
    shape=${folder##*piles.0.shape=}
    resolved "$dir/run.yaml" | grep -qx "seed: $seed" || fail "run $folder: run.yaml does not resolve seed: $seed"
    resolved "$dir/run.yaml" | grep -qx "    shape: \"$shape\"" || fail "run $folder: run.yaml does not resolve shape: $shape"
    resolved "$dir/run.yaml" | grep -q "^  bed: \".*/beds/seed=$seed/bed.bed\"$" || fail "run $folder: run.yaml does not name the bed of seed $seed"
done
for seed in 1 2; do
    resolved "$sweep/beds/seed=$seed/run.yaml" | grep -qx "seed: $seed" || fail "bed of seed $seed: run.yaml does not resolve seed: $seed"
done
cmp -s "$sweep/beds/seed=1/bed.bed" "$sweep/beds/seed=2/bed.bed" && fail "the beds of seeds 1 and 2 are the same file"
# the drives started after the beds were written (afterok)
newest_bed=$(stat -c %.9Y "$sweep"/beds/*/bed.bed | sort -g | tail -n 1)
oldest_drive=$(stat -c %.9Y "$sweep"/seed=*/run.yaml | sort -g | head -n 1)
awk -v b="$newest_bed" -v d="$oldest_drive" 'BEGIN { exit !(b <= d) }' || fail "a drive started before the last bed was written"
grep -q '^flat,final_total_N,2,' "$sweep/groups.csv" || fail "groups.csv has no flat final_total_N group of 2"
grep -q '^triangular,final_total_N,2,' "$sweep/groups.csv" || fail "groups.csv has no triangular final_total_N group of 2"
[ -s "$sweep/charts/final_total_N.png" ] || fail "no chart"
say "passed: 2 beds and 4 drives on Slurm, each with its own grid values, tables consistent with the runs"
