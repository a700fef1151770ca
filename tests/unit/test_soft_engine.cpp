// The soft engine (src/physics/soft_engine.cpp on soft_solver.*, with Box2D's broad phase)
// against the closed forms of a linear spring contact, through the Engine interface alone.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "box2d/engines.hpp"
#include "model/particles.hpp"
#include "model/pile_geometry.hpp"
#include "physics/contact_summary.hpp"
#include "physics/engine.hpp"
#include "physics/health.hpp"
#include "soft_engine_support.hpp"
#include "test_support.hpp"

using namespace crushbox;
using test_support::disc_at;
using namespace crushbox::soft_test;

namespace {

// two paper discs meeting head on at 0.1 m/s each, no gravity, normal dashpot z: the steps with a
// loaded contact and the speeds after (dt 1e-7 s, 1/835 of the contact time)
struct Collision {
    int loaded_steps = 0;
    double v0 = 0, v1 = 0;   // m/s after
};
constexpr double kCollisionStep = 1e-7;   // s

Collision collide(double z)
{
    EngineSettings s = soft(kCollisionStep, 0.0, 0.0);
    s.viscous_damping = z;
    auto e = make_soft_engine(s);
    const std::vector<Disc> discs{disc_at(0, 0.0, 0, kRadius, 0.1, 0), disc_at(1, 2 * kRadius + 1e-5, 0, kRadius, -0.1, 0)};
    for (const Disc& d : discs) e->add_disc(d, disc_material());
    Collision c;
    for (int i = 0; i < 3000; ++i) {
        e->step();
        c.loaded_steps += !e->contacts().empty();
    }
    const Particles p = read(*e, discs);
    c.v0 = p.vx[0];
    c.v1 = p.vx[1];
    return c;
}

} // namespace

TEST_CASE("soft: a head-on collision lasts pi sqrt(m_eff / k) and keeps all the speed without damping")
{
    // m_eff = m / 2, k = 5e7 N/m: a linear spring's half period
    const Collision c = collide(0.0);
    const double expected = kPi * std::sqrt(0.5 * kMass / kDiscDisc);   // 8.35e-5 s
    CHECK(c.loaded_steps * kCollisionStep == doctest::Approx(expected).epsilon(3 * kCollisionStep / expected));
    CHECK(c.v0 == doctest::Approx(-0.1).epsilon(1e-3));   // restitution 1: the speeds swap
    CHECK(c.v1 == doctest::Approx(0.1).epsilon(1e-3));
}

TEST_CASE("soft: with viscous ratio z the restitution is exp(-pi z / sqrt(1 - z^2))")
{
    const double z = 0.2;
    const Collision c = collide(z);
    const double restitution = (c.v1 - c.v0) / 0.2;
    CHECK(restitution == doctest::Approx(std::exp(-kPi * z / std::sqrt(1 - z * z))).epsilon(5e-3));   // 0.527
    // the overlap x = e^(-z w t) sin(w_d t) pushes while k x + c x' > 0, i.e. until
    // tan(w_d t) = -2 z sqrt(1 - z^2) / (1 - 2 z^2): w_d t = pi - 0.403 for z = 0.2 (then the dashpot pulls)
    const double w_d = std::sqrt(kDiscDisc / (0.5 * kMass)) * std::sqrt(1 - z * z);
    const double pushing = (kPi - std::atan(2 * z * std::sqrt(1 - z * z) / (1 - 2 * z * z))) / w_d;
    CHECK(c.loaded_steps * kCollisionStep == doctest::Approx(pushing).epsilon(3 * kCollisionStep / pushing));
}

TEST_CASE("soft: a disc resting on the floor sinks m g / k and the floor carries m g")
{
    auto e = make_soft_engine(soft(kSafeStep, 0.7));
    add_floor(*e);
    const std::vector<Disc> discs{disc_at(0, 0, kRadius, kRadius)};
    e->add_disc(discs[0], disc_material());
    for (int i = 0; i < 40000; ++i) e->step();
    const Particles p = read(*e, discs);
    const double weight = kMass * 9.81;
    CHECK(kRadius - p.y[0] == doctest::Approx(weight / kDiscWall).epsilon(1e-3));   // 7.6e-9 m
    REQUIRE(e->contacts().size() == 1);
    CHECK(e->contacts()[0].normal_N == doctest::Approx(weight).epsilon(1e-6));
}

