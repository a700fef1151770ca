#pragma once
// Reading a scenario file (and --set overrides) into the plain structs of src/scenario.hpp,
// and writing a resolved scenario back as YAML. The only place yaml-cpp is used for scenarios.
#include <string>
#include <vector>

#include "scenario.hpp"
#include "source_map.hpp"

namespace crushbox {

// Reads `path`, applies each "KEY=VALUE" of `overrides`, fills every key into a Scenario.
// Syntax errors, wrong types, unknown keys and bad --set paths are collected and thrown
// together as an InputError; `where` receives the location of every key that was read.
Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides, SourceMap& where);

// The resolved scenario (every default filled in) as a YAML document.
std::string scenario_to_yaml(const Scenario& scenario);

} // namespace crushbox
