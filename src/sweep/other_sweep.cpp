#include "sweep/other_sweep.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>

#include "model/text_join.hpp"
#include "sweep/run_settings.hpp"
#include "sweep/sweep_grid.hpp"
#include "sweep/sweep_run_state.hpp"
#include "yaml/yaml_sweep.hpp"

namespace crushbox {

namespace fs = std::filesystem;

namespace {

fs::path absolute_from(const std::string& folder, const std::string& path)
{
    return fs::absolute(fs::path(folder) / path).lexically_normal();
}

const std::string* value_in(const std::vector<Setting>& settings, const std::string& key)
{
    for (const Setting& x : settings)
        if (x.key == key) return &x.value;
    return nullptr;
}

// the other sweep's run for one run of this grid (its grid values, in the other grid's order)
std::vector<Setting> other_run_settings(const SweepSpec& spec, const std::vector<Setting>& run, const SweepSpec& other)
{
    std::vector<Setting> settings;
    for (const GridAxis& axis : other.grid) {
        const bool per = std::count(spec.bed_per.begin(), spec.bed_per.end(), axis.key) > 0;
        const std::string* v = per ? value_in(run, axis.key) : value_in(spec.bed_run, axis.key);
        settings.push_back(Setting{axis.key, v ? *v : ""});
    }
    return settings;
}

// a drive's final.bed in the other sweep's folder, relative to this sweep's folder (runs.csv's bed)
std::string bed_of(const OtherSweep& other, const std::string& folder)
{
    return "../" + fs::path(other.dir).filename().string() + "/" + folder + "/final.bed";
}

// the format number of a bed file's first line (`crushbox-bed N`), 0 when it is not one
int bed_format_of(const fs::path& bed)
{
    std::ifstream in(bed);
    std::string word;
    int format = 0;
    in >> word >> format;
    return word == "crushbox-bed" ? format : 0;
}

} // namespace

OtherSweep read_other_sweep(const SweepSpec& spec, const std::string& sweep_dir, const SourceMap& where, SweepTable* runs)
{
    OtherSweep other;
    other.file = (fs::path(spec.folder) / spec.bed_sweep).lexically_normal().string();
    if (!fs::is_regular_file(other.file))
        throw InputError(where.at("bed.sweep", "no sweep file '" + other.file + "' (a path relative to the sweep file's folder)"));
    SourceMap other_where;
    other.spec = load_sweep(other.file, other_where);   // its own problems, at its own lines
    if (!other.spec.bed_sweep.empty())
        throw InputError(where.at("bed.sweep", other.file + " goes on from another sweep's runs itself (its bed.sweep): one link only, "
                                               "name the sweep that drives from beds"));
    std::vector<Problem> problems;
    std::vector<std::string> other_keys;
    for (const GridAxis& axis : other.spec.grid) other_keys.push_back(axis.key);
    for (const std::string& key : spec.bed_per)
        if (!std::count(other_keys.begin(), other_keys.end(), key))
            problems.push_back(where.at("bed.per", "'" + key + "' is not a grid key of " + other.file + " (its keys: " + join_text(other_keys, ", ") + ")"));
    for (const Setting& x : spec.bed_run) {
        const auto axis = std::find_if(other.spec.grid.begin(), other.spec.grid.end(), [&](const GridAxis& a) { return a.key == x.key; });
        if (axis == other.spec.grid.end())
            problems.push_back(where.at("bed.run." + x.key, "not a grid key of " + other.file + " (its keys: " + join_text(other_keys, ", ") + ")"));
        else if (std::count(spec.bed_per.begin(), spec.bed_per.end(), x.key))
            problems.push_back(where.at("bed.run." + x.key, "also in bed.per: each of the other sweep's keys comes from one of them"));
        else if (!std::count(axis->values.begin(), axis->values.end(), x.value))
            problems.push_back(where.at("bed.run." + x.key, "'" + x.value + "' is not one of its values in " + other.file + " (" +
                                                                 join_text(axis->values, ", ") + ")"));
    }
    for (const GridAxis& axis : other.spec.grid) {
        const bool per = std::count(spec.bed_per.begin(), spec.bed_per.end(), axis.key) > 0;
        if (!per && !value_in(spec.bed_run, axis.key)) {
            problems.push_back(where.at("bed.run", "gives no value of " + axis.key + ", a grid key of " + other.file +
                                                       " (each of its keys comes from bed.per or bed.run: one run of it per run here)"));
            continue;
        }
        if (!per) continue;
        // each value this grid gives a per key must be one the other sweep runs
        for (const GridAxis& mine : spec.grid) {
            if (mine.key != axis.key) continue;
            for (const std::string& v : mine.values)
                if (!std::count(axis.values.begin(), axis.values.end(), v))
                    problems.push_back(where.at("grid." + mine.key, "'" + v + "' is not one of its values in " + other.file + " (" +
                                                                        join_text(axis.values, ", ") + "), whose runs the drives go on from"));
        }
    }
    if (!problems.empty()) throw InputError(problems);

    fs::path here = fs::path(sweep_dir).lexically_normal();
    if (here.filename().empty()) here = here.parent_path();   // runs/x/ is the folder runs/x
    other.dir = (here.parent_path() / other.spec.name).string();
    if (fs::path(other.dir) == here)
        throw InputError(where.at("bed.sweep", other.file + " writes to this sweep's own folder " + here.string() +
                                               " (this sweep's --out, or its name, is the other's): give it another folder"));
    other.plan = expand_grid(other.spec);
    const SweepPaths paths = sweep_paths(other.spec, other.dir, other_where);
    other.jobs = sweep_jobs(beds_table(other.plan, other.spec), runs_table(other.plan, other.spec), paths);
    if (runs) {
        for (TableRow& row : runs->rows) {
            std::vector<Setting> mine;
            for (std::size_t k = 0; k < runs->keys.size(); ++k) mine.push_back(Setting{runs->keys[k], row.values[k]});
            row.bed = bed_of(other, folder_name(other_run_settings(spec, mine, other.spec)));
        }
    }
    return other;
}

SweepPaths sweep_paths(const SweepSpec& spec, const std::string& sweep_dir, const SourceMap& where, const OtherSweep* read)
{
    SweepPaths paths;
    paths.sweep_dir = sweep_dir;
    paths.scenario = absolute_from(spec.folder, spec.scenario).string();
    if (spec.has_bed) paths.bed_scenario = absolute_from(spec.folder, spec.bed_scenario).string();
    if (spec.bed_sweep.empty()) return paths;
    std::optional<OtherSweep> owned;
    if (!read) owned = read_other_sweep(spec, sweep_dir, where, nullptr);
    const OtherSweep& other = read ? *read : *owned;
    for (const SweepJob& job : other.jobs)
        if (!job.is_bed) paths.bed_settings[bed_of(other, job.folder)] = as_bed_settings(settings_of_job(job, other.jobs));
    return paths;
}

std::vector<Problem> unready_runs_gone_on_from(const std::vector<SweepJob>& jobs, const OtherSweep& other, const SourceMap& where)
{
    std::vector<Problem> problems;
    for (const SweepJob& job : jobs) {
        if (job.is_bed || job.bed.empty() || run_state(job.dir) == RunState::finished) continue;
        const fs::path bed = job.bed, dir = bed.parent_path();
        const std::string folder = dir.filename().string();
        const auto source = std::find_if(other.jobs.begin(), other.jobs.end(), [&](const SweepJob& j) { return !j.is_bed && j.folder == folder; });
        const auto run = std::find_if(other.plan.runs.begin(), other.plan.runs.end(), [&](const DriveRun& r) { return r.folder == folder; });
        if (source == other.jobs.end() || run == other.plan.runs.end()) continue;   // read_other_sweep names only its runs
        const RunState state = fs::is_directory(dir) ? run_state(dir.string()) : RunState::fresh;
        const std::string status = fs::is_directory(dir) ? read_exit_status(dir.string()) : "";
        std::string why, next = "make it first: ";   // "": no command makes it
        if (state == RunState::resumable) {
            why = "it has not finished (its checkpoint is there to go on from)";
        } else if (!status.empty() && status != "0") {
            why = "it failed (exit status " + status + ")";
        } else if (state == RunState::fresh) {
            why = "it has not run";
        } else if (!fs::exists(bed)) {
            why = "it finished without its final.bed there (a run taken from a study keeps none), and its sweep will not "
                  "drive it again there: go on from a final.bed of your own, or drive both piles in one run "
                  "(scenarios/second_pile.yaml)";
            next = "";
        } else if (const int format = bed_format_of(bed); format < figures_bed_format) {
            why = "its final.bed is of format " + std::to_string(format) + ", which carries no figures of the pile it drove (a "
                  "drive from it reports no ratios)";
            next = "remove that run's folder and make it again with this build: ";
        } else if (const std::string d = settings_difference(settings_of_run_folder(dir.string()), settings_of_job(*source, other.jobs));
                   !d.empty()) {
            why = "it was made at other settings than its sweep's now (" + d + "): that sweep sets it aside and runs it again";
        }
        if (why.empty()) continue;
        std::string command = "crushbox sweep " + other.file;
        for (const Setting& x : run->settings) command += " --only " + x.key + "=" + x.value;
        if (fs::path(other.dir) != fs::absolute("runs/" + other.spec.name).lexically_normal()) command += " --out " + other.dir;
        problems.push_back(where.at("bed.sweep", "the drive " + job.folder + " goes on from " + bed.string() + ", but " + why +
                                                     (next.empty() ? std::string() : "; " + next + command)));
    }
    return problems;
}

} // namespace crushbox
