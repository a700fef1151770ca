// Where Box2D's method fails, and what catches it: one test per failure, through the Engine
// interface (third_party_adapters/box2d/box2d_engine.cpp), the contact summary and the health check of
// docs/health.md (src/physics/health.cpp). Every expected number is a closed form or a measured value,
// stated in the comment above the check (measured on this adapter, Box2D 2.4.1, Release).
// Test names carry no ';': doctest_discover_tests would split them (a CMake list) and ctest would run nothing.
#include "box2d/engines.hpp"
#include "model/particles.hpp"
#include "model/pile_geometry.hpp"
#include "physics/contact_summary.hpp"
#include "physics/engine.hpp"
#include "physics/health.hpp"
#include "test_support.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

using crushbox::Disc;
using crushbox::Engine;
using crushbox::EngineSettings;
using crushbox::HealthError;
using crushbox::HealthLimits;
using crushbox::Particles;
using crushbox::PileOutline;
using crushbox::PlacedPile;
using crushbox::Wall;
using Vec = Eigen::Vector2d;

using test_support::disc_at;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadius = 0.003;         // m, the paper's disc
constexpr double kFriction = 0.5;         // Coulomb coefficient of every body
constexpr double kWallThickness = 0.01;   // m, container wall boxes
constexpr double kCentreX = 0.2;          // m: scenes sit mid-way across the default 0.4 m container of HealthLimits


// kg per thickness: areal_density pi r^2
double mass(const EngineSettings& s, double radius) { return s.areal_density * kPi * radius * radius; }

// an engine with its discs mirrored in Particles and the summary of the last step's contacts,
// as the step pipeline (src/run/step.cpp) keeps them
struct Scene {
    std::unique_ptr<Engine> engine;
    Particles particles;
    crushbox::ContactSummary summary{};
    int pile_count = 0;

    explicit Scene(const EngineSettings& s) : engine(crushbox::make_box2d_engine(s)) {}
    void add_disc(const Disc& d)
    {
        engine->add_disc(d, kFriction);
        particles.add(d);
    }
    void add_pile(const PileOutline& outline, Vec position)
    {
        engine->add_pile(pile_count++, outline, position, kFriction);
    }
    // floor top face at y = 0 from x_lo to x_hi; side walls' inner faces at x_lo and x_hi (m)
    void add_box(double x_lo, double x_hi, double wall_height)
    {
        const double t = kWallThickness;
        engine->add_wall(Wall::bottom, Vec(x_lo - t, -t), Vec(x_hi + t, 0), kFriction, false);
        engine->add_wall(Wall::left, Vec(x_lo - t, 0), Vec(x_lo, wall_height), kFriction, false);
        engine->add_wall(Wall::right, Vec(x_hi, 0), Vec(x_hi + t, wall_height), kFriction, false);
    }
    void step()
    {
        engine->step();
        engine->read_discs(particles);
        crushbox::summarize_contacts(engine->contacts(), particles, pile_count, summary);
    }
};

