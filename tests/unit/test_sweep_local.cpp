// The local workers: the progress line, the order runs start in.
#include <doctest/doctest.h>

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>

#include "run/checkpoint.hpp"
#include "sweep/sweep_local.hpp"
#include "sweep/sweep_run_state.hpp"
#include "test_support.hpp"

using namespace crushbox;

TEST_CASE("durations for the progress line")
{
    CHECK(format_duration(44.6) == "45 s");
    CHECK(format_duration(200) == "3 min 20 s");
    CHECK(format_duration(7500) == "2 h 05 min");   // 2 h + 300 s
    CHECK(format_duration(-3) == "0 s");
}

TEST_CASE("a sweep's time left: each kind's mean run times its runs left, over the workers")
{
    // a bed of 600 s ended, 1 bed and 3 drives left, no drive ended: unknown, not 4 x 600 s
    CHECK(sweep_time_left({600, 1, 1, {}}, {0, 0, 3, {}}, 1) < 0);
    // beds 600 s, drives 6,000 s each: 1 x 600 + 3 x 6,000 = 18,600 s on one worker, 9,300 on two
    CHECK(sweep_time_left({600, 1, 1, {}}, {12000, 2, 3, {}}, 1) == doctest::Approx(18600));
    CHECK(sweep_time_left({600, 1, 1, {}}, {12000, 2, 3, {}}, 2) == doctest::Approx(9300));
    // no beds left: the beds' pace does not matter, none ended is no obstacle
    CHECK(sweep_time_left({0, 0, 0, {}}, {12000, 2, 3, {}}, 1) == doctest::Approx(18000));
    CHECK(sweep_time_left({0, 0, 0, {}}, {0, 0, 0, {}}, 1) == 0);   // nothing left
    // a drive running for 4,000 s of a 6,000 s mean has 2,000 s left, on however many workers: one
    // run keeps one busy; one running beyond the mean counts none
    CHECK(sweep_time_left({0, 0, 0, {}}, {12000, 2, 1, {4000}}, 8) == doctest::Approx(2000));
    CHECK(sweep_time_left({0, 0, 0, {}}, {12000, 2, 3, {4000, 7000}}, 2) == doctest::Approx((2000 + 0 + 6000) / 2.0));
}

TEST_CASE("a sweep's pace is made of the runs that ended normally, at their whole recorded wall time")
{
    KindPace drives;
    drives.left = 5;
    count_ended_run(drives, 2, false, 0.1, -1);      // bad input: stopped at once
    count_ended_run(drives, 143, false, 900, -1);    // stopped by a signal: not a whole run
    count_ended_run(drives, 0, true, 900, -1);       // resumed, no recorded time: only its rest ran here
    CHECK(drives.left == 2);
    CHECK(drives.ended == 0);
    CHECK(sweep_time_left({}, drives, 1) < 0);       // still unknown, not "about 0 s"
    count_ended_run(drives, 0, true, 900, 7000);     // resumed, its summary's wall_s: the whole run
    CHECK(drives.ended == 1);
    CHECK(sweep_time_left({}, drives, 1) == doctest::Approx(7000));
    count_ended_run(drives, 0, false, 5000, -1);     // from its start, no summary: this sweep's seconds
    CHECK(drives.ended == 2);
    CHECK(sweep_time_left({}, drives, 1) == 0);      // none left
    // a run finished before this sweep began: a pace, no run fewer left
    KindPace beds;
    beds.left = 2;
    count_finished_run(beds, 600);
    count_finished_run(beds, -1);                    // no summary: nothing
    CHECK(beds.ended == 1);
    CHECK(beds.left == 2);
    CHECK(sweep_time_left(beds, {}, 1) == doctest::Approx(1200));
}

TEST_CASE("a finished run's recorded wall time is its summary.yaml's wall_s")
{
    test_support::TempDir dir;
    std::ofstream(dir.file("summary.yaml")) << "piles:\n  - name: \"flat\"\n    final_tip_N: 1\nwall_s: 8368.5\nsteps: 10\n";
    CHECK(recorded_wall_s(dir.path.string()) == 8368.5);
    std::ofstream(dir.file("summary.yaml")) << "steps: 10\n";
    CHECK(recorded_wall_s(dir.path.string()) < 0);
    std::ofstream(dir.file("summary.yaml")) << "{ not yaml\n";
    CHECK(recorded_wall_s(dir.path.string()) < 0);
    CHECK(recorded_wall_s((dir.path / "none").string()) < 0);
}

// a job of a sweep of stand-in runs: `name` its folder in `dir`, `depends_on` its bed's job (-1: none)
static SweepJob stand_in_job(const test_support::TempDir& dir, const std::string& name, bool is_bed, int depends_on)
{
    SweepJob j;
    j.is_bed = is_bed;
    j.folder = name;
    j.dir = dir.file(name);
    j.arguments = {"run", "scenario.yaml", "--out", j.dir};
    j.depends_on = depends_on;
    return j;
}

