// The soft method through the real binary: every shipped scenario accepts it, a settled bed's
// floor carries its weight, a drive runs, and threads do not change the files.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>

#include "run_binary.hpp"

using namespace scenario_test;
namespace fs = std::filesystem;

TEST_CASE("soft: every scenario in scenarios/ is accepted with solver.method soft")
{
    // the scenarios that start from the paper bed get a small bed of the same 0.4 m container
    const std::string dir = fresh_dir("soft_check");
    const std::string bed = dir + "/small.bed";
    const Result made = run_crushbox("run " + source("tests/scenario/files/soft_settle.yaml") + " --quiet --out " + dir +
                                     "/bed --set container.width=0.4 --set sample.generate.count=60 "
                                     "--set preparation.settle.max_time=0.01 --set preparation.save_bed=" + bed);
    REQUIRE(made.status == 0);
    int checked = 0;
    for (const auto& entry : fs::recursive_directory_iterator(source("scenarios"))) {
        // sweep files are not scenarios
        if (entry.path().extension() != ".yaml" || entry.path().parent_path().filename() == "sweeps") continue;
        const bool from_bed = read_text(entry.path().string()).find("{bed: ") != std::string::npos;
        // the small bed is a few millimetres deep: a pile driven 45 cm into it is refused before the run
        const Result r = run_crushbox("check " + entry.path().string() + " --set solver.method=soft" +
                                      (from_bed ? " --set sample.bed=" + bed + " --set piles.0.depth=0.002" : std::string()));
        INFO(entry.path().string() << "\n" << r.output);
        CHECK(r.status == 0);
        CHECK(r.output.find("soft") != std::string::npos);
        ++checked;
    }
    CHECK(checked >= 12);
}

TEST_CASE("soft: a settled bed on frictionless walls rests on the floor with its whole weight")
{
    const std::string out = fresh_dir("soft_settle");
    const Result r = run_crushbox("run " + source("tests/scenario/files/soft_settle.yaml") + " --quiet --out " + out);
    INFO(r.output);
    REQUIRE(r.status == 0);
    const Table prep = read_csv(out + "/preparation.csv");
    REQUIRE(prep.size() > 10);
    // 40 discs of 2 mm, 2500 kg/m^3, 1 m thick: 40 * 2500 * pi * (0.002 m)^2 * 9.81 m/s^2 = 12.33 N
    const double weight = 40 * 2500 * 3.14159265358979323846 * 0.002 * 0.002 * 9.81;
    const std::size_t last = prep.size() - 1;
    CHECK(prep.num(last, "bottom_N") == doctest::Approx(weight).epsilon(0.005));
    // frictionless side walls take no weight, only the bed's sideways push
    CHECK(prep.num(last, "kinetic_J") < 1e-6);
    // the auto step is recorded: 0.2 sqrt(m / k) of a 2 mm disc on the stiffest contact (2 x 9.09e7 N/m)
    const std::string run_yaml = read_text(out + "/run.yaml");
    const double m = 2500 * 3.14159265358979323846 * 0.002 * 0.002;
    const double expected = 0.2 * std::sqrt(m / (2 * 1e8 * 1e9 / 1.1e9));   // 2.63e-6 s
    CHECK(run_yaml.find("time_step auto = ") != std::string::npos);
    const std::string summary = read_text(out + "/summary.yaml");
    const std::size_t at = summary.find("time_step_s: ");
    REQUIRE(at != std::string::npos);
    CHECK(std::stod(summary.substr(at + 13)) == doctest::Approx(expected).epsilon(1e-12));
}

TEST_CASE("soft: a pile drive through a small bed runs healthy and meets resistance")
{
    const std::string out = fresh_dir("soft_drive");
    const Result r = run_crushbox("run " + source("tests/scenario/files/tiny_drive.yaml") + " --quiet --out " + out +
                                  " --set solver.method=soft --set solver.time_step=auto --set piles.0.depth=0.006 "
                                  "--set piles.0.advance_per_step=5e-7 --set preparation.settle.max_time=0.15");
    INFO(r.output);
    REQUIRE(r.status == 0);
    const Table series = read_csv(out + "/series.csv");
    REQUIRE(series.size() >= 3);
    CHECK(series.num(series.size() - 1, "tip_N") > 0);
}

TEST_CASE("soft: one thread or two give the same files, byte for byte")
{
    // 2,500 discs, threads used from 1,000 candidate pairs on (the default would keep this scene on one)
    auto run = [](int threads) {
        const std::string out = fresh_dir("soft_threads_" + std::to_string(threads));
        const Result r = run_crushbox("run " + source("tests/scenario/files/soft_settle.yaml") + " --quiet --out " + out +
                                      " --set sample.generate.count=2500 --set container.width=0.3 --set container.height=0.2"
                                      " --set preparation.settle.max_time=0.02 --set solver.threads_from=1000 --set solver.threads=" +
                                      std::to_string(threads));
        INFO(r.output);
        REQUIRE(r.status == 0);
        return out;
    };
    const std::string one = run(1), two = run(2);
    CHECK(read_text(one + "/preparation.csv") == read_text(two + "/preparation.csv"));
    CHECK(read_text(one + "/particles_final.csv") == read_text(two + "/particles_final.csv"));
}

TEST_CASE("soft: one thread or two give the same pile drive, crushes included")
{
    // the threads' sums by disc feed the pile's forces and the breakage rule: 200 discs, a flat pile
    // 4 mm down (about 20 crushes), threads on every step (threads_from 1)
    auto run = [](int threads) {
        const std::string out = fresh_dir("soft_threads_drive_" + std::to_string(threads));
        const Result r = run_crushbox("run " + source("tests/scenario/files/tiny_drive.yaml") + " --quiet --out " + out +
                                      " --set solver.method=soft --set solver.time_step=auto --set piles.0.depth=0.004"
                                      " --set piles.0.advance_per_step=5e-7 --set preparation.settle.max_time=0.15"
                                      " --set solver.threads_from=1 --set solver.threads=" + std::to_string(threads),
                                      "OMP_WAIT_POLICY=passive");   // the test suite may keep the other core busy
        INFO(r.output);
        REQUIRE(r.status == 0);
        return out;
    };
    const std::string one = run(1), two = run(2);
    const Table crushes = read_csv(one + "/crush_events.csv");
    CHECK(crushes.size() >= 5);
    CHECK(read_text(one + "/crush_events.csv") == read_text(two + "/crush_events.csv"));
    CHECK(without_column(one + "/series.csv", "wall_s") == without_column(two + "/series.csv", "wall_s"));
    CHECK(read_text(one + "/particles_final.csv") == read_text(two + "/particles_final.csv"));
}
