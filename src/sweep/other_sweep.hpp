#pragma once
// A sweep whose drives go on from another sweep's runs (`bed: {sweep: FILE, run: {...}, per: [...]}`,
// docs/sweeps.md "Going on from another sweep's runs"): the paper's second pile driven from the end
// of the flat pile's drive in the shapes sweep, as PFC's `restore`, instead of driving the flat pile
// again. Each drive reads the final.bed of the other sweep's run whose grid values are this run's
// values of the per keys and bed.run's; the other sweep's folder is the one of its name beside this
// sweep's folder (runs/<its name> where both sweeps write to runs/, the default). One link only: the
// other sweep makes its own beds (bed.scenario) or none.
#include <string>
#include <vector>

#include "input/source_map.hpp"
#include "model/input_error.hpp"
#include "model/sweep_spec.hpp"
#include "sweep/sweep_grid.hpp"
#include "sweep/sweep_jobs.hpp"
#include "sweep/sweep_table.hpp"

namespace crushbox {

// final.bed's format that carries the figures of the piles a run drove (docs/beds-and-resume.md): a
// drive from an older one reports no ratio to the pile it follows
inline constexpr int figures_bed_format = 4;

struct OtherSweep {
    SweepSpec spec;                // its sweep file, read (the file as this sweep file names it)
    std::string file;              // that file's path, as `crushbox sweep` would be given it
    std::string dir;               // its sweep folder, absolute
    SweepPlan plan;                // its grid's runs
    std::vector<SweepJob> jobs;    // its jobs, as it would run them now
};

// The sweep paths of `spec` (read from its file, or a sweep folder's copy) in `sweep_dir`, with the
// settings of the other sweep's runs when it has a bed.sweep. Throws InputError naming bed.sweep when
// the other sweep file does not read, is itself a bed.sweep, or its grid and bed.run and bed.per do
// not name one run of it for each run of this grid.
// `other`: that sweep read already (read_other_sweep), or nullptr to read it here.
SweepPaths sweep_paths(const SweepSpec& spec, const std::string& sweep_dir, const SourceMap& where, const OtherSweep* other = nullptr);

// the other sweep of a spec with a bed.sweep, checked as above; `runs` is this sweep's runs.csv,
// whose bed column this sets to each run's ../<other folder>/<run>/final.bed (relative to this sweep's)
OtherSweep read_other_sweep(const SweepSpec& spec, const std::string& sweep_dir, const SourceMap& where, SweepTable* runs);

// a problem at bed.sweep for each drive of `jobs` still to run (not finished) whose other sweep's run
// is not finished at that sweep's settings with a final.bed of figures_bed_format or later: what it
// lacks and the command that makes it
std::vector<Problem> unready_runs_gone_on_from(const std::vector<SweepJob>& jobs, const OtherSweep& other, const SourceMap& where);

} // namespace crushbox
