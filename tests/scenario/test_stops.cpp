// Runs that stop before their end (docs/command-line.md, docs/output-files.md): an unhealthy run (exit 3) leaves
// summary.yaml with `stopped`, a last frame and a checkpoint; a full disk or a removed output folder
// ends the run with exit 2 and a message, the checkpoint left readable.
#include <doctest/doctest.h>
#include <signal.h>
#include <sys/mount.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "run/checkpoint.hpp"
#include "run_binary.hpp"

using namespace scenario_test;
namespace fs = std::filesystem;

namespace {

const std::string scenario = source("tests/scenario/files/resume_drive.yaml");


// "step: N" of summary.yaml's stopped line, -1 when there is none
long long stopped_step(const std::string& summary)
{
    const std::size_t at = summary.find("stopped: {step: ");
    return at == std::string::npos ? -1 : std::atoll(summary.c_str() + at + 16);
}

} // namespace

TEST_CASE("stops: an unhealthy run writes summary.yaml with stopped, a last frame and a checkpoint, and resumes to the same stop")
{
    // resume_drive's deepest overlap is 0.18 of the smaller radius (its summary): 0.12 stops it mid-drive (step 18,882)
    const std::string out = fresh_dir("stops_unhealthy");
    const std::string args = "run " + scenario + " --quiet --set solver.max_overlap=0.12 --set output.vtk=true --out " + out;
    const Result r = run_crushbox(args);
    INFO(r.output);
    REQUIRE(r.status == 3);
    const std::string summary = read_text(out + "/summary.yaml");
    const long long step = stopped_step(summary);
    CHECK(step > 0);
    CHECK(summary.find("reason: \"step " + std::to_string(step)) != std::string::npos);
    CHECK(summary.find("overlap") != std::string::npos);
    CHECK(summary.find("final_tip_N") != std::string::npos);   // the pile it stopped in, so far
    // the deepest overlap seen counts the step that stopped the run: above the limit that stopped it
    const std::size_t at = summary.find("max_overlap_fraction: ");
    REQUIRE(at != std::string::npos);
    CHECK(std::stod(summary.substr(at + 22)) > 0.12);
    // the last frame, at the failure
    CHECK(fs::exists(out + "/frames/0000.vtp"));
    // the checkpoint of the last checkpoint step before the failure
    REQUIRE(fs::exists(crushbox::checkpoint_path(out)));
    const crushbox::Checkpoint c = crushbox::read_checkpoint(out);
    CHECK(c.step < step);
    CHECK(c.step > step - 1000);
    // resumed with the same settings, it stops again at the same step (it is the same run)
    const Result again = run_crushbox(args + " --resume");
    CHECK(again.status == 3);
    CHECK(stopped_step(read_text(out + "/summary.yaml")) == step);
}

TEST_CASE("stops: a full disk ends the run with exit 2 and a message")
{
    // /dev/full in place of preparation.csv: every write fails with ENOSPC
    const std::string out = fresh_dir("stops_full");
    fs::create_directories(out);
    fs::create_symlink("/dev/full", out + "/preparation.csv");
    const Result r = run_crushbox("run " + scenario + " --quiet --out " + out);
    CHECK(r.status == 2);
    CHECK(r.output.find("crushbox: error: cannot write " + out + "/preparation.csv: No space left on device") !=
          std::string::npos);
}

TEST_CASE("stops: a disk that fills during the run: exit 2, the checkpoint readable, resumed elsewhere it is the same run")
{
    // a small tmpfs (needs root): without it the test cannot set up its condition, and says so in the
    // line that makes ctest report it skipped, not passed (CMakeLists.txt, SKIP_REGULAR_EXPRESSION)
    const std::string mount_point = fresh_dir("stops_tmpfs");
    fs::create_directories(mount_point);
    if (mount("tmpfs", mount_point.c_str(), "tmpfs", 0, "size=160k") != 0) {
        std::printf("CRUSHBOX-SKIP: no tmpfs (mounting one needs root): the filling disk is not tested here\n");
        return;
    }
    struct Unmount {
        std::string at;
        ~Unmount() { umount(at.c_str()); }
    } unmount{mount_point};
    const std::string out = mount_point + "/run";
    // frames (about 30 kB each) fill 160 kB in the drive, after checkpoints of the preparation
    const std::string sets = " --set output.vtk=true --set output.frames_at=[0.002,0.004,0.006,0.008,0.01,0.012,0.014]"
                             " --set output.checkpoint_every=1e-9";
    const Result r = run_crushbox("run " + scenario + " --quiet" + sets + " --out " + out);
    INFO(r.output);
    CHECK(r.status == 2);
    CHECK(r.output.find("No space left on device") != std::string::npos);
    REQUIRE(fs::exists(crushbox::checkpoint_path(out)));
    const crushbox::Checkpoint c = crushbox::read_checkpoint(out);   // throws if unreadable
    CHECK(c.step > 0);

    // the folder copied to a disk with room and resumed there: the run that never stopped
    const std::string copy = fresh_dir("stops_full_copy"), whole = fresh_dir("stops_full_whole");
    fs::copy(out, copy, fs::copy_options::recursive);
    REQUIRE(run_crushbox("run " + scenario + " --quiet --resume" + sets + " --out " + copy).status == 0);
    REQUIRE(run_crushbox("run " + scenario + " --quiet" + sets + " --out " + whole).status == 0);
    CHECK(without_column(copy + "/series.csv", "wall_s") == without_column(whole + "/series.csv", "wall_s"));
    CHECK(read_text(copy + "/particles_final.csv") == read_text(whole + "/particles_final.csv"));
}

TEST_CASE("stops: an output folder removed during the run ends it with exit 2 and a message")
{
    const std::string out = fresh_dir("stops_removed");
    const std::string log = out + ".log";
    const pid_t pid = spawn({"run", scenario, "--quiet", "--out", out}, log);
    bool started = false;
    for (int i = 0; i < 500 && !started; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        started = fs::exists(out + "/preparation.csv") && read_csv(out + "/preparation.csv").size() > 2;
    }
    REQUIRE(started);
    fs::remove_all(out);
    int status = 0;
    waitpid(pid, &status, 0);
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 2);
    CHECK(read_text(log).find("the output folder or the file was removed during the run") != std::string::npos);
}
