#!/usr/bin/env bash
# docs/reproduction.md's study tables from the studies in studies/paper/ (docs/sweeps.md, "Studies"):
# gathers each study folder that has runs, then copies its sweep.md between the markers
#   <!-- study NAME -->  ...  <!-- end of study NAME -->
# in docs/reproduction.md (NAME: the study folder's name). A test (tests/scenario/test_study_tables.cpp)
# gathers the committed studies again and checks that the tables there are these, byte for byte.
#
#   bash tools/study_tables.sh [BINARY]      (default build/crushbox)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${1:-$root/build/crushbox}
doc=$root/docs/reproduction.md
for study in "$root"/studies/paper/*/; do
    name=$(basename "$study")
    [ -f "$study/runs.csv" ] || continue
    "$bin" gather "$study" --quiet
    python3 - "$doc" "$name" "$study/sweep.md" <<'PY'
import sys
doc, name, table = sys.argv[1], sys.argv[2], open(sys.argv[3]).read()
start, end = f"<!-- study {name} -->\n", f"<!-- end of study {name} -->\n"
text = open(doc).read()
if start not in text:
    text += f"\n### Study {name}\n\n{start}{end}"
before, rest = text.split(start, 1)
_, after = rest.split(end, 1)
open(doc, "w").write(before + start + table + end + after)
PY
    echo "study_tables: $name"
done
