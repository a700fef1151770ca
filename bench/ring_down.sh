#!/usr/bin/env bash
# How fast a quasi-statically driven bed comes to rest once its pile stops (docs/limitations.md, "The
# bed rings"): from a finished drive's final.bed, a probe pile 1 cm wide travels 10 cm through the air
# at the scenario's speed above the bed's left side while the first pile is held where it stopped;
# series.csv's kinetic_J, every row (1 mm of the probe's advance), is the bed's kinetic energy.
# Prints the energy at the start, its peak (the soil under the held pile springing back), the time to
# fall to 1/100 and 1/1000 of the peak, and the e-fold time between the peak and 1/1000 of it.
#
#   bash bench/ring_down.sh RUN_DIR [BINARY]     (RUN_DIR: a finished drive of
#                                                scenarios/quasi_static/flat_tip.yaml; ~3 min on one core)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
run=$(cd "$1" && pwd)
bin=${2:-$root/build/crushbox}
out=$(mktemp -d /tmp/crushbox_ring_down.XXXXXX)
trap 'rm -rf "$out"' EXIT
seed=$(sed -n 's/^seed: *//p' "$run/run.yaml" | head -1)
"$bin" run "$root/scenarios/quasi_static/flat_tip.yaml" --out "$out/probe" --quiet --set solver.threads=1 \
    --set seed="${seed:-1}" --set sample.bed="$run/final.bed" --set piles.0.name=probe --set piles.0.x=0.03 \
    --set piles.0.width=0.01 --set piles.0.start_gap=0.1 --set piles.0.depth=0.002 \
    --set output.images=false --set output.vtk=false
python3 - "$out/probe/series.csv" <<'PY'
import csv, math, sys
rows = [r for r in csv.DictReader(open(sys.argv[1])) if r["pile"] == "probe" and float(r["depth_m"]) < 0]
t0 = float(rows[0]["time_s"])
t = [float(r["time_s"]) - t0 for r in rows]
e = [float(r["kinetic_J"]) for r in rows]
k = max(range(len(e)), key=e.__getitem__)
print(f"kinetic_J at the first row {e[0]:.3g} J/m; peak {e[k]:.3g} J/m at {1000 * t[k]:.0f} ms")
for fall in (100, 1000):
    after = next((i for i in range(k, len(e)) if e[i] < e[k] / fall), None)
    print(f"  below 1/{fall} of the peak at " + (f"{1000 * t[after]:.0f} ms" if after is not None else "(not in the air time)"))
low = next((i for i in range(k, len(e)) if e[i] < e[k] / 1000), None)
if low is not None:
    print(f"  e-fold time, peak to 1/1000: {1000 * (t[low] - t[k]) / math.log(e[k] / e[low]):.1f} ms")
print(f"  at the end of the air time ({1000 * t[-1]:.0f} ms): {e[-1]:.3g} J/m")
PY
