#pragma once
// Warnings (docs/command-line.md): keys written in the file or by --set that the chosen method ignores,
// and scenes that are legal but probably not meant. Located like errors; they never stop a run.
#include <vector>

#include "input/source_map.hpp"
#include "model/input_error.hpp"
#include "model/scenario.hpp"

namespace crushbox {

std::vector<Problem> scenario_warnings(const Scenario& scenario, const SourceMap& where);

} // namespace crushbox
