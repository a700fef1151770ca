#pragma once
// Refusals that need the discs a run starts from (docs/command-line.md: bad input, before any simulation):
// a generated sample taller than the container, a bed prepared in a container of another width, a pile
// deeper than the sample under it.
// For a valid scenario only (after check_scenario); generates the sample or reads the bed to know.
#include <string>
#include <vector>

#include "input/source_map.hpp"
#include "model/input_error.hpp"
#include "model/scenario.hpp"

namespace crushbox {

std::vector<Problem> check_sample_fit(const Scenario& scenario, const SourceMap& where);

// Why a bed whose container is `bed_width` m wide cannot start this scenario ("" when it can).
std::string bed_width_problem(double bed_width, const Scenario& scenario);

} // namespace crushbox