// the health check's message, or "" when it passes
std::string health_message(long long step, const Scene& scene, const std::vector<PlacedPile>& piles,
                           const HealthLimits& limits)
{
    try {
        crushbox::check_health(step, scene.particles, scene.summary, piles, limits);
    } catch (const HealthError& e) {
        return e.what();
    }
    return "";
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// ---- a. a fast fragment and a 1 mm pile wall ----

constexpr double kFragment = 3e-4;            // m, radius: an R/10 fragment
constexpr double kPileWall = 0.001;           // m, the paper's open pile wall
constexpr double kPileInner = 0.03;           // m, inside width
const Vec kPileAt(kCentreX, 0.1);             // m, pile frame origin (tip centre)
constexpr double kOuterFace = kCentreX - kPileInner / 2 - kPileWall;   // m, x of the left wall's outer face (0.184)
constexpr double kInnerFace = kCentreX - kPileInner / 2;               // m, x of its inner face (0.185)

struct Shot {
    std::string first_health_error;   // "" when every step passed
    long long error_step = 0;
    double x = 0;                     // m, the fragment's centre after the last step
};

// fires the fragment from x0 along +x at `per_step` m per step, for `steps` steps, checking health after each
Shot fire(bool continuous, double x0, double per_step, int steps)
{
    EngineSettings s;
    s.gravity = Vec(0, 0);
    s.continuous = continuous;
    Scene scene(s);
    const PileOutline outline = crushbox::open_pile(kPileInner, kPileWall, 0.1);
    scene.add_pile(outline, kPileAt);
    scene.add_disc(disc_at(0, x0, kPileAt.y() + 0.05, kFragment, per_step / s.time_step, 0));
    const std::vector<PlacedPile> placed{PlacedPile{"open", &outline, kPileAt, crushbox::bounds(outline)}};
    Shot shot;
    for (int k = 1; k <= steps; ++k) {
        scene.step();
        const std::string message = health_message(k, scene, placed, HealthLimits{});
        if (!message.empty() && shot.first_health_error.empty()) shot.first_health_error = message, shot.error_step = k;
    }
    shot.x = scene.particles.x[0];
    return shot;
}

// ---- b. a heavy disc on light fragments ----

struct Overlap {
    double deepest = 0;          // largest ContactSummary::max_overlap_fraction over the run
    std::string health_error;    // first message of check_health with the given limits, "" if none
};

// `heavy` discs of kRadius stacked on two fragments of radius r_small, each wedged between the
// heavy disc and a side wall 1.5 r apart from the axis (so the fragments do not touch each other and the
// deepest overlap is heavy on light); a stack is kept upright by a fixed open pile around it
Overlap heavy_on_fragments(double r_small, int heavy, const HealthLimits& limits, int steps)
{
    EngineSettings s;   // dt 1e-4 s, 8/3 iterations, gravity 9.81 m/s^2
    Scene scene(s);
    const double half_gap = 1.5 * r_small;   // m, fragment centre from the axis
    scene.add_box(kCentreX - half_gap - r_small, kCentreX + half_gap + r_small, 0.05);
    scene.add_disc(disc_at(0, kCentreX - half_gap, r_small, r_small));
    scene.add_disc(disc_at(1, kCentreX + half_gap, r_small, r_small));
    // touching both fragments: centre distance R + r
    const double y_heavy = r_small + std::sqrt(std::pow(kRadius + r_small, 2) - half_gap * half_gap);
    for (int k = 0; k < heavy; ++k) scene.add_disc(disc_at(2 + k, kCentreX, y_heavy + 2 * kRadius * k, kRadius));
    if (heavy > 1) {
        const double clearance = 5e-5;   // m each side of the stack
        scene.add_pile(crushbox::open_pile(2 * (kRadius + clearance), 0.002, 2 * kRadius * heavy), Vec(kCentreX, y_heavy));
    }
    Overlap o;
    for (int k = 1; k <= steps; ++k) {
        scene.step();
        o.deepest = std::max(o.deepest, scene.summary.max_overlap_fraction);
        if (o.health_error.empty()) o.health_error = health_message(k, scene, {}, limits);
    }
    return o;
}

// ---- c. a deep column ----

struct Balance {
    double mean_step_error = 0;   // mean over the steps of |walls' downward force / weight - 1|
    double window_error = 0;      // |mean walls' force over the window / weight - 1|, as series rows average it
};

// n discs of kRadius in a column on the floor, side walls 0.05 mm clear of it; after settle_steps,
// the container's vertical force balance over window_steps
Balance column_balance(int n, int velocity_iterations, int settle_steps, int window_steps)
{
    EngineSettings s;
    s.velocity_iterations = velocity_iterations;
    Scene scene(s);
    const double clearance = 5e-5;   // m
    scene.add_box(kCentreX - kRadius - clearance, kCentreX + kRadius + clearance, 2 * kRadius * n + 0.1);
    for (int k = 0; k < n; ++k) scene.add_disc(disc_at(k, kCentreX, kRadius + 2 * kRadius * k, kRadius));
    const double weight = n * mass(s, kRadius) * s.gravity.norm();   // N
    for (int k = 0; k < settle_steps; ++k) scene.step();
    Balance b;
    double walls_sum = 0;   // N, summed over the window's steps
    for (int k = 0; k < window_steps; ++k) {
        scene.step();
        walls_sum += scene.summary.container_down_N;
        b.mean_step_error += std::abs(scene.summary.container_down_N / weight - 1) / window_steps;
    }
    b.window_error = std::abs(walls_sum / window_steps / weight - 1);
    return b;
}

// ---- d. a disc squeezed by a pile ----

// per-step increments of the tip force (N) while a flat pile, resting on a disc that rests on the
// floor (gravity 0), moves down `advance` m each step
std::vector<double> squeeze_increments(double time_step, int velocity_iterations, double advance, int steps)
{
    EngineSettings s;
    s.time_step = time_step;
    s.velocity_iterations = velocity_iterations;
    s.gravity = Vec(0, 0);
    Scene scene(s);
    scene.add_box(kCentreX - 0.05, kCentreX + 0.05, 0.02);
    scene.add_disc(disc_at(0, kCentreX, kRadius, kRadius));
    const Vec tip_at(kCentreX, 2 * kRadius);   // m: the tip face on the disc's top
    scene.add_pile(crushbox::flat_pile(0.02, 0.1), tip_at);
    for (int k = 0; k < 10; ++k) scene.step();   // contacts made, nothing loaded
    std::vector<double> increments;
    double before = scene.summary.piles[0].tip_N;
    for (int k = 1; k <= steps; ++k) {
        scene.engine->move_pile_to(0, tip_at - Vec(0, advance * k));
        scene.step();
        increments.push_back(scene.summary.piles[0].tip_N - before);
        before = scene.summary.piles[0].tip_N;
    }
    return increments;
}

} // namespace

