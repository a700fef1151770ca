#include <doctest/doctest.h>

#include "run/progress.hpp"

using namespace crushbox;

TEST_CASE("progress text: the stage's quantity, its target and unit, then the run's figures")
{
    ProgressInfo i{"settle", "t", "s", "%.2f", 0.09, 0.6, 600, 0, 21000, 3, -1};
    CHECK(progress_text(i) == "settle t 0.09 / 0.60 s  particles 600  crushes 0  21000 steps/s  3 s elapsed, ? left");
    ProgressInfo c{"compact", "force", "N", "%.4g", 18.94, 8482.3, 6500, 2, 900, 40, 12};
    CHECK(progress_text(c) == "compact force 18.94 / 8482 N  particles 6500  crushes 2  900 steps/s  40 s elapsed, 12 s left");
    ProgressInfo d{"drive flat", "depth", "m", "%.3f", 0.12, 0.45, 6600, 31, 800, 100, 400};
    CHECK(progress_text(d).rfind("drive flat depth 0.120 / 0.450 m", 0) == 0);
    // a stage that ends at rest or on its time limit: the time its limit would take is a bound
    ProgressInfo bound{"settle", "t", "s", "%.2f", 0.5, 3, 600, 0, 21000, 3, 17};
    bound.left_is_bound = true;
    CHECK(progress_text(bound) == "settle t 0.50 / 3.00 s  particles 600  crushes 0  21000 steps/s  3 s elapsed, up to about 17 s left");
}

TEST_CASE("time left: steps cost in proportion to the particles, which keep growing as they have")
{
    // no step yet: unknown
    CHECK(time_left(0, 0, 0, 100, 100, 10) == -1);
    // constant count: 100 steps of 100 particles took 10 s (1e-3 s per particle-step); 50 steps left
    // cost 50 x 100 x 1e-3 = 5 s, the plain steps / rate estimate
    CHECK(time_left(10, 100 * 100, 100, 100, 100, 50) == doctest::Approx(5.0));
    // growing count: 100 -> 200 over 100 steps (g = 1 per step), 1.5e4 particle-steps in 15 s (1e-3 s each);
    // the next 100 steps hold 200 + 201 + ... ~ 100 x 200 + 100^2 / 2 = 25,000 particle-steps: 25 s
    // (twice the 12.5 s of steps / rate, which a drive that crushes as it goes would take for the truth)
    CHECK(time_left(15, 15000, 100, 100, 200, 100) == doctest::Approx(25.0));
}
