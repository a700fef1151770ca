#pragma once
// A sweep folder's own runs made at other settings than the sweep's with this build (run_settings.hpp:
// a scenario file edited since, a --set changed in the sweep file, another physics revision): a
// finished or half-done drive of that kind is not the sweep's answer, so it is set aside and run again.
// So is a half-done run whose checkpoint is of another build's format (run/checkpoint.hpp), which
// `run --resume` cannot read.
#include <string>

#include "sweep/sweep_jobs.hpp"
#include "sweep/sweep_table.hpp"

namespace crushbox {

// the folder inside a sweep folder that set-aside runs are moved to (stale/<run folder>, then
// stale/<run folder>.2, ...)
constexpr const char* stale_folder = "stale";

// Moves each bed and drive of the sweep whose folder holds a finished run or a checkpoint made at other
// settings, or a checkpoint of another format version, into the sweep folder's stale/, so that the sweep runs it afresh; a line on stderr names it
// and the first difference unless `quiet`. A drive's settings include its bed's, so the drives into a
// bed set aside follow it. Returns how many were moved.
int set_aside_stale_runs(const SweepTable& beds, const SweepTable& runs, const SweepPaths& paths, bool quiet);

} // namespace crushbox
