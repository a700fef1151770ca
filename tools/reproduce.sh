#!/usr/bin/env bash
# `make reproduce`: prepares the paper's bed for each method (once), runs the four paper scenarios
# with both methods (box2d: scenarios/*.yaml as shipped; soft: scenarios/soft/*.yaml), independent
# runs in parallel on all cores, and writes docs/reproduction.md: paper, box2d and soft side by side.
# Run from the repository root after `make build`.
#   tools/reproduce.sh [--table-only] [--methods "box2d soft"]
set -euo pipefail
bin=./build/crushbox
table_only=0 methods="box2d soft"
while [ $# -gt 0 ]; do
  case "$1" in
    --table-only) table_only=1; shift ;;
    --methods) methods=$2; shift 2 ;;
    *) echo "reproduce: unknown option $1" >&2; exit 2 ;;
  esac
done
mkdir -p docs runs
jobs=$(nproc)
scenarios="flat_tip open_pile triangular_tip second_pile"

# scenario file and run folder of a scenario for a method
scenario_of() { [ "$1" = soft ] && echo "scenarios/soft/$2.yaml" || echo "scenarios/$2.yaml"; }
run_of() { [ "$1" = soft ] && echo "runs/$2_soft" || echo "runs/$2"; }

if [ $table_only = 0 ]; then
  # the beds: made once, in parallel, reused by the four scenarios of each method
  beds=()
  for m in $methods; do
    if [ $m = soft ]; then [ -f scenarios/beds/paper_soft.bed ] || beds+=(paper_bed_soft); else [ -f scenarios/beds/paper.bed ] || beds+=(paper_bed); fi
  done
  if [ ${#beds[@]} -gt 0 ]; then
    echo "reproduce: preparing ${beds[*]}"
    printf '%s\n' "${beds[@]}" | xargs -P "$jobs" -I{} $bin run scenarios/{}.yaml --quiet --out runs/{}
  fi
  # the drives, longest first so that the cores stay busy
  list=()
  for m in $methods; do list+=("$(scenario_of $m second_pile) $(run_of $m second_pile)"); done
  for m in $methods; do for s in flat_tip open_pile triangular_tip; do list+=("$(scenario_of $m $s) $(run_of $m $s)"); done; done
  echo "reproduce: ${#list[@]} runs on $jobs cores"
  start=$(date +%s)
  printf '%s\n' "${list[@]}" | xargs -P "$jobs" -L1 bash -c 'echo "reproduce: $0"; '"$bin"' run "$0" --quiet --out "$1" || echo "reproduce: $0 failed ($?)"'
  echo "reproduce: runs took $(( $(date +%s) - start )) s"
fi

# value of KEY for the pile named PILE in a summary.yaml (our own flat layout)
pile_value() { [ -f "$1" ] || return 0; awk -v pile="$2" -v key="$3" '
  /^  - name:/ { gsub(/"/, "", $3); current = $3 }
  current == pile && $1 == key":" { print $2; exit }' "$1"; }
run_value() { [ -f "$1" ] || return 0; awk -v key="$2" '$1 == key":" { print $2; exit }' "$1"; }
kn() { awk -v v="$1" 'BEGIN { if (v == "") print "-"; else printf "%.3g", v }'; }
# standard error of the total resistance over the last 3 cm: the spread of the series rows there / sqrt(rows)
# (rows 1 mm apart are correlated, so this is a lower bound on the uncertainty)
spread() { [ -f "$1" ] || { echo "-"; return; }; awk -F, -v pile="$2" '
  NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
  $col["pile"] == pile { d[n] = $col["depth_m"]; t[n] = $col["total_N"]; n++ }
  END { if (n == 0) { print "-"; exit } last = d[n - 1]; for (i = 0; i < n; i++) if (d[i] > last - 0.03) { s += t[i]; q += t[i] * t[i]; m++ }
        mean = s / m; var = q / m - mean * mean; if (var < 0) var = 0; printf "%.2g", sqrt(var / m) }' "$1"; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { if (a == "" || b == "" || b == 0) print "-"; else printf "%.2f", a / b }'; }
holds() { awk -v a="$1" -v b="$2" 'BEGIN { if (a == "" || b == "") print "-"; else print (a > b) ? "yes" : "no" }'; }
# the walls' forces in the last compaction row and after unloading (the last row) of a bed run
bed_walls() { [ -f "$1" ] || { echo "| $2 | - | - |"; return; }; awk -F, -v m="$2" '
  NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  $1 == "compact" { loaded = sprintf("top %.3g, bottom %.3g, left %.3g, right %.3g", $c["top_N"], $c["bottom_N"], $c["left_N"], $c["right_N"]) }
  { last = sprintf("bottom %.3g, left %.3g, right %.3g", $c["bottom_N"], $c["left_N"], $c["right_N"]); top = $c["top_wall_y_m"] }
  END { printf "| %s | %s | %s (top wall removed at %.3f m) |\n", m, loaded, last, top }' "$1"; }

{
  echo "# Reproduction of Lobo-Guerrero & Vallejo (2007), Table 1 and section 6"
  echo
  echo "Made by \`make reproduce\` on $(date -u +%Y-%m-%d), crushbox $($bin --version | cut -d' ' -f2),"
  echo "$(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')."
  if [[ " $methods " == *" box2d "* ]]; then
    echo "**box2d**: \`scenarios/*.yaml\` as shipped (Box2D's rigid contacts, 8/3 iterations, time step 1.25e-5 s,"
    echo "advance 1e-5 m per step: the pile moves at 0.8 m/s), from \`scenarios/beds/paper.bed\`."
  fi
  echo "**soft**: \`scenarios/soft/*.yaml\` (the paper's linear contacts: discs 1e8 N/m, walls and piles 1e9, friction 0.7,"
  echo "local damping 0.7; advance 1e-6 m per step at 2e-6 s, 0.5 m/s; fragments kept to the paper's fifth generation,"
  echo "each with its own inertia at its own multi-rate step and judged for breakage there: see scenarios/soft/README.md),"
  echo "from \`scenarios/beds/paper_soft.bed\`."
  echo "Forces are N per metre of thickness, means over the last 3 cm of advance (\`output.final_average\`), ± the"
  echo "standard error of the series rows there (a lower bound: rows are correlated)."
  echo
  echo "## The beds: walls' forces (N) at the end of compaction and after unloading"
  echo
  echo "| method | loaded (last compaction row) | unloaded |"
  echo "|---|---|---|"
  for m in $methods; do bed_walls "runs/paper_bed$([ $m = soft ] && echo _soft)/preparation.csv" $m; done
  echo
  echo "## Table 1"
  echo
  echo "| pile | method | tip N (paper) | outer shaft N (paper) | inner shaft N (paper) | total N (paper) | crushed | max generation (paper) | particles at end | wall time s |"
  echo "|---|---|---|---|---|---|---|---|---|---|"
  row() { # name method summary pile paper_tip paper_outer paper_inner paper_total paper_gen
    local f=$3 p=$4
    if [ ! -f "$f" ] && [ -f "$(dirname $f)/series.csv" ]; then   # still running, or stopped: where it got to
      awk -F, -v name="$1" -v m="$2" -v pile="$p" 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
        $c["pile"] == pile { d[n] = $c["depth_m"]; t[n] = $c["total_N"]; k[n] = $c["tip_N"]; x[n] = $c["crushed"]; g[n] = $c["max_generation"]; q[n] = $c["particles"]; w[n] = $c["wall_s"]; n++ }
        END { if (n == 0) { printf "| %s | %s | not run | | | | | | | |\n", name, m; exit }
              for (i = 0; i < n; i++) if (d[i] > d[n - 1] - 0.03) { st += t[i]; sk += k[i]; r++ }
              printf "| %s | %s | %.3g (not finished: at %.1f cm, means over its last 3 cm) | | | %.3g | %s | %s | %s | %.0f |\n", name, m, sk / r, 100 * d[n - 1], st / r, x[n - 1], g[n - 1], q[n - 1], w[n - 1] }' "$(dirname $f)/series.csv"
      return
    fi
    if [ ! -f "$f" ]; then echo "| $1 | $2 | not run | | | | | | | |"; return; fi
    echo "| $1 | $2 | $(kn "$(pile_value $f $p final_tip_N)") ($5) | $(kn "$(pile_value $f $p final_outer_shaft_N)") ($6) | $(kn "$(pile_value $f $p final_inner_shaft_N)") ($7) | $(kn "$(pile_value $f $p final_total_N)") ± $(spread "$(dirname $f)/series.csv" $p) ($8) | $(pile_value $f $p crushed) | $(pile_value $f $p max_generation) ($9) | $(pile_value $f $p particles_end) | $(run_value $f wall_s | cut -d. -f1) |"
  }
  for m in $methods; do
    row "flat closed tip" $m $(run_of $m flat_tip)/summary.yaml flat 4.5e4 0.75e4 - 5.25e4 5
    row "open pile" $m $(run_of $m open_pile)/summary.yaml open 0.8e4 1e4 1.9e4 3.7e4 4
    row "triangular tip" $m $(run_of $m triangular_tip)/summary.yaml triangular 2.9e4 0.6e4 - 3.5e4 4
    s=$(run_of $m second_pile)/summary.yaml
    row "second pile: first" $m $s first 4.5e4 0.75e4 - 5.25e4 5
    row "second pile: second" $m $s second 8e4 2.5e4 - "8e4 + 2.5e4" 5
  done
  for m in $methods; do
    s=$(run_of $m second_pile)/summary.yaml
    [ -f $s ] || continue
    t1=$(pile_value $s first final_tip_N); t2=$(pile_value $s second final_tip_N)
    s1=$(pile_value $s first final_outer_shaft_N); s2=$(pile_value $s second final_outer_shaft_N)
    echo
    echo "Second pile ($m): tip ratio to the first $(ratio "$t2" "$t1") (paper 1.78), shaft ratio $(ratio "$s2" "$s1") (paper 3.33),"
    echo "driven $(awk -v d="$(pile_value $s second depth_m)" 'BEGIN { printf "%.1f", 100 * d }') cm to reach the first tip (paper 52.4 cm);"
    echo "ground heave beside the first pile while it was driven: $(awk -v h="$(pile_value $s first ground_heave_m)" 'BEGIN { printf "%.1f", 1000 * h }') mm;"
    echo "beside the second while it was driven: $(awk -v h="$(pile_value $s second ground_heave_m)" 'BEGIN { printf "%.1f", 1000 * h }') mm."
  done
  echo
  echo "## The paper's ordering claims (one bed each; the sweep section below has many)"
  echo
  echo "| claim | $(echo $methods | sed 's/ / | /g') |"
  echo "|---|$(for m in $methods; do printf -- '---|'; done)"
  claim() { # text key_a run_a pile_a key_b run_b pile_b  (for each method)
    local line="| $1 |"
    for m in $methods; do
      line="$line $(holds "$(pile_value $(run_of $m $3)/summary.yaml $4 $2)" "$(pile_value $(run_of $m $6)/summary.yaml $7 $5)") |"
    done
    echo "$line"
  }
  claim "total resistance flat > open" final_total_N flat_tip flat final_total_N open_pile open
  claim "total resistance open > triangular" final_total_N open_pile open final_total_N triangular_tip triangular
  claim "crushing flat > open" crushed flat_tip flat crushed open_pile open
  claim "crushing open > triangular" crushed open_pile open crushed triangular_tip triangular
  claim "second pile tip above the first's" final_tip_N second_pile second final_tip_N second_pile first
  claim "second pile shaft above the first's" final_outer_shaft_N second_pile second final_outer_shaft_N second_pile first
  claim "second pile crushes more than the first" crushed second_pile second crushed second_pile first
  echo
  echo "## Crushing counts"
  echo
  counted=()
  for m in $methods; do for n in $scenarios; do counted+=("$n ($m)=$(run_of $m $n)"); done; done
  python3 tools/reproduction_counts.py "${counted[@]}"
} > docs/reproduction.md.new
# keep what follows the generated part (hand-written sections below the marker)
if [ -f docs/reproduction.md ] && grep -q '^<!-- end of generated part -->' docs/reproduction.md; then
  { cat docs/reproduction.md.new; echo; sed -n '/^<!-- end of generated part -->/,$p' docs/reproduction.md; } > docs/reproduction.md.tmp
  mv docs/reproduction.md.tmp docs/reproduction.md; rm docs/reproduction.md.new
else
  { cat docs/reproduction.md.new; echo; echo "<!-- end of generated part -->"; } > docs/reproduction.md; rm docs/reproduction.md.new
fi
echo "reproduce: wrote docs/reproduction.md"
