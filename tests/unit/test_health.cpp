// The health check (src/physics/health.cpp, docs/health.md) on hand-placed discs: a disc whose
// centre is strictly inside a pile's outline has tunnelled, also in the notches of a concave one.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "model/particles.hpp"
#include "physics/contact_summary.hpp"
#include "input/key_list.hpp"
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

namespace {

// the keys (as "solver.continuous", and the last part alone for pile keys such as "speed") that only
// `method` reads, from the key reference (docs/scenario-keys.md)
std::vector<std::string> keys_only_of(Method method)
{
    std::vector<std::string> keys;
    for (const KeyEntry& k : list_keys(Scenario{}).keys) {
        if (k.doc.method != method) continue;
        keys.push_back(k.path);
        if (k.path.rfind("piles.", 0) == 0) keys.push_back(k.path.substr(k.path.rfind('.') + 1));
    }
    return keys;
}

// the messages of every check_health failure under `method`: a NaN, a disc out of the container, one
// inside a pile, an overlap past the limit
std::vector<std::string> every_failure(Method method)
{
    HealthLimits limits;
    limits.method = method;
    const std::vector<PlacedPile> piles{PlacedPile{"comb", &comb_outline, Eigen::Vector2d(0.1, 0.2), bounds(comb_outline)}};
    auto message = [&](double x, double y, double vx, double overlap) {
        Particles p;
        p.add(test_support::disc_at(7, x, y, 0.0005));
        p.vx[0] = vx;
        ContactSummary summary;
        summary.load.resize(1);
        summary.max_overlap_fraction = overlap;
        summary.overlap_ids[0] = 7, summary.overlap_ids[1] = 8;
        try {
            check_health(12, p, summary, piles, limits);
        } catch (const HealthError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    std::vector<std::string> all{message(0.05, 0.05, std::nan(""), 0), message(-0.01, 0.05, 0, 0), message(0.105, 0.21, 0, 0)};
    // a deep overlap stops only box2d (the soft method counts it: the next test)
    if (method == Method::box2d) all.push_back(message(0.05, 0.05, 0, 1.5));
    return all;
}

} // namespace

TEST_CASE("health: every hint names only keys the run's method reads (docs/health.md)")
{
    for (Method method : {Method::box2d, Method::soft}) {
        const Method other = method == Method::soft ? Method::box2d : Method::soft;
        const std::vector<std::string> foreign = keys_only_of(other);
        REQUIRE(foreign.size() >= 4);   // solver.continuous, velocity_iterations, ... / safety, damping, ...
        for (const std::string& m : every_failure(method)) {
            CAPTURE(m);
            REQUIRE_FALSE(m.empty());
            for (const std::string& key : foreign) {
                // a pile key's last part ("normal_stiffness") may be a word of another key's name: whole keys only
                const bool dotted = key.find('.') != std::string::npos;
                const std::size_t at = m.find(dotted ? key : "pile's " + key);
                CHECK_MESSAGE(at == std::string::npos, "names " << key << ", which " << word_of(method) << " does not read");
            }
        }
    }
    // and the soft hints send the user to soft's own keys
    const std::vector<std::string> soft = every_failure(Method::soft);
    CHECK(soft[2].find("solver.safety") != std::string::npos);
    CHECK(every_failure(Method::box2d)[2].find("solver.continuous") != std::string::npos);
}

TEST_CASE("health: a deep overlap stops box2d, and is only counted for the soft method (docs/health.md)")
{
    Particles p;
    p.add(test_support::disc_at(7, 0.05, 0.05, 0.0005));
    ContactSummary summary;
    summary.load.resize(1);
    summary.max_overlap_fraction = 1.5;   // the smaller centre half a radius past the other's surface
    summary.overlap_ids[0] = 7, summary.overlap_ids[1] = 8;
    HealthLimits limits;
    limits.method = Method::box2d;
    CHECK_THROWS_WITH_AS(check_health(12, p, summary, {}, limits), doctest::Contains("overlaps disc 8 by 150 %"), HealthError);
    limits.method = Method::soft;
    CHECK_NOTHROW(check_health(12, p, summary, {}, limits));
}

TEST_CASE("health: a centre pressed into a pile face or a wall by less than its radius is not a tunnelled disc")
{
    // the comb's first tooth's tip face is at y = 0.2 (x 0.10-0.11): a 0.5 mm disc 0.3 mm up into it is
    // pushed back out by the face (contact_geometry.hpp); 0.6 mm up, the whole disc is in
    CHECK(message_for(0.105, 0.2003).empty());
    CHECK(message_for(0.105, 0.2006).find("inside pile 'comb'") != std::string::npos);
    // the left wall's face is x = 0: 0.3 mm into it is pressed, 0.6 mm has left the container
    Particles p;
    p.add(test_support::disc_at(7, -0.0003, 0.05, 0.0005));
    ContactSummary summary;
    summary.load.resize(1);
    CHECK_NOTHROW(check_health(12, p, summary, {}, HealthLimits{}));
    p.x[0] = -0.0006;
    CHECK_THROWS_WITH_AS(check_health(12, p, summary, {}, HealthLimits{}), doctest::Contains("left the container"), HealthError);
}

TEST_CASE("health: below the side walls' top a disc pressed into a wall passes, one through it stops the run")
{
    // HealthLimits{}: a 0.4 m wide box whose side walls are 0.8 m high; a 0.5 mm fragment at 0.5 m
    Particles p;
    p.add(test_support::disc_at(7, 0.4001, 0.5, 0.0005));
    ContactSummary summary;
    summary.load.resize(1);
    // a centre 0.1 mm into the wall is pressed against it; 0.6 mm, through it
    CHECK_NOTHROW(check_health(12, p, summary, {}, HealthLimits{}));
    p.x[0] = 0.4006;
    CHECK_THROWS_WITH_AS(check_health(12, p, summary, {}, HealthLimits{}), doctest::Contains("left the container"), HealthError);
}
