// Crushing that keeps its grains (docs/breakage.md): with min_fragment_radius at the paper's fifth
// generation, fragments break again, each crush drops exactly the paper's 1/6 of its parent, the
// particle count rises, and the deep overlaps of small fragments under large loads are counted
// while the run goes on (docs/health.md).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "packed_bed.hpp"
#include "run_binary.hpp"

using namespace scenario_test;

TEST_CASE("soft: fragments to the fifth generation break again, each crush dropping 1/6 of its parent")
{
    // 360 discs of 2 mm on a hexagonal lattice, neighbours overlapping 1 um, written as a bed; every
    // disc breakable (max_coordination 6) at 628 N (strength_at_1mm 2e5 Pa); a flat pile pressed 3 mm in
    const std::string dir = fresh_dir("soft_generations");
    write_packed_bed(dir + "/packed.bed", 0.002, 30, 12, 0.122, 0.1);
    const double min_fragment = 9e-5;   // m: the R/2 line of a 2 mm disc to its fourth generation (0.125 mm)
    const std::string scenario = write_file(dir + "/packed.yaml", packed_scenario("soft_generations", ", min_inertial_radius: 3.0e-4",
                                                                                 ", min_fragment_radius: 9.0e-5", 0.122, 0.1, 0.003));
    const std::string out = dir + "/run";
    const Result run = run_crushbox("run " + scenario + " --quiet --out " + out);
    INFO(run.output);
    REQUIRE(run.status == 0);   // healthy to depth, deep overlaps and all

    const Table crushes = read_csv(out + "/crush_events.csv");
    REQUIRE(crushes.size() >= 20);
    int whole = 0, generation_max = 0;
    for (std::size_t i = 0; i < crushes.size(); ++i) {
        const double R = crushes.num(i, "radius_m"), parent_kg = 2500 * 3.14159265358979323846 * R * R;
        const double fines = crushes.num(i, "fines_kg");
        // a disc crushed whole inside the pile (cause pile) goes to fines whole, by another rule
        const std::string cause = crushes.rows[i].at(crushes.col("cause"));
        CHECK((cause == "brazilian" || cause == "pile"));
        if (cause == "pile") {
            CHECK(fines == doctest::Approx(parent_kg).epsilon(1e-12));
            continue;
        }
        generation_max = std::max(generation_max, int(crushes.num(i, "generation")));
        CAPTURE(R);
        if (R / 6 >= min_fragment) {
            // all eight kept: the paper's Fig. 1c drops exactly 1/6 (1 - 1/2 - 2/9 - 1/9)
            CHECK(crushes.num(i, "fragments") == 8);
            CHECK(fines == doctest::Approx(parent_kg / 6).epsilon(1e-12));
            ++whole;
        } else {
            // children under the fifth generation's size go too, and only those
            CHECK(crushes.num(i, "fragments") < 8);
            CHECK(fines > parent_kg / 6);
        }
    }
    CHECK(whole >= 10);
    CHECK(generation_max >= 3);   // fragments of fragments of fragments

    // more particles at the end than at the start: crushing makes grains
    const std::string summary = read_text(out + "/summary.yaml");
    CHECK(number_after(summary, "particles_end: ") > number_after(summary, "particles_start: "));
    // the deepest count of a series row is within the run's most at any step
    const Table series = read_csv(out + "/series.csv");
    double row_max = 0;
    for (std::size_t i = 0; i < series.size(); ++i) row_max = std::max(row_max, series.num(i, "deep_overlaps"));
    CHECK(row_max <= number_after(summary, "deep_overlaps_max: "));
}

TEST_CASE("soft: multi-rate levels leave a scene of one level as it was, file for file, and step fragments finer")
{
    // the packed bed of equal 2 mm discs, time_step auto: with breakage off every disc needs the same
    // step, so solver.multirate_levels changes nothing (docs/multirate.md: a one-level step is the
    // one-rate step bit for bit); with breakage on, fragments appear below the discs' step and move
    // at finer levels: the run stays healthy, keeps crushing fragments, and its series differ
    const std::string dir = fresh_dir("soft_multirate");
    write_packed_bed(dir + "/packed.bed", 0.002, 30, 12, 0.122, 0.1);
    const std::string scenario = write_file(dir + "/packed.yaml", packed_scenario("soft_multirate", "", ", min_fragment_radius: 9.0e-5",
                                                                                 0.122, 0.1, 0.002, "preparation: {settle: {max_time: 0}}\n"));
    auto run = [&](const std::string& name, const std::string& sets) {
        const Result r = run_crushbox("run " + scenario + " --quiet --out " + dir + "/" + name + " " + sets);
        INFO(r.output);
        REQUIRE(r.status == 0);
        return dir + "/" + name;
    };
    const std::string one = run("one", "--set breakage.enabled=false");
    const std::string levels = run("levels", "--set breakage.enabled=false --set solver.multirate_levels=6");
    CHECK(without_column(one + "/series.csv", "wall_s") == without_column(levels + "/series.csv", "wall_s"));
    CHECK(read_text(one + "/particles_final.csv") == read_text(levels + "/particles_final.csv"));

    const std::string crushing_one = run("crushing_one", "--set solver.min_inertial_radius=3.0e-4");
    const std::string crushing = run("crushing", "--set solver.multirate_levels=6");
    CHECK(read_text(crushing + "/run.yaml").find("multi-rate levels") != std::string::npos);   // the step line says so
    const Table crushes = read_csv(crushing + "/crush_events.csv");
    int generation_max = 0;
    for (std::size_t i = 0; i < crushes.size(); ++i) generation_max = std::max(generation_max, int(crushes.num(i, "generation")));
    CHECK(generation_max >= 3);
    CHECK(without_column(crushing_one + "/series.csv", "wall_s") != without_column(crushing + "/series.csv", "wall_s"));
}
