#pragma once
// Warnings (SPEC section 1): keys written in the file or by --set that the chosen method ignores,
// and scenes that are legal but probably not meant. Located like errors; they never stop a run.
#include <vector>

#include "input_error.hpp"
#include "scenario.hpp"
#include "source_map.hpp"

namespace crushbox {

std::vector<Problem> scenario_warnings(const Scenario& scenario, const SourceMap& where);

} // namespace crushbox
