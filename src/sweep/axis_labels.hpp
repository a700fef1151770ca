#pragma once
// The axis labels of gather's charts: a summary.yaml figure or a swept scenario key with its unit
// ("final_total_N (N)", "piles.0.speed (m/s)"), from the output table (files/output_columns.hpp)
// and the scenario key reference; a name without a unit stays as it is.
#include <string>

namespace crushbox {

// a figure as gather names it (model/summary_figures.hpp): "final_total_N", "second.final_tip_N",
// "profile_s.solve", "generation_counts.2", "run.steps"
std::string figure_axis_label(const std::string& figure);

// a scenario key as a sweep's group_by names it: "piles.0.speed", "seed"
std::string key_axis_label(const std::string& key);

} // namespace crushbox
