// The checkpoint file (src/run/checkpoint.cpp): written and read back it is the same state, bit
// for bit (exact resume needs it), and broken files are refused with an InputError.
#include <doctest/doctest.h>

#include <cmath>
#include <sstream>

#include "model/input_error.hpp"
#include "run/checkpoint.hpp"
#include "test_support.hpp"

using namespace crushbox;
using test_support::disc_at;

namespace {

// a state with awkward numbers: float-derived doubles (what Box2D gives back), thirds, tiny values
Checkpoint awkward_state()
{
    Checkpoint c;
    c.scenario_fingerprint = 18415571614205198829ull;
    c.step = 7000;
    c.time_s = 7000 * 5e-5;
    c.crushes = 3;
    c.fines_kg = 1.0 / 3;
    c.series_bytes = 1234;
    c.crush_bytes = 56;
    c.preparation_bytes = 789;
    c.preparation.stage = PrepStage::compact;
    c.preparation.next_row_s = 0.36000000000000004;
    c.preparation.top_wall_face_m = double(float(0.0385088768)) * 1e-3 * 1e3;
    c.preparation.frictionless = true;
    c.preparation.max_contact_N = 1e-300;
    c.preparation.top_wall_N = 2.0 / 7;
    c.drive.pile = -1;
    c.springs.push_back(ShearSpring{BodyRef{BodyKind::disc, 4, Face::tip}, BodyRef{BodyKind::pile, 1, Face::inner_shaft}, 3, -0.1});
    c.loads.push_back(crushbox::WindowedLoad{BodyRef{BodyKind::disc, 4, Face::tip}, BodyRef{BodyKind::pile, 0, Face::outer_shaft},
                                             1.0 / 3, std::exp(-0.1), 12.5, 7});
    for (int i = 0; i < 3; ++i) {
        Disc d = disc_at(10 - i, double(float(0.01 + i / 3.0)) * 1e-3, double(float(0.02 / (i + 1))), 0.002 / (i + 1),
                         double(float(-1e-7 * i)));
        d.omega = double(float(3.3 * i));
        d.generation = i;
        c.particles.add(d);
    }
    c.particles.next_id = 42;
    return c;
}

Checkpoint parse(const std::string& text)
{
    std::istringstream in(text);
    return parse_checkpoint(in, "checkpoint.txt");
}

} // namespace

TEST_CASE("checkpoint: written and read back, every number is the same double and the discs keep their slots")
{
    test_support::TempDir dir;
    const Checkpoint a = awkward_state();
    write_checkpoint(dir.path.string(), a);
    const Checkpoint b = read_checkpoint(dir.path.string());
    CHECK(b.scenario_fingerprint == a.scenario_fingerprint);
    CHECK(b.step == a.step);
    CHECK(b.time_s == a.time_s);
    CHECK(b.fines_kg == a.fines_kg);
    CHECK(b.preparation_bytes == a.preparation_bytes);
    CHECK(b.preparation.stage == PrepStage::compact);
    CHECK(b.preparation.next_row_s == a.preparation.next_row_s);
    CHECK(b.preparation.top_wall_face_m == a.preparation.top_wall_face_m);
    CHECK(b.preparation.frictionless);
    CHECK(b.preparation.max_contact_N == a.preparation.max_contact_N);
    CHECK(b.preparation.top_wall_N == a.preparation.top_wall_N);
    REQUIRE(b.springs.size() == 1);
    CHECK(b.springs[0].b.kind == BodyKind::pile);
    CHECK(b.springs[0].b.face == Face::inner_shaft);
    CHECK(b.springs[0].shear_N == -0.1);
    CHECK(b.springs[0].feature == 3);
    // box2d's averaged breakage loads (breakage.load_window), to the bit
    REQUIRE(b.loads.size() == 1);
    CHECK(b.loads[0].b.face == Face::outer_shaft);
    CHECK(b.loads[0].average_N == 1.0 / 3);
    CHECK(b.loads[0].decay == std::exp(-0.1));
    CHECK(b.loads[0].window_steps == 12.5);
    CHECK(b.loads[0].age == 7);
    REQUIRE(b.particles.size() == 3);
    CHECK(b.particles.next_id == 42);
    for (std::size_t i = 0; i < 3; ++i) {
        CAPTURE(i);
        CHECK(b.particles.id_of(i) == a.particles.id_of(i));   // slot order kept: 10, 9, 8
        CHECK(b.particles.x[i] == a.particles.x[i]);
        CHECK(b.particles.y[i] == a.particles.y[i]);
        CHECK(b.particles.radius[i] == a.particles.radius[i]);
        CHECK(b.particles.vx[i] == a.particles.vx[i]);
        CHECK(b.particles.omega[i] == a.particles.omega[i]);
        CHECK(b.particles.generation[i] == a.particles.generation[i]);
    }
    // and written again, the same bytes
    test_support::TempDir again;
    write_checkpoint(again.path.string(), b);
    CHECK(test_support::slurp(checkpoint_path(again.path.string())) == test_support::slurp(checkpoint_path(dir.path.string())));
}

TEST_CASE("checkpoint: broken files are refused, not half read")
{
    test_support::TempDir dir;
    write_checkpoint(dir.path.string(), awkward_state());
    const std::string good = test_support::slurp(checkpoint_path(dir.path.string()));
    auto replaced = [&](const std::string& from, const std::string& to) {
        std::string s = good;
        const std::size_t at = s.find(from);
        REQUIRE(at != std::string::npos);
        return s.replace(at, from.size(), to);
    };
    CHECK_NOTHROW(parse(good));
    CHECK_THROWS_AS(parse(good.substr(0, good.size() / 2)), InputError);              // truncated
    const std::string version = "crushbox-checkpoint " + std::to_string(checkpoint_format_version);
    CHECK_THROWS_AS(parse(replaced(version, "crushbox-checkpoint " + std::to_string(checkpoint_format_version - 1))),
                    InputError);   // old format
    CHECK_THROWS_AS(parse(replaced("preparation compact", "preparation squash")), InputError);
    CHECK_THROWS_AS(parse(replaced("springs 1", "springs -1")), InputError);          // not a huge count
    CHECK_THROWS_AS(parse(replaced("discs 3 42", "discs 3 10")), InputError);         // ids must be below next_id
    CHECK_THROWS_AS(parse(replaced("d 9 ", "d 10 ")), InputError);                    // an id twice
    CHECK_THROWS_AS(parse(replaced("discs 3 42", "discs 3 999999999999")), InputError);   // next_id too large to hold
}
