// Multi-rate stepping of the soft method (src/physics/soft_multirate.cpp, docs/multirate.md): a scene
// of one level is the one-rate step bit for bit; light fragments under a heavy disc move at their own
// finer steps and agree with a one-rate run at the finest step; momentum is conserved exactly.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "box2d/engines.hpp"
#include "model/particles.hpp"
#include "model/pile_geometry.hpp"
#include "physics/contact_summary.hpp"
#include "physics/engine.hpp"
#include "soft_engine_support.hpp"
#include "test_support.hpp"

using namespace crushbox;
using test_support::disc_at;
using namespace crushbox::soft_test;

namespace {

constexpr double kFragment = 2e-4;                 // m, a fragment radius
constexpr double kStiffest = 2 * kDiscWall;        // N/m: a disc's shear on a wall (critical_time_step.hpp)

// the soft settings with up to `levels` multi-rate levels, each disc's stable step 0.2 sqrt(m / kStiffest)
EngineSettings multirate(double dt, double damping, int levels, double gravity = -9.81)
{
    EngineSettings s = soft(dt, damping, gravity);
    s.multirate_levels = levels;
    s.safety = 0.2;
    s.stiffest_contact = kStiffest;
    return s;
}

double stable_step(double radius) { return 0.2 * std::sqrt(2500 * kPi * radius * radius / kStiffest); }

// three paper discs side by side on the floor and two on top, pressed 1 um together, at rest
std::vector<Disc> paper_stack()
{
    const double r = kRadius, d = 2 * r - 1e-6;
    return {disc_at(0, -d, r, r), disc_at(1, 0, r, r), disc_at(2, d, r, r),
            disc_at(3, -0.5 * d, r + d * std::sqrt(0.75), r), disc_at(4, 0.5 * d, r + d * std::sqrt(0.75), r)};
}

// a paper disc dropped from 0.1 mm onto two fragments on the floor
std::vector<Disc> heavy_on_fragments()
{
    const double f = kFragment, gap = 1e-5;
    return {disc_at(0, -1.2 * f, f, f), disc_at(1, 1.2 * f, f, f),
            disc_at(2, 0, f + std::sqrt(std::pow(kRadius + f, 2) - std::pow(1.2 * f, 2)) + gap, kRadius)};
}

Particles run(const EngineSettings& s, const std::vector<Disc>& discs, double seconds)
{
    auto e = make_soft_engine(s);
    add_floor(*e);
    for (const Disc& d : discs) e->add_disc(d, disc_material());
    const long long steps = std::llround(seconds / s.time_step);
    for (long long i = 0; i < steps; ++i) e->step();
    return read(*e, discs);
}

bool finite(const Particles& p)
{
    for (std::size_t i = 0; i < p.size(); ++i)
        if (!std::isfinite(p.x[i]) || !std::isfinite(p.y[i]) || !std::isfinite(p.vy[i])) return false;
    return true;
}

} // namespace

TEST_CASE("multi-rate: a scene whose discs all fit the step is the one-rate step bit for bit")
{
    // paper discs at 0.2 of their critical step: level 0 under 4 levels, so no step is divided
    const double dt = stable_step(kRadius);
    REQUIRE(dt <= kSafeStep);
    std::vector<Disc> discs = paper_stack();
    discs[3].vx = 0.05;   // something moves: friction, rolling and the floor all take part
    const Particles one = run(soft(dt, 0.7), discs, 0.01);
    const Particles multi = run(multirate(dt, 0.7, 4), discs, 0.01);
    check_same_discs(one, multi);
}

