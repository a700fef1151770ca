#!/usr/bin/env bash
# bench/step_blocks.sh: the wall time of each block of 1,000 steps of the paper's second soft pile
# driven from the end of the first one's run (scenarios/second_pile_from_state.yaml; its sample.bed is
# runs/flat_tip_soft/final.bed, so run scenarios/soft/flat_tip.yaml first, or give --bed): the deep,
# crushed bed of about 19,500 discs down to the fifth generation, where a step costs most. Each build
# runs SECONDS of wall time, one thread, one after the other, ROUNDS times (alternated, so that a
# machine's load falls on both alike); rows of series.csv are 1,000 steps apart.
#
#   bench/step_blocks.sh [--bin A] [--bin B ...] [--bed FINAL_BED] [--seconds 130] [--rounds 2] [-- --set ...]
set -euo pipefail
bins=() bed=runs/flat_tip_soft/final.bed seconds=130 rounds=2 extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --bin) bins+=("$2"); shift 2 ;;
    --bed) bed=$2; shift 2 ;;
    --seconds) seconds=$2; shift 2 ;;
    --rounds) rounds=$2; shift 2 ;;
    --) shift; extra=("$@"); break ;;
    *) echo "step_blocks: unknown option $1" >&2; exit 2 ;;
  esac
done
[ ${#bins[@]} -gt 0 ] || bins=(./build/crushbox)
[ -f "$bed" ] || { echo "step_blocks: $bed does not exist (run scenarios/soft/flat_tip.yaml first, or give --bed)" >&2; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "round,build,first_step,steps,wall_s"
for round in $(seq "$rounds"); do
  for bin in "${bins[@]}"; do
    rm -rf "$out/run"
    # stopped from outside after SECONDS: the rows written by then are the measurement
    OMP_NUM_THREADS=1 timeout "$seconds" "$bin" run scenarios/second_pile_from_state.yaml --out "$out/run" --quiet \
      --set sample.bed="$(realpath "$bed")" --set solver.threads=1 "${extra[@]}" > /dev/null 2>&1 || true
    # the first row comes after the bed is read: its wall_s is not a block's
    awk -F, -v round="$round" -v bin="$bin" '
      NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
      { s = $col["step"]; w = $col["wall_s"]; if (NR > 2) printf "%s,%s,%d,%d,%.2f\n", round, bin, ps, s - ps, w - pw; ps = s; pw = w }' "$out/run/series.csv"
  done
done
