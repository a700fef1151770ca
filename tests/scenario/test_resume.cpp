// Exact resume (SPEC section 5): a run killed at a checkpoint step - while settling, while compacting,
// early and late in a drive, just after a crush - and resumed writes the same files, byte for byte
// (the wall_s column and the timings of summary.yaml aside), as the run that was never killed.
//
// The kill uses the test hook CRUSHBOX_STOP_AT_STEP=N (src/run/run.cpp): the run writes the checkpoint
// of step N (a multiple of checkpoint_grid_steps) and then SIGKILLs itself, as a kill right after
// that checkpoint would. The checkpoint's stage is read back to be sure each kill lands where it should.
#include <doctest/doctest.h>

#include <map>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "checkpoint.hpp"
#include "run_binary.hpp"
#include "run_state.hpp"

using namespace scenario_test;
namespace fs = std::filesystem;

namespace {

const std::string scenario = source("tests/scenario/files/resume_drive.yaml");

// summary.yaml without its timings (wall_s, steps_per_s, profile_s)
std::string summary_without_timings(const std::string& path)
{
    std::stringstream in(read_text(path));
    std::string s;
    for (std::string line; std::getline(in, line);)
        if (line.rfind("wall_s:", 0) && line.rfind("steps_per_s:", 0) && line.rfind("profile_s:", 0)) s += line + "\n";
    return s;
}

// every output file of `a` equals that of `b`, the wall_s column and the timings aside
void check_same_files(const std::string& a, const std::string& b)
{
    for (const std::string name : {"preparation.csv", "crush_events.csv", "particles_final.csv"}) {
        CAPTURE(name);
        CHECK(read_text(a + "/" + name) == read_text(b + "/" + name));
    }
    CHECK(without_column(a + "/series.csv", "wall_s") == without_column(b + "/series.csv", "wall_s"));
    CHECK(summary_without_timings(a + "/summary.yaml") == summary_without_timings(b + "/summary.yaml"));
    // run.yaml: the same but for the command line (the output folder)
    auto resolved = [](const std::string& dir) {
        const std::string text = read_text(dir + "/run.yaml");
        return text.substr(text.find("\n# command:") + 1).substr(text.substr(text.find("\n# command:") + 1).find('\n'));
    };
    CHECK(resolved(a) == resolved(b));
    CHECK_FALSE(fs::exists(b + "/state"));   // no checkpoint and no empty state/ left
}

// the soft method's resume scene: every shear spring must come back with the discs
const std::string soft_scenario = source("tests/scenario/files/soft_resume.yaml");

// the uninterrupted run of a scenario, made once per process (ctest runs each test case in its own)
const std::string& reference(const std::string& of = scenario)
{
    static std::map<std::string, std::string> made;
    auto it = made.find(of);
    if (it != made.end()) return it->second;
    const std::string dir = fresh_dir("resume_reference_" + std::to_string(made.size()) + "_" + std::to_string(getpid()));
    const Result r = run_crushbox("run " + of + " --quiet --out " + dir);
    REQUIRE(r.status == 0);
    return made[of] = dir;
}

// the first `bytes` of a file
std::string head(const std::string& path, std::uintmax_t bytes) { return read_text(path).substr(0, bytes); }

// kills a run right after the checkpoint of `step`, checks its stage, resumes, compares with the reference
void kill_and_resume(long long step, const std::string& stage, bool driving, const std::string& scenario = scenario)
{
    CAPTURE(step);
    CAPTURE(scenario);
    const std::string out = fresh_dir("resume_at_" + std::to_string(step));
    const Result killed = run_crushbox("run " + scenario + " --quiet --out " + out, "CRUSHBOX_STOP_AT_STEP=" + std::to_string(step));
    REQUIRE((killed.status == -1 || killed.status == 128 + SIGKILL));   // killed (the shell may report 137)
    REQUIRE_FALSE(fs::exists(out + "/summary.yaml"));

    // the kill landed where it should, and the rows before the checkpoint are the reference's
    const crushbox::Checkpoint c = crushbox::read_checkpoint(out);
    CHECK(c.step == step);
    CHECK(c.preparation.stage == stage);
    CHECK((c.drive.pile >= 0) == driving);
    CHECK(head(out + "/preparation.csv", c.preparation_bytes) == head(reference(scenario) + "/preparation.csv", c.preparation_bytes));
    CHECK(head(out + "/crush_events.csv", c.crush_bytes) == head(reference(scenario) + "/crush_events.csv", c.crush_bytes));

    // resumed from the checkpoint, not from the start: it says where, and takes fewer steps
    const Result resumed = run_crushbox("run " + scenario + " --resume --out " + out);
    INFO(resumed.output);
    REQUIRE(resumed.status == 0);
    CHECK(resumed.output.find("resumed " + out + " at step " + std::to_string(step) + ",") != std::string::npos);
    check_same_files(reference(scenario), out);
}

// the first checkpoint step at or after the first crush of the drive
long long first_checkpoint_after_crush(const std::string& of = scenario)
{
    const Table events = read_csv(reference(of) + "/crush_events.csv");
    REQUIRE(events.size() > 0);
    const long long g = crushbox::checkpoint_grid_steps;
    const long long crush_step = (long long)events.num(0, "step");
    return (crush_step / g + 1) * g;
}


std::size_t rows_of(const std::string& path) { return read_csv(path).size(); }

} // namespace

