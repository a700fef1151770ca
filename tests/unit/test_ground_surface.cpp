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

TEST_CASE("soil_discs: a disc touching another or the floor is soil, a grain in the air is not")
{
    Particles p;
    p.add(disc_at(0, 0.010, 0.003, 0.003));     // on the floor (bottom at 0)
    p.add(disc_at(1, 0.016, 0.003, 0.003));     // touching disc 0 (centres 0.006 = 2 r apart), on the floor
    p.add(disc_at(2, 0.013, 0.0082, 0.003));    // resting on 0 and 1: 0.0060 from each, r + r = 0.006
    p.add(disc_at(3, 0.013, 0.0148, 0.0005));   // 0.0066 above disc 2's centre, r + r = 0.0035: a gap of
                                                // 0.0031, far beyond 10 %: in the air
    p.add(disc_at(4, 0.030, 0.0100, 0.001));    // alone, off the floor
    p.add(disc_at(5, 0.0065, 0.003, 0.0005));   // 0.0035 left of disc 0's centre: touching it, off the floor
    const std::vector<char> soil = soil_discs(p);
    CHECK(soil == std::vector<char>{1, 1, 1, 0, 0, 1});
    // a gap just within 10 % of the two radii still touches: 0.0035 x 1.09 above disc 2
    p.y[3] = 0.0082 + 0.0035 * 1.09;
    CHECK(soil_discs(p)[3] == 1);
    p.y[3] = 0.0082 + 0.0035 * 1.11;
    CHECK(soil_discs(p)[3] == 0);

    // left of x = 0 (cells of negative index) the same: two discs touching, one alone
    Particles left;
    left.add(disc_at(0, -0.010, 0.02, 0.003));
    left.add(disc_at(1, -0.004, 0.02, 0.003));   // centres 0.006 = r + r apart
    left.add(disc_at(2, -0.050, 0.02, 0.003));
    CHECK(soil_discs(left) == std::vector<char>{1, 1, 0});
}

TEST_CASE("ground_surface and mean_surface with the soil only: a fragment in flight above is not the ground")
{
    Particles p;
    p.add(disc_at(0, 0.010, 0.003, 0.003));
    p.add(disc_at(1, 0.016, 0.003, 0.003));
    p.add(disc_at(2, 0.013, 0.0082, 0.003));    // the soil's top: 0.0082 + 0.003 = 0.0112
    p.add(disc_at(3, 0.014, 0.40, 0.0002));     // a fragment 0.4 m up (as at the end of a crushing drive)
    const std::vector<char> soil = soil_discs(p);
    CHECK(ground_surface(p, 0.012, 0.015) == doctest::Approx(0.4002));          // every disc: the fragment
    CHECK(ground_surface(p, 0.012, 0.015, &soil) == doctest::Approx(0.0112));   // the soil: disc 2's top
    // one column over [0.005, 0.02): the soil's highest top, 0.0112, not the fragment's 0.4002
    CHECK(mean_surface(p, 0.005, 0.02, 0.015, &soil) == doctest::Approx(0.0112));
    CHECK(mean_surface(p, 0.005, 0.02, 0.015) == doctest::Approx(0.4002));
}
