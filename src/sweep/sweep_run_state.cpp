#include "sweep/sweep_run_state.hpp"

#include <filesystem>
#include <fstream>

#include "files/atomic_file.hpp"
#include "run/checkpoint.hpp"

namespace crushbox {

namespace fs = std::filesystem;

std::string read_exit_status(const std::string& dir)
{
    std::ifstream in(fs::path(dir) / exit_status_file);
    std::string status;
    in >> status;
    return status;
}

void write_exit_status(const std::string& dir, int status)
{
    write_file_atomically((fs::path(dir) / exit_status_file).string(), std::to_string(status) + "\n");
}

RunState run_state(const std::string& dir)
{
    if (fs::exists(checkpoint_path(dir))) return RunState::resumable;
    const std::string status = read_exit_status(dir);
    if (fs::exists(fs::path(dir) / "summary.yaml") && (status.empty() || status == "0")) return RunState::finished;
    return RunState::fresh;
}

} // namespace crushbox
