#!/usr/bin/env bash
# Does a longer breakage.load_window converge better? The speed/accuracy chart's box2d reference
# check (docs/speed-accuracy.md) for one window: its reference (1.5625e-6 s, 30/10 iterations) and
# refined (7.8125e-7 s) settings on the chart's 3 box2d beds (bench/results/beds/, made by
# build/speed_accuracy), then the refined run's change against the beds' spread, as the chart gives it.
# A third run per bed at the reference's step with the pile 1 micrometre to the side gives the change
# that no refinement removes: a drive through crushing grains is chaotic, so any change to a run (a
# step, or a micrometre) moves its crushes and resistance by about this much, bed by bed.
#
#   bash bench/load_window_check.sh LOAD_WINDOW [BINARY]     (about 15 minutes on one core)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
lw=$1
bin=${2:-$root/build/crushbox}
out=$root/bench/results/load_window_$lw
# the pile's axis in bench/reference.yaml, and 1 micrometre to its right
x_shifted=$(awk '/^ +x:/ { printf "%.9g", $2 + 1e-6; exit }' "$root/bench/reference.yaml")
for seed in 1 2 3; do
    bed=$root/bench/results/beds/box2d_seed$seed.bed
    [ -f "$bed" ] || { echo "no $bed: run build/speed_accuracy first (it makes the beds)" >&2; exit 2; }
    for case in 1.5625e-06 7.8125e-07 1.5625e-06_shifted; do
        dt=${case%_shifted} moved=()
        [ "$case" = "$dt" ] || moved=(--set piles.0.x="$x_shifted")
        run=$out/dt${case}_seed$seed
        [ -f "$run/summary.yaml" ] && continue
        "$bin" run "$root/bench/reference.yaml" --out "$run" --quiet --set solver.method=box2d --set solver.time_step=$dt \
            --set piles.0.advance_per_step=$dt --set breakage.every=1 --set breakage.load_window=$lw \
            --set solver.velocity_iterations=30 --set solver.position_iterations=10 --set solver.continuous=false \
            --set sample.bed="$bed" "${moved[@]}"
    done
done
python3 - "$out" "$lw" <<'PY'
import re, statistics as st, sys
out, lw = sys.argv[1], sys.argv[2]
def figure(seed, dt, key):
    text = open(f"{out}/dt{dt}_seed{seed}/summary.yaml").read()
    return float(re.search(r"\n\s+" + key + r": ([-0-9.e+]+)", text).group(1))
for key in ("crushed", "final_total_N"):
    ref = [figure(s, "1.5625e-06", key) for s in (1, 2, 3)]
    fine = [figure(s, "7.8125e-07", key) for s in (1, 2, 3)]
    shifted = [figure(s, "1.5625e-06_shifted", key) for s in (1, 2, 3)]
    change = st.mean(abs(f - r) / abs(r) for r, f in zip(ref, fine))
    chaos = st.mean(abs(f - r) / abs(r) for r, f in zip(ref, shifted))
    print(f"load_window {lw} {key}: reference {ref}, refined {fine}: change {100 * change:.1f} %, "
          f"bed-to-bed spread {100 * st.stdev(ref) / st.mean(ref):.1f} %; "
          f"pile 1 micrometre over {shifted}: change {100 * chaos:.1f} %")
PY
