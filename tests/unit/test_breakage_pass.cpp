// The breakage pass (src/physics/breakage_pass.cpp) on hand-made loads: which discs break, the
// fragments that replace them, the fines, and the comminution limit (breakage.min_crush_radius).
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "box2d/engines.hpp"
#include "model/particles.hpp"
#include "physics/breakage_pass.hpp"
#include "physics/contact_summary.hpp"
#include "soft_engine_support.hpp"
#include "test_support.hpp"

using namespace crushbox;
using namespace crushbox::soft_test;
using test_support::disc_at;

namespace {

// a 3 mm disc and a 0.5 mm fragment far apart, each with one loaded contact of 1.1 x the crushing
// force (9424.78 N at the defaults, for every size: test_breakage_rule.cpp), broken with `model`
std::vector<CrushEvent> crush_both(const BreakageModel& model, Particles& p)
{
    auto e = make_soft_engine(soft(1e-7, 0.7, 0.0));
    const std::vector<Disc> discs{disc_at(0, 0.05, 0.05, kRadius), disc_at(1, 0.15, 0.05, 0.0005)};
    for (const Disc& d : discs) {
        p.add(d);
        e->add_disc(d, disc_material());
    }
    ContactSummary summary;
    begin_summary(p.size(), 0, summary);
    for (LoadState& load : summary.load) add_contact(load, 1.1 * crushing_force(1e-3, model.strength), Eigen::Vector2d(0, 1));
    return break_particles(p, *e, summary, {}, model);
}

} // namespace

TEST_CASE("breakage pass: both discs break into eight, each crush dropping 1/6 of its parent's mass")
{
    BreakageModel model;
    model.min_fragment_radius = 0;
    Particles p;
    const std::vector<CrushEvent> events = crush_both(model, p);
    REQUIRE(events.size() == 2);
    CHECK(p.size() == 16);
    for (const CrushEvent& e : events) {
        CHECK(e.fragments == 8);
        CHECK(e.generation == 1);
        // the paper's Fig. 1c: 1/2 + 2/9 + 1/9 of the area kept, 1/6 to the fines (docs/breakage.md)
        const double parent_kg = model.areal_density * kPi * e.radius * e.radius;
        CHECK(e.fines_kg == doctest::Approx(parent_kg / 6).epsilon(1e-12));
    }
}

TEST_CASE("breakage pass: a disc under the comminution limit does not break, whatever its load")
{
    BreakageModel model;
    model.min_fragment_radius = 0;
    model.min_crush_radius = 1e-3;   // m: the 0.5 mm fragment is under it, the 3 mm disc is not
    Particles p;
    const std::vector<CrushEvent> events = crush_both(model, p);
    REQUIRE(events.size() == 1);
    CHECK(events[0].parent_id == 0);
    CHECK(p.size() == 1 + 8);
    CHECK(p.slot_of(1) >= 0);   // the fragment is still there, whole
}