TEST_CASE("multi-rate: a heavy disc landing on light fragments agrees with one rate at the finest step")
{
    // the paper disc's stable step is 15 x a 0.2 mm fragment's (stable steps go as the radius): at the
    // paper disc's step the fragments need 2^4 sub-steps
    const double dt = stable_step(kRadius);
    REQUIRE(stable_step(kFragment) < dt / 8);
    REQUIRE(stable_step(kFragment) >= dt / 16);
    const std::vector<Disc> discs = heavy_on_fragments();
    const double seconds = 0.01;   // landing, a few bounces, settling under viscous damping

    EngineSettings coarse = soft(dt, 0.0);
    coarse.viscous_damping = 0.2;
    EngineSettings fine = coarse;
    fine.time_step = dt / 16;
    EngineSettings levels = multirate(dt, 0.0, 6);
    levels.viscous_damping = 0.2;

    // one rate at the coarse step is unstable for the fragments (above 2 sqrt(m / k) on the floor): the
    // heavy disc ends 4 cm off
    const Particles at_coarse = run(coarse, discs, seconds);
    const Particles at_fine = run(fine, discs, seconds);
    const Particles multi = run(levels, discs, seconds);
    REQUIRE(finite(at_fine));
    REQUIRE(finite(multi));
    const bool coarse_blew_up = !finite(at_coarse) || std::abs(at_coarse.y[2] - at_fine.y[2]) > kRadius;
    CHECK(coarse_blew_up);
    // the heavy disc's height and the fragments' places agree with the fine run to 0.1 % of a
    // fragment's radius, 0.2 um (measured: 2.5e-8 m), the speeds to 1 mm/s (measured: 5e-5 m/s)
    for (std::size_t i = 0; i < discs.size(); ++i) {
        CAPTURE(i);
        CHECK(std::abs(multi.x[i] - at_fine.x[i]) < 1e-3 * kFragment);
        CHECK(std::abs(multi.y[i] - at_fine.y[i]) < 1e-3 * kFragment);
        CHECK(std::abs(multi.vy[i] - at_fine.vy[i]) < 1e-3);
    }
}

TEST_CASE("multi-rate: local damping acts on a disc's total force, as at one rate")
{
    // a flat pile pushes a paper disc onto two 0.2 mm fragments on the floor at 1 cm/s for 2 ms, then
    // holds, under PFC's local damping 0.7. The pile's contact with the disc is at the disc's level,
    // the fragments' at theirs, 16 x finer. Local damping, alpha |F| against the velocity, is not linear
    // in F: taken on the disc's total force at its own instants, the pile meets the force of one rate
    // at the finest step to 2 % (measured: 709 N against 716 N), and the floor carries it with the
    // weights to 3 % (measured: 1.8 %; each contact's force is its last evaluation's, and the
    // fragments' is 15/16 of a step later than the pile's). Taken impulse by impulse, the damping eased
    // the pile's push and strengthened every fragment's resistance: measured, the pile met 452 N and
    // the floor 904 N, and on the paper's pile the resistance tripled.
    const double dt = stable_step(kRadius);
    struct Loads {
        double pile = 0, floor = 0;
    };
    auto press = [&](const EngineSettings& s) {
        auto e = make_soft_engine(s);
        add_floor(*e);
        std::vector<Disc> discs = heavy_on_fragments();
        discs[2].y -= 1e-5;   // resting on the fragments
        for (const Disc& d : discs) e->add_disc(d, disc_material());
        double tip = discs[2].y + kRadius + 1e-6;
        e->add_pile(0, flat_pile(0.01, 0.02), Vec(0, tip), ContactMaterial(0.7, kWallK, kWallK));
        const long long steps = std::llround(0.004 / s.time_step), pushing = steps / 2;
        for (long long i = 0; i < steps; ++i) {
            if (i < pushing) tip -= 0.01 * s.time_step;
            e->move_pile_to(0, Vec(0, tip));
            e->step();
        }
        Loads l;
        for (const ContactForce& c : e->contacts()) {
            if (c.b.kind == BodyKind::pile) l.pile += c.normal_N;
            if (c.b.kind == BodyKind::wall) l.floor += c.normal_N;
        }
        return l;
    };
    const Loads fine = press(soft(dt / 16, 0.7));
    const Loads multi = press(multirate(dt, 0.7, 6));
    const double weights = 9.81 * 2500 * kPi * (kRadius * kRadius + 2 * kFragment * kFragment);
    REQUIRE(fine.pile > 100);   // N: pressed well past the weights (2.2 N)
    CHECK(multi.pile == doctest::Approx(fine.pile).epsilon(0.02));
    CHECK(multi.floor == doctest::Approx(multi.pile + weights).epsilon(0.03));
}

