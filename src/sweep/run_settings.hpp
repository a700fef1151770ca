#pragma once
// The settings a run was made at, as a study compares them (docs/sweeps.md, "Studies"): the
// physics revision its run.yaml names (model/physics_revision.hpp; 0 before run.yaml named one), its
// resolved scenario, without comment lines and without the paths of its sample's bed and of a bed it
// saves (a sweep folder's own paths: the same bed is elsewhere on another machine or day), and, for a
// drive into a bed a sweep made, the same of the bed's run (the bed folder's run.yaml; in a study, the
// run's bed_run.yaml), so that a study does not mix runs into beds made at other settings.
#include <string>
#include <vector>

#include "sweep/sweep_jobs.hpp"

namespace crushbox {

struct RunSettings {
    int physics_revision = 0;   // a bed job's: its bed revision (model/physics_revision.hpp)
    bool bed_job = false;       // the settings a sweep's bed job would run at: a bed run's revision is compared as a bed's
    std::string scenario;   // one line per key, as run.yaml writes them
    std::string bed;        // the bed run's revision and scenario lines; "" for a drive not into a sweep's bed
    // a drive going on from another sweep's run (bed.sweep): the bytes of the final.bed it began from
    // (its run.yaml's `# sample.bed bytes N`) or, wanted, of the one there now; "" when not known
    // (a run.yaml that names none, a final.bed not on this machine): then not compared
    std::string bed_bytes;
    bool compare_bed_bytes = false;   // wanted settings of a bed.sweep drive: the bytes count (an ordinary drive's do not)
};

// a study's copy of the run.yaml of the bed a run was driven into
inline constexpr const char* bed_run_file = "bed_run.yaml";

// a bed run's settings as a drive's RunSettings::bed: its bed revision, then its scenario lines
std::string as_bed_settings(const RunSettings& bed_run);

// the settings of a run.yaml's text (no bed)
RunSettings settings_of_run_yaml(const std::string& text);

// the settings of the run in a sweep's folder `dir`, from its run.yaml (none there: revision 0 and no
// lines, which match no build) and its bed's: the run.yaml beside the bed file its sample.bed names,
// where there is one
RunSettings settings_of_run_folder(const std::string& dir);

// the same of a study's copy of a run: its bed's settings from `dir`/bed_run.yaml alone
RunSettings settings_of_study_run(const std::string& dir);

// the run.yaml beside the bed file that the run in `dir` names in its sample.bed or, that file gone
// (sweep folders moved to another path), beside the bed of that name in the run's own sweep folder's
// beds/ or, for another sweep's run's final.bed, in the folder of that sweep's name beside the run's
// own sweep folder, or else the run's own bed_run.yaml (a run taken from a study); "" when there is none
std::string bed_run_yaml_of(const std::string& dir);

// the settings `job` of `jobs` (sweep_jobs.hpp) would run at with this build: its scenario and --set
// values resolved, and for a drive the bed job it depends on resolved too
RunSettings settings_of_job(const SweepJob& job, const std::vector<SweepJob>& jobs);

// "" when `a` and `b` are the same settings; otherwise the first difference, for a message
// ("physics revision 0, this build 1", "run.yaml line 'friction: 0.5' against 'friction: 0.7'",
// "the bed's run.yaml line ...")
std::string settings_difference(const RunSettings& made, const RunSettings& wanted);

} // namespace crushbox
