#pragma once
// Part of a sweep's grid (`crushbox sweep FILE --only KEY=V1,V2`, docs/sweeps.md): a study grows a
// few beds at a time, so a sweep may run only the combinations whose KEY is one of the values given
// (every --only must hold), and the beds those need. The sweep folder's runs.csv and tables still
// cover the whole grid; the other combinations are left as they are (not run, or finished before).
#include <string>
#include <utility>
#include <vector>

#include "model/input_error.hpp"
#include "model/sweep_spec.hpp"
#include "sweep/sweep_table.hpp"

namespace crushbox {

struct GridFilter {
    std::vector<std::pair<std::string, std::vector<std::string>>> keep;   // key -> the values kept
    bool empty() const { return keep.empty(); }
};

// The --only options, each KEY=VALUE[,VALUE...] with KEY a grid key and each VALUE one of its values
// as the sweep file writes it; a problem naming what is allowed for each one that is not.
GridFilter parse_grid_filter(const std::vector<std::string>& only, const std::vector<GridAxis>& grid,
                             std::vector<Problem>& problems);

// the rows of `table` (runs.csv or beds.csv: columns `table.keys`) that the filter keeps; a key that
// is not a column of the table (a grid key the beds do not vary by) keeps every row
SweepTable filtered(const SweepTable& table, const GridFilter& filter);

} // namespace crushbox
