#include <doctest/doctest.h>

#include "progress.hpp"

using namespace crushbox;

TEST_CASE("progress text: the stage's quantity, its target and unit, then the run's figures")
{
    ProgressInfo i{"settle", "t", "s", "%.2f", 0.09, 0.6, 600, 0, 21000, 3, -1};
    CHECK(progress_text(i) == "settle t 0.09 / 0.60 s  particles 600  crushes 0  21000 steps/s  3 s elapsed, ? left");
    ProgressInfo c{"compact", "force", "N", "%.4g", 18.94, 8482.3, 6500, 2, 900, 40, 12};
    CHECK(progress_text(c) == "compact force 18.94 / 8482 N  particles 6500  crushes 2  900 steps/s  40 s elapsed, 12 s left");
    ProgressInfo d{"drive flat", "depth", "m", "%.3f", 0.12, 0.45, 6600, 31, 800, 100, 400};
    CHECK(progress_text(d).rfind("drive flat depth 0.120 / 0.450 m", 0) == 0);
}
