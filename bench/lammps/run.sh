#!/bin/bash
# crushbox's soft method and LAMMPS side by side (bench/lammps/README.md). Not part of CI.
#
#   bench/lammps/run.sh [BED [WORK]]
#
# BED: a crushbox bed file (default: a small 800-disc bed made here with small_bed.yaml);
# WORK: the folder for both runs (default runs/lammps_bench). Run from the repository root after
# building (build/crushbox, or CRUSHBOX=path). Installs Debian's lammps and gnuplot when missing.
# Extra options for side_by_side.py (--advance, --depth, --viscous-damping, --chart ...) go in
# SIDE_BY_SIDE_OPTIONS.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
crushbox=${CRUSHBOX:-build/crushbox}
work=${2:-runs/lammps_bench}
mkdir -p "$work"

need=()
command -v lmp > /dev/null || need+=(lammps)
command -v gnuplot > /dev/null || need+=(gnuplot-nox)
if [ ${#need[@]} -gt 0 ]; then
    echo "installing ${need[*]} (apt-get)"
    apt-get install -y "${need[@]}" > "$work/apt-get.log" 2>&1 ||
        { apt-get update > /dev/null && apt-get install -y "${need[@]}" > "$work/apt-get.log" 2>&1; }
fi
[ -x "$crushbox" ] || { echo "run.sh: no crushbox at $crushbox (build first, or set CRUSHBOX)" >&2; exit 2; }

bed=${1:-}
if [ -z "$bed" ]; then
    bed=$(cd "$work" && pwd)/small.bed
    if [ ! -f "$bed" ]; then
        echo "making the small bed $bed"
        OMP_NUM_THREADS=1 "$crushbox" run "$here/small_bed.yaml" --out "$work/small_bed" --quiet \
            --set preparation.save_bed="$bed"
    fi
fi

# shellcheck disable=SC2086
exec python3 "$here/side_by_side.py" --bed "$bed" --work "$work" --crushbox "$crushbox" ${SIDE_BY_SIDE_OPTIONS:-}
