#!/usr/bin/env bash
# bench/drive_speed.sh: the speed of a paper drive, both methods (the goal: 45 cm in 3 minutes).
#
# Drives the flat paper pile (box2d: scenarios/flat_tip.yaml; soft: scenarios/soft/flat_tip.yaml, each
# method's shipped settings) from the method's paper bed to TO m and times the
# segment FROM..TO, where crushing is under way, from the wall_s column of series.csv; prints per
# method: wall time per cm, particle-steps per second over the segment, the stage profile of
# summary.yaml (whole run), and the time 45 cm would take at the segment's pace.
#
#   bench/drive_speed.sh [--from 0.02] [--to 0.05] [--methods "box2d soft"] [--label NAME] [--bin BINARY] [-- --set KEY=VALUE ...]
#
# Beds: scenarios/beds/paper.bed (box2d) and paper_soft.bed (soft) are made first when missing
# (scenarios/paper_bed.yaml, paper_bed_soft.yaml). Run from the repository root after `make build`.
set -euo pipefail
from=0.02 to=0.05 methods="box2d soft" label="" bin=./build/crushbox
while [ $# -gt 0 ]; do
  case "$1" in
    --from) from=$2; shift 2 ;;
    --to) to=$2; shift 2 ;;
    --methods) methods=$2; shift 2 ;;
    --label) label=$2; shift 2 ;;
    --bin) bin=$2; shift 2 ;;
    --) shift; break ;;
    *) echo "drive_speed: unknown option $1" >&2; exit 2 ;;
  esac
done
extra=("$@")

[ -f scenarios/beds/paper.bed ] || $bin run scenarios/paper_bed.yaml --quiet
[ -f scenarios/beds/paper_soft.bed ] || $bin run scenarios/paper_bed_soft.yaml --quiet

echo "drive_speed: flat pile, $from..$to m, $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')${label:+, $label}"
printf "%-6s %10s %12s %14s %12s %10s  %s\n" method "s per cm" "steps/s" "particle-st/s" "45 cm (s)" particles "profile (solve gather break, s)"
for m in $methods; do
  scenario=scenarios/flat_tip.yaml; [ "$m" = soft ] && scenario=scenarios/soft/flat_tip.yaml
  out=runs/bench_drive_speed/$m${label:+_$label}
  $bin run $scenario --quiet --out "$out" \
    --set piles.0.depth=$to --set output.images=false --set output.vtk=false --set output.frames_at=[] "${extra[@]}"
  awk -F, -v from="$from" -v to="$to" -v m="$m" -v summary="$out/summary.yaml" '
    NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    { d = $c["depth_m"]; if (!started && d >= from) { started = 1; w0 = $c["wall_s"]; s0 = $c["step"]; d0 = d }
      if (started) { w1 = $c["wall_s"]; s1 = $c["step"]; d1 = d; np += $c["particles"]; n++ } }
    END {
      while ((getline line < summary) > 0) if (line ~ /^profile_s:/) { gsub(/profile_s: |[{}]|solve: |gather: |break: /, "", line); prof = line }
      cm = (d1 - d0) * 100; wall = w1 - w0; steps = s1 - s0
      printf "%-6s %10.2f %12.0f %14.3g %12.0f %10.0f  %s\n", m, wall / cm, steps / wall, steps * (np / n) / wall, 45 * wall / cm, np / n, prof }' "$out/series.csv"
done
