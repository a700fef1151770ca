#pragma once
// Reading a run's summary.yaml (docs/output-files.md) back as named numbers, for gather. Names follow
// src/model/summary_figures.hpp; text values (pile names, a stop reason) are left out.
#include <string>
#include <utility>
#include <vector>

namespace crushbox {

using Figures = std::vector<std::pair<std::string, double>>;   // in file order

// throws std::runtime_error naming the file when it cannot be read or is not YAML
Figures read_summary_figures(const std::string& path);

} // namespace crushbox