TEST_CASE("stability: with continuous collision off a fast fragment tunnels into or through a 1 mm pile wall, "
          "and continuous collision holds it")
{
    // a 0.3 mm fragment at 18-19 m/s moves 1.8-1.9 mm per step at dt = 1e-4 s: more than its diameter plus
    // the wall (0.6 + 1.0 = 1.6 mm), under Box2D's cap of 2 units (2 mm) per step. Discrete collision only
    // sees where a step ends. The pile is kinematic with hollow edge fixtures, so a centre that lands
    // between the wall's two faces (0.5 mm from each, more than the 0.3 mm radius) touches neither.
    const double step_into = 0.0018, step_past = 0.0019;   // m per step
    const int steps = 8;

    SUBCASE("continuous off, landing inside the wall: the health check names the pile")
    {
        // x = 0.1791 + 0.0018 k: 0.1809, 0.1827 (clear of the wall), then 0.1845, mid-wall (0.184 - 0.185)
        const Shot shot = fire(false, 0.1791, step_into, steps);
        INFO(shot.first_health_error);
        CHECK(shot.error_step == 3);
        CHECK(contains(shot.first_health_error, "inside pile 'open'"));
        CHECK(contains(shot.first_health_error, "turn on solver.continuous"));
        // and it flies on out of the far face: nothing ever pushed it
        CHECK(shot.x > kInnerFace + kFragment);
    }
    SUBCASE("continuous off, stepping over the wall: it ends on the far side and no check sees it")
    {
        // x = 0.17785 + 0.0019 k: 0.18355 after step 3 (its edge 0.15 mm short of the outer face), 0.18545
        // after step 4 (its edge 0.15 mm beyond the inner face): never in contact, never inside the
        // outline. It is now inside the open pile's bore, which is soil space, so check_health passes:
        // this tunnelling is invisible to the health check
        const Shot shot = fire(false, 0.17785, step_past, 4);
        INFO(shot.first_health_error);
        CHECK(shot.first_health_error.empty());
        CHECK(shot.x > kInnerFace + kFragment);
        CHECK(shot.x < kCentreX);
    }
    SUBCASE("continuous on: held on the near side, both shots")
    {
        // Box2D 2.4.1's b2World::SolveTOI skips only pairs of non-bullet dynamic bodies: a dynamic disc
        // against a kinematic (or static) body gets a time of impact, so no bullet flag is needed here
        // (disc against disc is not guarded: that would need b2BodyDef::bullet). The TOI stops it at
        // Box2D's target separation, one linear slop (0.005 mm) into the outer face; restitution 0.
        // measured: x = 0.183695 m after the hit, both shots, and it stays
        for (const auto& [x0, per_step] : {std::pair{0.1791, step_into}, std::pair{0.17785, step_past}}) {
            const Shot shot = fire(true, x0, per_step, steps);
            INFO("x0 " << x0 << ": x " << shot.x << " m; " << shot.first_health_error);
            CHECK(shot.first_health_error.empty());
            CHECK(shot.x < kOuterFace - kFragment + 1e-5);
            CHECK(shot.x > kOuterFace - kFragment - 1e-5);
        }
    }
}