TEST_CASE("multi-rate: a heavy disc hitting a light fragment keeps the momentum exactly and the energy of an elastic collision")
{
    // head on, no gravity, no damping: the fragment's contact is taken 8 x a step, each impulse equal and
    // opposite on the two discs; the outcome of a 1D elastic collision, v1' = ((m1 - m2) v1 + 2 m2 v2) / (m1 + m2)
    const double dt = stable_step(kRadius);
    const double m1 = 2500 * kPi * kRadius * kRadius, m2 = 2500 * kPi * kFragment * kFragment;
    const double v1 = 0.1, v2 = -0.1;
    const std::vector<Disc> discs{disc_at(0, 0, 0, kRadius, v1, 0), disc_at(1, kRadius + kFragment + 1e-5, 0, kFragment, v2, 0)};
    auto e = make_soft_engine(multirate(dt, 0.0, 4, 0.0));
    for (const Disc& d : discs) e->add_disc(d, disc_material(0.0));
    for (int i = 0; i < 400; ++i) e->step();
    const Particles p = read(*e, discs);
    CHECK(m1 * p.vx[0] + m2 * p.vx[1] == doctest::Approx(m1 * v1 + m2 * v2).epsilon(1e-12));
    CHECK(p.x[1] - p.x[0] > kRadius + kFragment);   // apart again
    const double v1_after = ((m1 - m2) * v1 + 2 * m2 * v2) / (m1 + m2), v2_after = ((m2 - m1) * v2 + 2 * m1 * v1) / (m1 + m2);
    CHECK(p.vx[0] == doctest::Approx(v1_after).epsilon(1e-3));
    CHECK(p.vx[1] == doctest::Approx(v2_after).epsilon(1e-2));
}

TEST_CASE("multi-rate by contact: a disc-disc contact is taken at the level its own stiffness needs, and keeps the elastic collision")
{
    // a 0.333 mm fragment: 0.2 sqrt(m / k) on the stiffest contact any disc makes (a wall's shear, 2 x
    // 9.09e7 N/m) is dt / 9, so its level is 4; on two discs' stiffest (2 x 5e7 N/m, shear) it is
    // dt / 6.7, level 3 (critical_time_step.hpp's rule with each stiffness)
    const double fragment = 3.333e-4, dt = stable_step(kRadius);
    const double disc_k = 2 * kDiscDisc;
    const double stable_disc = 0.2 * std::sqrt(2500 * kPi * fragment * fragment / disc_k);
    REQUIRE(stable_step(fragment) < dt / 8);
    REQUIRE(stable_disc >= dt / 8);
    const double m1 = 2500 * kPi * kRadius * kRadius, m2 = 2500 * kPi * fragment * fragment;
    const double v1 = 0.1, v2 = -0.1;
    const std::vector<Disc> discs{disc_at(0, 0, 0, kRadius, v1, 0), disc_at(1, kRadius + fragment + 1e-5, 0, fragment, v2, 0)};
    for (const bool by_contact : {false, true}) {
        CAPTURE(by_contact);
        EngineSettings s = multirate(dt, 0.0, 6, 0.0);
        if (by_contact) s.stiffest_disc_contact = disc_k;
        auto e = make_soft_engine(s);
        for (const Disc& d : discs) e->add_disc(d, disc_material(0.0));
        int finest = 0;
        for (int i = 0; i < 400; ++i) {
            e->step();
            finest = std::max(finest, e->last_step_levels());
        }
        CHECK(finest == (by_contact ? 3 : 4));
        // the head-on elastic collision's outcome (the test above) at either level
        const Particles p = read(*e, discs);
        CHECK(m1 * p.vx[0] + m2 * p.vx[1] == doctest::Approx(m1 * v1 + m2 * v2).epsilon(1e-12));
        const double v2_after = ((m2 - m1) * v2 + 2 * m1 * v1) / (m1 + m2);
        CHECK(p.x[1] - p.x[0] > kRadius + fragment);
        CHECK(p.vx[1] == doctest::Approx(v2_after).epsilon(1e-2));
    }
    // on a wall the fragment's contact keeps the wall's level, 4
    EngineSettings s = multirate(dt, 0.0, 6);
    s.stiffest_disc_contact = disc_k;
    auto e = make_soft_engine(s);
    add_floor(*e);
    e->add_disc(disc_at(0, 0, fragment - 1e-7, fragment), disc_material());
    e->step();
    CHECK(e->last_step_levels() == 4);
}