TEST_CASE("soft: a disc sliding on the floor is braked by mu m g until it rolls at 2/3 of its speed")
{
    // a disc of I = m r^2 / 2 sliding at v0 without spin: friction mu m g slows it and spins it up
    // until v = omega r, at v0 / (1 + I / (m r^2)) = 2 v0 / 3, after v0 / (3 mu g)
    const double mu = 0.5, v0 = 0.5, g = 9.81;
    auto e = make_soft_engine(soft(kSafeStep, 0.0));
    add_floor(*e, 0.7);
    const double rest_overlap = kMass * g / kDiscWall;
    const std::vector<Disc> discs{disc_at(0, 0, kRadius - rest_overlap, kRadius, v0, 0)};
    e->add_disc(discs[0], disc_material(mu));
    const double slip_time = v0 / (3 * mu * g);   // 0.034 s
    const int slip_steps = int(0.8 * slip_time / kSafeStep);
    for (int i = 0; i < slip_steps; ++i) {
        e->step();
        if (i < 10) continue;   // the spring first stretches to the limit
        REQUIRE(e->contacts().size() == 1);
        const ContactForce& c = e->contacts()[0];
        CHECK(std::abs(c.tangent_N) == doctest::Approx(mu * c.normal_N).epsilon(1e-9));
        if (i % 1000 == 0) CHECK(c.normal_N == doctest::Approx(kMass * g).epsilon(1e-6));
    }
    for (int i = slip_steps; i < int(2 * slip_time / kSafeStep); ++i) e->step();
    const Particles p = read(*e, discs);
    CHECK(p.vx[0] == doctest::Approx(2 * v0 / 3).epsilon(2e-3));
    CHECK(-p.omega[0] * kRadius == doctest::Approx(2 * v0 / 3).epsilon(2e-3));   // rolling to the right: omega < 0
}

TEST_CASE("soft: a column of discs carries its weight, each overlap is the weight above over k")
{
    const int n = 10;
    auto e = make_soft_engine(soft(kSafeStep, 0.7));
    add_floor(*e);
    std::vector<Disc> discs;
    for (int k = 0; k < n; ++k) discs.push_back(disc_at(k, 0, kRadius + 2 * kRadius * k, kRadius));
    for (const Disc& d : discs) e->add_disc(d, disc_material());
    for (int i = 0; i < 150000; ++i) e->step();
    const Particles p = read(*e, discs);
    const double w = kMass * 9.81;
    CHECK(kRadius - p.y[0] == doctest::Approx(n * w / kDiscWall).epsilon(1e-3));   // the floor: all n
    double floor_N = 0;
    for (const ContactForce& c : e->contacts())
        if (c.b.kind == BodyKind::wall) floor_N += c.normal_N;
    CHECK(floor_N == doctest::Approx(n * w).epsilon(1e-6));
    for (int k = 0; k + 1 < n; ++k) {
        // between disc k and k + 1: the n - 1 - k discs above
        const double overlap = 2 * kRadius - (p.y[k + 1] - p.y[k]);
        CHECK(overlap == doctest::Approx((n - 1 - k) * w / kDiscDisc).epsilon(1e-3));
    }
}

