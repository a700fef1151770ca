// Discs thrown over the top of a side wall are removed and returned (src/physics/escapes.cpp,
// docs/health.md "Discs thrown out"), from the particles and the engine alike; the rest stay.
#include <doctest/doctest.h>

#include <memory>

#include "model/constants.hpp"
#include "box2d/engines.hpp"
#include "physics/escapes.hpp"
#include "soft_engine_support.hpp"
#include "test_support.hpp"

using namespace crushbox;
using namespace crushbox::soft_test;

TEST_CASE("escapes: a fragment over a side wall's top is removed with its mass, one still above the box stays")
{
    // a 0.4 m wide box whose side walls are 0.8 m high: a centre is out when x < 0 or x > 0.4 and y > 0.8
    CHECK(over_a_side_wall(0.4001, 0.95, 0.4, 0.8));
    CHECK(over_a_side_wall(-0.0001, 0.81, 0.4, 0.8));
    CHECK_FALSE(over_a_side_wall(0.399, 0.95, 0.4, 0.8));    // above the box, between the walls: flying
    CHECK_FALSE(over_a_side_wall(0.4001, 0.79, 0.4, 0.8));   // below the top: pressed into the wall
    Particles particles;
    std::unique_ptr<Engine> engine = make_soft_engine(soft(1e-7, 0.7));
    auto add = [&](std::int64_t id, double x, double y, double r) {
        Disc d = test_support::disc_at(id, x, y, r);
        d.vx = 2.0, d.vy = 4.25;
        particles.add(d);
        engine->add_disc(d, disc_material());
    };
    add(3, 0.2, 0.1, 0.003);         // in the box
    add(7, 0.4001, 0.95, 0.0005);    // over the right wall's top
    add(8, 0.399, 0.95, 0.0005);     // above the box
    add(9, -0.001, 0.85, 0.00025);   // over the left wall's top
    const std::vector<Escape> gone = remove_escaped(particles, *engine, 0.4, 0.8, 2500);
    REQUIRE(gone.size() == 2);
    CHECK(gone[0].disc.id == 7);
    CHECK(gone[0].disc.vy == 4.25);
    CHECK(gone[1].disc.id == 9);
    // areal density 2500 kg/m^2 x pi r^2: 1.963e-3 and 4.909e-4 kg per metre of thickness
    CHECK(gone[0].mass_kg == doctest::Approx(2500 * kPi * 0.0005 * 0.0005).epsilon(1e-12));
    CHECK(gone[1].mass_kg == doctest::Approx(2500 * kPi * 0.00025 * 0.00025).epsilon(1e-12));
    // the rest, in the particles and in the engine
    REQUIRE(particles.size() == 2);
    CHECK(particles.slots.contains(3));
    CHECK(particles.slots.contains(8));
    CHECK_FALSE(particles.slots.contains(7));
    // the engine steps on with the two it keeps: disc 8 moves 2 m/s x 1e-7 s to the right
    engine->step();
    Particles read = particles;
    engine->read_discs(read);
    CHECK(read.x[std::size_t(read.slots.slot_of(8))] == doctest::Approx(0.399 + 2e-7).epsilon(1e-9));
}
