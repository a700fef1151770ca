#pragma once
// Where one run of a sweep stands, read from its folder (the same rule in the local workers and the
// Slurm task scripts): finished = summary.yaml present, no checkpoint, and its recorded exit status
// 0 (or none recorded); resumable = a checkpoint (state/checkpoint.txt) is there; else it starts afresh.
// The exit status of each run is recorded in DIR/exit_status (one number and a line break) by whoever
// started it, so that gather reads it the same way after local and Slurm sweeps.
#include <string>

namespace crushbox {

enum class RunState { finished, resumable, fresh };

RunState run_state(const std::string& dir);

// "" when no exit status is recorded
std::string read_exit_status(const std::string& dir);
void write_exit_status(const std::string& dir, int status);

// the file names inside a run folder that this rule reads
constexpr const char* exit_status_file = "exit_status";
constexpr const char* run_log_file = "log.txt";

} // namespace crushbox
