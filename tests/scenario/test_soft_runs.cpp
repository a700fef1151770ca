// The soft method through the real binary: every shipped scenario accepts it, a settled bed's
// floor carries its weight, a drive runs, and threads do not change the files.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "packed_bed.hpp"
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
    // and a small run's end state, holding a pile named flat, for a scenario that goes on from a final.bed
    const Result ended = run_crushbox("run " + source("tests/scenario/files/state_first_pile.yaml") + " --quiet --out " + dir +
                                      "/end --set container.width=0.4 --set piles.0.name=flat --set piles.0.depth=0.001");
    REQUIRE(ended.status == 0);
    int checked = 0;
    for (const auto& entry : fs::recursive_directory_iterator(source("scenarios"))) {
        // sweep files are not scenarios
        if (entry.path().extension() != ".yaml" || entry.path().parent_path().filename() == "sweeps") continue;
        const std::string text = read_text(entry.path().string());
        const bool from_state = text.find("/final.bed}") != std::string::npos || text.find("/final.bed\"}") != std::string::npos;
        const bool from_bed = text.find("{bed: ") != std::string::npos;
        // the small bed is a few millimetres deep: a pile driven 45 cm into it is refused before the run;
        // a box2d scenario's fixed step is above soft's critical one (refused): soft's paper step instead,
        // or for a run's end state, which holds fragments, a step below their critical one unless the scenario sets multirate levels
        const bool fragments = from_state && text.find("multirate_levels") == std::string::npos;
        const Result r = run_crushbox("check " + entry.path().string() + " --set solver.method=soft --set solver.time_step=" +
                                      (fragments ? "1e-6" : "2e-6") +
                                      (from_state ? " --set sample.bed=" + dir + "/end/final.bed"
                                                  : from_bed ? " --set sample.bed=" + bed + " --set piles.0.depth=0.002" : std::string()));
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
    // the floor carries the whole weight: the frictionless side walls carry none of it
    CHECK(prep.num(last, "bottom_N") == doctest::Approx(weight).epsilon(0.005));
    // they take the bed's sideways push only, the same from both sides (the bed is at rest)
    CHECK(prep.num(last, "left_N") > 0);
    CHECK(std::abs(prep.num(last, "left_N") - prep.num(last, "right_N")) < 0.005 * weight);
    CHECK(prep.num(last, "kinetic_J") < 1e-6);
    // the auto step is recorded: 0.2 sqrt(m / k) of a 2 mm disc on the stiffest contact (2 x 9.09e7 N/m)
    const std::string run_yaml = read_text(out + "/run.yaml");
    const double m = 2500 * 3.14159265358979323846 * 0.002 * 0.002;
    const double expected = 0.2 * std::sqrt(m / (2 * 1e8 * 1e9 / 1.1e9));   // 2.63e-6 s
    CHECK(run_yaml.find("time_step auto = ") != std::string::npos);
    const std::string summary = read_text(out + "/summary.yaml");
    CHECK(number_after(summary, "time_step_s: ") == doctest::Approx(expected).epsilon(1e-12));
}

TEST_CASE("soft: a pile drive through a small bed runs healthy and meets resistance")
{
    const std::string out = fresh_dir("soft_drive");
    const Result r = run_crushbox("run " + source("tests/scenario/files/tiny_drive.yaml") + " --quiet --out " + out +
                                  " --set solver.method=soft --set solver.time_step=auto --set piles.0.depth=0.006 "
                                  "--set piles.0.advance_per_step=0 --set piles.0.speed=0.2 --set preparation.settle.max_time=0.15");
    INFO(r.output);
    REQUIRE(r.status == 0);
    const Table series = read_csv(out + "/series.csv");
    REQUIRE(series.size() >= 3);
    // the tip meets the bed on the way down (at 0.2 m/s under the default dashpot the few loose rows
    // of this bed give way around it: the last row may read 0)
    double most = 0;
    for (std::size_t i = 0; i < series.size(); ++i) most = std::max(most, series.num(i, "tip_N"));
    CHECK(most > 100);
}

