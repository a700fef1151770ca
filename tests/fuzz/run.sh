#!/usr/bin/env bash
# Runs each libFuzzer target of tests/fuzz/ for a fixed number of executions (no wall-time limit, so
# CI's log says the same amount of fuzzing every time), seeded from the project's files.
# usage: tests/fuzz/run.sh BUILD_DIR [RUNS_SCENARIO RUNS_BED RUNS_CHECKPOINT]
set -euo pipefail
cd "$(dirname "$0")/../.."
build=$1
runs_scenario=${2:-50000} runs_bed=${3:-400000} runs_checkpoint=${4:-400000}
work=$build/fuzz-corpus
mkdir -p "$work"/{scenario,bed,checkpoint} "$build/fuzz-findings"
# -timeout: an input that takes longer is a hang (a finding); findings go to fuzz-findings/
common=(-timeout=10 -rss_limit_mb=2048 -print_final_stats=1 "-artifact_prefix=$build/fuzz-findings/")
run() {
    local name=$1 runs=$2; shift 2
    echo "== $name: $runs executions"
    local start=$SECONDS
    "$build/$name" "${common[@]}" -runs="$runs" "$work/${name#fuzz_}" "$@" 2>&1 | grep -E "^(#[0-9]+ +DONE|Done|stat::number_of_executed_units|==[0-9]+==ERROR|SUMMARY)|deadly signal|Test unit written" || true
    local status=${PIPESTATUS[0]}
    echo "== $name: exit $status, $((SECONDS - start)) s"
    return "$status"
}
run fuzz_scenario "$runs_scenario" scenarios tests/bad tests/scenario/files
run fuzz_bed "$runs_bed" tests/fuzz/seeds/bed
run fuzz_checkpoint "$runs_checkpoint" tests/fuzz/seeds/checkpoint
