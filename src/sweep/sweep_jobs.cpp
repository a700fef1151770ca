#include "sweep/sweep_jobs.hpp"

#include <filesystem>

#include "sweep/sweep_run_state.hpp"

namespace crushbox {

std::string yaml_quoted(const std::string& text)
{
    std::string s = "'";
    for (char c : text) s += c == '\'' ? std::string("''") : std::string(1, c);
    return s + "'";
}

namespace {

SweepJob job_of(const TableRow& row, const std::vector<std::string>& keys, const std::string& scenario,
                const SweepPaths& paths, bool is_bed)
{
    SweepJob job;
    job.is_bed = is_bed;
    job.folder = row.folder;
    job.dir = (std::filesystem::path(paths.sweep_dir) / row.folder).string();
    job.arguments = {"run", scenario, "--out", job.dir, "--quiet", "--set", "solver.threads=1"};
    for (std::size_t k = 0; k < keys.size(); ++k) {
        // a drive from a bed is not given the grid's sample.* keys (the bed is its sample; they name its folder)
        if (!is_bed && !row.bed.empty() && keys[k].rfind("sample.", 0) == 0) continue;
        job.arguments.insert(job.arguments.end(), {"--set", keys[k] + "=" + row.values[k]});
    }
    if (!row.bed.empty()) {
        // lexically normal: another sweep's run is ../<its folder>/<run>/final.bed
        job.bed = (std::filesystem::path(paths.sweep_dir) / row.bed).lexically_normal().string();
        job.arguments.insert(job.arguments.end(),
                             {"--set", std::string(is_bed ? "preparation.save_bed=" : "sample.bed=") + yaml_quoted(job.bed)});
    }
    return job;
}

} // namespace

std::vector<SweepJob> sweep_jobs(const SweepTable& beds, const SweepTable& runs, const SweepPaths& paths)
{
    std::vector<SweepJob> jobs;
    for (const TableRow& row : beds.rows) jobs.push_back(job_of(row, beds.keys, paths.bed_scenario, paths, true));
    for (const TableRow& row : runs.rows) {
        SweepJob job = job_of(row, runs.keys, paths.scenario, paths, false);
        if (const auto found = paths.bed_settings.find(row.bed); found != paths.bed_settings.end()) job.bed_settings = found->second;
        for (std::size_t b = 0; b < beds.rows.size(); ++b)
            if (!row.bed.empty() && beds.rows[b].bed == row.bed) job.depends_on = int(b);
        jobs.push_back(job);
    }
    return jobs;
}

std::vector<SweepJob> without_unneeded_beds(const std::vector<SweepJob>& jobs)
{
    std::vector<bool> needed(jobs.size(), false);
    for (const SweepJob& j : jobs)
        if (!j.is_bed && j.depends_on >= 0 && run_state(j.dir) != RunState::finished) needed[std::size_t(j.depends_on)] = true;
    std::vector<int> new_index(jobs.size(), -1);
    std::vector<SweepJob> kept;
    for (std::size_t i = 0; i < jobs.size(); ++i) {
        if (jobs[i].is_bed && !needed[i]) continue;
        new_index[i] = int(kept.size());
        kept.push_back(jobs[i]);
    }
    for (SweepJob& j : kept)
        if (j.depends_on >= 0) j.depends_on = new_index[std::size_t(j.depends_on)];   // -1: a finished drive's dropped bed
    return kept;
}

} // namespace crushbox