TEST_CASE("stability: a heavy disc on light fragments overlaps them more as the mass ratio grows, "
          "and the overlap limit of the health check stops it")
{
    // a 3 mm disc on two fragments of r: mass ratio (R / r)^2 = 1, 36 (R/6) and 1296 (R/36), at the
    // defaults (dt 1e-4 s, 8/3 iterations), over 0.2 s. Box2D leaves one linear slop (0.005 mm) of overlap
    // at rest: slop / r = 0.17 %, 1.0 %, 6.0 % of the fragment's radius. Sequential impulses move the light
    // fragment, not the heavy disc: each iteration takes only ~ m_light / m_heavy of the heavy disc's
    // approach speed, so at 1296:1 it sinks in before the contact holds it.
    // measured deepest overlap (fraction of r, depth): 1:1 0.199 % (6.0 um), 36:1 1.22 % (6.1 um),
    // 1296:1 23.4 % (19.5 um, 4 slops)
    const int steps = 2000;   // 0.2 s
    HealthLimits loose;
    loose.max_overlap_fraction = 10;   // never trips: only measure
    const double equal = heavy_on_fragments(kRadius, 1, loose, steps).deepest;
    const double r6 = heavy_on_fragments(kRadius / 6, 1, loose, steps).deepest;
    const double r36 = heavy_on_fragments(kRadius / 36, 1, loose, steps).deepest;
    INFO("deepest overlap / r: 1:1 " << equal << ", 36:1 " << r6 << ", 1296:1 " << r36);
    CHECK(equal < 0.005);
    CHECK(r6 < 0.03);
    CHECK(r36 > 0.15);
    CHECK(r36 > 10 * r6);

    // a 10 % limit stops the 1296:1 run (at step 8) and lets the others pass
    HealthLimits tight;
    tight.max_overlap_fraction = 0.10;
    const Overlap caught = heavy_on_fragments(kRadius / 36, 1, tight, steps);
    INFO(caught.health_error);
    CHECK(contains(caught.health_error, "overlaps disc"));
    CHECK(contains(caught.health_error, "limit 10 %"));
    CHECK(heavy_on_fragments(kRadius / 6, 1, tight, steps).health_error.empty());
    CHECK(heavy_on_fragments(kRadius, 1, tight, steps).health_error.empty());

    // a heavier load, 8 heavy discs stacked (in a fixed open pile that keeps the stack upright):
    // measured 92.7 % at 1296:1 and 1.65 % at 36:1. A 50 % limit stops the first only (at step 37,
    // 51 %). The default solver.max_overlap is 100 % (a centre reaching the other disc's surface):
    // it would let this 92.7 % through, which is what the paper's own soft contacts allow
    // (9.4 kN over k/2 = 5e7 N/m is 0.19 mm, 75 % of a 0.25 mm fragment).
    HealthLimits half;
    half.max_overlap_fraction = 0.5;
    const Overlap loaded = heavy_on_fragments(kRadius / 36, 8, half, steps);
    const Overlap loaded_r6 = heavy_on_fragments(kRadius / 6, 8, half, steps);
    INFO("8 heavy discs: deepest overlap / r: 1296:1 " << loaded.deepest << ", 36:1 " << loaded_r6.deepest);
    INFO(loaded.health_error);
    CHECK(contains(loaded.health_error, "overlaps disc"));
    CHECK(loaded_r6.health_error.empty());
    CHECK(loaded_r6.deepest < 0.03);
}

