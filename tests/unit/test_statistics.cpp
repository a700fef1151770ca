// The statistics of groups.csv against hand computations.
#include <doctest/doctest.h>

#include <cmath>

#include "sweep/statistics.hpp"

using namespace crushbox;

TEST_CASE("statistics of 1, 2, 3, 4: mean 2.5, sample std sqrt(5/3), stderr std / 2")
{
    const Statistics s = statistics({1, 2, 3, 4});
    CHECK(s.count == 4);
    CHECK(s.mean == doctest::Approx(2.5));   // 10 / 4
    // squares of the deviations: 2.25 + 0.25 + 0.25 + 2.25 = 5; divided by n - 1 = 3
    CHECK(s.std == doctest::Approx(std::sqrt(5.0 / 3.0)));
    CHECK(s.standard_error == doctest::Approx(std::sqrt(5.0 / 3.0) / 2));   // / sqrt(4)
}

TEST_CASE("statistics: large equal offsets do not cancel, a single value has no spread, none has nothing")
{
    // 1e9 + {1, 2, 3, 4}: the same spread as above
    const Statistics big = statistics({1e9 + 1, 1e9 + 2, 1e9 + 3, 1e9 + 4});
    CHECK(big.std == doctest::Approx(std::sqrt(5.0 / 3.0)));

    const Statistics one = statistics({7});
    CHECK(one.count == 1);
    CHECK(one.mean == 7);
    CHECK(std::isnan(one.std));
    CHECK(std::isnan(one.standard_error));

    const Statistics none = statistics({});
    CHECK(none.count == 0);
    CHECK(std::isnan(none.mean));
}
