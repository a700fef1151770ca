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
    const std::string scenario = write_file(dir + "/packed.yaml", "name: soft_generations\n"
        "solver: {method: soft, time_step: auto, min_inertial_radius: 3.0e-4}\n"
        "breakage: {strength_at_1mm: 2.0e5, max_coordination: 6, min_fragment_radius: 9.0e-5}\n"
        "container: {width: 0.122, height: 0.1}\n"
        "sample: {bed: packed.bed}\n"
        "piles:\n  - {name: p, shape: flat, width: 0.02, x: 0.061, start_gap: 0.0002, depth: 0.003, speed: 0.2}\n"
        "output: {series_every: 0.0002, final_average: 0.001, images: false, vtk: false}\n");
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
