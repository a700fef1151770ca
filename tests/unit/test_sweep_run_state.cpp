// Where a run of a sweep stands: skipped, resumed or started afresh.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "sweep/sweep_run_state.hpp"
#include "test_support.hpp"

using namespace crushbox;
namespace fs = std::filesystem;

TEST_CASE("run state: finished only with summary.yaml, no checkpoint and exit status 0 or none")
{
    test_support::TempDir dir;
    const std::string run = dir.path.string();
    CHECK(run_state(run) == RunState::fresh);
    std::ofstream(dir.path / "summary.yaml") << "piles: []\n";
    CHECK(run_state(run) == RunState::finished);   // run by hand: no exit status recorded
    write_exit_status(run, 0);
    CHECK(read_exit_status(run) == "0");
    CHECK(run_state(run) == RunState::finished);
    write_exit_status(run, 3);   // unhealthy runs write a summary too: they are run again
    CHECK(run_state(run) == RunState::fresh);
    fs::create_directories(dir.path / "state");
    std::ofstream(dir.path / "state" / "checkpoint.txt") << "x";
    CHECK(run_state(run) == RunState::resumable);
}
