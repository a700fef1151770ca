#pragma once
// The names gather gives the figures of a run's summary.yaml (docs/output-files.md), which the sweep file's
// `figures` may name: pile 0's per-pile figures under their own names (the first listed: a held
// pile of a final.bed, where it carries figures), a further pile's as
// "<pile name>.<figure>", list items as "<figure>.<index>", mappings as "<figure>.<key>", the run
// totals under their own names except `steps`, which is "run.steps" (pile 0 has a `steps` too).
#include <array>
#include <string>

namespace crushbox {

constexpr std::array<const char*, 16> pile_figures = {
    "final_tip_N", "final_outer_shaft_N", "final_inner_shaft_N", "final_total_N", "depth_m", "steps",
    "particles_start", "particles_end", "crushed", "max_generation", "ground_heave_m", "speed_m_s", "inertial_number",
    "tip_ratio", "outer_shaft_ratio", "total_ratio"};
constexpr std::array<const char*, 16> run_figures = {
    "wall_s", "steps_per_s", "fines_kg", "escaped_discs", "escaped_kg", "run.steps", "time_step_s", "max_overlap_fraction",
    "deep_overlaps_max", "force_balance_error_mean", "force_balance_error_max", "profile_s.solve", "profile_s.gather",
    "profile_s.break", "profile_s.rebuild", "threaded_steps"};
constexpr const char* run_steps_name = "run.steps";

// true for a name the rule above can give (a pile prefix may be any pile name)
inline bool is_summary_figure(const std::string& name)
{
    auto is_one_of = [](const std::string& n, const auto& names) {
        for (const char* k : names)
            if (n == k) return true;
        return false;
    };
    auto is_pile_figure = [&](const std::string& n) {
        const std::string counts = "generation_counts.";
        if (n.rfind(counts, 0) == 0 && n.size() > counts.size())
            return n.find_first_not_of("0123456789", counts.size()) == std::string::npos;
        return is_one_of(n, pile_figures);
    };
    if (is_one_of(name, run_figures) || name == "stopped.step" || is_pile_figure(name)) return true;
    const std::size_t dot = name.find('.');
    return dot != std::string::npos && dot > 0 && is_pile_figure(name.substr(dot + 1));
}

} // namespace crushbox
