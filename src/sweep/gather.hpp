#pragma once
// crushbox gather DIR (docs/sweeps.md): the tables and charts of a sweep folder's runs.
//   sweep.csv   one row per run of runs.csv: index, folder, the swept values, exit_status (as recorded
//               in the run's exit_status file, "" when it never ran), every summary.yaml figure of a
//               finished run (names of summary_figures.hpp; empty for runs that did not finish)
//   groups.csv  group keys..., figure, count, mean, std, stderr: for every figure, the statistics over
//               the finished runs of each group of group_by values (std: n - 1; stderr = std / sqrt(n);
//               both empty when n < 2)
//   charts/<figure>.png   mean +- 2 standard errors per group, for each figure the sweep file names
//   sweep.md    the groups as a Markdown table of the named figures (mean ± standard error, n)
// Reads DIR/sweep.yaml (written by crushbox sweep) for group_by and figures, and DIR/runs.csv.
#include <string>
#include <vector>

namespace crushbox {

struct GatherResult {
    int runs = 0;          // rows of runs.csv
    int finished = 0;      // counted in the statistics
    int failed = 0;        // ran, and did not finish (exit status other than 0, or no summary.yaml)
    std::vector<std::string> warnings;   // e.g. a named figure no finished run has
    // a sweep with a study (sweep.yaml `study`): runs added to it now, and its finished and listed runs
    int added_to_study = 0, study_finished = 0, study_runs = 0;
};

// throws InputError when DIR is not a sweep folder, std::runtime_error when a file cannot be written
GatherResult gather(const std::string& dir);

} // namespace crushbox
