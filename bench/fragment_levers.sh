#!/usr/bin/env bash
# bench/fragment_levers.sh: what keeping fragments to the paper's fifth generation costs and
# changes, lever by lever (docs/breakage.md). The soft paper flat pile (scenarios/soft/flat_tip.yaml,
# the paper's dynamic drive: local damping 0.7, 0.5 m/s) driven DEPTH from each bed with:
#
#   cutoff0.9       fragments under 0.9 mm dropped, each fragment its own inertia, 2e-6 s (the soft
#                   paper set before fragments were kept)
#   gen5_reference  fragments to the fifth generation (min_fragment_radius 9e-5 m), each its own
#                   inertia, time_step auto (0.2 of the lightest disc's critical step): the reference
#   gen5_scaled     the same fragments, those under 0.9 mm moving with a 0.9 mm disc's inertia, 2e-6 s
#                   (the soft paper set now)
#   comminution     nothing under the fifth generation is made: discs under 0.54 mm do not break
#                   (min_crush_radius 5.4e-4 m, min_fragment_radius 0), scaled as gen5_scaled
#   gen5_multirate  the reference's fragments and inertia, in multi-rate levels (multirate_levels 6,
#                   docs/multirate.md), time_step auto: the heaviest disc's step, each lighter one at
#                   its own power-of-two fraction of it
#   gen5_multirate_2e-6  the same at the soft paper set's fixed 2e-6 s
#   gen5_multirate_judged  the same, each finer disc judged at its own sub-steps (breakage.judge_sub_steps)
#   gen5_multirate_by_contact  the same, each disc-disc contact at the level two discs' stiffness needs
#                   (solver.multirate_by_contact), not the stiffest contact any disc makes (a wall's)
#   gen5_multirate_safety_0.4  the same with solver.safety 0.4 (the others: 0.2): each disc's
#                   level from twice the step, so every fragment one level coarser
#   gen5_multirate_auto_0.4  the same at time_step auto (the heaviest disc's stable step at safety 0.4)
#                   and the pile at 0.5 m/s: the 3 mm discs at their own step, not the fixed 2e-6 s
#   gen5_multirate_4e-6_0.4  the same at a fixed 4e-6 s (0.2 of a 3 mm disc's critical step), 0.5 m/s
#   gen5_multirate_4e-6_0.2  4e-6 s at safety 0.2: the 3 mm discs' contacts with the pile on level 1
#                   (2e-6 s), their contacts with other discs at 4e-6 s
#   gen5_multirate_4e-6_0.1  4e-6 s at safety 0.1: the 3 mm discs on level 1 (2e-6 s), every disc at
#                   least as fine as at 2e-6 s and safety 0.2, the breakage pass and contact search
#                   every 4e-6 s
#
# One row per (bed, lever) in results.csv: the mean tip and total resistance over the last WINDOW,
# crushes, the highest generation, the particles at the end, the fines, the most deep overlaps in a
# step, steps, wall time and the time per cm of drive. Runs already there are skipped.
# The beds are box2d beds (scenarios/paper_bed.yaml); under the drive's local damping 0.7 their
# overlaps are damped as the drive starts, so they are not settled first (settle.max_time 0).
#
#   bench/fragment_levers.sh --beds "A.bed B.bed" [--levers "..."] [--depth 0.05] [--window 0.01]
#                            [--out runs/bench_fragment_levers] [--bin BINARY]
set -euo pipefail
beds="" levers="cutoff0.9 gen5_scaled comminution gen5_reference gen5_multirate gen5_multirate_2e-6 gen5_multirate_judged gen5_multirate_by_contact gen5_multirate_safety_0.4 gen5_multirate_auto_0.4 gen5_multirate_4e-6_0.4 gen5_multirate_4e-6_0.2 gen5_multirate_4e-6_0.1" depth=0.05 window=0.01
out=runs/bench_fragment_levers bin=./build/crushbox
while [ $# -gt 0 ]; do
  case "$1" in
    --beds) beds=$2; shift 2 ;;
    --levers) levers=$2; shift 2 ;;
    --depth) depth=$2; shift 2 ;;
    --window) window=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --bin) bin=$2; shift 2 ;;
    *) echo "fragment_levers: unknown option $1" >&2; exit 2 ;;
  esac
done
[ -n "$beds" ] || { echo "fragment_levers: --beds is required (paper beds: scenarios/paper_bed.yaml)" >&2; exit 2; }
mkdir -p "$out"
results=$out/results.csv
[ -f "$results" ] || echo "bed,lever,depth_m,window_m,tip_N,total_N,crushed,max_generation,particles_end,fines_kg,deep_overlaps_max,steps,wall_s,s_per_cm,machine" > "$results"
machine="$(nproc --all) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"