TEST_CASE("multi-rate: with judge_sub_steps a fragment is judged on its most loaded sub-step, as a one-rate run at its step would")
{
    // a 0.2 mm fragment at 0.3 m/s hits a paper disc at rest, no gravity: the contact lasts
    // pi sqrt(m_eff / k) = 7.9e-6 s, two of the paper disc's steps. The largest P1 breakage could
    // see on the fragment (its load in the step's summary) over the impact: a one-rate run at the
    // fragment's step sees every sub-step; multi-rate sees each step's end, or with judge_sub_steps
    // (breakage.max_coordination 3) the most loaded of the fragment's own sub-steps. Measured: fine
    // 37.49 N, at the step's end 29.9 N, judged at the sub-steps 37.49 N.
    const double dt = stable_step(kRadius);
    const double gap = 1.6e-6;   // m: the impact's peak falls between two of the paper disc's step ends
    auto peak = [&](const EngineSettings& s) {
        auto e = make_soft_engine(s);
        const std::vector<Disc> discs{disc_at(0, 0, 0, kFragment, 0.3, 0), disc_at(1, kFragment + kRadius + gap, 0, kRadius)};
        Particles p;
        for (const Disc& d : discs) {
            e->add_disc(d, disc_material());
            p.add(d);
        }
        ContactSummary summary;
        double most = 0;
        for (long long i = 0, steps = std::llround(1e-4 / s.time_step); i < steps; ++i) {
            e->step();
            e->summarize(p, 0, summary);
            if (summary.load[0].coordination <= 3) most = std::max(most, summary.load[0].p1);
        }
        return most;
    };
    const double fine = peak(soft(dt / 16, 0.0, 0.0));
    EngineSettings at_end = multirate(dt, 0.0, 6, 0.0);
    EngineSettings judged = at_end;
    judged.judge_sub_steps = 3;
    const double end = peak(at_end), sub = peak(judged);
    REQUIRE(fine > 10);   // N: v sqrt(k m_eff) = 0.3 x sqrt(5e7 x 3.1e-4) = 37.5
    CHECK(sub == doctest::Approx(fine).epsilon(0.02));
    CHECK(end < 0.9 * fine);
}

TEST_CASE("multi-rate: two fragments that close their gap within a step meet at the sub-step they touch")
{
    // two 0.2 mm fragments at 1 m/s head on, 4 um apart, close the gap half-way through a paper disc's
    // step and are mid-collision at its end. Both are on level 4 (dt / 16), so the multi-rate step is
    // the one-rate step at dt / 16, and the collision must have begun at the same sub-step: a contact
    // apart at the step's start is taken at every sub-step of its level (a scheme that left such
    // contacts out for the step would change nothing here, and fail)
    const double dt = stable_step(kRadius), v = 1.0, gap = 4e-6;
    REQUIRE(2 * v * dt > gap);
    REQUIRE(stable_step(kFragment) >= dt / 16);
    const std::vector<Disc> discs{disc_at(0, 0, 0.01, kFragment, v, 0), disc_at(1, 2 * kFragment + gap, 0.01, kFragment, -v, 0)};
    auto multi = make_soft_engine(multirate(dt, 0.0, 4, 0.0));
    auto fine = make_soft_engine(soft(dt / 16, 0.0, 0.0));
    for (const Disc& d : discs) multi->add_disc(d, disc_material(0.0)), fine->add_disc(d, disc_material(0.0));
    multi->step();
    for (int i = 0; i < 16; ++i) fine->step();
    const Particles m = read(*multi, discs), f = read(*fine, discs);
    REQUIRE(f.vx[0] < 0.9 * v);   // the collision has begun: the fragments slowed
    for (std::size_t i = 0; i < 2; ++i) {
        CAPTURE(i);
        CHECK(m.vx[i] == doctest::Approx(f.vx[i]).epsilon(1e-9));
        CHECK(m.x[i] == doctest::Approx(f.x[i]).epsilon(1e-12));
    }
}