TEST_CASE("soft: undamped, the leapfrog energy is kept to 1e-6 over 10,000 steps at safety 0.2")
{
    // a column of 5 discs released from 1.5 times its resting overlaps, no damping: every contact
    // stays closed and linear, so E = 1/2 m v(n - 1/2) v(n + 1/2) + springs + m g y is the invariant of
    // the central-difference scheme (it changes by exactly 0 per step in exact arithmetic)
    const int n = 5;
    const double w = kMass * 9.81;
    auto e = make_soft_engine(soft(kSafeStep, 0.0));
    add_floor(*e);
    std::vector<Disc> discs;
    double y = kRadius - 1.5 * n * w / kDiscWall;
    for (int k = 0; k < n; ++k) {
        discs.push_back(disc_at(k, 0, y, kRadius));
        y += 2 * kRadius - 1.5 * (n - 1 - k) * w / kDiscDisc;
    }
    for (const Disc& d : discs) e->add_disc(d, disc_material());
    auto potential = [&](const Particles& p) {
        double u = 0.5 * kDiscWall * std::pow(std::max(0.0, kRadius - p.y[0]), 2);
        for (int k = 0; k + 1 < n; ++k) u += 0.5 * kDiscDisc * std::pow(std::max(0.0, 2 * kRadius - (p.y[k + 1] - p.y[k])), 2);
        for (int k = 0; k < n; ++k) u += w * p.y[k];
        return u;
    };
    Particles before = read(*e, discs);   // x(0), v(-1/2) = 0
    e->step();
    Particles now = read(*e, discs);      // x(1), v(1/2)
    auto invariant = [&](const Particles& prev, const Particles& next) {
        double kinetic = 0;
        for (int k = 0; k < n; ++k) kinetic += 0.5 * kMass * prev.vy[k] * next.vy[k];
        return kinetic + potential(prev);   // at the time of prev's positions
    };
    HealthLimits limits;
    double first = 0, worst = 0, swing = 0;
    for (int i = 0; i < 10000; ++i) {
        Particles prev = now;
        e->step();
        check_energy(i, *e->energy(), limits);   // never judged unstable
        now = read(*e, discs);
        const double E = invariant(prev, now);
        if (i == 0) first = E;
        worst = std::max(worst, std::abs(E - first));
        swing = std::max(swing, 0.5 * kMass * now.vy[n - 1] * now.vy[n - 1]);
    }
    CHECK(swing > 1e-9);   // it does move: 1/2 m v^2 of the top disc, J
    // relative to the elastic energy that moves about (the springs' energy at the start, ~1e-8 J)
    double springs0 = 0.5 * kDiscWall * std::pow(1.5 * n * w / kDiscWall, 2);
    CHECK(worst / springs0 < 1e-6);
    (void)before;
}

TEST_CASE("soft: a time step above the stable one is caught by the energy check within a few hundred steps")
{
    // leapfrog on m and k is stable while dt < 2 sqrt(m / k): 2.5 sqrt(m / k) is not
    const double unstable = 2.5 * std::sqrt(kMass / kDiscWall);
    // a disc held between the floor and a fixed lid, so that it cannot leave its springs
    auto e = make_soft_engine(soft(unstable, 0.0));
    add_floor(*e);
    e->add_wall(Wall::top, Vec(-0.5, 2 * kRadius - 2e-8), Vec(0.5, 0.02), wall_material(), false);
    e->add_disc(disc_at(0, 0, kRadius - 1e-8, kRadius), disc_material());
    HealthLimits limits;
    limits.time_step = unstable;
    limits.critical_time_step = std::sqrt(kMass / kDiscWall);
    int caught_at = -1;
    for (int i = 0; i < 500 && caught_at < 0; ++i) {
        e->step();
        try {
            check_energy(i, *e->energy(), limits);
        } catch (const HealthError& err) {
            caught_at = i;
            CHECK(std::string(err.what()).find("lower solver.time_step") != std::string::npos);
        }
    }
    CHECK(caught_at >= 0);
    CHECK(caught_at < 300);
}

TEST_CASE("soft: a disc on a pile corner has one contact, on the tip face")
{
    // a flat pile's bottom-left corner at (0, 0); a disc below-left of it, overlapping the corner only
    auto e = make_soft_engine(soft(kSafeStep, 0.7, 0.0));
    e->add_pile(0, flat_pile(0.03, 0.1), Vec(0.015, 0), ContactMaterial(0.7, kWallK, kWallK));
    const double d = kRadius - 1e-5;   // centre distance from the corner
    e->add_disc(disc_at(0, -d / std::sqrt(2.0), -d / std::sqrt(2.0), kRadius), disc_material());
    e->step();
    REQUIRE(e->contacts().size() == 1);
    const ContactForce& c = e->contacts()[0];
    CHECK(c.b.kind == BodyKind::pile);
    CHECK(c.b.face == Face::tip);
    CHECK(c.normal_N == doctest::Approx(kDiscWall * 1e-5).epsilon(1e-6));
    CHECK(c.normal.x() == doctest::Approx(1 / std::sqrt(2.0)).epsilon(1e-9));   // from the disc to the corner
}