for bed in $beds; do
  for lever in $levers; do
    # every lever sets each of these keys, whatever the scenario file says (its safety, 0.4, too: the
    # levers before the last were measured at 0.2)
    safety=0.2
    one_rate=(--set solver.multirate_levels=0 --set breakage.judge_sub_steps=false)
    multi_rate=(--set solver.multirate_levels=6 --set solver.min_inertial_radius=0 --set breakage.min_fragment_radius=9e-5
                --set solver.multirate_by_contact=false)
    # the soft paper set's levers: multi-rate, judged at sub-steps, each contact at its own level
    by_contact=("${multi_rate[@]}" --set breakage.judge_sub_steps=true --set solver.multirate_by_contact=true)
    # the pile at the paper's 0.5 m/s whatever the step (for a step other than 2e-6 s)
    at_paper_speed=(--set piles.0.advance_per_step=0 --set piles.0.speed=0.5)
    case "$lever" in
      cutoff0.9) extra=("${one_rate[@]}" --set breakage.min_fragment_radius=9e-4 --set solver.min_inertial_radius=0) ;;
      gen5_reference) extra=("${one_rate[@]}" --set breakage.min_fragment_radius=9e-5 --set solver.min_inertial_radius=0
                             --set solver.time_step=auto "${at_paper_speed[@]}") ;;
      gen5_scaled) extra=("${one_rate[@]}" --set breakage.min_fragment_radius=9e-5 --set solver.min_inertial_radius=9e-4) ;;
      comminution) extra=("${one_rate[@]}" --set breakage.min_fragment_radius=0 --set breakage.min_crush_radius=5.4e-4
                          --set solver.min_inertial_radius=9e-4) ;;
      gen5_multirate) extra=("${multi_rate[@]}" --set breakage.judge_sub_steps=false --set solver.time_step=auto "${at_paper_speed[@]}") ;;
      gen5_multirate_2e-6) extra=("${multi_rate[@]}" --set breakage.judge_sub_steps=false) ;;
      gen5_multirate_judged) extra=("${multi_rate[@]}" --set breakage.judge_sub_steps=true) ;;
      gen5_multirate_by_contact) extra=("${by_contact[@]}") ;;
      gen5_multirate_safety_0.4) extra=("${by_contact[@]}") safety=0.4 ;;
      gen5_multirate_4e-6_0.4) extra=("${by_contact[@]}" --set solver.time_step=4e-6 "${at_paper_speed[@]}") safety=0.4 ;;
      gen5_multirate_4e-6_0.2) extra=("${by_contact[@]}" --set solver.time_step=4e-6 "${at_paper_speed[@]}") ;;
      gen5_multirate_4e-6_0.1) extra=("${by_contact[@]}" --set solver.time_step=4e-6 "${at_paper_speed[@]}") safety=0.1 ;;
      gen5_multirate_auto_0.4) extra=("${by_contact[@]}" --set solver.time_step=auto "${at_paper_speed[@]}") safety=0.4 ;;
      *) echo "fragment_levers: unknown lever $lever" >&2; exit 2 ;;
    esac
    extra+=(--set solver.safety=$safety)
    key="$(basename "$bed"),$lever,"
    if grep -q "^$key" "$results"; then continue; fi
    run=$out/$(basename "$bed" .bed)_$lever
    echo "fragment_levers: $key$(date +%H:%M:%S)"
    rm -rf "$run"
    "$bin" run scenarios/soft/flat_tip.yaml --quiet --out "$run" --set sample.bed="$(realpath "$bed")" \
      --set piles.0.depth="$depth" --set solver.threads=1 --set output.final_average="$window" \
      --set output.series_every=0.0005 --set preparation.settle.max_time=0 --set output.images=false --set output.vtk=false --set output.frames_at=[] \
      "${extra[@]}" || continue
    python3 - "$run" "$key" "$window" "$depth" "$machine" >> "$results" <<'PY'
import sys
run, key, window, depth, machine = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4]), sys.argv[5]
s = {}
for line in open(run + "/summary.yaml"):
    k, _, v = line.strip().lstrip("- ").partition(": ")
    if k not in s: s[k] = v
wall = float(s["wall_s"])
print(f"{key}{depth:g},{window:g},{float(s['final_tip_N']):.6g},{float(s['final_total_N']):.6g},{s['crushed']},"
      f"{s['max_generation']},{s['particles_end']},{float(s['fines_kg']):.4g},{s['deep_overlaps_max']},{s['steps']},"
      f"{wall:.1f},{wall / (depth * 100):.2f},\"{machine}\"")
PY
  done
done
echo "fragment_levers: rows in $results"
