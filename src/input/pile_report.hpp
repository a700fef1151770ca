#pragma once
// What `crushbox check` adds after the resolved scenario, as YAML comments: each polygon pile's
// outline, edge by edge, with the face each edge is summed into (tip, outer_shaft, inner_shaft).
#include <string>

#include "model/scenario.hpp"

namespace crushbox {

// "" when the scenario has no polygon pile
std::string polygon_face_report(const Scenario& scenario);

} // namespace crushbox
