#!/usr/bin/env bash
# `make reproduce`: prepares the paper's bed (once), runs the four paper scenarios as shipped (the
# defaults but for time_step 1.25e-5 s, see the scenario files) and writes docs/reproduction.md, this project's figures beside the paper's.
# Run from the repository root after `make build`. Takes about an hour on one core.
set -euo pipefail
bin=./build/crushbox
mkdir -p docs runs

# the bed: made once, reused by the four scenarios
if [ ! -f scenarios/beds/paper.bed ]; then
  echo "reproduce: preparing the paper bed (scenarios/paper_bed.yaml)"
  $bin run scenarios/paper_bed.yaml --quiet
fi

# --table-only: rewrite docs/reproduction.md from the runs already in runs/
if [ "${1:-}" != "--table-only" ]; then
  for s in flat_tip open_pile triangular_tip second_pile; do
    echo "reproduce: $s"
    $bin run scenarios/$s.yaml --quiet --out runs/$s
  done
fi

# value of KEY for the pile named PILE in a summary.yaml (our own flat layout)
pile_value() { awk -v pile="$2" -v key="$3" '
  /^  - name:/ { gsub(/"/, "", $3); current = $3 }
  current == pile && $1 == key":" { print $2; exit }' "$1"; }
run_value() { awk -v key="$2" '$1 == key":" { print $2; exit }' "$1"; }
kn() { awk -v v="$1" 'BEGIN { if (v == "") print "-"; else printf "%.3g", v }'; }
# standard error of the total resistance over the last 3 cm: the spread of the series rows there / sqrt(rows)
# (rows 1 mm apart are correlated, so this is a lower bound on the uncertainty)
spread() { awk -F, -v pile="$2" '
  NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
  $col["pile"] == pile { d[n] = $col["depth_m"]; t[n] = $col["total_N"]; n++ }
  END { last = d[n - 1]; for (i = 0; i < n; i++) if (d[i] > last - 0.03) { s += t[i]; q += t[i] * t[i]; m++ }
        mean = s / m; var = q / m - mean * mean; if (var < 0) var = 0; printf "%.2g", sqrt(var / m) }' "$1"; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { if (b == 0) print "-"; else printf "%.2f", a / b }'; }

{
  echo "# Reproduction of Lobo-Guerrero & Vallejo (2007), Table 1 and section 6"
  echo
  echo "Made by \`make reproduce\` on $(date -u +%Y-%m-%d), crushbox $($bin --version | cut -d' ' -f2),"
  echo "$(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'). Default settings of"
  echo "SPEC section 2 except time_step 1.25e-5 s, set in the scenario files (8/3 iterations, advance 1e-5 m"
  echo "per step: 10x the paper's 1e-6, so the pile moves at 0.8 m/s)."
  echo "Forces are N per metre of thickness, means over the last 3 cm of advance (\`output.final_average\`)."
  echo
  echo "| pile | tip N (paper) | outer shaft N (paper) | inner shaft N (paper) | total N (paper) | crushed | max generation (paper) | particles at end | wall time s |"
  echo "|---|---|---|---|---|---|---|---|---|"
  row() { # name summary pile paper_tip paper_outer paper_inner paper_total paper_gen
    local f=$2 p=$3
    echo "| $1 | $(kn "$(pile_value $f $p final_tip_N)") ($4) | $(kn "$(pile_value $f $p final_outer_shaft_N)") ($5) | $(kn "$(pile_value $f $p final_inner_shaft_N)") ($6) | $(kn "$(pile_value $f $p final_total_N)") ± $(spread "$(dirname $f)/series.csv" $p) ($7) | $(pile_value $f $p crushed) | $(pile_value $f $p max_generation) ($8) | $(pile_value $f $p particles_end) | $(run_value $f wall_s | cut -d. -f1) |"
  }
  row "flat closed tip" runs/flat_tip/summary.yaml flat 4.5e4 0.75e4 - 5.25e4 5
  row "open pile" runs/open_pile/summary.yaml open 0.8e4 1e4 1.9e4 3.7e4 4
  row "triangular tip" runs/triangular_tip/summary.yaml triangular 2.9e4 0.6e4 - 3.5e4 4
  s=runs/second_pile/summary.yaml
  row "second pile: first" $s first 4.5e4 0.75e4 - 5.25e4 5
  row "second pile: second" $s second 8e4 2.5e4 - "8e4 + 2.5e4" 5
  echo
  t1=$(pile_value $s first final_tip_N); t2=$(pile_value $s second final_tip_N)
  s1=$(pile_value $s first final_outer_shaft_N); s2=$(pile_value $s second final_outer_shaft_N)
  echo "Second pile: tip ratio to the first $(ratio "$t2" "$t1") (paper 1.78), shaft ratio $(ratio "$s2" "$s1") (paper 3.33),"
  echo "driven $(awk -v d="$(pile_value $s second depth_m)" 'BEGIN { printf "%.1f", 100 * d }') cm to reach the first tip (paper 52.4 cm);"
  echo "ground heave beside the first pile while it was driven: $(awk -v h="$(pile_value $s first ground_heave_m)" 'BEGIN { printf "%.1f", 1000 * h }') mm;"
  echo "beside the second while it was driven: $(awk -v h="$(pile_value $s second ground_heave_m)" 'BEGIN { printf "%.1f", 1000 * h }') mm."
  echo
  echo "Ordering the paper claims (total resistance and crushing: flat > open > triangular; second pile above the first):"
  for n in flat_tip:flat open_pile:open triangular_tip:triangular; do
    f=runs/${n%%:*}/summary.yaml; p=${n##*:}
    echo "- ${n%%:*}: total $(kn "$(pile_value $f $p final_total_N)") N, crushed $(pile_value $f $p crushed)"
  done
  holds() { awk -v a="$1" -v b="$2" 'BEGIN { print (a > b) ? "yes" : "no" }'; }
  ft=$(pile_value runs/flat_tip/summary.yaml flat final_total_N); ot=$(pile_value runs/open_pile/summary.yaml open final_total_N)
  tt=$(pile_value runs/triangular_tip/summary.yaml triangular final_total_N)
  fc=$(pile_value runs/flat_tip/summary.yaml flat crushed); oc=$(pile_value runs/open_pile/summary.yaml open crushed)
  tc=$(pile_value runs/triangular_tip/summary.yaml triangular crushed)
  echo
  echo "| claim | holds here |"
  echo "|---|---|"
  echo "| total resistance flat > open | $(holds "$ft" "$ot") |"
  echo "| total resistance open > triangular | $(holds "$ot" "$tt") |"
  echo "| crushing flat > open | $(holds "$fc" "$oc") |"
  echo "| crushing open > triangular | $(holds "$oc" "$tc") |"
  echo "| second pile tip above the first's | $(holds "$t2" "$t1") |"
  echo "| second pile shaft above the first's | $(holds "$s2" "$s1") |"
  echo "| second pile crushes more than the first | $(holds "$(pile_value $s second crushed)" "$(pile_value $s first crushed)") |"
} > docs/reproduction.md
echo "reproduce: wrote docs/reproduction.md"
