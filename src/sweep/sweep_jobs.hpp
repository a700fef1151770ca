#pragma once
// The crushbox command of each run of a sweep, the same for the local workers and (spelt in bash) the
// Slurm task scripts:
//   crushbox run SCENARIO --out DIR --quiet --set solver.threads=1 --set KEY=VALUE... [--set BED] [--resume]
// where BED is preparation.save_bed='SWEEP/beds/.../bed.bed' for a bed run and
// sample.bed='SWEEP/beds/.../bed.bed' for a drive (absolute paths, so the scenario's folder does not matter);
// a drive going on from another sweep's run (bed.sweep: sweep/other_sweep.hpp) reads that run's final.bed.
#include <map>
#include <string>
#include <vector>

#include "sweep/sweep_table.hpp"

namespace crushbox {

struct SweepPaths {
    std::string sweep_dir;      // absolute
    std::string scenario;       // absolute
    std::string bed_scenario;   // absolute; "" without a bed
    // bed.sweep: the settings, as a bed (run_settings.hpp's RunSettings::bed), of the other sweep's
    // run each drive goes on from, by its bed as runs.csv names it (sweep/other_sweep.hpp)
    std::map<std::string, std::string> bed_settings;
};

struct SweepJob {
    bool is_bed = false;
    std::string folder;                  // relative to the sweep folder, for messages
    std::string dir;                     // absolute run folder
    std::vector<std::string> arguments;  // after the program name, without --resume
    std::string bed;                     // the bed file it writes (a bed run) or reads (a drive), absolute; "" none
    int depends_on = -1;                 // the job (an index into the list) that must succeed first
    std::string bed_settings;            // a drive into another sweep's run's final.bed: that run's settings as a bed
};

// the bed runs first (in beds.csv order), then the drives (in runs.csv order)
std::vector<SweepJob> sweep_jobs(const SweepTable& beds, const SweepTable& runs, const SweepPaths& paths);

// `jobs` without the bed runs that no unfinished drive needs (a drive a study or an earlier sweep
// finished needs no bed), the drives' depends_on renumbered
std::vector<SweepJob> without_unneeded_beds(const std::vector<SweepJob>& jobs);

// a text as a single-quoted YAML scalar ('it''s')
std::string yaml_quoted(const std::string& text);

} // namespace crushbox
