#!/usr/bin/env bash
# The mutation check: breaks the code (or a test's set-up) the way each claim of the test suite
# says it cannot be broken, one mutation at a time, and reports which tests catch each. Every
# mutation should be caught by at least one test (for threads-reverse-sum: two, one a unit test).
#
#   bash tools/mutation_check.sh [--full] [NAME...]
#
# It works on a copy of the tree (git ls-files: tracked and new files) in a temporary folder, built with its own build
# folder, so the working tree is never touched. Each mutation is an exact text replacement that
# must match once (a mutation that no longer applies is an error, not a pass). Per mutation the
# tests of its family are run (the ctest -R filter below; --full: the whole suite), after a
# baseline run that must pass. slurm-drops-grid-sets runs tests/slurm/test_slurm.sh (root or sudo,
# slurm-wlm and munge; `make test-slurm` installs them) and is reported "not run" without them.
# About 10 minutes on two cores.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
full=0
only=()
for a in "$@"; do
    case "$a" in
        --full) full=1 ;;
        -h|--help) sed -n '2,15p' "$0"; exit 0 ;;
        *) only+=("$a") ;;
    esac
done
jobs=${JOBS:-2}

# name | file | text | replacement | ctest -R filter of the tests that should catch it
# (fields separated by '|', so a text holds none; \n in text and replacement is a newline)
mutations=$(cat <<'EOF'
semicolon-name|tests/unit/test_bed_file.cpp|round-trip in version 2, and a bed without springs|round-trip in version 2; a bed without springs|^bed file
threads-reverse-sum|src/physics/soft_contact_forces.cpp|for (std::uint32_t e = incident_begin_[i]; e < incident_begin_[i + 1]; ++e) {|for (std::uint32_t e = incident_begin_[i + 1]; e-- > incident_begin_[i];) {|^soft
capture-drops-springs|src/run/run_state.cpp|    c.springs = ctx.engine->shear_springs();\n||^resume|^soft|^run state
capture-drops-fines|src/run/run_state.cpp|    c.fines_kg = ctx.fines_kg;\n||^resume|^run state
capture-drops-drive|src/run/run_state.cpp|    c.drive = drive;\n||^resume|^run state
capture-drops-contact-max|src/run/run_state.cpp|    c.preparation.max_contact_N = ctx.contacts.max_contact_N;\n||^resume|^run state
restore-drops-profile|src/run/run_state.cpp|    ctx.profile = c.profile;\n||^resume|^run state
slurm-drops-grid-sets|src/sweep/sweep_slurm.cpp|    sets+=(--set "${keys[k]}=${values[k]}")\n||SLURM
strength-2pc-low|src/physics/breakage_rule.cpp|return model.strength_at_1mm * std::pow(|return 0.98 * model.strength_at_1mm * std::pow(|^brazilian
sweep-restarts-killed-run|src/sweep/sweep_local.cpp|    if (resume) args.push_back("--resume");\n||^sweep
frames-late|src/run/pile_drive.cpp|d_.depth() + 1e-12 >= frames_at[d_.next_frame]|d_.depth() + 1e-12 >= frames_at[d_.next_frame] + 5e-5|^frames|^pictures
tmpfs-unavailable|tests/scenario/test_stops.cpp|mount("tmpfs", mount_point.c_str(), "tmpfs"|mount("tmpfs", mount_point.c_str(), "no-such-fs"|^stops
layer-upward-include|src/physics/health.cpp|#include "physics/health.hpp"\n|#include "physics/health.hpp"\n#include "run/run.hpp"\n|^layers
walls-take-weight|src/physics/soft_contact_forces.cpp|    c.mu = std::min(A.mu, mu_b);|    c.mu = std::max(A.mu, mu_b);|^soft
speed-follows-step|src/model/pile_spec.hpp|pile.advance_per_step : pile.speed * time_step;|pile.advance_per_step : pile.speed * 5e-5;|^pile speed
rest-on-speed-alone|src/run/preparation.cpp|return within(st.balance) && within(st.balance_before) && max_speed|return max_speed|^preparation
soft-hint-box2d-keys|src/physics/health.cpp|return limits.method == Method::soft ? soft : box2d;|return box2d;|^health
edge-nearest-point|src/physics/contact_geometry.hpp|    if (cross < 0) {|    if (false) {|^soft: a small|^contact geometry
soft-stops-on-overlap|src/physics/health.cpp|if (limits.method == Method::box2d && contacts.max_overlap_fraction|if (contacts.max_overlap_fraction|^health
deep-not-counted|src/physics/soft_contact_forces.cpp|if (o.overlap_fraction > deep_overlap_fraction) ++my_deep;|;|^soft: deep
crush-below-limit|src/physics/breakage_pass.cpp|if (r < model.min_crush_radius) continue;|;|^breakage pass
one-damping-for-all-stages|src/run/step.cpp|ctx.active_pile >= 0 ? ctx.scenario.solver.damping : ctx.scenario.preparation.damping|ctx.scenario.solver.damping|^soft: preparation runs
soft-bed-not-relaxed|src/run/preparation.cpp|    return s.sample.source == SampleSource::bed && s.solver.method == Method::soft && s.preparation.settle.max_time > 0;|    return false;|^beds: the soft method
final-bed-drops-springs|src/run/run.cpp|    end.springs = ctx.engine->shear_springs();\n||^from state
state-step-not-kept|src/run/run.cpp|        ctx.step = start.state_step;\n||^from state
depth-not-rounded|src/model/number_format.hpp|return std::round(depth_m * 1e9) / 1e9 + 0.0;|return depth_m;|^run: depths|^numbers
sweep-makes-every-bed|src/sweep/sweep_jobs.cpp|        if (jobs[i].is_bed && !needed[i]) continue;\n||^sweep: 2 seeds|^study
depth-along-x|third_party_adapters/cairo/cairo_charts.cpp|    forces.depth_down = true;|    forces.depth_down = false;|^charts
multirate-one-level-not-one-rate|src/physics/soft_solver.cpp|if (needs_sub_steps()) {|if (true) {|multi-rate
multirate-switch-by-contacts|src/physics/soft_solver.cpp|if (needs_sub_steps()) {|if (last_step_levels_ > 0) {|^multi-rate
multirate-top-from-contacts|src/physics/soft_multirate.cpp|    for (std::uint8_t level : levels_) top = std::max(top, int(level));\n||^multi-rate
multirate-drift-split-by-contacts|src/physics/soft_multirate.cpp|        d.x = anchor_[i][0] + t * d.vx;\n        d.y = anchor_[i][1] + t * d.vy;\n|        d.x += t * d.vx;\n        d.y += t * d.vy;\n        anchor_[i] = {d.x, d.y};\n        sub_step_[i] = s;\n|^multi-rate|^resume
multirate-damping-per-impulse|src/physics/soft_multirate.cpp|d.vy += j.fy * d.inv_mass;|d.vy += locally_damped(j.fy, d.vy, alpha) * d.inv_mass;|^multi-rate
load-window-off|third_party_adapters/box2d/box2d_engine.cpp|        if (!(settings_.load_window > 0)) return f.normal_N;|        return f.normal_N;|^box2d: with the load|^load window
multirate-judged-at-step-end|src/physics/soft_multirate.cpp|if (critical_found_[i]) summary_.load[i] = critical_load_[i];|if (critical_found_[i]) {}|^multi-rate
multirate-levels-from-stiffest|src/physics/soft_solver.hpp|return settings_.stiffest_disc_contact > 0 ? settings_.stiffest_disc_contact : settings_.stiffest_contact;|return settings_.stiffest_contact;|^multi-rate
multirate-packed-not-copied-back|src/physics/soft_multirate.cpp|            contacts_[k].take_evaluation(packed_contacts_[p]);\n||^multi-rate
pile-crushing-ignores-strength|src/physics/pile_crushing.cpp|        if (!(sigma_t > sigma_max)) continue;\n||^pile crushing
fragments-kept-inside-pile|src/physics/breakage_pass.cpp|            if (in_pile) {|            if (false && in_pile) {|^breakage pass|^brazilian
study-takes-other-settings|src/sweep/study.cpp|        if (!why.empty()) {|        if (false) {|^study:
study-keeps-other-settings|src/sweep/study.cpp|        if (recorded_finished(kept) && settings_difference(settings_of_run_folder(kept.string()), made).empty()) continue;|        if (recorded_finished(kept)) continue;|^study:
study-adds-other-settings|src/sweep/study.cpp|settings_difference(made, wanted); !why.empty()) {|settings_difference(made, wanted); false) {|^study:
sweep-keeps-stale-runs|src/sweep/stale_runs.cpp|        if (why.empty()) continue;|        continue;|^study:
paper-tables-half-threshold|tools/paper_tables.py|    if z < -2:|    if z < -0.5:|^paper tables
paper-tables-summed-errors|tools/paper_tables.py|math.hypot(a[1], b[1])|a[1] + b[1]|^paper tables
study-ignores-bed-settings|src/sweep/run_settings.cpp|    if (const std::string d = first_difference(made.bed, wanted.bed); !d.empty()) return "the bed's run.yaml " + d;\n||^study
stale-keeps-beds|src/sweep/stale_runs.cpp|    for (const SweepJob& job : jobs) {\n        if (!fs::is_directory(job.dir)|    for (const SweepJob& job : jobs) {\n        if (job.is_bed) continue;\n        if (!fs::is_directory(job.dir)|^study
escapes-kept|src/physics/escapes.hpp|) && y > height;|) && y > 1e9 * height;|^escapes
escapes-mass-of-diameter|src/physics/escapes.cpp|areal_density * disc_area(particles.radius[i])|areal_density * disc_area(2 * particles.radius[i])|^escapes
depth-profiles-piles-mixed|src/sweep/gather.cpp|                    if (p.pile == names[k]) rows.push_back(p.rows);|                    rows.push_back(p.rows);|^gather|^sweep
box2d-bed-loads-dropped|src/run/run.cpp|    else ctx.engine->set_contact_loads(start.bed_loads);\n||^from state
held-piles-not-reported|src/run/run_summary.cpp|    if (r.held && !r.carried) continue;|    if (r.held) continue;|^from state
held-pile-forgets-its-leader|src/run/run_summary.cpp|    if (f.follows >= 0) r.carried_follows = held[std::size_t(f.follows)].spec.name;\n||^from state
time-left-ignores-recorded-wall|src/sweep/sweep_local.cpp|status == 0 ? recorded_wall_s(jobs[i].dir) : -1);|-1);|^local sweep
time-left-ignores-checkpoint-wall|src/sweep/sweep_local.cpp|slots[i].resumed ? checkpoint_wall_s(jobs[i].dir) : 0;|0.0;|^local sweep
chain-runs-before-their-bed|src/sweep/sweep_command.cpp|            throw InputError(unready);|            (void)unready;|^sweep from another
chain-drops-bed-settings|src/sweep/sweep_jobs.cpp|job.bed_settings = found->second;|(void)found;|^sweep from another
chain-takes-old-format|src/sweep/other_sweep.cpp|format < figures_bed_format|format < 0|^sweep from another
chain-takes-other-settings|src/sweep/other_sweep.cpp|                   !d.empty()) {|                   d.empty() && false) {|^sweep from another
chain-study-absolute-sweep|src/sweep/study.cpp|    own.bed_sweep = relative_to(spec.bed_sweep, study);\n||^sweep from another
chain-moved-folders-lost|src/sweep/run_settings.cpp|: sweep_dir.parent_path() / made_in.parent_path().filename() / made_in.filename() / "run.yaml";|: fs::path("/nonexistent");|^sweep from another
time-left-ignores-outside-runs|src/sweep/sweep_local.cpp|count_finished_run(j.is_bed ? beds : drives, recorded_wall_s(j.dir));|(void)j;|^local sweep
chain-ignores-bed-bytes|src/sweep/run_settings.cpp|if (wanted.compare_bed_bytes && !made.bed_bytes.empty()|if (false && !made.bed_bytes.empty()|^sweep from another
gather-warns-before-any-run|src/sweep/gather.cpp|if (result.finished > 0 && std::find(|if (std::find(|^sweep: 2 seeds
held-pile-not-in-world|src/run/pile_drive.cpp|    const Eigen::Vector2d origin = pile_origin(ctx, k, tip);|    const Eigen::Vector2d origin = pile_origin(ctx, k, tip + (k < int(ctx.results.size()) && ctx.results[k].held ? 1.0 : 0.0));|^from state
paper-ratio-inverted|tools/paper_tables.py|math.log(x / y) for x, y in pairs|math.log(y / x) for x, y in pairs|^paper tables
paper-ratio-wide-band|tools/paper_tables.py|if abs(z) <= 2 else|if abs(z) <= 20 else|^paper tables
paper-ratio-zero-unsaid|tools/paper_tables.py|    left_out = f"; {zeros} bed|    left_out = "" and f"; {zeros} bed|^paper tables
chain-refusal-leaves-folder|src/sweep/sweep_command.cpp|if (!existed) fs::remove_all(dir, ec);|(void)existed;|^sweep from another|^sweep --slurm: every
chain-refusal-writes-runs|src/sweep/sweep_command.cpp|            throw InputError(unready);\n|            write_file_atomically((dir / "runs.csv").string(), table_to_csv(runs)), throw InputError(unready);\n|^sweep from another|^sweep --slurm: every
park-drops-gone-on-from|tools/park.sh|            gone+=("$g")\n||^park
unpark-no-study-run|tools/park.sh|                cp -rp "$kept" "$run_dir"\n||^park
park-forgets-old-archive|tools/park.sh|from=$work/old/gone_on_from/$g|from=/nonexistent|^park
park-ignores-stopped-run-bed|tools/park.sh|    if len(parts) >= 3 and parts[-1] == "final.bed"|    if False and len(parts) >= 3|^park
bed-maker-any-save-bed|third_party_adapters/yaml/yaml_scenario.cpp|LoadFile(scenario_file)["preparation"]["save_bed"]|LoadFile(scenario_file)["notes"]|^a missing bed|^beds: a missing
EOF
)

work=$(mktemp -d /tmp/crushbox-mutation.XXXXXX)
trap 'rm -rf "$work"' EXIT
echo "mutation check: copying the tree to $work"
(cd "$root" && git ls-files -z --cached --others --exclude-standard | xargs -0 cp --parents -t "$work")
build="$work/build"

build_tree() { cmake --build "$build" -j "$jobs" > "$work/build.log" 2>&1; }
# the tests of `filter` that fail or are skipped, one per line ("name (Failed)" / "name (Skipped)")
run_tests() {
    local filter=$1
    local args=(-j "$jobs")
    [ "$full" = 1 ] || args+=(-R "$filter")
    (cd "$build" && ctest "${args[@]}" > "$work/ctest.log" 2>&1) || true
    sed -n 's/^[[:space:]]*[0-9]\+ - \(.*\) (\([^()]*\))$/\1 (\2)/p' "$work/ctest.log" | sort -u
}
have_slurm() { command -v slurmctld >/dev/null && command -v munged >/dev/null && { [ "$(id -u)" = 0 ] || sudo -n true 2>/dev/null; }; }
run_slurm() { bash "$work/tests/slurm/test_slurm.sh" "$build/crushbox" > "$work/slurm.log" 2>&1 && echo pass || echo fail; }

cmake -S "$work" -B "$build" -DCMAKE_BUILD_TYPE=Release > /dev/null
echo "mutation check: building (first build, a few minutes)"
build_tree || { tail -n 30 "$work/build.log"; echo "mutation check: the unmutated tree does not build" >&2; exit 1; }

# the baseline: every filter's tests pass on the unmutated tree
filters=$(cut -d'|' -f5- <<< "$mutations" | grep -v '^SLURM$' | paste -sd'|')
baseline=$(run_tests "$filters")
if [ -n "$baseline" ]; then
    echo "mutation check: the unmutated tree fails these tests, fix them first:" >&2
    echo "$baseline" >&2
    exit 1
fi
if have_slurm && [ "$(run_slurm)" = fail ]; then
    echo "mutation check: tests/slurm/test_slurm.sh fails on the unmutated tree:" >&2
    tail -n 20 "$work/slurm.log" >&2
    exit 1
fi

report="$work/report.md"
printf '| mutation | caught by |\n|---|---|\n' > "$report"
missed=0
while IFS='|' read -r name file text replacement filter rest; do
    [ -n "$rest" ] && filter="$filter|$rest"
    if [ ${#only[@]} -gt 0 ] && [[ ! " ${only[*]} " == *" $name "* ]]; then continue; fi
    echo "mutation check: $name ($file)"
    cp "$work/$file" "$work/$file.orig"
    python3 - "$work/$file" "$text" "$replacement" <<'PY' || { echo "mutation $name no longer applies to $file" >&2; exit 1; }
import sys
path, text, repl = sys.argv[1], sys.argv[2].replace('\\n', '\n'), sys.argv[3].replace('\\n', '\n')
s = open(path).read()
if s.count(text) != 1:
    sys.exit(1)
open(path, 'w').write(s.replace(text, repl))
PY
    caught=""
    if ! build_tree; then
        caught="the build"
    elif [ "$filter" = SLURM ]; then
        if have_slurm; then
            if [ "$(run_slurm)" = fail ]; then
                caught="tests/slurm/test_slurm.sh ($(grep -m1 'FAILED' "$work/slurm.log" | sed 's/^test-slurm: //'))"
            fi
        else
            caught="not run (no Slurm here: make test-slurm installs it)"
        fi
    else
        caught=$(run_tests "$filter" | sed 's/$/;/' | tr '\n' ' ' | sed 's/; $//')
    fi
    if [ -z "$caught" ]; then caught="**nothing**"; missed=$((missed + 1)); fi
    printf '| %s | %s |\n' "$name" "$caught" | tee -a "$report"
    mv "$work/$file.orig" "$work/$file"
    touch "$work/$file"
done <<< "$mutations"
build_tree   # back to the unmutated binaries (nothing is kept, but a failed restore would show)

echo
cat "$report"
[ "$missed" = 0 ] || { echo "mutation check: $missed mutation(s) caught by no test" >&2; exit 1; }
