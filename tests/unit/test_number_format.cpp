// Numbers as the output files write them (model/number_format.hpp): the shortest text that reads
// back to the same double, and a pile's depth on its 1e-9 m grid.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>

#include "model/number_format.hpp"

using namespace crushbox;

TEST_CASE("numbers: the shortest text that reads back to the same double")
{
    CHECK(format_number(0.14) == "0.14");                        // not %.17g's 0.14000000000000001
    CHECK(format_number(0.1 + 0.2) == "0.30000000000000004");    // a different double: all its digits
    CHECK(format_number(2e-6) == "2e-06");
    CHECK(format_number(0.0) == "0");
    for (double v : {0.1 + 0.2, 1.0 / 3, 6.02214076e23, -7.771561172376096e-16, 0.45})
        CHECK(std::strtod(format_number(v).c_str(), nullptr) == v);
    CHECK(format_yaml_number(1e8) == "1.0e+08");
}

TEST_CASE("numbers: a pile's depth is written on a 1e-9 m grid, its round-off and a negative zero gone")
{
    // values a 45 cm drive of 1e-6 m steps wrote before (sums of advances)
    CHECK(format_number(reported_depth(0.005999999999994159)) == "0.006");
    CHECK(format_number(reported_depth(0.002109999999998405)) == "0.00211");
    CHECK(format_number(reported_depth(-7.771561172376096e-16)) == "0");
    CHECK_FALSE(std::signbit(reported_depth(-3.2e-15)));
    CHECK(format_number(reported_depth(-0.0015000000000008028)) == "-0.0015");
    // a real difference of a nanometre or more stays
    CHECK(format_number(reported_depth(0.4500012)) == "0.4500012");
    CHECK(reported_depth(0.45) == 0.45);
}

TEST_CASE("numbers: sums of steps to their significant digits")
{
    CHECK(format_number(significant(0.05693000000001563, 10)) == "0.05693");
    CHECK(format_number(significant(0.39999999999935365, 10)) == "0.4");
    CHECK(format_number(significant(0.9140019999893818, 10)) == "0.914002");   // after 457,001 steps of 2e-6 s
    CHECK(format_number(significant(123456.789, 4)) == "123500");
    CHECK_FALSE(std::signbit(significant(-0.0, 12)));
    CHECK(std::isnan(significant(std::nan(""), 12)));
}
