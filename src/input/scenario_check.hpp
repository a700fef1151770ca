#pragma once
// The one validation of a scenario read from a file: every problem, located, at once.
#include <vector>

#include "input/bed_maker.hpp"
#include "input/source_map.hpp"
#include "model/input_error.hpp"
#include "model/pile_spec.hpp"
#include "model/scenario.hpp"

namespace crushbox {

// `save_bed_of` reads another scenario's preparation.save_bed, so that a missing sample.bed's error
// can name the scenario that makes it (input/bed_maker.hpp); without it the error names none.
std::vector<Problem> check_scenario(const Scenario& scenario, const SourceMap& where, const SaveBedOf& save_bed_of = {});

} // namespace crushbox