// resume_drive (dt 5e-5 s, checkpoint steps every 1000): settles in about 5,800 steps, compacts
// until about 7,800, unloads for about 70 steps and drives from about 7,900 to 23,900
TEST_CASE("resume: killed while settling, the resumed run is the uninterrupted one")
{
    kill_and_resume(3000, "settle", false);
}

TEST_CASE("resume: killed while compacting")
{
    kill_and_resume(7000, "compact", false);
}

TEST_CASE("resume: killed early in the drive")
{
    kill_and_resume(8000, "done", true);
}

TEST_CASE("resume: killed late in the drive")
{
    kill_and_resume(22000, "done", true);
}

TEST_CASE("resume: killed just after a crush")
{
    const long long step = first_checkpoint_after_crush();
    kill_and_resume(step, "done", true);
    // a crush between the previous checkpoint step and this one (the break happened just before)
    const Table events = read_csv(reference() + "/crush_events.csv");
    CHECK(events.num(0, "step") > step - crushbox::checkpoint_grid_steps);
}

TEST_CASE("resume: SIGTERM and SIGINT write the last checkpoint, exit 143 / 130, and --resume goes on exactly")
{
    for (const int signal : {SIGTERM, SIGINT}) {
        CAPTURE(signal);
        const std::string out = fresh_dir("resume_signal_" + std::to_string(signal));
        const std::string log = out + ".log";
        const pid_t pid = spawn({"run", scenario, "--quiet", "--out", out}, log);
        // in the drive: some series rows
        bool driving = false;
        for (int i = 0; i < 600 && !driving; ++i) {
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
            driving = fs::exists(out + "/series.csv") && rows_of(out + "/series.csv") > 10;
        }
        REQUIRE(driving);
        kill(pid, signal);
        int status = 0;
        waitpid(pid, &status, 0);
        REQUIRE(WIFEXITED(status));
        CHECK(WEXITSTATUS(status) == 128 + signal);
        CHECK(read_text(log).find("--resume goes on from step") != std::string::npos);
        REQUIRE(fs::exists(crushbox::checkpoint_path(out)));
        const Result resumed = run_crushbox("run " + scenario + " --quiet --resume --out " + out);
        REQUIRE(resumed.status == 0);
        check_same_files(reference(), out);
    }
}

TEST_CASE("resume: another scenario's checkpoint is refused")
{
    const std::string out = fresh_dir("resume_other");
    fs::create_directories(out + "/state");
    write_file(out + "/state/checkpoint.txt", "crushbox-checkpoint 1\nscenario 12345\n");
    const Result r = run_crushbox("run " + scenario + " --quiet --resume --out " + out);
    CHECK(r.status == 2);
    CHECK(r.output.find("checkpoint") != std::string::npos);
}

TEST_CASE("resume: nothing to resume is said, a replaced finished run is said, no empty state/ is left")
{
    const std::string tiny = source("tests/scenario/files/tiny_drive.yaml");
    const std::string out = fresh_dir("resume_nothing");
    Result r = run_crushbox("run " + tiny + " --resume --out " + out);
    REQUIRE(r.status == 0);
    CHECK(r.output.find("nothing to resume in " + out + " (no checkpoint): the run starts from the beginning") !=
          std::string::npos);
    CHECK_FALSE(fs::exists(out + "/state"));
    r = run_crushbox("run " + tiny + " --out " + out);
    REQUIRE(r.status == 0);
    CHECK(r.output.find(out + " holds a finished run: it is replaced") != std::string::npos);
    // --quiet: only errors
    r = run_crushbox("run " + tiny + " --quiet --out " + out);
    CHECK(r.output.empty());
}

TEST_CASE("resume: the soft method, killed while settling and just after a crush, resumes exactly (springs kept)")
{
    kill_and_resume(2000, "settle", false, soft_scenario);
    const long long after_crush = first_checkpoint_after_crush(soft_scenario);
    CHECK(after_crush > 2000);
    kill_and_resume(after_crush, "done", true, soft_scenario);
}
