// The Brazilian test through the real binary (paper section 3, docs/breakage.md): one disc on the
// floor, no gravity, squeezed by a flat pile moving 1e-6 m per step.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "run_binary.hpp"

using namespace scenario_test;

namespace {

constexpr double pi = 3.14159265358979323846;
// P = pi L sigma_1mm (1 mm): the crushing force of every disc size with the defaults (docs/breakage.md)
constexpr double crushing_force_N = pi * 1.0 * 3.0e6 * 1.0e-3;   // 9424.78 N
constexpr double areal_density = 2500 * 1.0;                                          // kg/m^2

std::vector<double> sorted_radii(const Table& t)
{
    std::vector<double> r;
    for (std::size_t i = 0; i < t.size(); ++i) r.push_back(t.num(i, "radius_m"));
    std::sort(r.begin(), r.end());
    return r;
}

// `method` at its defaults (time_step auto); `extra` adds --set options; `tolerance` is relative
void check_squeeze(const std::string& name, double radius, const std::vector<double>& expected_radii,
                   const std::string& method, const std::string& extra, double tolerance)
{
    const std::string out = fresh_dir(name + "_" + method);
    const Result r = run_crushbox("run " + source("tests/scenario/files/" + name + ".yaml") + " --quiet --out " + out +
                                  " --set solver.method=" + method + " " + extra);
    INFO(r.output);
    REQUIRE(r.status == 0);

    // the first break: generation 1, at the crushing force to within `tolerance` either way
    const Table events = read_csv(out + "/crush_events.csv");
    REQUIRE(events.size() >= 1);
    CHECK(events.num(0, "generation") == 1);
    CHECK(events.num(0, "radius_m") == doctest::Approx(radius));
    CHECK(events.num(0, "coordination") == 2);   // the pile and the floor
    const double force = events.num(0, "max_force_N");
    CHECK(std::abs(force / crushing_force_N - 1) <= tolerance);
    CHECK(events.num(0, "sigma_t_Pa") > events.num(0, "strength_Pa"));
    // and not early: the platen's mean force over the last series row before the break was below P
    const Table series = read_csv(out + "/series.csv");
    double before = -1;
    for (std::size_t i = 0; i < series.size(); ++i)
        if (series.num(i, "step") < events.num(0, "step")) before = series.num(i, "tip_N");
    CHECK(before > 0.9 * crushing_force_N);
    CHECK(before < crushing_force_N);

    CHECK(events.num(0, "fragments") == double(expected_radii.size()));
    // soft: the fragments along the load take over the parent's overlaps with floor and platen,
    // hence its force, and break in the next pass; the rigid contacts have no such memory
    if (method == "soft") return;

    // the fragments: the Apollonian radii, and the rest of the area as fines
    const Table final_discs = read_csv(out + "/particles_final.csv");
    const std::vector<double> radii = sorted_radii(final_discs);
    REQUIRE(radii.size() == expected_radii.size());
    double kept_area = 0;
    for (std::size_t i = 0; i < radii.size(); ++i) {
        CHECK(radii[i] == doctest::Approx(expected_radii[i]).epsilon(1e-12));
        kept_area += pi * radii[i] * radii[i];
    }
    for (std::size_t i = 0; i < final_discs.size(); ++i) CHECK(final_discs.num(i, "generation") == 1);
    const double parent_area = pi * radius * radius;
    CHECK(events.num(0, "fines_kg") == doctest::Approx((parent_area - kept_area) * areal_density).epsilon(1e-9));
}

// the soft method's platen: 0.025 m/s (1e-7 m per step at the 3 mm disc's auto step); at 0.25 m/s the
// disc rings on its two springs and breaks 1.5-2.3 % late (README, Brazilian test). The soft
// contacts give way P / (k / 2) = 0.21 mm before the break: the platen stops 0.03 mm later.
const std::string soft_platen = "--set piles.0.speed=0.025 --set piles.0.depth=0.00024";

} // namespace

TEST_CASE("brazilian: a 3 mm disc breaks at 9425 N into 2 x R/2, 2 x R/3, 4 x R/6 (box2d defaults, within 1 %)")
{
    const double R = 0.003;
    check_squeeze("brazilian_3mm", R, {R / 6, R / 6, R / 6, R / 6, R / 3, R / 3, R / 2, R / 2}, "box2d", "", 0.01);
}

TEST_CASE("brazilian: a 3 mm disc breaks at 9425 N (soft defaults, within 0.5 %)")
{
    const double R = 0.003;
    check_squeeze("brazilian_3mm", R, {R / 6, R / 6, R / 6, R / 6, R / 3, R / 3, R / 2, R / 2}, "soft", soft_platen, 0.005);
}

