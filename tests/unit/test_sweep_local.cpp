// The local workers' progress line.
#include <doctest/doctest.h>

#include "sweep/sweep_local.hpp"

using namespace crushbox;

TEST_CASE("durations for the progress line")
{
    CHECK(format_duration(44.6) == "45 s");
    CHECK(format_duration(200) == "3 min 20 s");
    CHECK(format_duration(7500) == "2 h 05 min");   // 2 h + 300 s
    CHECK(format_duration(-3) == "0 s");
}
