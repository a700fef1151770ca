// bench/speed_accuracy_grid.hpp: the time step and advance each benchmark setting is given.
#include <doctest/doctest.h>

#include <set>

#include "../../bench/speed_accuracy_grid.hpp"

using namespace speed_accuracy;

TEST_CASE("the smallest fragment follows docs/breakage.md's R/2, R/3, R/6 down to min_fragment_radius")
{
    // 3 mm -> 1.5, 1, 0.5 mm; 1.5 -> 0.75, 0.5, 0.25; 1 -> 0.5, 0.333, 0.167; 0.75 -> 0.375, 0.25, 0.125
    CHECK(smallest_fragment(3e-3, 5e-4) == doctest::Approx(5e-4));
    CHECK(smallest_fragment(3e-3, 2e-4) == doctest::Approx(2.5e-4));
    CHECK(smallest_fragment(3e-3, 2e-3) == doctest::Approx(3e-3));   // no fragment of 3 mm is 2 mm or more but 1.5
    CHECK(smallest_fragment(3e-3, 1.5e-3) == doctest::Approx(1.5e-3));
}

TEST_CASE("a soft setting's step is safety x the critical step of its lightest inertia")
{
    // crushbox's run.yaml for the 3 mm disc at the default stiffnesses: critical step 1.9717304351298556e-05 s;
    // sqrt(m / k) scales with r (m ~ r^2), so a 1.5 mm disc's is half of it and a 0.5 mm disc's a sixth
    Setting s;
    s.method = "soft";
    s.safety = 0.2;
    s.min_inertial_radius = 1.5e-3;
    CHECK(time_step(s) == doctest::Approx(0.2 * 1.9717304351298556e-05 / 2).epsilon(1e-9));
    s.min_inertial_radius = 0;   // the smallest fragment, 0.5 mm, sets it
    CHECK(time_step(s) == doctest::Approx(0.2 * 1.9717304351298556e-05 / 6).epsilon(1e-9));
    s.speed = 2;
    CHECK(advance_per_step(s) == doctest::Approx(2 * time_step(s)));
}

TEST_CASE("a box2d setting keeps its own step, and the pile's speed is the same across the time steps")
{
    Setting s;
    s.time_step = 2.5e-5;
    CHECK(time_step(s) == 2.5e-5);
    CHECK(advance_per_step(s) == doctest::Approx(pile_speed * 2.5e-5));
    for (const Setting& g : full_grid())
        if (g.name.find("speed") == std::string::npos) CHECK(advance_per_step(g) / time_step(g) == doctest::Approx(pile_speed));
}

TEST_CASE("each family's reference is finer than each of its settings, and the refinement finer still")
{
    std::set<std::string> names;
    for (const Setting& ref : full_grid()) {
        CHECK(names.insert(ref.name).second);   // names are unique: they name the run folders
        if (ref.role != Role::reference) continue;
        for (const Setting& s : full_grid()) {
            // the same family on the same beds (the soft reference on the box2d beds is a comparison, not a setting)
            if (s.family() != ref.family() || s.beds_of() != ref.beds_of() || s.role == Role::reference) continue;
            CAPTURE(s.name);
            if (s.role == Role::refined) CHECK(time_step(s) < time_step(ref));
            else if (s.method == "box2d") CHECK((time_step(s) > time_step(ref) || s.velocity_iterations < ref.velocity_iterations));
            else CHECK(time_step(s) > time_step(ref));
            CHECK(s.speed >= ref.speed);
            if (s.method == "soft") CHECK(s.min_inertial_radius >= ref.min_inertial_radius);
            else CHECK(s.velocity_iterations <= ref.velocity_iterations);
        }
    }
}

TEST_CASE("the box2d_window family runs box2d with a load window of one contact time, the others without")
{
    int window = 0;
    for (const Setting& s : full_grid()) {
        CAPTURE(s.name);
        CHECK(s.name.rfind(s.family() + "_", 0) == 0);   // its name starts with its family
        if (s.family() == "box2d_window") {
            CHECK((s.method == "box2d" && s.load_window == 1.0));
            ++window;
        } else {
            CHECK(s.load_window == 0.0);
        }
    }
    CHECK(window >= 4);   // a reference, its refinement and settings
}
