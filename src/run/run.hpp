#pragma once
// A whole run: sample, preparation, the piles one after another, and the output folder of docs/output-files.md.
#include <functional>
#include <string>

#include "model/scenario.hpp"
#include "physics/breakage_pass.hpp"
#include "physics/engine.hpp"

namespace crushbox {

struct RunOptions {
    std::string out_dir;          // already resolved (--out, output.directory or runs/<name>)
    std::string resolved_yaml;    // the scenario with every default, for run.yaml
    std::string identity_yaml;    // the same of checkpoint_identity (run_start.hpp): the checkpoint's fingerprint
    std::string version;          // crushbox version, for run.yaml
    std::string command_line;     // for run.yaml
    bool quiet = false;
    bool resume = false;          // continue from DIR/state/checkpoint.txt when there is one
    bool progress = true;         // the progress line (only shown on a terminal)
    // what the user is told beside the progress line (where a run resumed, a finished run replaced)
    std::function<void(const std::string&)> notice;
    // a warning found while running, on the scenario key it concerns (KEY.PATH): the caller prints it
    // located at that key (FILE:LINE:COLUMN, docs/command-line.md); not called when quiet
    std::function<void(const std::string& key_path, const std::string& text)> warn;
};

// The output folder a scenario writes to when --out is not given.
std::string default_out_dir(const Scenario& scenario);

// Throws InputError for bad input found before anything is written (bed file, output folder),
// WriteError when an output file cannot be written (full disk, removed folder), HealthError when the
// simulation becomes unhealthy (after writing summary.yaml with `stopped`, a frame and the last
// checkpoint), Stopped after SIGINT / SIGTERM (after writing the last checkpoint).
void run_scenario(const Scenario& scenario, const RunOptions& options);

} // namespace crushbox
