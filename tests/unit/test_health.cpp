// The health check (src/physics/health.cpp, docs/health.md) on hand-placed discs: a disc whose
// centre is strictly inside a pile's outline has tunnelled, also in the notches of a concave one.
#include <doctest/doctest.h>

#include <string>

#include "model/particles.hpp"
#include "physics/contact_summary.hpp"
#include "physics/health.hpp"
#include "test_support.hpp"

using namespace crushbox;

namespace {

// a comb with three 10 mm teeth hanging down from a 10 mm bar, 50 mm wide and 30 mm high, its
// frame's origin at (0.1, 0.2) m
const PileOutline comb_outline = polygon_pile({{0.00, 0.0}, {0.01, 0.0}, {0.01, 0.02}, {0.02, 0.02}, {0.02, 0.0},
                                               {0.03, 0.0}, {0.03, 0.02}, {0.04, 0.02}, {0.04, 0.0}, {0.05, 0.0},
                                               {0.05, 0.03}, {0.00, 0.03}},
                                              {}, {});

// the check's message for one 0.5 mm disc at (x, y) m, or "" when it passes
std::string message_for(double x, double y)
{
    Particles p;
    p.add(test_support::disc_at(7, x, y, 0.0005));
    ContactSummary summary;
    summary.load.resize(1);
    const std::vector<PlacedPile> piles{PlacedPile{"comb", &comb_outline, Eigen::Vector2d(0.1, 0.2), bounds(comb_outline)}};
    HealthLimits limits;
    try {
        check_health(12, p, summary, piles, limits);
    } catch (const HealthError& e) {
        return e.what();
    }
    return "";
}

} // namespace

TEST_CASE("health: a disc inside a concave pile has tunnelled, and one between its teeth or outside has not")
{
    // inside the first tooth, inside the bar, inside the last tooth
    for (const auto& [x, y] : {std::pair{0.105, 0.21}, std::pair{0.125, 0.225}, std::pair{0.145, 0.201}}) {
        CAPTURE(x);
        CAPTURE(y);
        const std::string m = message_for(x, y);
        CHECK(m.find("step 12: disc 7 is inside pile 'comb' (it tunnelled through a face)") != std::string::npos);
    }
    // in the gaps between the teeth (inside the outline's bounding box), below and beside it
    for (const auto& [x, y] : {std::pair{0.115, 0.21}, std::pair{0.135, 0.205}, std::pair{0.125, 0.19}, std::pair{0.16, 0.21}})
        CHECK(message_for(x, y).empty());
    // on a face (the tip of the first tooth): touching, not inside
    CHECK(message_for(0.105, 0.2).empty());
}
