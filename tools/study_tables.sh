#!/usr/bin/env bash
# docs/reproduction.md's tables from the studies in studies/paper/ (docs/sweeps.md, "Studies"):
# gathers each study folder that has runs and copies its sweep.md between the markers
#   <!-- study NAME -->  ...  <!-- end of study NAME -->
# in docs/reproduction.md (NAME: the study folder's name), then puts the comparison with the paper
# (tools/paper_tables.py) between <!-- paper tables --> and <!-- end of paper tables -->. A test
# (tests/scenario/test_study_tables.cpp) gathers the committed studies again and checks that the
# tables there are these, byte for byte.
#
#   bash tools/study_tables.sh [BINARY]      (default build/crushbox)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${1:-$root/build/crushbox}
doc=$root/docs/reproduction.md
# replaces what lies between the lines START and END of the doc with the file TABLE's text
put_between() {
    python3 - "$doc" "$1" "$2" "$3" <<'PY'
import sys
doc, start, end, table = sys.argv[1], sys.argv[2] + "\n", sys.argv[3] + "\n", open(sys.argv[4]).read()
text = open(doc).read()
if start not in text:
    text += f"\n{start}{end}"
before, rest = text.split(start, 1)
_, after = rest.split(end, 1)
open(doc, "w").write(before + start + table + end + after)
PY
}
for study in "$root"/studies/paper/*/; do
    name=$(basename "$study")
    [ -f "$study/runs.csv" ] || continue
    "$bin" gather "$study" --quiet
    put_between "<!-- study $name -->" "<!-- end of study $name -->" "$study/sweep.md"
    echo "study_tables: $name"
done
tables=$(mktemp)
trap 'rm -f "$tables"' EXIT
python3 "$root/tools/paper_tables.py" "$root/studies/paper" > "$tables"
put_between "<!-- paper tables -->" "<!-- end of paper tables -->" "$tables"
echo "study_tables: paper tables"
