#!/usr/bin/env bash
# A refactor proves itself by identical files: runs a fixed set of scenes with one crushbox binary,
# or compares the folders two binaries wrote, file by file and byte for byte (the wall_s column of
# series.csv and the timing lines of summary.yaml aside; run.yaml's command line aside).
#
#   bash tools/same_outputs.sh run BINARY DIR [PAPER_BED]   the scenes into DIR (a few minutes)
#   bash tools/same_outputs.sh compare DIR_A DIR_B           every file of A equal to B's; exit 1 if not
#
# The scenes: the quick scenario with box2d and with soft (crushing, every file, frames and
# pictures), the LAMMPS bench scene (its small bed made here, a 2 cm drive), the two-bed tiny sweep
# of the tests, and with PAPER_BED (a paper bed, e.g. from scenarios/paper_bed.yaml) a 5 cm drive of
# the flat pile with each method.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)

run_scenes() {
    local bin=$1 dir=$2 paper=${3:-}
    mkdir -p "$dir"
    bin=$(realpath "$bin")
    export OMP_NUM_THREADS=1
    echo "same_outputs: quick (box2d)"
    "$bin" run "$root/scenarios/quick.yaml" --quiet --out "$dir/quick_box2d" --set solver.method=box2d --set solver.time_step=5e-5
    echo "same_outputs: quick (soft)"
    "$bin" run "$root/scenarios/quick.yaml" --quiet --out "$dir/quick_soft" --set solver.method=soft \
        --set solver.time_step=auto
    echo "same_outputs: the LAMMPS bench scene"
    "$bin" run "$root/bench/lammps/small_bed.yaml" --quiet --out "$dir/lammps_bed" \
        --set preparation.save_bed="$dir/lammps_bed/small.bed"
    "$bin" run "$root/bench/lammps/drive.yaml" --quiet --out "$dir/lammps_drive" --set sample.bed="$dir/lammps_bed/small.bed" \
        --set container.width=0.15 --set container.height=0.30 --set piles.0.x=0.075 --set piles.0.depth=0.02 \
        --set output.frames_at=[0.01,0.02] --set output.vtk=true
    echo "same_outputs: the tiny sweep (2 beds, 4 drives)"
    "$bin" sweep "$root/tests/scenario/files/tiny_sweep.yaml" --jobs 2 --quiet --out "$dir/sweep"
    if [ -n "$paper" ]; then
        # the paper's flat pile with each method (scenarios/flat_tip.yaml, scenarios/soft/flat_tip.yaml)
        for scenario in flat_tip.yaml soft/flat_tip.yaml; do
            echo "same_outputs: 5 cm of the paper's flat pile ($scenario)"
            "$bin" run "$root/scenarios/$scenario" --quiet --out "$dir/paper_${scenario%%/*}" --set sample.bed="$(realpath "$paper")" \
                --set piles.0.depth=0.05 --set output.frames_at=[0.05]
        done
    fi
}

# a file as compared: series.csv without wall_s, summary.yaml without timings, run.yaml without
# its command line, the folder's own path (`base`) as DIR; pictures as they are
normalised() {
    local file=$1 base=$2
    case "$file" in *.png) cat "$file"; return ;; esac
    normalised_text "$file" | sed "s|$base|DIR|g"
}
normalised_text() {
    local file=$1
    case "$(basename "$file")" in
        summary.yaml) grep -v -E '^(wall_s|steps_per_s|profile_s):' "$file" ;;
        run.yaml) grep -v '^# command:' "$file" | sed -E 's|^# crushbox .*|# crushbox|' ;;
        log.txt|sweep.md) sed -E 's/[0-9.]+ s\b/T s/g' "$file" ;;
        *.csv) without_timings "$file" ;;
        *) cat "$file" ;;
    esac
}
# a CSV file without the wall-clock columns (series.csv, sweep.csv) and rows (groups.csv)
without_timings() {
    python3 - "$1" <<'PY'
import csv, sys
timing = lambda name: name in ("wall_s", "steps_per_s") or name.startswith("profile_s")
rows = list(csv.reader(open(sys.argv[1], newline="")))
keep = [i for i, name in enumerate(rows[0] if rows else []) if not timing(name)]
out = csv.writer(sys.stdout, lineterminator="\n")
for row in rows:
    if any(timing(cell) for cell in row[:2]) and row is not rows[0]:
        continue
    out.writerow([row[i] for i in keep if i < len(row)])
PY
}

compare_dirs() {
    local a b differ=0 files=0
    a=$(realpath "$1") b=$(realpath "$2")
    while IFS= read -r rel; do
        files=$((files + 1))
        if [ ! -f "$b/$rel" ]; then echo "only in $a: $rel"; differ=1; continue; fi
        if ! cmp -s <(normalised "$a/$rel" "$a") <(normalised "$b/$rel" "$b"); then echo "differs: $rel"; differ=1; fi
    done < <(cd "$a" && find . -type f ! -name '*.log' | sed 's|^\./||' | sort)
    while IFS= read -r rel; do
        [ -f "$a/$rel" ] || { echo "only in $b: $rel"; differ=1; }
    done < <(cd "$b" && find . -type f ! -name '*.log' | sed 's|^\./||' | sort)
    if [ "$differ" = 0 ]; then echo "same_outputs: $files files, all the same"; else echo "same_outputs: files differ"; fi
    return "$differ"
}

case "${1:-}" in
    run) [ $# -ge 3 ] || { sed -n '5,7p' "$0"; exit 2; }; run_scenes "$2" "$3" "${4:-}" ;;
    compare) [ $# = 3 ] || { sed -n '5,7p' "$0"; exit 2; }; compare_dirs "$2" "$3" ;;
    *) sed -n '2,13p' "$0"; exit 2 ;;
esac
