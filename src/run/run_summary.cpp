#include "run/run_summary.hpp"

#include <algorithm>
#include <cmath>

#include "files/atomic_file.hpp"
#include "model/number_format.hpp"
#include "model/pile_spec.hpp"
#include "model/text_join.hpp"
#include "run/physics_parameters.hpp"

namespace crushbox {

namespace {

// a YAML double-quoted scalar
std::string quoted(const std::string& text)
{
    std::string q = "\"";
    for (char c : text) {
        if (c == '"' || c == '\\') q += '\\';
        if (c == '\n') q += "\\n";
        else q += c;
    }
    return q + "\"";
}

} // namespace

void write_summary(const RunContext& ctx, const PreparationState& prep, const std::vector<PileResult>& results,
                   const std::string& stopped)
{
    std::string s = "piles:\n";
    bool any = false;
    for (std::size_t k = 0; k < results.size(); ++k) {
        const PileResult& r = results[k];   // the piles in order, as they were driven
        if (r.held && !r.carried) continue; // a final.bed's pile whose figures the bed does not carry
        any = true;
        s += "  - name: \"" + r.name + "\"\n";
        if (r.held) s += "    held: true\n";   // driven by the run that wrote the final.bed: its figures
        s += "    final_tip_N: " + format_number(r.final_forces.tip_N) + "\n";
        s += "    final_outer_shaft_N: " + format_number(r.final_forces.outer_shaft_N) + "\n";
        s += "    final_inner_shaft_N: " + format_number(r.final_forces.inner_shaft_N) + "\n";
        s += "    final_total_N: " + format_number(r.final_forces.total_N()) + "\n";
        s += "    depth_m: " + format_number(reported_depth(r.depth_m)) + "\n";
        s += "    steps: " + std::to_string(r.steps) + "\n";
        s += "    particles_start: " + std::to_string(r.particles_start) + "\n";
        s += "    particles_end: " + std::to_string(r.particles_end) + "\n";
        s += "    crushed: " + std::to_string(r.crushed) + "\n";
        s += "    max_generation: " + std::to_string(r.max_generation) + "\n";
        s += "    generation_counts: [" + join_text(r.generation_counts, ", ", [](long long c) { return std::to_string(c); }) + "]\n";
        s += "    ground_heave_m: " + format_number(r.ground_heave_m) + "\n";
        const PileSpec& spec = ctx.scenario.piles[k];
        const double speed = r.held ? r.carried_speed_m_s : pile_speed(spec, ctx.scenario.solver);
        const double inertial = inertial_number(speed, 2 * pile_half_width(spec), r.mean_diameter_m, r.final_forces.tip_N,
                                                ctx.scenario.material.density);
        s += "    speed_m_s: " + format_number(speed) + "\n";
        // a pile driven to the tip of an earlier one (of this run, or held with its figures): its final
        // forces over that pile's
        const std::string& follows = r.held ? r.carried_follows : spec.to_tip_of;
        for (std::size_t j = 0; j < k; ++j)
            if (!follows.empty() && results[j].name == follows && (!results[j].held || results[j].carried)) {
                const PileForces& mine = r.final_forces;
                const PileForces& theirs = results[j].final_forces;
                // (left out where that pile's force is 0)
                auto ratio = [&](const char* name, double a, double b) {
                    if (b != 0) s += std::string("    ") + name + ": " + format_number(a / b) + "\n";
                };
                ratio("tip_ratio", mine.tip_N, theirs.tip_N);
                ratio("outer_shaft_ratio", mine.outer_shaft_N, theirs.outer_shaft_N);
                ratio("total_ratio", mine.total_N(), theirs.total_N());
            }
        s += "    inertial_number: " + (std::isfinite(inertial) ? format_number(inertial) : std::string(".inf")) + "\n";
    }
    if (!any) s = "piles: []\n";
    const double wall = ctx.wall_s();
    s += "wall_s: " + format_number(wall) + "\n";
    const long long steps = ctx.step - ctx.first_step;   // this run's (a run from a final.bed starts at its step)
    s += "steps_per_s: " + format_number(double(steps) / std::max(wall, 1e-9)) + "\n";
    s += "fines_kg: " + format_number(ctx.fines_kg) + "\n";
    s += "escaped_discs: " + std::to_string(ctx.escaped) + "\n";
    s += "escaped_kg: " + format_number(ctx.escaped_kg) + "\n";
    s += "steps: " + std::to_string(steps) + "\n";
    s += "time_step_s: " + format_number(ctx.engine->settings().time_step) + "\n";
    s += "max_overlap_fraction: " + format_number(ctx.diagnostics.max_overlap_fraction) + "\n";
    s += "deep_overlaps_max: " + std::to_string(ctx.diagnostics.max_deep_overlaps) + "\n";
    s += "force_balance_error_mean: " + format_number(ctx.diagnostics.balance_error_mean()) + "\n";
    s += "force_balance_error_max: " + format_number(ctx.diagnostics.balance_error_max) + "\n";
    s += "profile_s: {solve: " + format_number(ctx.profile.solve_s) + ", gather: " + format_number(ctx.profile.gather_s) +
         ", break: " + format_number(ctx.profile.break_s) + ", rebuild: " + format_number(ctx.profile.rebuild_s) + "}\n";
    s += "threaded_steps: " + std::to_string(ctx.profile.threaded_steps) + "\n";
    std::string unsettled;
    if (prep.settle_unsettled) unsettled += "settle";
    if (prep.unload_unsettled) unsettled += std::string(unsettled.empty() ? "" : ", ") + "unload";
    s += "unsettled_stages: [" + unsettled + "]\n";
    if (!stopped.empty()) s += "stopped: {step: " + std::to_string(ctx.step) + ", reason: " + quoted(stopped) + "}\n";
    write_file_atomically(ctx.out_dir + "/summary.yaml", s);
}

PileResult held_result(const std::vector<HeldPile>& held, std::size_t k)
{
    const HeldPile& h = held[k];
    PileResult r;
    r.name = h.spec.name;
    r.held = true;
    r.tip_elevation_m = h.tip_elevation_m;
    if (!h.figures) return r;
    const DrivenFigures& f = *h.figures;
    r.carried = true;
    r.carried_speed_m_s = f.speed_m_s;
    r.final_forces = PileForces{f.tip_N, f.outer_shaft_N, f.inner_shaft_N};
    r.depth_m = f.depth_m;
    r.steps = f.steps;
    r.particles_start = std::size_t(f.particles_start);
    r.particles_end = std::size_t(f.particles_end);
    r.crushed = f.crushed;
    r.max_generation = f.max_generation;
    r.generation_counts = f.generation_counts;
    r.ground_heave_m = f.ground_heave_m;
    r.mean_diameter_m = f.mean_diameter_m;
    if (f.follows >= 0) r.carried_follows = held[std::size_t(f.follows)].spec.name;
    return r;
}

std::optional<DrivenFigures> figures_of(const RunContext& ctx, std::size_t k)
{
    const PileResult& r = ctx.results[k];
    if (r.held && !r.carried) return std::nullopt;
    DrivenFigures f;
    f.tip_N = r.final_forces.tip_N;
    f.outer_shaft_N = r.final_forces.outer_shaft_N;
    f.inner_shaft_N = r.final_forces.inner_shaft_N;
    f.depth_m = r.depth_m;
    f.steps = r.steps;
    f.particles_start = (long long)r.particles_start;
    f.particles_end = (long long)r.particles_end;
    f.crushed = r.crushed;
    f.max_generation = r.max_generation;
    f.generation_counts = r.generation_counts;
    f.ground_heave_m = r.ground_heave_m;
    f.mean_diameter_m = r.mean_diameter_m;
    f.speed_m_s = r.held ? r.carried_speed_m_s : pile_speed(ctx.scenario.piles[k], ctx.scenario.solver);
    const std::string& follows = r.held ? r.carried_follows : ctx.scenario.piles[k].to_tip_of;
    for (std::size_t j = 0; j < ctx.results.size() && !follows.empty(); ++j)
        if (ctx.results[j].name == follows) f.follows = int(j);
    return f;
}

} // namespace crushbox
