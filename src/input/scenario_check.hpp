#pragma once
// The one validation of a scenario read from a file: every problem, located, at once.
#include <Eigen/Core>
#include <vector>

#include "input_error.hpp"
#include "scenario.hpp"
#include "source_map.hpp"

namespace crushbox {

std::vector<Problem> check_scenario(const Scenario& scenario, const SourceMap& where);

// A polygon pile's `vertices` as points, m, pile frame.
std::vector<Eigen::Vector2d> pile_vertices(const PileSpec& pile);

// Half the outer width of a pile, m (for the container check and for the ground surface under it).
double pile_half_width(const PileSpec& pile);

} // namespace crushbox
