#include <doctest/doctest.h>

#include <string>

#include "model/input_error.hpp"

using namespace crushbox;

// the form of every located message (src/model/input_error.hpp; docs/command-line.md, "Exit status")
TEST_CASE("format_location: line and column only when the line is known, the key only when one is meant")
{
    CHECK(format_location(Problem{"s.yaml", 3, 7, "piles.0.width", "-1 is not allowed (a number > 0)"}) ==
          "s.yaml:3:7: piles.0.width: -1 is not allowed (a number > 0)");
    CHECK(format_location(Problem{"s.yaml", 0, 0, "piles.0.width", "too wide"}) == "s.yaml: piles.0.width: too wide");
    CHECK(format_location(Problem{"series.csv", 12, 1, "", "a bad number"}) == "series.csv:12:1: a bad number");
    // the error and the warning are the same text behind their prefix
    const Problem p{"s.yaml", 2, 1, "solver.method", "'x' is not allowed"};
    CHECK(format_problem(p) == "crushbox: error: " + format_location(p));
    CHECK(format_warning(p) == "crushbox: warning: " + format_location(p));
}
