#!/usr/bin/env bash
# `make reproduce`: grows the paper study (studies/paper/, docs/sweeps.md "Studies") by running its
# sweeps, each skipping the runs the study already holds, one run per core, then writes
# docs/reproduction.md's tables from the study (tools/study_tables.sh). Many hours for the whole
# grid (8 beds x 3 shapes and the second pile, each method); stopped, it resumes where it was.
# Commit studies/paper/ and docs/reproduction.md afterwards; a sitting that ends before its runs do
# carries them in the study with `make park` (tools/park.sh), and reproduce goes on with them. Run
# from the repository root after `make build`.
# Methods: quasi_static (the soft method at crushbox's quasi-static default drive), soft (the soft
# method at the paper's 0.5 m/s under local damping), box2d. --seeds 3,4 runs only those beds of each
# sweep (sweep --only seed=3,4), a batch that fits a sitting: each method's shapes, then its second pile.
#   tools/reproduce.sh [--table-only] [--methods "quasi_static soft box2d"] [--seeds 3,4]
set -euo pipefail
bin=./build/crushbox
table_only=0 methods="quasi_static soft box2d" only=()
while [ $# -gt 0 ]; do
  case "$1" in
    --table-only) table_only=1; shift ;;
    --methods) methods=$2; shift 2 ;;
    --seeds) only=(--only "seed=$2"); shift 2 ;;
    *) echo "reproduce: unknown option $1" >&2; exit 2 ;;
  esac
done
if [ $table_only = 0 ]; then
  # runs stopped on another machine and carried in the study (`make park`) go on here
  bash tools/park.sh unpark
  # the sweeps of the soft beds (scenarios/paper_bed_soft.yaml) take them from the first that made
  # them, the box2d second pile from the box2d shapes sweep (sweep --beds-from, docs/sweeps.md)
  bed_source() {
    case $1 in
      paper_shapes_quasi_static) echo "" ;;
      paper_shapes_soft|second_pile_quasi_static|second_pile_soft) echo runs/paper_shapes_quasi_static ;;
      second_pile_box2d) echo "" ;;   # its drives go on from paper_shapes's flat drives (bed.sweep)
    esac
  }
  for m in $methods; do
    case $m in
      quasi_static) sweeps="paper_shapes_quasi_static second_pile_quasi_static" ;;
      soft) sweeps="paper_shapes_soft second_pile_soft" ;;
      box2d) sweeps="paper_shapes second_pile_box2d" ;;
      *) echo "reproduce: unknown method $m (quasi_static, soft, box2d)" >&2; exit 2 ;;
    esac
    for s in $sweeps; do
      echo "reproduce: sweep scenarios/sweeps/$s.yaml"
      # a run that became unhealthy (3) or failed (1) is in the sweep's table; the others go on
      from=$(bed_source "$s")
      beds=()
      if [ -n "$from" ] && [ -d "$from" ]; then beds=(--beds-from "$from"); fi
      $bin sweep scenarios/sweeps/$s.yaml --jobs "$(nproc)" --out "runs/$s" "${beds[@]}" "${only[@]}" || echo "reproduce: $s exit $?"
    done
  done
fi
bash tools/study_tables.sh "$bin"
echo "reproduce: wrote docs/reproduction.md"
