// ground_surface and mean_surface (src/model/ground_surface.cpp) against hand computations.
#include <doctest/doctest.h>

#include "model/ground_surface.hpp"
#include "test_support.hpp"

using namespace crushbox;
using test_support::disc_at;

namespace {

// three discs: tops at 0.012 (x 0.01), 0.025 (x 0.03) and 0.016 (x 0.05), radius 0.002 / 0.005 / 0.001
Particles three_discs()
{
    Particles p;
    p.add(disc_at(0, 0.01, 0.010, 0.002));
    p.add(disc_at(1, 0.03, 0.020, 0.005));
    p.add(disc_at(2, 0.05, 0.015, 0.001));
    return p;
}

} // namespace

TEST_CASE("ground_surface: the highest top of the discs reaching into the interval")
{
    const Particles p = three_discs();
    CHECK(ground_surface(p, 0.0, 0.06) == doctest::Approx(0.025));    // disc 1: 0.020 + 0.005
    CHECK(ground_surface(p, 0.0, 0.02) == doctest::Approx(0.012));    // only disc 0 (disc 1 starts at 0.025)
    CHECK(ground_surface(p, 0.024, 0.026) == doctest::Approx(0.025)); // disc 1's edge at 0.025 reaches in
    CHECK(ground_surface(p, 0.0125, 0.0245) == doctest::Approx(0.0)); // between disc 0 (ends 0.012) and 1: nothing
    CHECK(ground_surface(p, 0.049, 0.06) == doctest::Approx(0.016));  // disc 2: 0.015 + 0.001
}

TEST_CASE("mean_surface: the mean of each column's highest top, empty columns at 0")
{
    const Particles p = three_discs();
    // columns of 0.02 over [0, 0.06): [0, 0.02) holds disc 0 (top 0.012), [0.02, 0.04) disc 1 (0.025),
    // [0.04, 0.06) disc 2 (0.016): (0.012 + 0.025 + 0.016) / 3
    CHECK(mean_surface(p, 0.0, 0.06, 0.02) == doctest::Approx((0.012 + 0.025 + 0.016) / 3));
    // columns of 0.01 over [0, 0.04): centres at 0.01 and 0.03 fall in columns 1 and 3; 0 and 2 are empty
    CHECK(mean_surface(p, 0.0, 0.04, 0.01) == doctest::Approx((0 + 0.012 + 0 + 0.025) / 4));
    // an interval narrower than a column is one column
    CHECK(mean_surface(p, 0.025, 0.035, 0.02) == doctest::Approx(0.025));
}
