// The step pipeline: solve contacts -> gather contact forces -> check health -> break particles.
#include <algorithm>
#include <chrono>

#include "number_format.hpp"
#include "run_context.hpp"

namespace crushbox {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

void log_crushes(RunContext& ctx, const std::vector<CrushEvent>& events)
{
    const std::string pile = ctx.active_pile >= 0 ? ctx.scenario.piles[ctx.active_pile].name : "";
    for (const CrushEvent& e : events) {
        ctx.crush_log.row({ctx.step, pile, ctx.active_depth_m, e.parent_id, e.generation, e.x, e.y, e.radius, e.coordination,
                           e.max_force_N, e.sigma_t_Pa, e.strength_Pa, e.fragments, e.fines_kg});
        ctx.fines_kg += e.fines_kg;
    }
    ctx.crushes += (long long)events.size();
}

} // namespace

void advance_step(RunContext& ctx)
{
    // solve contacts
    auto t = std::chrono::steady_clock::now();
    ctx.engine->step();
    ctx.step += 1;
    ctx.time_s = double(ctx.step) * ctx.engine->settings().time_step;   // no summed rounding
    ctx.profile.solve_s += seconds_since(t);

    // gather contact forces, check health
    t = std::chrono::steady_clock::now();
    ctx.engine->read_discs(ctx.particles);
    const int pile_count = int(ctx.scenario.piles.size());
    summarize_contacts(ctx.engine->contacts(), ctx.particles, pile_count, ctx.contacts);
    check_health(ctx.step, ctx.particles, ctx.contacts, ctx.placed, ctx.health);
    ctx.profile.gather_s += seconds_since(t);

    // break particles
    if (!ctx.breakage_on || ctx.step % ctx.scenario.breakage.every != 0) return;
    t = std::chrono::steady_clock::now();
    const std::vector<CrushEvent> events = break_particles(ctx.particles, *ctx.engine, ctx.contacts, ctx.breakage);
    if (!events.empty()) {
        log_crushes(ctx, events);
        // the per-slot loads of the removed parents are gone: summarize again for what follows
        summarize_contacts(ctx.engine->contacts(), ctx.particles, pile_count, ctx.contacts);
    }
    ctx.profile.break_s += seconds_since(t);
}

int max_generation(const Particles& particles)
{
    int g = 0;
    for (int x : particles.generation) g = std::max(g, x);
    return g;
}

} // namespace crushbox
