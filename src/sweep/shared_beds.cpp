#include "sweep/shared_beds.hpp"

#include <cstdio>
#include <filesystem>

#include "sweep/run_settings.hpp"
#include "sweep/sweep_grid.hpp"
#include "sweep/sweep_run_state.hpp"

namespace crushbox {

namespace fs = std::filesystem;

int take_beds_from(const std::string& from_dir, const std::vector<SweepJob>& jobs, bool quiet)
{
    int taken = 0;
    for (const SweepJob& job : jobs) {
        if (!job.is_bed) continue;
        const fs::path here = job.dir, there = fs::path(from_dir) / job.folder;
        if (fs::exists(here) && run_state(here.string()) != RunState::fresh) continue;   // made here, or to resume
        if (!fs::is_directory(there) || run_state(there.string()) != RunState::finished || read_exit_status(there.string()) != "0" ||
            !fs::exists(there / bed_file_name))
            continue;
        const std::string why = settings_difference(settings_of_run_folder(there.string()), settings_of_job(job, jobs));
        if (!why.empty()) {
            if (!quiet)
                std::fprintf(stderr, "crushbox: sweep: the bed %s was made at other settings (%s): it is made here\n",
                             there.string().c_str(), why.c_str());
            continue;
        }
        // into a hidden folder beside it, then renamed: a stopped copy leaves no half bed
        const fs::path partial = here.parent_path() / ("." + here.filename().string() + ".partial");
        fs::remove_all(partial);
        fs::create_directories(here.parent_path());
        fs::copy(there, partial, fs::copy_options::recursive);
        fs::remove_all(here);
        fs::rename(partial, here);
        if (!quiet) std::fprintf(stderr, "crushbox: sweep: the bed %s taken from %s\n", job.folder.c_str(), there.string().c_str());
        ++taken;
    }
    return taken;
}

} // namespace crushbox