TEST_CASE("soft: a disc under the tip by its right corner has one contact, the tip face's")
{
    // the flat pile's bottom-right corner (0.03, 0) starts the right shaft edge. A disc 1 mm in from
    // it and 2 mm below the tip is 2.24 mm from the corner, within its 3 mm radius, but the corner is
    // part of the face it touches: one contact, the tip's, overlap 1 mm. (The nearest-point rule gave
    // the shaft edge a second contact at its start vertex on the right corners only, where that edge
    // starts, and none on the left, where the tip edge starts.)
    auto e = make_soft_engine(soft(kSafeStep, 0.7, 0.0));
    e->add_pile(0, flat_pile(0.03, 0.1), Vec(0.015, 0), ContactMaterial(0.7, kWallK, kWallK));
    e->add_disc(disc_at(0, 0.029, -0.002, kRadius), disc_material());
    e->step();
    REQUIRE(e->contacts().size() == 1);
    CHECK(e->contacts()[0].b.face == Face::tip);
    CHECK(e->contacts()[0].normal_N == doctest::Approx(kDiscWall * 1e-3).epsilon(1e-6));
    // and its mirror image by the left corner the same
    auto m = make_soft_engine(soft(kSafeStep, 0.7, 0.0));
    m->add_pile(0, flat_pile(0.03, 0.1), Vec(0.015, 0), ContactMaterial(0.7, kWallK, kWallK));
    m->add_disc(disc_at(0, 0.001, -0.002, kRadius), disc_material());
    m->step();
    REQUIRE(m->contacts().size() == 1);
    CHECK(m->contacts()[0].normal_N == doctest::Approx(kDiscWall * 1e-3).epsilon(1e-6));
}

TEST_CASE("soft: a small fragment whose centre is pressed past the pile's tip face, or the floor, is pushed back out")
{
    // a 0.09 mm fragment (the paper's fifth generation) under the flat pile's tip (y = 0.01, the solid
    // above) with its centre 0.02 mm inside: the face pushes it down, out of the pile (contact_geometry.hpp).
    // The nearest-point rule turned the normal over once the centre crossed, and pulled it in.
    const double r = 9e-5, m = 2500 * kPi * r * r;
    const double dt = 0.2 * std::sqrt(m / kDiscWall);
    auto e = make_soft_engine(soft(dt, 0.7, 0.0));
    e->add_pile(0, flat_pile(0.03, 0.1), Vec(0.0, 0.01), ContactMaterial(0.7, kWallK, kWallK));
    add_floor(*e);
    const std::vector<Disc> discs{disc_at(0, 0.0, 0.01 + 2e-5, r), disc_at(1, 0.05, -2e-5, r)};
    for (const Disc& d : discs) e->add_disc(d, disc_material());
    e->step();
    const Particles first = read(*e, discs);
    CHECK(first.vy[0] < 0);   // pushed down, out of the pile
    CHECK(first.vy[1] > 0);   // pushed up, out of the floor
    for (int i = 0; i < 2000; ++i) e->step();
    const Particles p = read(*e, discs);
    CHECK(p.y[0] < 0.01 - r);   // wholly out, below the face
    CHECK(p.y[1] > r);          // and above the floor
}

TEST_CASE("soft: deep disc-disc overlaps are counted, the same on one thread and two")
{
    // pairs of a 3 mm disc and a 0.5 mm fragment with centres 3 mm apart (overlap 0.5 mm: 1.0 of the
    // fragment's radius, not deeper), 2.9 mm (1.2: deep) and 2.7 mm (1.6: deep), far apart, no gravity
    ContactSummary by_threads[2];
    for (int threads : {1, 2}) {
        auto e = make_soft_engine(soft_threaded(1e-8, 0.7, threads, 0));
        std::vector<Disc> discs;
        const double gaps[] = {0.003, 0.0029, 0.0027};
        for (int k = 0; k < 3; ++k) {
            discs.push_back(disc_at(2 * k, 0.02 * k, 0, kRadius));
            discs.push_back(disc_at(2 * k + 1, 0.02 * k + gaps[k], 0, 0.0005));
        }
        for (const Disc& d : discs) e->add_disc(d, disc_material());
        e->step();
        const Particles p = read(*e, discs);
        e->summarize(p, 0, by_threads[threads - 1]);
        CHECK(by_threads[threads - 1].deep_overlaps == 2);
        CHECK(by_threads[threads - 1].max_overlap_fraction == doctest::Approx(1.6));
    }
    CHECK(by_threads[0].deep_overlaps == by_threads[1].deep_overlaps);
}

