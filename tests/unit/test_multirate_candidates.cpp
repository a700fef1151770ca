// Multi-rate stepping does not depend on the candidate pairs that are apart (src/physics/
// soft_multirate.cpp, docs/multirate.md): the same scene on Box2D's broad phase, which holds the pairs
// whose fat boxes overlap, and on one that holds every pair there is, touching or not, gives the same
// discs bit for bit. A resumed run's broad phase, made anew, holds other such pairs than the run that
// was never stopped, so this is what makes a multi-rate resume exact (tests/scenario/test_resume.cpp).
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "box2d/engines.hpp"
#include "model/particles.hpp"
#include "physics/broad_phase.hpp"
#include "physics/engine.hpp"
#include "physics/soft_contact.hpp"
#include "physics/soft_engine.hpp"
#include "physics/soft_solver.hpp"
#include "soft_engine_support.hpp"
#include "test_support.hpp"

using namespace crushbox;
using test_support::disc_at;
using namespace crushbox::soft_test;

namespace {

// every disc with every other disc and with every wall, at every step (the scenes have no piles)
class EveryPair : public BroadPhase {
public:
    explicit EveryPair(SoftSolver& solver) : solver_(solver) {}
    void disc_added(std::int64_t) override {}
    void disc_removed(std::size_t) override {}
    void wall_set(Wall) override {}
    void wall_removed(Wall) override {}
    void pile_added(int) override {}
    void update() override
    {
        std::vector<SoftContact> fresh;
        const std::size_t n = solver_.disc_count();
        for (std::size_t i = 0; i < n; ++i) {
            const std::int64_t a = solver_.id_of(i);
            for (std::size_t j = 0; j < n; ++j)
                if (solver_.id_of(j) > a) fresh.push_back(pair(PairKey{a, BodyKind::disc, solver_.id_of(j), 0}));
            for (int w = 0; w < 4; ++w)
                if (solver_.has_wall(Wall(w))) fresh.push_back(pair(PairKey{a, BodyKind::wall, w, 0}));
        }
        solver_.add_candidates(fresh);
    }

private:
    static SoftContact pair(const PairKey& key)
    {
        SoftContact c;
        c.key = key;
        return c;
    }
    SoftSolver& solver_;
};

// the paper's walls' and discs' stiffest contacts (the shears: 2 x the series stiffness)
EngineSettings levels(double dt, double stiffest_disc_contact)
{
    EngineSettings s = soft(dt, 0.7);
    s.multirate_levels = 6;
    s.safety = 0.2;
    s.stiffest_contact = 2 * kDiscWall;
    s.stiffest_disc_contact = stiffest_disc_contact;
    return s;
}

double stable_step(double radius, double k) { return 0.2 * std::sqrt(2500 * kPi * radius * radius / k); }

// the discs after `steps`, and the finest level of a step's contacts and discs (the most of any step)
Particles run(std::unique_ptr<Engine> e, const std::vector<Disc>& discs, long long steps, int& finest)
{
    add_floor(*e);
    for (const Disc& d : discs) e->add_disc(d, disc_material());
    finest = 0;
    for (long long i = 0; i < steps; ++i) {
        e->step();
        finest = std::max(finest, e->last_step_levels());
    }
    return read(*e, discs);
}

// the scene on Box2D's broad phase and on every pair, the discs compared bit for bit; the finest
// levels of the two runs' steps
std::array<int, 2> check_same_on_every_pair(const EngineSettings& s, const std::vector<Disc>& discs, long long steps)
{
    std::array<int, 2> finest{};
    const Particles box2d = run(make_soft_engine(s), discs, steps, finest[0]);
    const Particles every = run(make_soft_engine_on(s, [](SoftSolver& solver) { return std::make_unique<EveryPair>(solver); }),
                                discs, steps, finest[1]);
    check_same_discs(box2d, every);
    return finest;
}

} // namespace

TEST_CASE("multi-rate: pairs that are apart change no bit, fragments on finer levels and one in free flight")
{
    // a paper disc dropped onto two 0.2 mm fragments on the floor (level 4 at the paper disc's step,
    // stable steps going as the radius), and a 0.05 mm fragment (level 6) falling 5 cm away from all
    // of them. On every pair the paper disc's contacts with the far fragment are taken 64 times a
    // step, where Box2D's broad phase holds none of them: if a disc's position depended on how often
    // its contacts asked for it, the paper disc would part in its last bits; and the far fragment,
    // finer than every contact Box2D's broad phase holds, must still move at its own level
    const double dt = stable_step(kRadius, 2 * kDiscWall), f = 2e-4, gap = 1e-5;
    REQUIRE(stable_step(5e-5, 2 * kDiscWall) < dt / 32);
    const std::vector<Disc> discs{disc_at(0, -1.2 * f, f, f), disc_at(1, 1.2 * f, f, f),
                                  disc_at(2, 0, f + std::sqrt(std::pow(kRadius + f, 2) - std::pow(1.2 * f, 2)) + gap, kRadius),
                                  disc_at(3, 0.05, 0.05, 5e-5)};
    const std::array<int, 2> finest = check_same_on_every_pair(levels(dt, 0), discs, 1500);   // 6 ms: landing, first bounces
    CHECK(finest[0] == 6);   // the far fragment's own level, with no contact on Box2D's broad phase
    CHECK(finest[1] == 6);
}

TEST_CASE("multi-rate: a wall that is apart changes no bit where the discs need sub-steps only on walls")
{
    // paper discs colliding in the air, 5 cm over the floor, at a step between their stable step on
    // each other (level 0) and on a wall (level 1, solver.multirate_by_contact): only a candidate pair
    // with the floor could ask for sub-steps, and every pair holds three, Box2D's broad phase none. A
    // step that went multi-rate only when a candidate asked would take the collision one way here and
    // another way there
    const double on_wall = stable_step(kRadius, 2 * kDiscWall), on_disc = stable_step(kRadius, 2 * kDiscDisc);
    const double dt = 0.5 * (on_wall + on_disc);
    REQUIRE(dt > on_wall);
    REQUIRE(dt < on_disc);
    // three in a row, pressed 1 um together, the outer two moving in on the middle one: its two
    // contacts' forces are summed over a step at one rate and as two impulses in a multi-rate step
    const double d = 2 * kRadius - 1e-6;
    const std::vector<Disc> discs{disc_at(0, -d, 0.05, kRadius, 0.2, 0.01), disc_at(1, 0, 0.05, kRadius),
                                  disc_at(2, d, 0.05, kRadius, -0.2, -0.01)};
    const std::array<int, 2> finest = check_same_on_every_pair(levels(dt, 2 * kDiscDisc), discs, 1000);
    CHECK(finest[0] == 0);   // Box2D's broad phase: the discs' contact alone
    CHECK(finest[1] == 1);   // every pair: the floor's too
}
