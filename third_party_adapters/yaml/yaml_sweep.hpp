#pragma once
// Reading a sweep file (docs/sweeps.md) into the plain structs of src/model/sweep_spec.hpp, and
// writing one back (the copy gather reads in the sweep folder). The only place yaml-cpp reads sweeps.
#include <string>

#include "input/source_map.hpp"
#include "model/sweep_spec.hpp"

namespace crushbox {

// Throws InputError with every problem of the file, each at FILE:LINE:COLUMN: a missing or unreadable
// file, YAML syntax, unknown keys (with "did you mean"), wrong types, values that cannot be a folder
// name or a CSV cell, group_by / bed.per keys that are not grid keys, unknown figures.
// `where` receives the location of every key (grid.<key> for the grid's).
SweepSpec load_sweep(const std::string& path, SourceMap& where);

// The sweep as a YAML document, paths as they are in `spec`.
std::string sweep_to_yaml(const SweepSpec& spec);

} // namespace crushbox
