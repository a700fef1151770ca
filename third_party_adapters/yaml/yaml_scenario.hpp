#pragma once
// Reading a scenario file (and --set overrides) into the plain structs of src/model/scenario.hpp,
// and writing a resolved scenario back as YAML. The only place yaml-cpp is used for scenarios.
#include <string>
#include <vector>

#include "input/source_map.hpp"
#include "model/scenario.hpp"

namespace crushbox {

// Reads `path`, applies each "KEY=VALUE" of `overrides`, fills every key into a Scenario.
// A missing file or a YAML syntax error throws InputError; wrong types, unknown keys and bad
// --set paths are appended to `problems` (the key keeps its default) so that the checks after
// reading can add theirs and all are reported at once. `where` receives every key's location.
Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides, SourceMap& where,
                       std::vector<Problem>& problems);

// A scenario file's preparation.save_bed as written, "" when it has none or is not YAML that can be
// read (the bed maker's lookup, input/bed_maker.hpp).
std::string saved_bed_of(const std::string& scenario_file);

// The resolved scenario (every default filled in) as a YAML document.
std::string scenario_to_yaml(const Scenario& scenario);

} // namespace crushbox
