#include "sweep/sweep_command.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <thread>

#include "files/atomic_file.hpp"
#include "model/input_error.hpp"
#include "sweep/gather.hpp"
#include "sweep/grid_filter.hpp"
#include "sweep/other_sweep.hpp"
#include "sweep/shared_beds.hpp"
#include "sweep/stale_runs.hpp"
#include "sweep/sweep_grid.hpp"
#include "sweep/sweep_jobs.hpp"
#include "sweep/sweep_local.hpp"
#include "sweep/sweep_slurm.hpp"
#include "sweep/sweep_table.hpp"
#include "sweep/study.hpp"
#include "yaml/yaml_scenario.hpp"
#include "yaml/yaml_sweep.hpp"

namespace crushbox {

namespace fs = std::filesystem;

namespace {

bool is_path_problem(const Problem& p)
{
    for (const char* start : {"unknown key", "no such list item", "cannot set a key"})
        if (p.message.rfind(start, 0) == 0) return true;
    return false;
}

// the scenario at `path` (relative to the sweep file) must exist and read; its own problems are reported
Scenario read_scenario(const SourceMap& where, const std::string& key, const std::string& path,
                       std::vector<Problem>& problems, bool& ok)
{
    ok = false;
    if (!fs::is_regular_file(path)) {
        problems.push_back(where.at(key, "no scenario file '" + path + "' (a path relative to the sweep file's folder)"));
        return Scenario{};
    }
    SourceMap scenario_where;
    std::vector<Problem> found;
    Scenario s;
    try {
        s = load_scenario(path, {}, scenario_where, found);
    } catch (const InputError& e) {
        found = e.problems();
    }
    problems.insert(problems.end(), found.begin(), found.end());
    ok = found.empty();
    return s;
}

// a grid key the scenario does not have is a sweep file error, not one failed run per combination
void check_grid_keys(const std::string& scenario, const std::vector<GridAxis>& axes, const SourceMap& where,
                     std::vector<Problem>& problems)
{
    for (const GridAxis& axis : axes) {
        const std::string set = axis.key + "=" + axis.values.front();
        SourceMap w;
        std::vector<Problem> found;
        load_scenario(scenario, {set}, w, found);
        for (const Problem& p : found)
            if (p.file == "--set " + set && is_path_problem(p))
                problems.push_back(where.at("grid." + axis.key, "not a key of " + scenario + ": " + p.key_path + ": " + p.message));
    }
}

bool writable_folder(const fs::path& dir)
{
    std::error_code ec;
    fs::create_directories(dir, ec);
    const std::string probe = (dir / ".crushbox-write-test").string();
    std::FILE* f = ec ? nullptr : std::fopen(probe.c_str(), "w");
    if (f) std::fclose(f), fs::remove(probe);
    return f != nullptr;
}

} // namespace

int sweep_command(const SweepOptions& options)
{
    SourceMap where;
    SweepSpec spec = load_sweep(options.file, where);

    // the scenarios: present, readable, and holding every grid key
    std::vector<Problem> problems;
    const std::string scenario = fs::absolute(fs::path(spec.folder) / spec.scenario).lexically_normal().string(),
                      bed_scenario = fs::absolute(fs::path(spec.folder) / spec.bed_scenario).lexically_normal().string();
    bool base_ok = false, bed_ok = false;
    const Scenario base = read_scenario(where, "scenario", scenario, problems, base_ok);
    if (base_ok) check_grid_keys(scenario, spec.grid, where, problems);
    if (spec.has_bed) {
        read_scenario(where, "bed.scenario", bed_scenario, problems, bed_ok);
        std::vector<GridAxis> per;
        for (const GridAxis& a : spec.grid)
            for (const std::string& k : spec.bed_per)
                if (a.key == k) per.push_back(a);
        if (bed_ok) check_grid_keys(bed_scenario, per, where, problems);
    }
    if ((spec.has_bed || !spec.bed_sweep.empty()) && base_ok && base.sample.source != SampleSource::bed)
        problems.push_back(where.at("bed", "the base scenario " + scenario +
                                               " must read its sample from a bed (sample: {bed: ...}); the sweep "
                                               "sets sample.bed to each bed it makes or run it goes on from"));
    const GridFilter only = parse_grid_filter(options.only, spec.grid, problems);
    if (!only.empty() && options.slurm)
        problems.push_back(Problem{"--only", 0, 0, "", "is for local sweeps (--slurm submits the whole grid as one job array)"});
    if (!options.beds_from.empty() && !fs::is_directory(options.beds_from))
        problems.push_back(Problem{options.beds_from, 0, 0, "--beds-from", "not a folder (the sweep folder whose beds/ to take beds from)"});
    if (!problems.empty()) throw InputError(problems);

    // the sweep folder and its tables
    fs::path dir = fs::absolute(options.out.empty() ? "runs/" + spec.name : options.out).lexically_normal();
    if (dir.filename().empty()) dir = dir.parent_path();   // runs/x/: the folder runs/x (its parent holds the other sweeps' folders)
    const SweepPlan plan = expand_grid(spec);
    const SweepTable beds = beds_table(plan, spec);
    SweepTable runs = runs_table(plan, spec);
    // a sweep going on from another sweep's runs: each drive's bed is one of that sweep's final.bed
    std::optional<OtherSweep> other;
    if (!spec.bed_sweep.empty()) other = read_other_sweep(spec, dir.string(), where, &runs);
    const SweepPaths paths = sweep_paths(spec, dir.string(), where, other ? &*other : nullptr);
    const bool existed = fs::exists(dir);
    if (!writable_folder(dir))
        throw InputError(Problem{dir.string(), 0, 0, "", "cannot create or write the sweep folder (a writable folder is needed)"});
    // what this invocation runs: the whole grid, or the part --only keeps
    const SweepTable beds_here = filtered(beds, only), runs_here = filtered(runs, only);
    SweepSpec copy = spec;
    copy.scenario = paths.scenario;
    copy.bed_scenario = paths.bed_scenario;
    if (other) copy.bed_sweep = fs::absolute(other->file).lexically_normal().string();
    if (!spec.study.empty()) copy.study = fs::absolute(fs::path(spec.folder) / spec.study).lexically_normal().string();
    // the folder's own runs made at other settings run again; runs a study already holds are not run
    // again (their beds neither, unless another run needs one)
    (void)set_aside_stale_runs(beds, runs, paths, options.quiet);
    if (!copy.study.empty()) (void)study_runs(copy.study, runs);   // a study of this grid, or none yet
    const int from_study = copy.study.empty() ? 0 : take_from_study(copy.study, beds, runs, paths, options.quiet);
    if (from_study > 0 && !options.quiet)
        std::fprintf(stderr, "crushbox: sweep %s: %d runs taken from the study %s\n", spec.name.c_str(), from_study, copy.study.c_str());
    // this invocation's jobs: its drives still to run and the beds they need (taking beds from another
    // folder below changes no drive's state, so the list holds after it)
    const std::vector<SweepJob> jobs_here = without_unneeded_beds(sweep_jobs(beds_here, runs_here, paths));
    if (other)
        if (const std::vector<Problem> unready = unready_runs_gone_on_from(jobs_here, *other, where); !unready.empty()) {
            // before the folder's tables are written; a folder this invocation made goes whole (what is
            // in it, runs taken from the study, came from this invocation)
            std::error_code ec;
            if (!existed) fs::remove_all(dir, ec);
            throw InputError(unready);
        }
    write_file_atomically((dir / "runs.csv").string(), table_to_csv(runs));
    if (spec.has_bed) write_file_atomically((dir / "beds.csv").string(), table_to_csv(beds));
    write_file_atomically((dir / "sweep.yaml").string(), "# written by crushbox sweep " + options.file +
                                                             "; crushbox gather reads it\n" + sweep_to_yaml(copy));
    // beds another sweep folder made at the same settings, for the drives still to run
    if (!options.beds_from.empty())
        (void)take_beds_from(fs::absolute(options.beds_from).lexically_normal().string(), jobs_here, options.quiet);

    if (options.slurm) {
        for (const std::string& p : {paths.sweep_dir, paths.scenario, paths.bed_scenario})
            if (p.find_first_of(" \t\n'\"\\$`") != std::string::npos)
                throw InputError(Problem{p, 0, 0, "", "--slurm needs paths without spaces, quotes or $ (they go into #SBATCH lines and YAML values)"});
        SlurmOptions slurm;
        slurm.program = fs::read_symlink("/proc/self/exe").string();
        slurm.name = spec.name;
        slurm.options = options.slurm_options;
        const SlurmJobs jobs = submit_slurm(paths, slurm, int(plan.beds.size()), int(plan.runs.size()));
        if (!jobs.bed.empty()) std::printf("bed job %s: %zu bed runs\n", jobs.bed.c_str(), plan.beds.size());
        std::printf("runs job %s: %zu runs%s\n", jobs.runs.c_str(), plan.runs.size(),
                    jobs.bed.empty() ? "" : (" after job " + jobs.bed).c_str());
        std::printf("gather job %s: tables in %s when the runs have ended\n", jobs.gather.c_str(), paths.sweep_dir.c_str());
        return 0;
    }

    LocalOptions local;
    local.workers = options.jobs > 0 ? options.jobs : int(std::max(1u, std::thread::hardware_concurrency()));
    local.quiet = options.quiet;
    local.name = spec.name;
    for (const SweepJob& j : sweep_jobs(beds, runs, paths))
        if (std::none_of(jobs_here.begin(), jobs_here.end(), [&](const SweepJob& h) { return h.dir == j.dir; })) local.outside.push_back(j);
    // a study gets each run as it finishes, not only when the whole sweep has (gather adds it)
    int added_to_study = 0;
    if (!copy.study.empty())
        local.after_drive = [&] {
            try {
                added_to_study += gather(paths.sweep_dir).added_to_study;
            } catch (const std::exception& e) {   // the runs go on; the gather at the end says it again
                std::fprintf(stderr, "crushbox: warning: sweep %s: gathering into the study failed: %s\n", spec.name.c_str(), e.what());
            }
        };
    const LocalOutcome outcome = run_local(jobs_here, local);
    if (outcome.stopped_by) {
        std::fprintf(stderr, "crushbox: sweep %s stopped; run the same command again to continue\n", spec.name.c_str());
        return 128 + outcome.stopped_by;
    }
    const GatherResult gathered = gather(paths.sweep_dir);
    for (const std::string& w : gathered.warnings) std::fprintf(stderr, "crushbox: warning: %s\n", w.c_str());
    const int failed = outcome.failed + outcome.not_started;
    if (!options.quiet || failed > 0)
        std::fprintf(stderr, "crushbox: sweep %s: %d of %zu runs finished (%d runs and beds skipped as finished before), %d failed; tables in %s\n",
                     spec.name.c_str(), gathered.finished, plan.runs.size(), outcome.skipped, failed, paths.sweep_dir.c_str());
    if (!copy.study.empty() && (!options.quiet || failed > 0))
        std::fprintf(stderr, "crushbox: study %s: %d runs added, %d of %d finished\n", copy.study.c_str(),
                     added_to_study + gathered.added_to_study,
                     gathered.study_finished, gathered.study_runs);
    if (outcome.unhealthy > 0) return 3;
    return failed > 0 ? 1 : 0;
}

} // namespace crushbox