TEST_CASE("soft: the order the discs come in, and a disc removed before the first step, change no bit")
{
    // proxies are made at the next step, in Z-order (box2d_broad_phase.cpp place_discs): 600 discs in rows
    // on a floor, added in id order, or in reverse with one more disc (id 600, overlapping disc 0)
    // that is removed again before any step, so it never gets a proxy
    std::vector<Disc> discs;
    for (int k = 0; k < 600; ++k) discs.push_back(disc_at(k, (k % 30) * 2.05 * kRadius - 0.09, kRadius + (k / 30) * 2.01 * kRadius, kRadius, 0.01 * (k % 5 - 2), 0));
    auto forward = make_soft_engine(soft(kSafeStep, 0.7));
    auto reverse = make_soft_engine(soft(kSafeStep, 0.7));
    add_floor(*forward);
    add_floor(*reverse);
    for (const Disc& d : discs) forward->add_disc(d, disc_material());
    reverse->add_disc(disc_at(600, discs[0].x + kRadius, discs[0].y, kRadius), disc_material());
    for (auto d = discs.rbegin(); d != discs.rend(); ++d) reverse->add_disc(*d, disc_material());
    reverse->remove_disc(600);
    for (int i = 0; i < 200; ++i) {
        forward->step();
        reverse->step();
    }
    const Particles a = read(*forward, discs), b = read(*reverse, discs);
    bool same = true, moved = false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        same = same && a.x[i] == b.x[i] && a.y[i] == b.y[i] && a.vx[i] == b.vx[i] && a.omega[i] == b.omega[i];
        moved = moved || a.x[i] != discs[i].x;
    }
    CHECK(same);
    CHECK(moved);   // the discs did move: the comparison is not of two untouched beds
    // the removed disc left no candidate pair behind
    bool stale = false;
    for (const ContactForce& c : reverse->contacts()) stale = stale || c.a.index == 600 || c.b.index == 600;
    CHECK(!stale);
}

TEST_CASE("soft: every overlapping pair is a contact, while fast discs keep leaving their broad-phase boxes")
{
    // 400 discs in a closed box at up to 5 m/s (20 um a step: a disc leaves its fat box, 0.3 r + 0.1
    // mm wider than itself, every ~50 steps), no dashpot, so every overlap carries a force: the
    // contacts of each step are exactly the pairs a brute-force search finds overlapping at its start
    const double side = 0.15;
    auto e = make_soft_engine(soft(kSafeStep, 0.0, 0.0));
    e->add_wall(Wall::bottom, Vec(-0.02, -0.02), Vec(side + 0.02, 0), wall_material(), false);
    e->add_wall(Wall::top, Vec(-0.02, side), Vec(side + 0.02, side + 0.02), wall_material(), false);
    e->add_wall(Wall::left, Vec(-0.02, 0), Vec(0, side), wall_material(), false);
    e->add_wall(Wall::right, Vec(side, 0), Vec(side + 0.02, side), wall_material(), false);
    std::vector<Disc> discs;
    for (int k = 0; k < 400; ++k)
        discs.push_back(disc_at(k, 0.01 + (k % 20) * 2.5 * kRadius, 0.01 + (k / 20) * 2.5 * kRadius, kRadius, (k * 7919 % 11) - 5.0,
                                (k * 104729 % 11) - 5.0));
    for (const Disc& d : discs) e->add_disc(d, disc_material());
    int steps_checked = 0, touching_seen = 0;
    bool complete = true;
    for (int step = 0; step < 400 && complete; ++step) {
        const Particles p = read(*e, discs);
        std::vector<std::pair<std::int64_t, std::int64_t>> overlapping;
        for (std::size_t i = 0; i < p.size(); ++i)
            for (std::size_t j = i + 1; j < p.size(); ++j) {
                const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], reach = p.radius[i] + p.radius[j];
                if (dx * dx + dy * dy < reach * reach) overlapping.emplace_back(p.id_of(i), p.id_of(j));
            }
        e->step();
        std::vector<std::pair<std::int64_t, std::int64_t>> found;
        for (const ContactForce& c : e->contacts())
            if (c.b.kind == BodyKind::disc) found.emplace_back(std::min(c.a.index, c.b.index), std::max(c.a.index, c.b.index));
        std::sort(found.begin(), found.end());
        complete = found == overlapping;
        touching_seen += int(overlapping.size());
        ++steps_checked;
    }
    CHECK(complete);
    CHECK(steps_checked == 400);
    CHECK(touching_seen > 400);   // the discs did collide (about 2 pairs a step)
}

