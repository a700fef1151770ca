#!/usr/bin/env bash
# Writes the references that the program prints: docs/scenario-keys.md (crushbox keys) and
# docs/output-files.md (crushbox keys output). A scenario test fails when they differ from the program.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/crushbox}
"$bin" keys > docs/scenario-keys.md
"$bin" keys output > docs/output-files.md
echo "wrote docs/scenario-keys.md and docs/output-files.md"