// The order runs are started in, with a stand-in program that records the folder it was given and
// leaves a summary.yaml there (a finished run to run_state). One worker: bed a is made before, its drive
// has a checkpoint (killed mid-drive), bed b and its drive are new. The drive of the made bed goes
// first (docs/sweeps.md: a free worker takes a drive whose bed is made before another bed), resumed; then bed b, then its drive.
TEST_CASE("local sweep: a drive whose bed was made before starts ahead of a new bed")
{
    test_support::TempDir dir;
    const std::string order = dir.file("order.txt");
    const std::string program = dir.file("stand_in.sh");
    {
        std::ofstream script(program);
        // $1 is "run", the folder follows --out; --resume, if given, is last
        script << "#!/bin/sh\nout=''\nlast=''\nprev=''\nfor a in \"$@\"; do\n"
                  "  [ \"$prev\" = --out ] && out=\"$a\"\n  prev=\"$a\"\n  last=\"$a\"\ndone\n"
                  "echo \"$(basename \"$out\") $last\" >> '" << order << "'\n"
                  "rm -f \"$out/state/checkpoint.txt\"\ntouch \"$out/summary.yaml\"\n";
    }
    std::filesystem::permissions(program, std::filesystem::perms::owner_all);

    auto job = [&](const std::string& name, bool is_bed, int depends_on) { return stand_in_job(dir, name, is_bed, depends_on); };
    const std::vector<SweepJob> jobs{job("bed_a", true, -1), job("bed_b", true, -1), job("drive_a", false, 0),
                                     job("drive_b", false, 1)};
    std::filesystem::create_directories(jobs[0].dir);
    std::ofstream(jobs[0].dir + "/summary.yaml") << "made before\n";
    std::filesystem::create_directories(std::filesystem::path(checkpoint_path(jobs[2].dir)).parent_path());
    std::ofstream(checkpoint_path(jobs[2].dir)) << "killed mid-drive\n";
    REQUIRE(run_state(jobs[2].dir) == RunState::resumable);

    LocalOptions options;
    options.program = program;
    options.quiet = true;
    const LocalOutcome outcome = run_local(jobs, options);
    CHECK(outcome.skipped == 1);
    CHECK(outcome.succeeded == 3);
    CHECK(test_support::slurp(order) == "drive_a --resume\nbed_b " + jobs[1].dir + "\ndrive_b " + jobs[3].dir + "\n");
}

// The time left the progress lines give, from the wall_s each finished run's summary.yaml records: a
// drive finished before this sweep (5,000 s) and one that ends in it (7,000 s by its summary, far
// more than the stand-in's half second here), resumed from a checkpoint that records 3,000 s. One
// worker, the resumed drive and a new one into a bed made before.
TEST_CASE("local sweep: the time left counts each finished run at its recorded wall_s, also one finished before or outside --only")
{
    test_support::TempDir dir;
    const std::string program = dir.file("stand_in.sh");
    {
        std::ofstream script(program);
        script << "#!/bin/sh\nout=''\nprev=''\nfor a in \"$@\"; do\n  [ \"$prev\" = --out ] && out=\"$a\"\n  prev=\"$a\"\ndone\n"
                  "sleep 0.5\nprintf 'piles: []\\nwall_s: 7000\\n' > \"$out/summary.yaml\"\n";
    }
    std::filesystem::permissions(program, std::filesystem::perms::owner_all);
    auto job = [&](const std::string& name, bool is_bed, int depends_on) {
        std::filesystem::create_directories(dir.file(name));
        return stand_in_job(dir, name, is_bed, depends_on);
    };
    const std::vector<SweepJob> jobs{job("bed", true, -1), job("drive_before", false, 0), job("drive_1", false, 0),
                                     job("drive_2", false, 0)};
    std::ofstream(jobs[0].dir + "/summary.yaml") << "piles: []\nwall_s: 600\n";
    std::ofstream(jobs[1].dir + "/summary.yaml") << "piles: []\nwall_s: 5000\n";
    Checkpoint stopped;
    stopped.wall_s = 3000.125;   // the header's number to the bit (1/8 is exact)
    stopped.preparation.stage = PrepStage::done;   // stopped in a drive
    write_checkpoint(jobs[2].dir, stopped);
    REQUIRE(run_state(jobs[2].dir) == RunState::resumable);
    CHECK(checkpoint_wall_s(jobs[2].dir) == 3000.125);
    CHECK(checkpoint_file_wall_s(jobs[2].dir) == read_checkpoint(jobs[2].dir).wall_s);
    CHECK(checkpoint_wall_s(jobs[3].dir) == 0);   // none

    LocalOptions options;
    options.program = program;
    options.name = "paced";
    // the progress lines go to stderr: into a file for the run
    const std::string log = dir.file("stderr.txt");
    std::fflush(stderr);
    const int saved = dup(fileno(stderr));
    const int file = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(file, fileno(stderr));
    // the drive finished before is a job of this sweep, or a run of its folder that this invocation
    // does not run (`--only seed=2` while it is seed 1's): it counts the same
    std::vector<SweepJob> these = jobs;
    int skipped = 2;
    SUBCASE("the drive finished before among the jobs") {}
    SUBCASE("the drive finished before outside the jobs")
    {
        options.outside = {jobs[1]};
        these.erase(these.begin() + 1);
        skipped = 1;
    }
    const LocalOutcome outcome = run_local(these, options);
    std::fflush(stderr);
    dup2(saved, fileno(stderr));
    close(file);
    close(saved);
    const std::string lines = test_support::slurp(log);
    INFO(lines);
    CHECK(outcome.succeeded == 2);
    CHECK(outcome.skipped == skipped);
    // while drive_1 runs: 5,000 s for drive_2, by the one finished before, and what 5,000 s leaves of
    // drive_1's 3,000 so far
    CHECK(lines.find("about 1 h 56 min left") != std::string::npos);
    // once drive_1 has ended: drive_2 at the mean of 5,000 and 7,000 s
    CHECK(lines.find("about 1 h 40 min left") != std::string::npos);
}
