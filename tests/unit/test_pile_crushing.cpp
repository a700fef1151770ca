// A disc pressed whole into a pile beyond its strength goes to fines (src/physics/pile_crushing.cpp,
// docs/breakage.md "Pressed into a pile"), and so does a fragment the breakage pass would make wholly
// inside a pile (src/physics/breakage_pass.cpp); any other disc inside a pile still stops the run.
#include <doctest/doctest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "box2d/engines.hpp"
#include "model/pile_geometry.hpp"
#include "physics/breakage_pass.hpp"
#include "physics/health.hpp"
#include "physics/pile_crushing.hpp"
#include "soft_engine_support.hpp"
#include "test_support.hpp"

using namespace crushbox;
using namespace crushbox::soft_test;

namespace {

// an open pile of the paper's size (3 cm inside, 1 mm walls) with its tip centre at (0.2, 0.3) m: its
// right wall spans x = 0.215 ... 0.216 m in the world
const PileOutline open_outline = open_pile(0.03, 0.001, 0.5);
const std::vector<PlacedPile> piles{PlacedPile{"open", &open_outline, Eigen::Vector2d(0.2, 0.3), bounds(open_outline)}};

constexpr double kFragmentR = 3e-3 / 18;   // m, a third-generation fragment: 0.167 mm
// sigma_t = 2 P / (pi D L) = P / (pi r) per metre of thickness above sigma_max = 3e6 (r / 1 mm)^-1 =
// 1.8e7 Pa from P = 1.8e7 pi r = 9,425 N (breakage_rule.hpp; the paper's strength)
constexpr double kBreakingN = 1.8e7 * kPi * kFragmentR;

struct Scene {
    Particles particles;
    std::unique_ptr<Engine> engine = make_soft_engine(soft(1e-7, 0.7));
    ContactSummary summary;
    void add(std::int64_t id, double x, double y, double r, double p1_N)
    {
        Disc d = test_support::disc_at(id, x, y, r);
        d.generation = 3;
        particles.add(d);
        engine->add_disc(d, disc_material());
        LoadState load;
        load.coordination = 5;   // more than max_coordination: the Brazilian rule would not break it
        load.p1 = p1_N;
        summary.load.push_back(load);
    }
};

BreakageModel model()
{
    BreakageModel m;
    m.areal_density = 2500;
    return m;
}

} // namespace

TEST_CASE("pile crushing: a fragment whole inside a pile's wall and loaded past its strength goes to fines")
{
    Scene s;
    s.add(1, 0.2155, 0.35, kFragmentR, 1.05 * kBreakingN);   // mid-wall: 0.5 mm from both faces, whole inside
    s.add(2, 0.2, 0.35, kFragmentR, 1.05 * kBreakingN);      // in the pile's mouth, between its walls
    s.add(3, 0.2159, 0.35, kFragmentR, 1.05 * kBreakingN);   // 0.1 mm from the outer face: partly out
    const std::vector<CrushEvent> events = crush_into_piles(s.particles, *s.engine, s.summary, piles, model());
    REQUIRE(events.size() == 1);
    const CrushEvent& e = events[0];
    CHECK(e.parent_id == 1);
    CHECK(e.into_pile);
    CHECK(e.generation == 4);
    CHECK(e.fragments == 0);
    CHECK(e.coordination == 5);
    // the whole disc's mass: pi r^2 x 2500 kg/m^3 x 1 m
    CHECK(e.fines_kg == doctest::Approx(kPi * kFragmentR * kFragmentR * 2500).epsilon(1e-12));
    CHECK(e.sigma_t_Pa == doctest::Approx(1.05 * 1.8e7).epsilon(1e-12));
    CHECK(e.strength_Pa == doctest::Approx(1.8e7).epsilon(1e-12));
    CHECK(s.particles.size() == 2);
    CHECK_FALSE(s.particles.slots.contains(1));
    CHECK(s.particles.slots.contains(2));
    CHECK(s.particles.slots.contains(3));
}

