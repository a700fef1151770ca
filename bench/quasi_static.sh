#!/usr/bin/env bash
# bench/quasi_static.sh: the flat paper pile driven from a bed at several speeds, to find where its
# resistance stops changing with speed (docs/pile-speed.md). One run per (bed, method, damping,
# speed) to DEPTH; per run one row of results.csv: the mean tip and total resistance over the last
# WINDOW of the drive with the standard error of its series rows, the crushes, the inertial number
# and the wall time. Runs already in results.csv are skipped, so the bench can be stopped and
# started again, and rows from several machines appended.
#
#   bench/quasi_static.sh --beds "A.bed B.bed" [--methods "soft box2d"] [--speeds "0.5 0.2 0.1"]
#                         [--dampings "local0.7 local0.3 dashpot"] [--depth 0.03] [--window 0.01]
#                         [--out runs/bench_quasi_static] [--bin BINARY]
#
# dampings: localX is PFC's local damping X (solver.damping, soft only); dashpot is local damping 0
# with a normal dashpot of 0.2 of critical (solver.viscous_damping, the law the LAMMPS bench
# matches). box2d has neither: its rows say "box2d". Scenarios: scenarios/flat_tip.yaml (box2d, at a
# fixed 1.25e-5 s step and 8/3 iterations) and scenarios/soft/flat_tip.yaml (soft, its fixed 2e-6 s step), the pile at
# piles.0.speed; soft's fragments pinned at 0.9 mm and up (below). Run from the repository root after
# `make build`.
set -euo pipefail
beds="" methods="soft box2d" speeds="1 0.5 0.2 0.1 0.05 0.02" dampings="local0.7 dashpot" depth=0.03 window=0.01
out=runs/bench_quasi_static bin=./build/crushbox
while [ $# -gt 0 ]; do
  case "$1" in
    --beds) beds=$2; shift 2 ;;
    --methods) methods=$2; shift 2 ;;
    --speeds) speeds=$2; shift 2 ;;
    --dampings) dampings=$2; shift 2 ;;
    --depth) depth=$2; shift 2 ;;
    --window) window=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --bin) bin=$2; shift 2 ;;
    *) echo "quasi_static: unknown option $1" >&2; exit 2 ;;
  esac
done
[ -n "$beds" ] || { echo "quasi_static: --beds is required (paper beds: scenarios/paper_bed.yaml)" >&2; exit 2; }
mkdir -p "$out"
results=$out/results.csv
[ -f "$results" ] || echo "bed,method,damping,speed_m_s,depth_m,window_m,tip_N,tip_se_N,total_N,total_se_N,crushed,inertial_number,steps,wall_s,machine" > "$results"
machine="$(nproc --all) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"

for bed in $beds; do
  for method in $methods; do
    scenario=scenarios/flat_tip.yaml; [ "$method" = soft ] && scenario=scenarios/soft/flat_tip.yaml
    for damping in $dampings; do
      extra=()
      case "$method/$damping" in
        soft/local*) extra=(--set solver.damping="${damping#local}" --set solver.viscous_damping=0) ;;
        soft/dashpot) extra=(--set solver.damping=0 --set solver.viscous_damping=0.2) ;;
        # box2d: the chart's rows' step and iterations, whatever the scenario file says now
        box2d/*) damping=box2d; extra=(--set solver.time_step=1.25e-5 --set solver.velocity_iterations=8 --set solver.position_iterations=3) ;;
      esac
      # soft: the fragments and stepping of the chart's rows, whatever the scenario file says now (0.9 mm
      # and up, each with its own inertia, one rate; the paper scenarios have since kept them to the fifth
      # generation, in multi-rate levels)
      case "$method" in
        soft) extra+=(--set breakage.min_fragment_radius=9e-4 --set solver.min_inertial_radius=0
                      --set solver.multirate_levels=0 --set breakage.judge_sub_steps=false --set solver.safety=0.2) ;;
      esac
      for speed in $speeds; do
        key="$(basename "$bed"),$method,$damping,$speed,"
        if grep -q "^$key" "$results"; then continue; fi
        run=$out/$(basename "$bed" .bed)_${method}_${damping}_$speed
        echo "quasi_static: $key$(date +%H:%M:%S)"
        rm -rf "$run"
        "$bin" run "$scenario" --quiet --out "$run" --set sample.bed="$(realpath "$bed")" --set piles.0.depth="$depth" \
          --set piles.0.advance_per_step=0 --set piles.0.speed="$speed" --set solver.threads=1 \
          --set output.final_average="$window" --set output.series_every=0.0005 \
          --set output.images=false --set output.vtk=false --set output.frames_at=[] "${extra[@]}" || continue
        python3 - "$run" "$key" "$window" "$machine" >> "$results" <<'PY'
import csv, math, sys
run, key, window, machine = sys.argv[1], sys.argv[2], float(sys.argv[3]), sys.argv[4]
s = {}
for line in open(run + "/summary.yaml"):
    k, _, v = line.strip().lstrip("- ").partition(": ")
    if k not in s: s[k] = v
rows = list(csv.DictReader(open(run + "/series.csv")))
depth = float(s["depth_m"])
def mean_se(column):
    xs = [float(r[column]) for r in rows if float(r["depth_m"]) > depth - window + 1e-9]
    m = sum(xs) / len(xs)
    se = math.sqrt(sum((x - m) ** 2 for x in xs) / (len(xs) - 1) / len(xs)) if len(xs) > 1 else float("nan")
    return m, se
tip, tip_se = mean_se("tip_N")
total, total_se = mean_se("total_N")
print(f"{key}{depth:.6g},{window:g},{tip:.6g},{tip_se:.3g},{total:.6g},{total_se:.3g},{s['crushed']},"
      f"{s['inertial_number']},{s['steps']},{float(s['wall_s']):.1f},\"{machine}\"")
PY
      done
    done
  done
done
echo "quasi_static: rows in $results"
