#!/usr/bin/env bash
# bench/quasi_static_deep.sh: the paper's flat pile driven 45 cm quasi-statically
# (scenarios/quasi_static/flat_tip.yaml: soft, dashpot 0.2, no local damping, 0.2 m/s, fragments to
# the fifth generation) from each bed, one run per bed into OUT/<bed>, and a row per finished run
# in OUT/results.csv (a bed already there is skipped); then the mean over the beds with its
# bed-to-bed standard error (docs/pile-speed.md, "45 cm").
#
#   bench/quasi_static_deep.sh --beds "A.bed B.bed C.bed" [--out runs/qs45] [--bin BINARY]
set -euo pipefail
beds="" out=runs/qs45 bin=./build/crushbox
while [ $# -gt 0 ]; do
  case "$1" in
    --beds) beds=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --bin) bin=$2; shift 2 ;;
    *) echo "quasi_static_deep: unknown option $1" >&2; exit 2 ;;
  esac
done
[ -n "$beds" ] || { echo "quasi_static_deep: --beds is required (paper beds: scenarios/paper_bed.yaml)" >&2; exit 2; }
mkdir -p "$out"
results=$out/results.csv
[ -f "$results" ] || echo "bed,depth_m,final_tip_N,final_total_N,crushed,max_generation,particles_end,deep_overlaps_max,inertial_number,steps,wall_s" > "$results"
for bed in $beds; do
  name=$(basename "$bed" .bed)
  grep -q "^$name.bed," "$results" && continue
  echo "quasi_static_deep: $name $(date +%H:%M:%S)"
  "$bin" run scenarios/quasi_static/flat_tip.yaml --quiet --out "$out/$name" --set sample.bed="$(realpath "$bed")" \
    --set solver.threads=1 --set output.images=false --set output.vtk=false --set output.frames_at=[] \
    --set output.final_average=0.05 || continue
  python3 bench/quasi_static_deep.py row "$out/$name" "$name.bed" >> "$results"
done
python3 bench/quasi_static_deep.py table "$results"
