#pragma once
// The one validation of a scenario read from a file: every problem, located, at once.
#include <vector>

#include "input/source_map.hpp"
#include "model/input_error.hpp"
#include "model/pile_spec.hpp"
#include "model/scenario.hpp"

namespace crushbox {

std::vector<Problem> check_scenario(const Scenario& scenario, const SourceMap& where);

} // namespace crushbox