namespace {

// the run total `key` of DIR's summary.yaml (a whole number)
double summary_count(const std::string& dir, const std::string& key)
{
    return number_after(read_text(dir + "/summary.yaml"), "\n" + key + ": ");
}

// discs of particles_final.csv with at least three loaded contacts
int discs_with_three_contacts(const std::string& dir)
{
    const Table t = read_csv(dir + "/particles_final.csv");
    int n = 0;
    for (std::size_t i = 0; i < t.size(); ++i) n += t.num(i, "coordination") >= 3;
    return n;
}

} // namespace

TEST_CASE("soft: one thread or two give the same files, byte for byte, on a packed bed that a pile crushes")
{
    // 2,500 discs of 2 mm on a hexagonal lattice whose neighbours overlap 1 um (six loaded contacts
    // each from the start), written as a bed; a flat pile pressed 2 mm in, every disc breakable
    // (max_coordination 6) at 628 N; threads from 1 candidate pair on, so every step of the
    // two-thread run takes the threaded path (summary.yaml: threaded_steps)
    const std::string dir = fresh_dir("soft_threads_packed");
    // bed width 2 r + 49.5 pitch = 0.20195 m: the shifted rows 50 um off the right wall
    write_packed_bed(dir + "/packed.bed", 0.002, 50, 50, 0.202, 0.3);
    const std::string scenario = write_file(dir + "/packed.yaml", "name: soft_threads\n"
        "solver: {method: soft, time_step: auto, threads_from: 1, damping: 0.7, viscous_damping: 0}\n"
        "breakage: {strength_at_1mm: 2.0e5, max_coordination: 6, min_fragment_radius: 9.0e-4}\n"
        "container: {width: 0.202, height: 0.3}\n"
        "sample: {bed: packed.bed}\n"
        "piles:\n  - {name: p, shape: flat, width: 0.02, x: 0.1, start_gap: 0.0002, depth: 0.002, speed: 0.2}\n"
        "output: {series_every: 0.0005, final_average: 0.001, images: false, vtk: false}\n");
    auto run = [&](int threads) {
        const std::string out = dir + "/threads_" + std::to_string(threads);
        const Result r = run_crushbox("run " + scenario + " --quiet --out " + out + " --set solver.threads=" + std::to_string(threads));
        INFO(r.output);
        REQUIRE(r.status == 0);
        return out;
    };
    const std::string one = run(1), two = run(2);
    const double steps = summary_count(two, "steps");
    CHECK(summary_count(one, "threaded_steps") == 0);
    CHECK(summary_count(two, "threaded_steps") == steps);   // the threaded path, every step
    CHECK(read_csv(one + "/crush_events.csv").size() >= 10);
    CHECK(discs_with_three_contacts(one) > 2000);
    CHECK(read_text(one + "/crush_events.csv") == read_text(two + "/crush_events.csv"));
    CHECK(without_column(one + "/series.csv", "wall_s") == without_column(two + "/series.csv", "wall_s"));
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
                                      " --set piles.0.advance_per_step=0 --set piles.0.speed=0.2 --set preparation.settle.max_time=0.15"
                                      " --set solver.damping=0.7 --set solver.viscous_damping=0"   // the paper's law: crushes
                                      " --set solver.threads_from=1 --set solver.threads=" + std::to_string(threads));
        INFO(r.output);
        REQUIRE(r.status == 0);
        return out;
    };
    const std::string one = run(1), two = run(2);
    CHECK(summary_count(two, "threaded_steps") == summary_count(two, "steps"));
    const Table crushes = read_csv(one + "/crush_events.csv");
    CHECK(crushes.size() >= 5);
    CHECK(read_text(one + "/crush_events.csv") == read_text(two + "/crush_events.csv"));
    CHECK(without_column(one + "/series.csv", "wall_s") == without_column(two + "/series.csv", "wall_s"));
    CHECK(read_text(one + "/particles_final.csv") == read_text(two + "/particles_final.csv"));
}
