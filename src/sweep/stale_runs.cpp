#include "sweep/stale_runs.hpp"

#include <cstdio>
#include <filesystem>

#include "run/checkpoint.hpp"
#include "sweep/run_settings.hpp"
#include "sweep/sweep_run_state.hpp"

namespace crushbox {

namespace fs = std::filesystem;

int set_aside_stale_runs(const SweepTable& beds, const SweepTable& runs, const SweepPaths& paths, bool quiet)
{
    int moved = 0;
    // the beds first (sweep_jobs' order): a drive into a bed set aside has no record of its bed, and follows
    const std::vector<SweepJob> jobs = sweep_jobs(beds, runs, paths);
    for (const SweepJob& job : jobs) {
        const RunState state = fs::is_directory(job.dir) ? run_state(job.dir) : RunState::fresh;
        if (state == RunState::fresh) continue;
        std::string why = settings_difference(settings_of_run_folder(job.dir), settings_of_job(job, jobs));
        // a checkpoint of another build's format cannot be resumed (`run --resume` refuses it)
        const int version = state == RunState::resumable ? checkpoint_file_version(job.dir) : checkpoint_format_version;
        const bool other_format = why.empty() && version != checkpoint_format_version;
        if (other_format)
            why = "its checkpoint is of format version " + std::to_string(version) + ", this build resumes version " +
                  std::to_string(checkpoint_format_version);
        if (why.empty()) continue;
        const fs::path aside = fs::path(paths.sweep_dir) / stale_folder;
        fs::path to = aside / job.folder;
        for (int n = 2; fs::exists(to); ++n) to = aside / (job.folder + "." + std::to_string(n));
        fs::create_directories(to.parent_path());   // a bed's: stale/beds/
        fs::rename(job.dir, to);
        if (!quiet)
            std::fprintf(stderr, "crushbox: sweep: %s was made %s (%s): set aside in %s; it runs again\n", job.dir.c_str(),
                         other_format ? "by another build" : "at other settings",
                         why.c_str(), to.string().c_str());
        ++moved;
    }
    return moved;
}

} // namespace crushbox
