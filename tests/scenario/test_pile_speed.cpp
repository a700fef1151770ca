// A pile driven at a speed in m/s (docs/pile-speed.md) through the real binary: its speed stays the
// same while time_step: auto makes the step smaller as fragments appear, both methods; summary.yaml
// reports the speed and the drive's inertial number.
#include <doctest/doctest.h>

#include <cmath>

#include "run_binary.hpp"

using namespace scenario_test;

TEST_CASE("pile speed: constant to rounding while the automatic time step shrinks under crushing (both methods)")
{
    const double speed = 0.2;   // m/s
    for (const std::string method : {"box2d", "soft"}) {
        CAPTURE(method);
        const std::string out = fresh_dir("pile_speed_" + method);
        const Result r = run_crushbox("run " + source("tests/scenario/files/tiny_drive.yaml") + " --quiet --out " + out +
                                      " --set solver.method=" + method + " --set solver.time_step=auto"
                                      " --set piles.0.advance_per_step=0 --set piles.0.speed=0.2 --set piles.0.depth=0.004"
                                      " --set preparation.settle.max_time=0.15 --set output.series_every=0.0002"
                                      // the paper's local damping: soft crushes in this small drive only under its drag
                                      " --set solver.damping=0.7 --set solver.viscous_damping=0");
        INFO(r.output);
        REQUIRE(r.status == 0);
        // the condition: fragments made the step smaller during the drive
        const double first_step = number_after(read_text(out + "/run.yaml"), "time_step auto = ");
        const std::string summary = read_text(out + "/summary.yaml");
        const double last_step = number_after(summary, "time_step_s: ");
        REQUIRE(number_after(summary, "crushed: ") > 0);
        REQUIRE(last_step < 0.8 * first_step);
        // depth over simulated time between rows, and the speed column, are the speed (the last row
        // may end short: the pile stops at its depth)
        const Table series = read_csv(out + "/series.csv");
        REQUIRE(series.size() >= 10);
        for (std::size_t i = 1; i + 1 < series.size(); ++i) {
            CAPTURE(i);
            const double moved = series.num(i, "depth_m") - series.num(i - 1, "depth_m");
            const double elapsed = series.num(i, "time_s") - series.num(i - 1, "time_s");
            CHECK(moved / elapsed == doctest::Approx(speed).epsilon(1e-6));
            CHECK(series.num(i, "speed_m_s") == doctest::Approx(speed).epsilon(1e-9));
        }
        CHECK(number_after(summary, "speed_m_s: ") == doctest::Approx(speed));
        // (speed / B) d / sqrt(p / rho) from the summary's own figures: B 0.016 m, rho 2500 kg/m^3,
        // d = the mean diameter of particles_final.csv (tiny_drive.yaml, docs/pile-speed.md)
        const Table discs = read_csv(out + "/particles_final.csv");
        double diameters = 0;
        for (std::size_t i = 0; i < discs.size(); ++i) diameters += 2 * discs.num(i, "radius_m");
        const double d = diameters / double(discs.size()), tip = number_after(summary, "final_tip_N: ");
        REQUIRE(tip > 0);
        CHECK(number_after(summary, "inertial_number: ") ==
              doctest::Approx((speed / 0.016) * d / std::sqrt(tip / 0.016 / 2500)).epsilon(1e-9));
    }
}
