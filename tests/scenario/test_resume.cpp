// A run killed (SIGKILL) in the middle of a drive resumes from its last checkpoint: the series is
// complete and continuous, no gap and no repeated row (SPEC sections 3 and 5).
#include <doctest/doctest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "run_binary.hpp"

using namespace scenario_test;

namespace {

// starts crushbox in the background, output discarded
pid_t spawn(const std::vector<std::string>& args)
{
    const pid_t pid = fork();
    if (pid == 0) {
        std::vector<char*> argv{const_cast<char*>(CRUSHBOX_BIN)};
        for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        std::freopen("/dev/null", "w", stderr);
        execv(CRUSHBOX_BIN, argv.data());
        _exit(127);
    }
    return pid;
}

std::size_t lines_of(const std::string& path) { return read_csv(path).size(); }

} // namespace

TEST_CASE("resume: a run killed mid-drive resumes with a complete, continuous series")
{
    const std::string scenario = source("tests/scenario/files/resume_drive.yaml");
    const std::string out = fresh_dir("resume");
    const pid_t pid = spawn({"run", scenario, "--quiet", "--out", out});

    // wait for a checkpoint and some rows past it, then kill without warning
    bool ready = false;
    for (int i = 0; i < 600 && !ready; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        ready = std::filesystem::exists(out + "/state/checkpoint.txt") && lines_of(out + "/series.csv") > 20;
    }
    REQUIRE(ready);
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    REQUIRE(WIFSIGNALED(status));
    REQUIRE_FALSE(std::filesystem::exists(out + "/summary.yaml"));   // it really stopped in the middle
    const std::size_t rows_when_killed = lines_of(out + "/series.csv");

    const Result resumed = run_crushbox("run " + scenario + " --quiet --resume --out " + out);
    INFO(resumed.output);
    REQUIRE(resumed.status == 0);

    // every row once, in order, series_every (0.5 mm) apart, up to the full depth
    const Table series = read_csv(out + "/series.csv");
    CHECK(series.size() > rows_when_killed);
    for (std::size_t i = 1; i < series.size(); ++i) {
        CAPTURE(i);
        CHECK(series.num(i, "depth_m") - series.num(i - 1, "depth_m") == doctest::Approx(0.0005).epsilon(1e-6));
        CHECK(series.num(i, "step") > series.num(i - 1, "step"));
    }
    CHECK(series.num(series.size() - 1, "depth_m") == doctest::Approx(0.03));
    // the same number of rows as an uninterrupted run: 2 mm of start gap and 30 mm of depth, every 0.5 mm
    CHECK(series.size() == std::size_t(std::lround((0.002 + 0.03) / 0.0005)));
    CHECK(std::filesystem::exists(out + "/summary.yaml"));
    CHECK_FALSE(std::filesystem::exists(out + "/state/checkpoint.txt"));

    // crush events are not repeated either: steps never go back
    const Table events = read_csv(out + "/crush_events.csv");
    for (std::size_t i = 1; i < events.size(); ++i) CHECK(events.num(i, "step") >= events.num(i - 1, "step"));
}

TEST_CASE("resume: another scenario's checkpoint is refused")
{
    const std::string out = fresh_dir("resume_other");
    std::filesystem::create_directories(out + "/state");
    write_file(out + "/state/checkpoint.txt", "crushbox-checkpoint 1\nscenario 12345\n");
    const Result r = run_crushbox("run " + source("tests/scenario/files/resume_drive.yaml") + " --quiet --resume --out " + out);
    CHECK(r.status == 2);
    CHECK(r.output.find("checkpoint") != std::string::npos);
}
