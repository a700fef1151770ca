// What crushbox's step pipeline costs on top of bare Box2D: the same settled bed stepped by a b2World
// driven directly and by advance_step (src/run/step.cpp) with breakage on, for the same number of steps.
//
//   box2d_overhead [DISCS [STEPS [SETTLE_S]]]     defaults 6500 discs, 1000 steps, 0.5 s of settling
//
// Both worlds use the same scaling (1 unit = 1 mm, mass in kg), dt 1e-4 s, 8/3 iterations, continuous
// collision off, sleeping off, the container of src/run/preparation.cpp and the discs of generate_sample,
// created in the same order: they are the same simulation, so their discs must end in the same places
// (printed as a check). The bed is settled once, in bare Box2D, and both start from that state; the
// timed steps alternate between the two in chunks so that load from other processes hits both alike.
// A benchmark: it prints numbers and asserts nothing. Goal: crushbox / bare <= 1.10.
#include <box2d/box2d.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

#include "box2d/engines.hpp"
#include "model/sample_generation.hpp"
#include "run/preparation.hpp"
#include "run/physics_parameters.hpp"
#include "run/run.hpp"
#include "run/run_context.hpp"

namespace {

using namespace crushbox;
using Clock = std::chrono::steady_clock;

constexpr double wall_thickness_m = 0.02;   // m, as src/run/preparation.cpp builds the container
constexpr int chunk_steps = 50;             // steps per alternation between the two worlds
constexpr int warm_up_steps = 20;           // untimed: both worlds build their contacts from cold

double seconds(Clock::time_point from, Clock::time_point to) { return std::chrono::duration<double>(to - from).count(); }

// the scenario the pipeline runs: defaults (dt 1e-4 s, 8/3, continuous off), no piles
Scenario bench_scenario()
{
    Scenario s;
    s.name = "box2d_overhead";
    s.solver.method = Method::box2d;   // not the default method: the engine settings must be box2d's (load window on)
    s.piles.clear();
    return s;
}

// ---- bare Box2D, written out as a user of Box2D would, with crushbox's scaling ----

struct BareWorld {
    double unit;                         // m per unit
    std::unique_ptr<b2World> world;
    std::vector<b2Body*> discs;          // in slot order

    BareWorld(const Scenario& s, const Particles& p) : unit(s.solver.length_unit)
    {
        world = std::make_unique<b2World>(b2Vec2(float(s.gravity[0] / unit), float(s.gravity[1] / unit)));
        world->SetAllowSleeping(false);
        world->SetContinuousPhysics(false);
        world->SetWarmStarting(true);
        // floor and side walls: boxes outside [0, width] x [0, height]
        const double t = wall_thickness_m, w = s.container.width, h = s.container.height;
        add_box(-t, -t, w + t, 0, s.container.friction);
        add_box(-t, 0, 0, h, s.container.friction);
        add_box(w, 0, w + t, h, s.container.friction);
        // discs: density per unit^2 so that mass stays in kg
        const float density = float(s.material.density * s.material.thickness * unit * unit);
        for (std::size_t i = 0; i < p.size(); ++i) {
            b2BodyDef def;
            def.type = b2_dynamicBody;
            def.position.Set(float(p.x[i] / unit), float(p.y[i] / unit));
            def.linearVelocity.Set(float(p.vx[i] / unit), float(p.vy[i] / unit));
            def.angularVelocity = float(p.omega[i]);
            b2Body* body = world->CreateBody(&def);
            b2CircleShape circle;
            circle.m_radius = float(p.radius[i] / unit);
            b2FixtureDef fixture;
            fixture.shape = &circle;
            fixture.density = density;
            fixture.friction = float(s.material.friction);
            fixture.restitution = 0;
            body->CreateFixture(&fixture);
            discs.push_back(body);
        }
    }

    void add_box(double x0, double y0, double x1, double y1, double friction)
    {
        b2BodyDef def;
        def.type = b2_staticBody;
        def.position.Set(float(0.5 * (x0 + x1) / unit), float(0.5 * (y0 + y1) / unit));
        b2Body* body = world->CreateBody(&def);
        b2PolygonShape box;
        box.SetAsBox(float(0.5 * (x1 - x0) / unit), float(0.5 * (y1 - y0) / unit));
        b2FixtureDef fixture;
        fixture.shape = &box;
        fixture.friction = float(friction);
        fixture.restitution = 0;
        body->CreateFixture(&fixture);
    }

    void step(const Scenario& s)
    {
        world->Step(float(s.solver.time_step.seconds), s.solver.velocity_iterations, s.solver.position_iterations);
    }

