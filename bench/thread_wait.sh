#!/usr/bin/env bash
# bench/thread_wait.sh: how the soft method's threads wait, beside a busy core. The quick scenario
# (scenarios/quick.yaml, pictures off) with every step on 2 threads (solver.threads 2,
# threads_from 1) under each OpenMP wait policy, and on one thread; each run at the priority of
# `--nice` so that it shares the cores evenly with what else runs, stopped after `--limit` seconds.
# With `--bed BED` (a soft paper bed, scenarios/paper_bed_soft.yaml) it drives the soft paper pile
# (scenarios/soft/flat_tip.yaml) 3 cm into BED instead: 6,500 discs, about 19,000 candidate pairs.
#
#   bench/thread_wait.sh [--policies "default passive"] [--limit 900] [--nice 10] [--bin BINARY] [--bed BED]
#
# "default" runs with OMP_WAIT_POLICY unset (crushbox then starts itself again with passive,
# src/main.cpp); "active" and "passive" set it. Prints one line per run: the policy, the wall time,
# and whether its crush_events.csv and particles_final.csv are the one-thread run's (they must be;
# `-` where either run did not finish).
# Start the busy core first (any long run); on an idle machine it measures what waiting costs there.
# Runs go to runs/bench_thread_wait/. Run from the repository root after `make build`.
set -euo pipefail
policies="default passive" limit=900 nice=10 bin=./build/crushbox bed=
while [ $# -gt 0 ]; do
  case "$1" in
    --policies) policies=$2; shift 2 ;;
    --limit) limit=$2; shift 2 ;;
    --nice) nice=$2; shift 2 ;;
    --bin) bin=$2; shift 2 ;;
    --bed) bed=$(realpath "$2"); shift 2 ;;
    *) echo "thread_wait: unknown option $1" >&2; exit 2 ;;
  esac
done
out=runs/bench_thread_wait
mkdir -p $out
quiet=(--quiet --set output.images=false --set output.vtk=false)
scenario=scenarios/quick.yaml
if [ -n "$bed" ]; then
  scenario=scenarios/soft/flat_tip.yaml
  quiet+=(--set "sample.bed=$bed" --set piles.0.depth=0.03)
fi
one() {   # name, env assignment, threads settings...
  local name=$1 env=$2; shift 2
  local start end status=0
  start=$(date +%s.%N)
  env $env timeout "$limit" nice -n "$nice" "$bin" run "$scenario" "${quiet[@]}" --out "$out/$name" "$@" || status=$?
  end=$(date +%s.%N)
  local same=-
  if [ "$name" != one_thread ] && [ $status -eq 0 ] && [ -f "$out/one_thread/particles_final.csv" ]; then
    if cmp -s "$out/$name/crush_events.csv" "$out/one_thread/crush_events.csv" &&
       cmp -s "$out/$name/particles_final.csv" "$out/one_thread/particles_final.csv"; then same=yes; else same=NO; fi
  fi
  if [ $status -eq 124 ]; then
    printf '%-10s not done after %s s (stopped)\n' "$name" "$limit"
  else
    printf '%-10s %7.1f s  exit %d  same files as one thread: %s\n' "$name" "$(echo "$end - $start" | bc)" $status $same
  fi
}
one one_thread "-u OMP_WAIT_POLICY" --set solver.threads=1
for p in $policies; do
  case $p in
    default) one default "-u OMP_WAIT_POLICY" --set solver.threads=2 --set solver.threads_from=1 ;;
    active|passive) one $p "OMP_WAIT_POLICY=$p" --set solver.threads=2 --set solver.threads_from=1 ;;
    *) echo "thread_wait: unknown policy $p (default, active, passive)" >&2; exit 2 ;;
  esac
done
