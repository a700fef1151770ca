#pragma once
// crushbox sweep FILE.yaml [--jobs N] [--out DIR] [--beds-from DIR] [--only KEY=VALUES] [--slurm [--slurm-option=OPT]...] (docs/command-line.md, docs/sweeps.md):
// reads and checks the sweep file (and that its grid keys are keys of the scenarios), writes the sweep
// folder's runs.csv, beds.csv and sweep.yaml, then runs everything on local workers and gathers, or
// submits Slurm job arrays.
#include <string>
#include <vector>

namespace crushbox {

struct SweepOptions {
    std::string file;
    std::string out;                          // "" = runs/<sweep>
    int jobs = 0;                             // local workers; 0 = the cores
    bool quiet = false;
    bool slurm = false;
    std::vector<std::string> slurm_options;   // #SBATCH lines
    std::string beds_from;                    // another sweep folder to copy finished beds from ("" none)
    std::vector<std::string> only;            // KEY=VALUE[,VALUE...]: run only the combinations with those values
};

// Exit status of a local sweep: 0 all runs succeeded; 3 some run became unhealthy (exit 3); else 1
// when some run failed (exit 2 or other) or was not started because its bed failed; 130 / 143 when
// SIGINT / SIGTERM stopped it. A submitted Slurm sweep: 0. Throws InputError for a bad sweep file or
// folder (exit 2), std::runtime_error otherwise (exit 1).
int sweep_command(const SweepOptions& options);

} // namespace crushbox