    void read(Particles& p) const
    {
        for (std::size_t i = 0; i < p.size(); ++i) {
            const b2Vec2 x = discs[i]->GetPosition(), v = discs[i]->GetLinearVelocity();
            p.x[i] = x.x * unit;
            p.y[i] = x.y * unit;
            p.vx[i] = v.x * unit;
            p.vy[i] = v.y * unit;
            p.omega[i] = discs[i]->GetAngularVelocity();
        }
    }
};

// ---- crushbox: a RunContext set up as src/run/run.cpp sets one up for a drive ----

std::unique_ptr<RunContext> crushbox_context(const Scenario& s, const Particles& bed)
{
    auto ctx = std::make_unique<RunContext>(s);
    ctx->out_dir = "";
    ctx->particles = bed;
    ctx->health.container_width = s.container.width;
    ctx->health.container_height = s.container.height;
    ctx->health.max_overlap_fraction = s.solver.max_overlap;
    ctx->health.ceiling = 10 * s.container.height;
    ctx->breakage = breakage_model(s);
    ctx->crush_log = CsvWriter("/dev/null", {"step", "pile", "depth_m", "parent_id", "generation", "x_m", "y_m",
                                             "radius_m", "coordination", "max_force_N", "sigma_t_Pa", "strength_Pa",
                                             "fragments", "fines_kg"});

    const EngineSettings es = engine_settings(s, s.solver.time_step.seconds);
    ctx->engine = make_box2d_engine(es);
    add_container(*ctx->engine, s.container);
    for (std::size_t i = 0; i < ctx->particles.size(); ++i) ctx->engine->add_disc(ctx->particles.get(i), s.material.friction);
    ctx->breakage_on = true;
    return ctx;
}

int positive_arg(int argc, char** argv, int k, int fallback)
{
    if (argc <= k) return fallback;
    const int v = std::atoi(argv[k]);
    if (v <= 0) {
        std::fprintf(stderr, "box2d_overhead: argument %d must be a positive integer\n", k);
        std::exit(2);
    }
    return v;
}

} // namespace

int main(int argc, char** argv)
{
    if (argc > 1 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
        std::printf("usage: box2d_overhead [DISCS [STEPS [SETTLE_S]]]   (defaults 6500 1000 0.5)\n");
        return 0;
    }
    const int count = positive_arg(argc, argv, 1, 6500);
    const int steps = positive_arg(argc, argv, 2, 1000);
    const double settle_s = argc > 3 ? std::atof(argv[3]) : 0.5;   // s of simulated time

    const Scenario s = bench_scenario();
    const double dt = s.solver.time_step.seconds;
    GenerateSpec spec;
    spec.count = count;
    spec.radius = 0.003;
    Particles bed = generate_sample(spec, s.container.width, s.container.height, std::uint64_t(s.seed)).discs;

    // settle once, in bare Box2D: the common starting state
    const auto settle_start = Clock::now();
    {
        BareWorld settling(s, bed);
        const long long settle_steps = std::llround(settle_s / dt);
        for (long long k = 0; k < settle_steps; ++k) settling.step(s);
        settling.read(bed);
    }
    const double settle_wall = seconds(settle_start, Clock::now());

    BareWorld bare(s, bed);
    std::unique_ptr<RunContext> ctx = crushbox_context(s, bed);
    for (int k = 0; k < warm_up_steps; ++k) {
        bare.step(s);
        advance_step(*ctx);
    }
    ctx->profile = StageProfile{};

    // timed: alternate chunks, same steps for each
    double bare_s = 0, crushbox_s = 0;
    for (int done = 0; done < steps; done += chunk_steps) {
        const int n = std::min(chunk_steps, steps - done);
        auto t0 = Clock::now();
        for (int k = 0; k < n; ++k) bare.step(s);
        auto t1 = Clock::now();
        for (int k = 0; k < n; ++k) advance_step(*ctx);
        auto t2 = Clock::now();
        bare_s += seconds(t0, t1);
        crushbox_s += seconds(t1, t2);
    }

    // same simulation: the discs end where bare Box2D put them (nothing crushed, same calls in the same order)
    Particles bare_end = bed;
    bare.read(bare_end);
    double max_diff = 0;   // m
    for (std::size_t i = 0; i < bare_end.size(); ++i) {
        const std::int64_t slot = ctx->particles.slot_of(bare_end.id_of(i));
        if (slot < 0) continue;
        max_diff = std::max(max_diff, std::hypot(bare_end.x[i] - ctx->particles.x[slot], bare_end.y[i] - ctx->particles.y[slot]));
    }

    const StageProfile& p = ctx->profile;
    std::printf("box2d_overhead: %d discs of 3 mm in %.2f x %.2f m, dt %g s, %d/%d iterations, continuous off, sleeping off\n",
                count, s.container.width, s.container.height, dt, s.solver.velocity_iterations, s.solver.position_iterations);
    std::printf("settled %.3g s of simulated time in %.1f s of wall time (bare Box2D), then %d untimed steps each\n",
                settle_s, settle_wall, warm_up_steps);
    std::printf("%-26s %10s %12s %12s\n", "", "steps", "wall_s", "ms_per_step");
    std::printf("%-26s %10d %12.3f %12.3f\n", "bare Box2D (b2World)", steps, bare_s, 1e3 * bare_s / steps);
    std::printf("%-26s %10d %12.3f %12.3f\n", "crushbox advance_step", steps, crushbox_s, 1e3 * crushbox_s / steps);
    std::printf("  of which solve (engine step) %.3f s, contact read-out + summary + health %.3f s, breakage %.3f s\n",
                p.solve_s, p.gather_s, p.break_s);
    std::printf("ratio crushbox / bare: %.3f (goal <= 1.10)\n", crushbox_s / bare_s);
    // the overhead split as docs/performance.md gives it, in % of bare Box2D's time
    std::printf("overhead over bare: engine step %.1f %%, contact read-out + summary + health %.1f %%, breakage %.1f %%\n",
                100 * (p.solve_s - bare_s) / bare_s, 100 * p.gather_s / bare_s, 100 * p.break_s / bare_s);
    std::printf("crushed: %lld; largest disc position difference between the two: %.3g m\n", ctx->crushes, max_diff);
    return 0;
}
