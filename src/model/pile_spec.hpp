#pragma once
// The geometry a pile's scenario keys give before any outline is built: a polygon's vertices as
// points, and the pile's half width (the container check, the ground surface under it, the heave).
#include <Eigen/Core>
#include <vector>

#include "model/scenario.hpp"

namespace crushbox {

// A polygon pile's `vertices` as points, m, pile frame.
std::vector<Eigen::Vector2d> pile_vertices(const PileSpec& pile);

// Half the outer width of a pile, m.
double pile_half_width(const PileSpec& pile);

} // namespace crushbox
