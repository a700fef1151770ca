// check_scenario (src/input/scenario_check.cpp): the checks that depend on more than one key.
#include <doctest/doctest.h>

#include "input/scenario_check.hpp"

using namespace crushbox;

namespace {

// the keys of every problem found
std::vector<std::string> problem_keys(const Scenario& s)
{
    std::vector<std::string> keys;
    for (const Problem& p : check_scenario(s, SourceMap{})) keys.push_back(p.key_path);
    return keys;
}

// a container 0.30 m tall: lower than the default depth (0.45 m)
Scenario low_container_two_piles(double first_depth)
{
    Scenario s;
    s.container.height = 0.30;
    s.piles.assign(2, PileSpec{});
    s.piles[0].name = "first";
    s.piles[0].x = 0.10;
    s.piles[0].depth = first_depth;
    s.piles[1].name = "second";
    s.piles[1].x = 0.30;
    s.piles[1].to_tip_of = "first";   // its own depth (the default 0.45 m) is ignored
    return s;
}

} // namespace

TEST_CASE("a to_tip_of pile is checked against the depth of the pile it follows, not its own")
{
    // the second pile keeps the default depth 0.45 m > 0.30 m: no problem, it follows the 0.10 m tip
    CHECK(problem_keys(low_container_two_piles(0.10)).empty());

    // the followed pile too deep: both the first pile and the one following it are told
    const std::vector<std::string> keys = problem_keys(low_container_two_piles(0.35));
    REQUIRE(keys.size() == 2);
    CHECK(keys[0] == "piles.0.depth");
    CHECK(keys[1] == "piles.1.to_tip_of");
}

TEST_CASE("a chain of to_tip_of piles takes the depth at its start")
{
    Scenario s = low_container_two_piles(0.35);
    s.piles.push_back(PileSpec{});
    s.piles[2].name = "third";
    s.piles[2].x = 0.20;
    s.piles[2].to_tip_of = "second";   // second follows first: 0.35 m
    const std::vector<std::string> keys = problem_keys(s);
    REQUIRE(keys.size() == 3);
    CHECK(keys[2] == "piles.2.to_tip_of");
}

TEST_CASE("a pile with its own depth is still checked against the container's height")
{
    Scenario s;
    s.container.height = 0.30;   // default depth 0.45 m
    const std::vector<std::string> keys = problem_keys(s);
    REQUIRE(keys.size() == 1);
    CHECK(keys[0] == "piles.0.depth");
}
