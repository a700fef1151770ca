#pragma once
// The settings a run was made at, as a study compares them (docs/sweeps.md, "Studies"): the
// physics revision its run.yaml names (model/physics_revision.hpp; 0 before run.yaml named one) and
// its resolved scenario, without comment lines and without the path of its sample's bed (a sweep
// folder's own path: the same bed is elsewhere on another machine or day).
#include <string>

#include "sweep/sweep_jobs.hpp"

namespace crushbox {

struct RunSettings {
    int physics_revision = 0;
    std::string scenario;   // one line per key, as run.yaml writes them
};

// the settings of a run.yaml's text
RunSettings settings_of_run_yaml(const std::string& text);

// the settings of the run in folder `dir`, from its run.yaml (none there: revision 0 and no lines,
// which match no build)
RunSettings settings_of_run_folder(const std::string& dir);

// the settings `job` would run at with this build: its scenario and --set values resolved
RunSettings settings_of_job(const SweepJob& job);

// "" when `a` and `b` are the same settings; otherwise the first difference, for a message
// ("physics revision 0, this build 1", "line 'friction: 0.5' against 'friction: 0.7'")
std::string settings_difference(const RunSettings& made, const RunSettings& wanted);

} // namespace crushbox