TEST_CASE("brazilian: a 1 mm disc breaks at the same force, and its R/6 fragments fall under min_fragment_radius (box2d)")
{
    // R/6 = 0.167 mm < min_fragment_radius 0.2 mm (docs/scenario-keys.md default): four fragments only
    const double R = 0.001;
    check_squeeze("brazilian_1mm", R, {R / 3, R / 3, R / 2, R / 2}, "box2d", "", 0.01);
}

TEST_CASE("brazilian: a 1 mm disc breaks at 9425 N (soft defaults, within 0.5 %)")
{
    const double R = 0.001;
    check_squeeze("brazilian_1mm", R, {R / 3, R / 3, R / 2, R / 2}, "soft", soft_platen, 0.005);
}

TEST_CASE("brazilian: the series row of the step a disc breaks keeps the platen's force of that step (both methods)")
{
    // one row per step (series_every below the move per step): the crush step's row is that step's
    // forces. The parent carried the platen's whole load during the step; its fragments have no
    // contacts yet, so a summary taken after the breakage pass alone would read 0 there.
    for (const std::string method : {"box2d", "soft"}) {
        CAPTURE(method);
        const std::string out = fresh_dir("brazilian_step_forces_" + method);
        const std::string platen = method == "soft" ? soft_platen + " --set output.series_every=5e-8"
                                                    : std::string("--set output.series_every=5e-7");
        const Result r = run_crushbox("run " + source("tests/scenario/files/brazilian_3mm.yaml") + " --quiet --out " + out +
                                      " --set solver.method=" + method + " " + platen);
        INFO(r.output);
        REQUIRE(r.status == 0);
        const Table events = read_csv(out + "/crush_events.csv");
        REQUIRE(events.size() >= 1);
        const Table series = read_csv(out + "/series.csv");
        bool found = false;
        for (std::size_t i = 0; i < series.size(); ++i) {
            if (series.num(i, "step") != events.num(0, "step")) continue;
            found = true;
            CHECK(series.num(i, "tip_N") > 0.9 * crushing_force_N);
        }
        CHECK(found);
    }
}

TEST_CASE("brazilian: a disc pressed past 2R/3 into a pile's wall keeps 5 fragments, the 3 inside the steel go to the fines (soft)")
{
    // tests/scenario/files/pressed_into_wall.yaml: a 0.5 mm disc under an open pile's 1 mm wall, the
    // pile soft enough that it presses 0.41 mm into the disc before the crushing force (docs/breakage.md,
    // "Pressed into a pile"); the split orientation puts the R/3 pair and the R/6 quartet's ends on the
    // load axis (breakage_geometry.hpp), so the upper R/3 and two R/6 would be born inside the wall
    const double R = 5e-4;
    const std::string out = fresh_dir("pressed_into_wall");
    const Result r = run_crushbox("run " + source("tests/scenario/files/pressed_into_wall.yaml") + " --quiet --out " + out);
    INFO(r.output);
    REQUIRE(r.status == 0);   // without the rule: exit 3, a fragment inside the pile
    const Table events = read_csv(out + "/crush_events.csv");
    REQUIRE(events.size() == 1);
    CHECK(events.num(0, "coordination") == 2);
    CHECK(std::abs(events.num(0, "max_force_N") / crushing_force_N - 1) <= 0.005);
    // the pile's overlap at the break, from the parent's centre: R - (tip face - centre) past 2R/3
    const double tip_face = 2 * R + 2e-5 - events.num(0, "depth_m");   // start: disc top + start_gap
    CHECK(R - (tip_face - events.num(0, "y_m")) > 2 * R / 3);
    CHECK(events.num(0, "fragments") == 5);
    CHECK(events.rows[0][events.col("cause")] == "brazilian");
    // fines: the paper's 1/6 plus one R/3 (1/9) and two R/6 (2/36) of the parent = 1/3 of its mass
    CHECK(events.num(0, "fines_kg") == doctest::Approx(pi * R * R * areal_density / 3).epsilon(1e-12));
    const std::vector<double> radii = sorted_radii(read_csv(out + "/particles_final.csv"));
    REQUIRE(radii.size() == 5);
    const std::vector<double> expected{R / 6, R / 6, R / 3, R / 2, R / 2};
    for (std::size_t i = 0; i < radii.size(); ++i) CHECK(radii[i] == doctest::Approx(expected[i]).epsilon(1e-12));
}