TEST_CASE("pile crushing: a disc inside a pile below its strength stays, and the health check stops the run on it")
{
    Scene s;
    s.add(1, 0.2155, 0.35, kFragmentR, 0.95 * kBreakingN);
    CHECK(crush_into_piles(s.particles, *s.engine, s.summary, piles, model()).empty());
    REQUIRE(s.particles.size() == 1);
    std::string message;
    try {
        check_health(5, s.particles, s.summary, piles, HealthLimits{});
    } catch (const HealthError& error) {
        message = error.what();
    }
    CHECK(message.find("disc 1 is inside pile 'open'") != std::string::npos);

    // under the comminution limit a disc does not break, in a pile or not
    Scene small;
    small.add(1, 0.2155, 0.35, kFragmentR, 10 * kBreakingN);
    BreakageModel limited = model();
    limited.min_crush_radius = 2e-4;
    CHECK(crush_into_piles(small.particles, *small.engine, small.summary, piles, limited).empty());
}

TEST_CASE("breakage pass: the fragments a parent pressed into a pile would make inside the steel go to fines")
{
    // a 0.5 mm disc under the right wall's tip face (y = 0.3 m), its centre 0.1 mm below it and 0.5 mm
    // from both side faces, loaded along y by the pile past its strength (coordination 1). Split
    // orientation (breakage_geometry.hpp): the R/3 pair lies on the load axis at +-2R/3 and the R/6
    // quartet at (+-R/2, +-2R/3). The upper R/3 (centre 0.233 mm above the face, radius 0.167 mm) and
    // the two upper R/6 (0.233 mm above, radius 0.083 mm, 0.25 mm from the side faces) lie wholly in
    // the wall; the R/2 pair (centres on y = 0.2999) and the lower three do not.
    constexpr double R = 5e-4;
    Particles particles;
    std::unique_ptr<Engine> engine = make_soft_engine(soft(1e-7, 0.7));
    const Disc parent = test_support::disc_at(1, 0.2155, 0.3 - 1e-4, R);
    particles.add(parent);
    engine->add_disc(parent, disc_material());
    BreakageModel m = model();
    m.min_fragment_radius = 0;
    ContactSummary summary;
    begin_summary(1, 0, summary);
    add_contact(summary.load[0], 1.1 * crushing_force(R, m.strength), Eigen::Vector2d(0, 1));

    const std::vector<CrushEvent> events = break_particles(particles, *engine, summary, piles, m);
    REQUIRE(events.size() == 1);
    CHECK(events[0].fragments == 5);
    CHECK_FALSE(events[0].into_pile);
    // fines: the paper's 1/6 plus one R/3 (1/9) and two R/6 (2/36) of the parent's area = 1/3
    const double parent_kg = kPi * R * R * 2500;
    CHECK(events[0].fines_kg == doctest::Approx(parent_kg / 3).epsilon(1e-12));
    REQUIRE(particles.size() == 5);
    double kept_area = 0;
    for (std::size_t i = 0; i < particles.size(); ++i) {
        kept_area += kPi * particles.radius[i] * particles.radius[i];
        CHECK_FALSE(inside_pile(piles[0], Eigen::Vector2d(particles.x[i], particles.y[i]), particles.radius[i]));
    }
    CHECK(kept_area == doctest::Approx(kPi * R * R * 2 / 3).epsilon(1e-12));
    // nothing is left for the health check to stop on
    CHECK_NOTHROW(check_health(1, particles, summary, piles, HealthLimits{}));

    // the same parent far from the pile keeps all eight
    Particles free_particles;
    std::unique_ptr<Engine> free_engine = make_soft_engine(soft(1e-7, 0.7));
    const Disc far = test_support::disc_at(1, 0.1, 0.1, R);
    free_particles.add(far);
    free_engine->add_disc(far, disc_material());
    const std::vector<CrushEvent> free_events = break_particles(free_particles, *free_engine, summary, piles, m);
    REQUIRE(free_events.size() == 1);
    CHECK(free_events[0].fragments == 8);
    CHECK(free_events[0].fines_kg == doctest::Approx(parent_kg / 6).epsilon(1e-12));
}
