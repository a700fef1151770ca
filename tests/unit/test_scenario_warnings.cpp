#include <doctest/doctest.h>

#include "input/scenario_warnings.hpp"
#include "model/input_error.hpp"

using namespace crushbox;

namespace {

SourceMap written(std::initializer_list<const char*> paths)
{
    SourceMap where;
    where.file = "s.yaml";
    int line = 1;
    for (const char* p : paths) where.marks[p] = {line++, 3};
    return where;
}

} // namespace

TEST_CASE("warnings: box2d keys under soft, written and away from their default")
{
    Scenario s;
    s.solver.method = Method::soft;
    s.solver.velocity_iterations = 20;
    s.solver.position_iterations = 3;   // written, but its default: a resolved file reads back quietly
    s.piles[0].length = 1.0;
    const std::vector<Problem> w = scenario_warnings(s, written({"solver.velocity_iterations", "solver.position_iterations"}));
    REQUIRE(w.size() == 1);
    CHECK(w[0].key_path == "solver.velocity_iterations");
    CHECK(w[0].line == 1);
    CHECK(format_warning(w[0]) ==
          "crushbox: warning: s.yaml:1:3: solver.velocity_iterations: solver.method is soft, which ignores this key "
          "(only method box2d reads it): it changes nothing");
    // not written (a default of the struct): nothing
    CHECK(scenario_warnings(s, written({})).empty());
}

TEST_CASE("warnings: a buried pile, and frames_at beyond the deepest pile (to_tip_of takes its pile's depth)")
{
    Scenario s;
    s.piles[0].length = 0.4;   // driven 0.45 m from 0.002 m above: 0.452 m needed
    s.piles.push_back(PileSpec{});
    s.piles[1].name = "second";
    s.piles[1].to_tip_of = "pile";
    s.output.frames_at = {0.1, 0.5};
    const std::vector<Problem> w = scenario_warnings(s, written({"output.frames_at"}));
    REQUIRE(w.size() == 2);
    CHECK(w[0].key_path == "piles.0.length");
    CHECK(w[0].message.find("0.4 m long, shorter than the pile is driven (0.45 m deep from 0.002 m") == 0);
    CHECK(w[1].key_path == "output.frames_at.1");
    CHECK(w[1].message == "0.5 m is deeper than any pile is driven (0.45 m): no frame is saved there");
}

TEST_CASE("input errors: a key with a reading problem gets no second one from the checks")
{
    std::vector<Problem> problems{{"f", 1, 1, "piles.0.depth", "expected a finite number"}};
    add_new_keys(problems, {{"f", 1, 1, "piles.0.depth", "0.45 m is deeper than the container"},
                            {"f", 2, 1, "piles.0.x", "outside"}});
    REQUIRE(problems.size() == 2);
    CHECK(problems[1].key_path == "piles.0.x");
}