TEST_CASE("soft: the summary the solver takes as it sums the forces equals one taken from its contacts afterwards")
{
    // 500 discs in 10 rows on a floor, a flat pile pressing on the top row; the particles are listed
    // in reverse, so the solver's loads must reach them by id
    std::vector<Disc> discs;
    for (int k = 0; k < 500; ++k) discs.push_back(disc_at(k, (k % 50) * 2.05 * kRadius - 0.15, kRadius + (k / 50) * 2.0 * kRadius, kRadius));
    // one thread, or two summing by disc (threads_from 1: every step)
    std::vector<ContactSummary> by_threads;
    for (int threads : {1, 2}) {
        CAPTURE(threads);
        auto e = make_soft_engine(soft_threaded(kSafeStep, 0.7, threads, 1));
        add_floor(*e);
        for (const Disc& d : discs) e->add_disc(d, disc_material());
        const double top = 10 * 2.0 * kRadius;   // the top row's tops
        e->add_pile(0, flat_pile(0.03, 0.1), Vec(0.0, top - 2e-5), ContactMaterial(0.7, kWallK, kWallK));
        for (int i = 0; i < 200; ++i) e->step();
        const Particles p = read(*e, std::vector<Disc>(discs.rbegin(), discs.rend()));

        ContactSummary own, walked;
        e->summarize(p, 1, own);
        summarize_contacts(e->contacts(), p, 1, walked);
        REQUIRE(own.load.size() == walked.load.size());
        int loaded = 0;
        bool same = true;
        for (std::size_t i = 0; i < own.load.size(); ++i) {
            same = same && own.load[i].coordination == walked.load[i].coordination && own.load[i].p1 == walked.load[i].p1 &&
                   own.load[i].p1_direction == walked.load[i].p1_direction;
            loaded += own.load[i].coordination > 0;
        }
        CHECK(same);
        CHECK(loaded == 500);                       // every disc rests on something
        CHECK(own.wall_N == walked.wall_N);
        CHECK(own.container_down_N == walked.container_down_N);
        CHECK(own.piles[0].tip_N == walked.piles[0].tip_N);
        CHECK(own.piles[0].tip_N > 0);              // the pile presses on the top row
        CHECK(own.max_contact_N == walked.max_contact_N);
        // the overlap: the solver's at the force's time, the walk's from the positions after the step
        CHECK(own.max_overlap_fraction == doctest::Approx(walked.max_overlap_fraction).epsilon(1e-3));
        by_threads.push_back(own);

        // listed in the solver's own order (a run's case: no look-up by id), also after a removal
        // moved the last disc into the hole, the same positions and loads as by id
        Particles q = read(*e, discs);
        e->remove_disc(7);
        q.remove(7);
        e->step();
        e->read_discs(q);
        const Particles by_id = read(*e, [&] {
            std::vector<Disc> rest;
            for (std::size_t i = q.size(); i-- > 0;) rest.push_back(q.get(i));
            return rest;
        }());
        ContactSummary in_order, looked_up;
        e->summarize(q, 1, in_order);
        e->summarize(by_id, 1, looked_up);
        REQUIRE(q.size() == 499);
        CHECK(q.id_of(7) == 499);   // the last disc took the removed one's slot
        bool same_in_order = true;
        for (std::size_t i = 0; i < q.size(); ++i) {
            const std::size_t j = std::size_t(by_id.slot_of(q.id_of(i)));
            same_in_order = same_in_order && q.x[i] == by_id.x[j] && q.vy[i] == by_id.vy[j] && q.omega[i] == by_id.omega[j] &&
                            in_order.load[i].coordination == looked_up.load[j].coordination &&
                            in_order.load[i].p1 == looked_up.load[j].p1;
        }
        CHECK(same_in_order);
        CHECK(in_order.load[7].coordination > 0);
    }
    // and the two threads' summary is the one thread's, bit for bit, the deepest pair included
    const ContactSummary& one = by_threads[0];
    const ContactSummary& two = by_threads[1];
    CHECK(one.wall_N == two.wall_N);
    CHECK(one.piles[0].tip_N == two.piles[0].tip_N);
    CHECK(one.max_contact_N == two.max_contact_N);
    CHECK(one.max_overlap_fraction == two.max_overlap_fraction);
    CHECK(one.overlap_ids[0] == two.overlap_ids[0]);
    CHECK(one.overlap_ids[1] == two.overlap_ids[1]);
    bool same_loads = true;
    for (std::size_t i = 0; i < one.load.size(); ++i)
        same_loads = same_loads && one.load[i].p1 == two.load[i].p1 && one.load[i].coordination == two.load[i].coordination;
    CHECK(same_loads);
}
