#pragma once
// crushbox sweep --slurm: the runs as Slurm job arrays. Writes into the sweep folder
//   bed.sbatch     one array task per line of beds.csv (only with a bed)
//   runs.sbatch    one array task per line of runs.csv
//   gather.sbatch  crushbox gather, once the drives have ended (whatever their exit status)
// and submits them with `sbatch --parsable`: the drives with --dependency=afterok:<bed job> (and
// --kill-on-invalid-dep=yes, so they are cancelled rather than left pending when a bed fails), gather
// with --dependency=afterany:<drive job>. Each task looks up its line of the table by
// $SLURM_ARRAY_TASK_ID and runs the command of sweep_jobs.hpp, with the same skip / resume rule and
// exit_status file as the local workers. Slurm's own log of each task: slurm/<job>-<task>.out.
#include <string>
#include <vector>

#include "sweep/sweep_jobs.hpp"

namespace crushbox {

struct SlurmOptions {
    std::string program;                // absolute path of the crushbox binary the tasks run
    std::string name;                   // the sweep's, for the job names
    std::vector<std::string> options;   // --slurm-option values, each written as an #SBATCH line
};

struct SlurmJobs {
    std::string bed, runs, gather;   // job ids; bed is "" without a bed
};

// the text of one task script; `table` is beds.csv or runs.csv, `count` its rows
std::string slurm_task_script(const SweepPaths& paths, const SlurmOptions& options, bool beds, int count);
std::string slurm_gather_script(const SweepPaths& paths, const SlurmOptions& options);

// writes the scripts and submits them; throws std::runtime_error when sbatch is missing or refuses
SlurmJobs submit_slurm(const SweepPaths& paths, const SlurmOptions& options, int bed_count, int run_count);

} // namespace crushbox