TEST_CASE("stability: too few velocity iterations break the container's force balance under a column of "
          "100 discs, and enough iterations keep it")
{
    // statics: the walls carry the column's weight, n m g = 100 x 0.0707 kg x 9.81 = 69.4 N. The momentum
    // balance of a step is exact, walls - weight = sum m dv / dt, so the error is what the discs still
    // accelerate: sequential impulses pass a load one contact per iteration, and with warm starting the
    // column converges over many steps, ringing meanwhile. After 0.2 s, over the next 0.05 s,
    // measured mean |walls / weight - 1| per step: 1 iteration 39 %, 2 iterations 29 %,
    // (8, the default, 10 %; 20, 1.9 %), 50 iterations 4e-6; the 0.05 s mean (as series rows average it):
    // 7.5 %, 5.7 %, 1e-6
    const int n = 100, settle = 2000, window = 500;
    const Balance one = column_balance(n, 1, settle, window);
    const Balance two = column_balance(n, 2, settle, window);
    const Balance fifty = column_balance(n, 50, settle, window);
    INFO("per step: 1 iteration " << one.mean_step_error << ", 2: " << two.mean_step_error << ", 50: "
                                  << fifty.mean_step_error);
    INFO("window: 1 iteration " << one.window_error << ", 2: " << two.window_error << ", 50: " << fifty.window_error);
    CHECK(one.mean_step_error > 0.2);
    CHECK(two.mean_step_error > 0.15);
    CHECK(fifty.mean_step_error < 1e-4);
    CHECK(one.window_error > 0.02);
    CHECK(fifty.window_error < 1e-4);
}

TEST_CASE("stability: a disc squeezed by a pile gains velocity_iterations m v / dt of force per step")
{
    // the disc can move neither way, so each velocity iteration stops it against the pile (impulse m v,
    // v = advance / dt) and then against the floor: the accumulated impulse grows by n m v per step, the
    // force by dF = n m v / dt = n m advance / dt^2 (no stiffness: it grows while the pile moves).
    // 3 mm disc, m = 0.0707 kg, advance 1e-5 m (the scenario default): n = 8, dt = 1e-4 s: 565.5 N per step,
    // the 9.42 kN crushing force in 17 steps (0.17 mm of travel into the disc). measured: 565.47-565.49 N
    const double advance = 1e-5;   // m per step
    const double m = mass(EngineSettings{}, kRadius);
    auto check_against_closed_form = [&](double dt, int iterations) {
        const double closed = iterations * m * (advance / dt) / dt;   // N per step
        const std::vector<double> increments = squeeze_increments(dt, iterations, advance, 12);
        for (std::size_t k = 1; k < increments.size(); ++k) {
            INFO("dt " << dt << " s, " << iterations << " iterations, step " << k + 1 << ": " << increments[k]
                       << " N, closed form " << closed << " N");
            CHECK(increments[k] == doctest::Approx(closed).epsilon(0.01));
        }
        double mean = 0;
        for (std::size_t k = 1; k < increments.size(); ++k) mean += increments[k] / double(increments.size() - 1);
        return mean;
    };
    const double base = check_against_closed_form(1e-4, 8);
    // half the step at the same advance per step: v doubles and 1 / dt doubles, so x 4 (measured 2261.9 N)
    const double half_dt = check_against_closed_form(5e-5, 8);
    CHECK(half_dt / base == doctest::Approx(4).epsilon(0.01));
    // half the iterations: half the increment
    const double four = check_against_closed_form(1e-4, 4);
    CHECK(four / base == doctest::Approx(0.5).epsilon(0.01));
}
