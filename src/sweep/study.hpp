#pragma once
// A study (docs/sweeps.md, "Studies"): a folder, kept in the repository, that holds the small files
// of every finished run of a sweep (summary.yaml, series.csv, run.yaml, exit_status; no frames, no
// particle or bed files) and the tables gathered from them, so that runs made on different days and
// machines add up. It is a sweep folder of its own: runs.csv (the union of the sweeps' rows),
// sweep.yaml, one folder per finished run, and what `crushbox gather STUDY` writes.
#include <string>
#include <vector>

#include "model/sweep_spec.hpp"
#include "sweep/sweep_jobs.hpp"
#include "sweep/sweep_table.hpp"

namespace crushbox {

// the files a study keeps of each finished run (and bed_run.yaml, its bed's run.yaml: run_settings.hpp)
inline constexpr const char* study_files[] = {"summary.yaml", "series.csv", "run.yaml", "exit_status"};

// The runs the study holds finished, at this build's settings (run_settings.hpp), that the sweep folder
// does not: their files copied into the sweep's run folders, where the sweep then finds them finished
// and skips them. A held run made at other settings is not taken (a line on stderr says why, unless
// `quiet`): the sweep runs it again and add_to_study replaces it. Returns how many were taken.
int take_from_study(const std::string& study_dir, const SweepTable& beds, const SweepTable& runs, const SweepPaths& paths,
                    bool quiet);

// The study's runs.csv (none yet: no rows, the sweep's keys). Throws InputError when the study was
// made by a sweep with other grid keys, or its runs.csv is not such a table.
SweepTable study_runs(const std::string& study_dir, const SweepTable& runs);

// Each finished run of the sweep folder (exit status 0 recorded), made at this build's settings for
// the sweep's scenario (run_settings.hpp; one made at others is left out, with a line in `warnings`),
// that the study lacks or holds at other settings: its files
// copied into the study, whose runs.csv becomes the union of its rows and the sweep's and whose
// sweep.yaml the sweep's (scenario paths relative to the study, no `study` key). A study folder is
// made with its first finished run. Returns how many runs were added. Throws InputError when the
// study was made by a sweep with other grid keys.
int add_to_study(const std::string& study_dir, const SweepSpec& spec, const SweepTable& runs, const std::string& sweep_dir,
                 std::vector<std::string>& warnings);

} // namespace crushbox
