#!/usr/bin/env bash
# bench/pile_speed.sh: the soft flat paper drive (scenarios/soft/flat_tip.yaml, 45 cm from the soft
# paper bed) at several pile advances per step, one run each on one thread, and how far each lies
# from the first (the paper's 1e-6 m per step): wall time, crushes, and the resistance at 45 cm.
#
#   bench/pile_speed.sh [--advances "1e-6 2e-6 4e-6"] [--scenario FILE] [--bin BINARY] [-- --set KEY=VALUE ...]
#
# Per advance: the pile speed (advance / time step), steps, wall_s of summary.yaml, crushes, the total
# and tip resistance (summary.yaml's final_*, the mean over output.final_average) with the standard
# error of the series rows in that window, and each as a change from the first advance's run.
# Runs go to runs/bench_pile_speed/. Run from the repository root after `make build`; the bed is made
# first when missing (scenarios/paper_bed_soft.yaml).
set -euo pipefail
advances="1e-6 2e-6 4e-6" scenario=scenarios/soft/flat_tip.yaml bin=./build/crushbox
while [ $# -gt 0 ]; do
  case "$1" in
    --advances) advances=$2; shift 2 ;;
    --scenario) scenario=$2; shift 2 ;;
    --bin) bin=$2; shift 2 ;;
    --) shift; break ;;
    *) echo "pile_speed: unknown option $1" >&2; exit 2 ;;
  esac
done
extra=("$@")
[ "$scenario" != scenarios/soft/flat_tip.yaml ] || [ -f scenarios/beds/paper_soft.bed ] ||
  $bin run scenarios/paper_bed_soft.yaml --quiet
name=$(basename "$scenario" .yaml)
dirs=()
for a in $advances; do
  out=runs/bench_pile_speed/${name}_$a
  $bin run "$scenario" --quiet --out "$out" --set piles.0.advance_per_step="$a" --set solver.threads=1 \
    --set output.images=false --set output.vtk=false --set output.frames_at=[] "${extra[@]}"
  dirs+=("$out")
done
echo "pile_speed: $scenario, $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
python3 - "${dirs[@]}" <<'PY'
import csv, math, sys

def summary(run):
    """the flat keys of summary.yaml that this bench reads (crushbox writes them one per line)"""
    out = {}
    for line in open(run + "/summary.yaml"):
        key, _, value = line.strip().lstrip("- ").partition(": ")
        if key in ("final_tip_N", "final_total_N", "crushed", "steps", "wall_s", "time_step_s", "depth_m") and key not in out:
            out[key] = float(value)
    return out

def window_se(run, depth, window, column):
    rows = [float(r[column]) for r in csv.DictReader(open(run + "/series.csv")) if float(r["depth_m"]) >= depth - window - 1e-9]
    mean = sum(rows) / len(rows)
    var = sum((x - mean) ** 2 for x in rows) / (len(rows) - 1)
    return math.sqrt(var / len(rows))

def final_average(run):
    for line in open(run + "/run.yaml"):
        if line.strip().startswith("final_average:"):
            return float(line.split(":")[1])
    return 0.03

runs = []
for run in sys.argv[1:]:
    s = summary(run)
    w = final_average(run)
    adv = float(run.rsplit("_", 1)[1])
    runs.append(dict(adv=adv, speed=adv / s["time_step_s"], steps=s["steps"], wall=s["wall_s"], crushed=s["crushed"],
                     total=s["final_total_N"], total_se=window_se(run, s["depth_m"], w, "total_N"),
                     tip=s["final_tip_N"], tip_se=window_se(run, s["depth_m"], w, "tip_N")))
base = runs[0]
print("%-9s %6s %8s %8s %8s %18s %18s %9s %9s %9s" % ("advance", "m/s", "steps", "wall_s", "crushed", "total_N (+- se)",
      "tip_N (+- se)", "d crushed", "d total", "d tip"))
for r in runs:
    print("%-9g %6.2f %8d %8.1f %8d %10.0f +- %4.0f %10.0f +- %4.0f %8.1f%% %8.1f%% %8.1f%%" % (
        r["adv"], r["speed"], r["steps"], r["wall"], r["crushed"], r["total"], r["total_se"], r["tip"], r["tip_se"],
        100 * (r["crushed"] / base["crushed"] - 1), 100 * (r["total"] / base["total"] - 1), 100 * (r["tip"] / base["tip"] - 1)))
PY
