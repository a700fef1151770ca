#pragma once
// Which shipped scenario makes a missing bed, so that the error for a sample.bed that does not
// exist can name the command that makes it (docs/scenario-guide.md, "Scenarios").
#include <functional>
#include <string>

namespace crushbox {

// A scenario file's preparation.save_bed as written ("" when it has none or cannot be read): the
// YAML adapter's saved_bed_of (third_party_adapters/yaml/yaml_scenario.hpp) reads it.
using SaveBedOf = std::function<std::string(const std::string& scenario_file)>;

// The scenario file (*.yaml) in `scenario_folder` or the folder above it, other than `reader` (the
// scenario that reads the bed), whose preparation.save_bed (`save_bed_of`), taken relative to that
// file, is `bed_path`; the first by name, or "" when none is. The path is given relative to the
// working directory when it lies under it.
std::string find_bed_maker(const std::string& bed_path, const std::string& scenario_folder, const std::string& reader,
                           const SaveBedOf& save_bed_of);

} // namespace crushbox
