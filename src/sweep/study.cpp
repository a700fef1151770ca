#include "sweep/study.hpp"

#include <cstdio>
#include <filesystem>

#include "files/atomic_file.hpp"
#include "files/text_file.hpp"
#include "model/input_error.hpp"
#include "model/text_join.hpp"
#include "sweep/other_sweep.hpp"
#include "sweep/run_settings.hpp"
#include "sweep/study_series.hpp"
#include "sweep/sweep_grid.hpp"
#include "sweep/sweep_run_state.hpp"
#include "yaml/yaml_sweep.hpp"

namespace crushbox {

namespace fs = std::filesystem;

namespace {

void copy_file_atomically(const fs::path& from, const fs::path& to)
{
    const fs::path tmp = to.parent_path() / ("." + to.filename().string() + ".partial");
    fs::copy_file(from, tmp, fs::copy_options::overwrite_existing);
    fs::rename(tmp, to);
}

// the study's files of one run from `from` to `to` (a run folder each), written atomically, series.csv
// as a study keeps it (study_series.hpp), with the run.yaml of the bed it was driven into as
// bed_run.yaml (run_settings.hpp)
void copy_run(const fs::path& from, const fs::path& to)
{
    fs::create_directories(to);
    for (const char* name : study_files) {
        if (!fs::exists(from / name)) continue;
        if (std::string(name) != "series.csv") copy_file_atomically(from / name, to / name);
        else write_file_atomically((to / name).string(), study_series_text(read_text_file((from / name).string())));
    }
    const std::string bed = bed_run_yaml_of(from.string());
    if (!bed.empty()) copy_file_atomically(bed, to / bed_run_file);
    else fs::remove(to / bed_run_file);
}

// finished, and its exit status 0 recorded: a run whose summary.yaml is written while its process
// has not ended yet (gather runs while other runs of the sweep go on) is not taken
bool recorded_finished(const fs::path& dir)
{
    return fs::is_directory(dir) && run_state(dir.string()) == RunState::finished && read_exit_status(dir.string()) == "0";
}

std::string relative_to(const std::string& path, const fs::path& folder)
{
    return path.empty() ? path : fs::relative(fs::absolute(path), fs::absolute(folder)).lexically_normal().string();
}

} // namespace

int take_from_study(const std::string& study_dir, const SweepTable& beds, const SweepTable& runs, const SweepPaths& paths,
                    bool quiet)
{
    int taken = 0;
    const std::vector<SweepJob> jobs = sweep_jobs(beds, runs, paths);
    for (const SweepJob& job : jobs) {
        if (job.is_bed) continue;
        const fs::path kept = fs::path(study_dir) / job.folder, here = job.dir;
        if (!recorded_finished(kept)) continue;
        if (fs::is_directory(here) && run_state(here.string()) != RunState::fresh) continue;   // its own, finished or to resume
        const std::string why = settings_difference(settings_of_study_run(kept.string()), settings_of_job(job, jobs));
        if (!why.empty()) {
            if (!quiet)
                std::fprintf(stderr, "crushbox: sweep: the study's %s was made at other settings (%s): it runs again, and replaces the study's\n",
                             job.folder.c_str(), why.c_str());
            continue;
        }
        copy_run(kept, here);
        ++taken;
    }
    return taken;
}

SweepTable study_runs(const std::string& study_dir, const SweepTable& runs)
{
    const std::string runs_csv = (fs::path(study_dir) / "runs.csv").string();
    SweepTable table;
    if (fs::exists(runs_csv)) {
        try {
            table = read_table(runs_csv);
        } catch (const std::runtime_error& e) {
            throw InputError(Problem{runs_csv, 0, 0, "study", e.what()});
        }
        if (table.keys != runs.keys) {
            throw InputError(Problem{runs_csv, 1, 0, "study", "this study's runs have the grid keys [" + join_text(table.keys, ", ") +
                                                                  "], the sweep's [" + join_text(runs.keys, ", ") +
                                                                  "] (a study keeps the runs of one grid: another study folder)"});
        }
    } else {
        table.keys = runs.keys;
    }
    return table;
}

int add_to_study(const std::string& study_dir, const SweepSpec& spec, const SweepTable& runs, const std::string& sweep_dir,
                 std::vector<std::string>& warnings)
{
    const fs::path study(study_dir);
    SweepTable table = study_runs(study_dir, runs);
    const std::string runs_csv = (study / "runs.csv").string();
    // a study begins with its first finished run
    bool any = fs::exists(runs_csv);
    for (const TableRow& row : runs.rows) any = any || recorded_finished(fs::path(sweep_dir) / row.folder);
    if (!any) return 0;
    fs::create_directories(study);
    // the union of the rows, the study's first, in order
    for (const TableRow& row : runs.rows) {
        bool known = false;
        for (const TableRow& r : table.rows) known = known || r.folder == row.folder;
        if (known) continue;
        TableRow added = row;
        added.index = int(table.rows.size());
        table.rows.push_back(added);
    }
    int added = 0;
    SweepPaths paths;
    try {
        paths = sweep_paths(spec, sweep_dir, SourceMap{spec.file, {}, {}});
    } catch (const InputError& e) {   // another sweep's file (bed.sweep) that no longer reads
        warnings.push_back("cannot read the sweep " + spec.file + " (" + e.what() + "): no run added to the study " + study_dir);
        return 0;
    }
    const std::vector<SweepJob> jobs = sweep_jobs(beds_table(expand_grid(spec), spec), runs, paths);
    for (const SweepJob& job : jobs) {
        if (job.is_bed) continue;
        const fs::path here = job.dir, kept = study / job.folder;
        if (!recorded_finished(here)) continue;
        const RunSettings made = settings_of_run_folder(here.string());
        RunSettings wanted;
        try {
            wanted = settings_of_job(job, jobs);
        } catch (const InputError& e) {
            warnings.push_back("cannot read the sweep's scenario " + spec.scenario + " (" + e.what() + "): no run added to the study " +
                               study_dir);
            break;
        }
        if (const std::string why = settings_difference(made, wanted); !why.empty()) {
            warnings.push_back(here.string() + " was made at other settings than this build's for " + spec.scenario + " (" +
                               why + "): not added to the study " + study_dir);
            continue;
        }
        // the study's copy is this run's when their settings are the same (a bed.sweep drive's: and its bed's bytes)
        RunSettings made_here = made;
        made_here.compare_bed_bytes = wanted.compare_bed_bytes;
        if (recorded_finished(kept) && settings_difference(settings_of_study_run(kept.string()), made_here).empty()) continue;
        copy_run(here, kept);
        ++added;
    }
    write_file_atomically(runs_csv, table_to_csv(table));
    SweepSpec own = spec;
    own.study.clear();
    own.scenario = relative_to(spec.scenario, study);
    own.bed_scenario = relative_to(spec.bed_scenario, study);
    own.bed_sweep = relative_to(spec.bed_sweep, study);
    write_file_atomically((study / "sweep.yaml").string(),
                          "# a study of crushbox sweep " + spec.name + " (docs/sweeps.md); crushbox gather reads it\n" + sweep_to_yaml(own));
    return added;
}

} // namespace crushbox
