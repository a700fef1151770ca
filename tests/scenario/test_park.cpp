// Runs carried in a study (tools/park.sh, studies/paper/README.md): a sweep stopped mid-run is
// parked with its bed into STUDY/parked.tar.xz, unparked into another sweep folder (another
// machine: the bed at another path), and the sweep there resumes the run from its checkpoint and
// ends as a sweep that was never stopped; a study that holds the run finished takes it back no more;
// a drive going on from another sweep's run is parked with that run's final.bed and resumes elsewhere.
#include <doctest/doctest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <sstream>
#include <thread>

#include "run/checkpoint.hpp"
#include "run_binary.hpp"

using namespace scenario_test;
namespace fs = std::filesystem;

namespace {

// seed 1 of the tiny bed, a flat and a triangular drive 3 cm into it, a checkpoint at every
// checkpoint step (1,000 steps), into `study`
std::string sweep_file(const std::string& dir)
{
    fs::create_directories(dir);
    return write_file(dir + "/tiny_park.yaml",
                      "sweep: tiny_park\n"
                      "scenario: " + source("tests/scenario/files/tiny_from_bed.yaml") + "\n"
                      "bed: {scenario: " + source("tests/scenario/files/tiny_bed.yaml") + ", per: [seed]}\n"
                      "grid:\n"
                      "  seed: [1]\n"
                      "  piles.0.shape: [flat, triangular]\n"
                      "  piles.0.depth: [0.03]\n"
                      "  output.checkpoint_every: [1.0e-9]\n"
                      "figures: [final_total_N, crushed]\n"
                      "study: study\n");
}

Result park(const std::string& action, const std::string& runs, const std::string& sweep)
{
    return run_command("bash " + source("tools/park.sh") + " " + action + " --runs " + runs + " " + sweep);
}

std::vector<std::string> archive_listing(const std::string& archive)
{
    std::vector<std::string> names;
    std::istringstream in(run_command("tar -tJf " + archive).output);
    for (std::string line; std::getline(in, line);) names.push_back(line);
    return names;
}

// the run folders of a sweep folder or study: those named seed=...
std::vector<std::string> run_folders(const std::string& dir)
{
    std::vector<std::string> names;
    if (fs::is_directory(dir))
        for (const auto& e : fs::directory_iterator(dir))
            if (e.is_directory() && e.path().filename().string().rfind("seed=", 0) == 0) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

bool listed(const std::vector<std::string>& names, const std::string& name)
{
    return std::find(names.begin(), names.end(), name) != names.end();
}

// starts `crushbox sweep` with `args`, and stops it with SIGTERM (as a session's end would) once a
// run of its sweep folder `folder` has a checkpoint of step 1,000 or later on disk; that run's folder
std::string stop_at_checkpoint(const std::vector<std::string>& args, const std::string& folder, const std::string& log)
{
    const pid_t pid = spawn(args, log);
    std::string run_dir;
    for (int i = 0; i < 60000 && run_dir.empty(); ++i) {
        for (const std::string& name : run_folders(folder))
            if (checkpoint_step(folder + "/" + name) >= 1000) run_dir = folder + "/" + name;
        if (run_dir.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    kill(pid, SIGTERM);
    int status = 0;
    waitpid(pid, &status, 0);
    return run_dir;
}

} // namespace

TEST_CASE("park: a sweep stopped mid-run is carried in its study with its bed, and resumed exactly in another sweep folder")
{
    const std::string root = fresh_dir("park_" + std::to_string(getpid()));
    const std::string sweep = sweep_file(root);
    const std::string study = root + "/study";

    // machine 1: the sweep makes the bed and starts the flat drive (one run at a time); SIGTERM once
    // the drive's checkpoint of step 1,000 is on disk (it runs 3,000 steps)
    const std::string here = root + "/here/tiny_park";
    const std::string run_dir = stop_at_checkpoint({"sweep", sweep, "--jobs", "1", "--quiet", "--out", here}, here, root + "/here.log");
    REQUIRE_FALSE(run_dir.empty());
    REQUIRE(fs::exists(crushbox::checkpoint_path(run_dir)));
    const std::string stopped = fs::path(run_dir).filename().string();
    const std::uintmax_t kept = crushbox::read_checkpoint(run_dir).series_bytes;
    const std::string kept_rows = read_text(run_dir + "/series.csv").substr(0, kept);
    REQUIRE_FALSE(fs::exists(study + "/" + stopped + "/summary.yaml"));

    // parked: the stopped run and its bed, no frames or particle files; the machine's folder goes
    const Result parked = park("park", root + "/here", sweep);
    INFO(parked.output);
    REQUIRE(parked.status == 0);
    const std::vector<std::string> names = archive_listing(study + "/parked.tar.xz");
    CHECK(listed(names, "beds/seed=1/bed.bed"));
    CHECK(listed(names, "beds/seed=1/summary.yaml"));
    CHECK(listed(names, stopped + "/state/checkpoint.txt"));
    CHECK(listed(names, stopped + "/series.csv"));
    for (const std::string& n : names) {
        CAPTURE(n);
        CHECK(n.find("frames") == std::string::npos);
        CHECK(n.find("particles_final.csv") == std::string::npos);
    }
    fs::copy_file(study + "/parked.tar.xz", root + "/parked_copy.tar.xz");
    fs::remove_all(root + "/here");

    // machine 2: another sweep folder; unparked, the sweep takes the bed as made and resumes the run
    const std::string there = root + "/there/tiny_park";
    const Result unparked = park("unpark", root + "/there", sweep);
    INFO(unparked.output);
    REQUIRE(unparked.status == 0);
    REQUIRE(fs::exists(crushbox::checkpoint_path(there + "/" + stopped)));
    const std::string bed_summary = read_text(there + "/beds/seed=1/summary.yaml");
    const Result resumed = run_crushbox("sweep " + sweep + " --jobs 1 --out " + there);
    INFO(resumed.output);
    REQUIRE(resumed.status == 0);
    CHECK(resumed.output.find("2 of 2 finished") != std::string::npos);
    CHECK(read_text(there + "/beds/seed=1/summary.yaml") == bed_summary);   // not made again
    CHECK(read_text(there + "/" + stopped + "/series.csv").substr(0, kept) == kept_rows);   // resumed, not begun again

    // and the study's runs are those of a sweep that was never stopped (wall time aside)
    const std::string whole_sweep = sweep_file(root + "/whole");
    REQUIRE(run_crushbox("sweep " + whole_sweep + " --jobs 1 --quiet --out " + root + "/whole/tiny_park").status == 0);
    const std::vector<std::string> runs = run_folders(study);
    REQUIRE(runs.size() == 2);
    CHECK(runs == run_folders(root + "/whole/study"));
    for (const std::string& name : runs) {
        CAPTURE(name);
        CHECK(without_column(study + "/" + name + "/series.csv", "wall_s") ==
              without_column(root + "/whole/study/" + name + "/series.csv", "wall_s"));
    }

    // nothing stopped any more: park takes the archive away
    const Result again = park("park", root + "/there", sweep);
    CHECK(again.status == 0);
    CHECK_FALSE(fs::exists(study + "/parked.tar.xz"));
    // an old archive unparked where the study holds its run finished: the bed comes back, the run does not
    fs::copy_file(root + "/parked_copy.tar.xz", study + "/parked.tar.xz");
    REQUIRE(park("unpark", root + "/third", sweep).status == 0);
    CHECK(fs::exists(root + "/third/tiny_park/beds/seed=1/bed.bed"));
    CHECK_FALSE(fs::exists(root + "/third/tiny_park/" + stopped));
}

TEST_CASE("park: a bad action or a missing sweep file is refused, exit 2")
{
    const Result none = run_command("bash " + source("tools/park.sh") + " pack");
    CHECK(none.status == 2);
    CHECK(none.output.find("park or unpark") != std::string::npos);
    const Result missing = run_command("bash " + source("tools/park.sh") + " park --runs /tmp /nonexistent/sweep.yaml");
    CHECK(missing.status == 2);
    CHECK(missing.output.find("/nonexistent/sweep.yaml: no such sweep file") != std::string::npos);
}

TEST_CASE("park: the study a sweep file names, plain, in quotes or with a comment after it")
{
    // a sweep folder with nothing stopped: park takes away the archive of the study the sweep names,
    // and only that one (a wrong reading of `study:` would leave it or name another folder)
    const std::string root = fresh_dir("park_study_" + std::to_string(getpid()));
    const std::vector<std::string> lines = {"study: plain", "study: \"double\"  # a comment", "study: 'single'",
                                            "study: commented # a comment"};
    for (const std::string& line : lines) {
        CAPTURE(line);
        const std::string name = line.substr(line.find_first_not_of(" \"'", 6));
        const std::string study = root + "/" + name.substr(0, name.find_first_of(" \"'"));
        fs::create_directories(study);
        write_file(study + "/parked.tar.xz", "");
        const std::string sweep = write_file(root + "/s.yaml", "sweep: s\nscenario: x.yaml\ngrid: {seed: [1]}\n" + line + "\n");
        const Result parked = park("park", root + "/runs", sweep);
        INFO(parked.output);
        CHECK(parked.status == 0);
        CHECK_FALSE(fs::exists(study + "/parked.tar.xz"));
        CHECK(parked.output.find(study + "/parked.tar.xz removed") != std::string::npos);
    }
}

// A sweep going on from another sweep's runs (bed: {sweep: ...}): its drive stopped mid-run is
// parked with the final.bed it goes on from (only that machine has it: a study keeps no final.bed),
// and on another machine the final.bed goes back into the other sweep's run folder, that run's
// files taken from the other sweep's study, so that the drive resumes there.
TEST_CASE("park: a drive going on from another sweep's run carries that run's final.bed, and resumes on another machine")
{
    const std::string root = fresh_dir("park_chain_" + std::to_string(getpid()));
    fs::create_directories(root + "/sweeps");
    write_file(root + "/sweeps/first_pile.yaml", read_text(source("tests/scenario/files/state_first_pile.yaml")));
    const std::string first = write_file(root + "/sweeps/first_piles.yaml",
                                         "sweep: first_piles\nscenario: first_pile.yaml\ngrid:\n  seed: [1]\n"
                                         "figures: [final_tip_N]\nstudy: first_study\n");
    const std::string second = write_file(root + "/sweeps/second_piles.yaml",
                                          "sweep: second_piles\n"
                                          "scenario: " + source("tests/scenario/files/state_second_pile.yaml") + "\n"
                                          "bed:\n  sweep: first_piles.yaml   # the form of the shipped sweeps\n  per: [seed]\n"
                                          "grid:\n  seed: [1]\n  output.checkpoint_every: [1.0e-9]\n"
                                          "figures: [second.tip_ratio]\nstudy: second_study\n");
    const std::string study = root + "/sweeps/second_study", first_run = "seed=1";

    // machine 1 (each sweep's folder named as its file, as park looks for it): the first pile's
    // sweep, then the second pile's, stopped once its checkpoint of step 1,000 is on disk
    const std::string here = root + "/here";
    REQUIRE(run_crushbox("sweep " + first + " --quiet --out " + here + "/first_piles").status == 0);
    const std::string bed = here + "/first_piles/" + first_run + "/final.bed", bed_bytes = read_text(bed);
    REQUIRE_FALSE(bed_bytes.empty());
    const std::string run_dir = stop_at_checkpoint({"sweep", second, "--jobs", "1", "--quiet", "--out", here + "/second_piles"},
                                                   here + "/second_piles", root + "/here.log");
    REQUIRE_FALSE(run_dir.empty());
    const std::string stopped = fs::path(run_dir).filename().string();
    const std::uintmax_t kept = crushbox::read_checkpoint(run_dir).series_bytes;
    const std::string kept_rows = read_text(run_dir + "/series.csv").substr(0, kept);

    // parked: the stopped drive and the final.bed it goes on from, which its run.yaml names (also
    // without the folder's runs.csv, as after an unpark before the sweep has run)
    const auto parks_both = [&](const std::string& machine) {
        const Result parked = park("park", machine, second);
        INFO(parked.output);
        REQUIRE(parked.status == 0);
        const std::vector<std::string> names = archive_listing(study + "/parked.tar.xz");
        CHECK(listed(names, stopped + "/state/checkpoint.txt"));
        CHECK(listed(names, "gone_on_from/first_piles/" + first_run + "/final.bed"));
    };
    fs::remove(here + "/second_piles/runs.csv");
    parks_both(here);
    fs::remove_all(here);

    // machine 2: unparked, the final.bed back in the first sweep's run folder, whose other files
    // come from the first sweep's study; the second pile's sweep resumes its drive and finishes it
    const std::string there = root + "/there";
    const Result unparked = park("unpark", there, second);
    INFO(unparked.output);
    REQUIRE(unparked.status == 0);
    CHECK(read_text(there + "/first_piles/" + first_run + "/final.bed") == bed_bytes);
    CHECK(read_text(there + "/first_piles/" + first_run + "/summary.yaml") ==
          read_text(root + "/sweeps/first_study/" + first_run + "/summary.yaml"));
    // parked again before the sweep has run there (no runs.csv yet), and again without the final.bed
    // on this machine: the archive keeps carrying it
    for (int k = 0; k < 2; ++k) {
        CAPTURE(k);
        if (k == 1) fs::rename(there + "/first_piles/" + first_run + "/final.bed", root + "/final.bed");
        parks_both(there);
    }
    fs::rename(root + "/final.bed", there + "/first_piles/" + first_run + "/final.bed");
    const Result resumed = run_crushbox("sweep " + second + " --jobs 1 --out " + there + "/second_piles");
    INFO(resumed.output);
    REQUIRE(resumed.status == 0);
    CHECK(read_text(there + "/second_piles/" + stopped + "/series.csv").substr(0, kept) == kept_rows);   // resumed
    CHECK(read_text(study + "/" + stopped + "/exit_status") == "0\n");

    // the drive finished: nothing left to carry, the archive goes
    REQUIRE(park("park", there, second).status == 0);
    CHECK_FALSE(fs::exists(study + "/parked.tar.xz"));
}
