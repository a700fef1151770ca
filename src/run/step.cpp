// The step pipeline: solve contacts -> gather contact forces -> crush discs pressed into piles -> remove
// discs thrown out of the box -> check health -> break particles.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "model/constants.hpp"
#include "model/number_format.hpp"
#include "physics/escapes.hpp"
#include "physics/pile_crushing.hpp"
#include "run/physics_parameters.hpp"
#include "run/run_context.hpp"
#include "run/time_step_choice.hpp"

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
        ctx.crush_log.row({ctx.step, pile, reported_depth(ctx.active_depth_m), e.parent_id, e.generation, e.x, e.y, e.radius, e.coordination,
                           e.max_force_N, e.sigma_t_Pa, e.strength_Pa, e.fragments, e.fines_kg,
                           std::string(e.into_pile ? "pile" : "brazilian")});
        ctx.fines_kg += e.fines_kg;
    }
    ctx.crushes += (long long)events.size();
}

// a disc thrown over a side wall's top is removed and counted (escapes.hpp); each is named on stderr
void log_escapes(RunContext& ctx, const std::vector<Escape>& gone)
{
    for (const Escape& e : gone) {
        ctx.escaped += 1;
        ctx.escaped_kg += e.mass_kg;
        const Disc& d = e.disc;
        ctx.warn("container.height",
                 "step " + std::to_string(ctx.step) + ": disc " + std::to_string(d.id) + " (radius " + format_number(d.radius) +
                     " m, generation " + std::to_string(d.generation) + ") went over the top of a side wall (centre at " +
                     format_number(d.x) + ", " + format_number(d.y) + " m, moving at " + format_number(d.vx) + ", " +
                     format_number(d.vy) + " m/s) and was removed (summary.yaml escaped_discs; docs/health.md)");
    }
}

// the deepest overlap, and while a pile is driven the container's vertical force balance:
// walls carry the discs' weight plus what the piles push down (quasi-static; force_balance_error_mean in docs/output-files.md)
void record_diagnostics(RunContext& ctx)
{
    RunDiagnostics& d = ctx.diagnostics;
    d.max_overlap_fraction = std::max(d.max_overlap_fraction, ctx.contacts.max_overlap_fraction);
    d.max_deep_overlaps = std::max(d.max_deep_overlaps, (long long)ctx.contacts.deep_overlaps);
    if (ctx.active_pile < 0) return;
    // the weight changes only when discs break
    if (d.weight_particles != ctx.particles.size() || d.weight_crushes != ctx.crushes) {
        const Particles& p = ctx.particles;
        double area = 0;
        for (std::size_t i = 0; i < p.size(); ++i) area += p.radius[i] * p.radius[i];
        const double g = std::hypot(ctx.scenario.gravity[0], ctx.scenario.gravity[1]);
        d.weight_N = ctx.breakage.areal_density * pi * area * g;
        d.weight_particles = p.size();
        d.weight_crushes = ctx.crushes;
    }
    const double weight = d.weight_N;
    double piles = 0;
    for (const PileForces& f : ctx.contacts.piles) piles += f.total_N();
    d.add_step(ctx.contacts.container_down_N, weight, piles);
}

// the per-slot loads of removed discs are gone: summarize again for what follows, but keep the step's
// forces (a removed disc's contacts pushed on walls and piles)
void summarize_after_removal(RunContext& ctx, int pile_count)
{
    StepForces step_forces = std::move(static_cast<StepForces&>(ctx.contacts));
    ctx.engine->summarize(ctx.particles, pile_count, ctx.contacts);
    static_cast<StepForces&>(ctx.contacts) = std::move(step_forces);
}

} // namespace

void RunContext::warn(const std::string& key_path, const std::string& text) const
{
    if (quiet) return;
    if (warn_sink) warn_sink(key_path, text);
    else std::fprintf(stderr, "crushbox: warning: %s: %s: %s\n", scenario.file.c_str(), key_path.c_str(), text.c_str());
}

void RunDiagnostics::add_step(double walls_down_N, double weight_N, double piles_N)
{
    window_walls_N += walls_down_N;
    window_load_N += weight_N + piles_N;
}

void RunDiagnostics::close_row()
{
    if (window_load_N > 0) {
        const double error = std::abs(window_walls_N - window_load_N) / window_load_N;
        balance_error_sum += error;
        balance_error_max = std::max(balance_error_max, error);
        ++balance_rows;
    }
    window_walls_N = window_load_N = 0;
}

void advance_step(RunContext& ctx)
{
    // solve contacts, under the local damping of the stage: the preparation's or the drives'
    auto t = std::chrono::steady_clock::now();
    const double damping = ctx.active_pile >= 0 ? ctx.scenario.solver.damping : ctx.scenario.preparation.damping;
    if (damping != ctx.engine->settings().damping) ctx.engine->set_local_damping(damping);
    ctx.engine->step();
    ctx.step += 1;
    ctx.profile.threaded_steps += ctx.engine->last_step_threaded();
    ctx.time_s += ctx.engine->settings().time_step;
    ctx.profile.solve_s += seconds_since(t);

    // gather contact forces, check health
    t = std::chrono::steady_clock::now();
    ctx.engine->read_discs(ctx.particles);
    const int pile_count = int(ctx.scenario.piles.size());
    ctx.engine->summarize(ctx.particles, pile_count, ctx.contacts);
    // a disc pressed whole into a pile beyond its strength is crushed to fines there (pile_crushing.hpp)
    if (ctx.breakage_on) {
        const std::vector<CrushEvent> pressed = crush_into_piles(ctx.particles, *ctx.engine, ctx.contacts, ctx.placed, ctx.breakage);
        if (!pressed.empty()) {
            log_crushes(ctx, pressed);
            summarize_after_removal(ctx, pile_count);
        }
    }
    const std::vector<Escape> gone = remove_escaped(ctx.particles, *ctx.engine, ctx.health.container_width,
                                                    ctx.health.container_height, ctx.breakage.areal_density);
    if (!gone.empty()) {
        log_escapes(ctx, gone);
        summarize_after_removal(ctx, pile_count);
    }
    // the step's diagnostics first, so that a step the health check stops counts in summary.yaml
    record_diagnostics(ctx);
    check_health(ctx.step, ctx.particles, ctx.contacts, ctx.placed, ctx.health);
    if (const EnergyBalance* energy = ctx.engine->energy()) check_energy(ctx.step, *energy, ctx.health);
    ctx.profile.gather_s += seconds_since(t);

    // break particles
    if (!ctx.breakage_on || ctx.step % ctx.scenario.breakage.every != 0) return;
    t = std::chrono::steady_clock::now();
    const std::vector<CrushEvent> events = break_particles(ctx.particles, *ctx.engine, ctx.contacts, ctx.placed, ctx.breakage);
    if (!events.empty()) {
        log_crushes(ctx, events);
        summarize_after_removal(ctx, pile_count);
        // time_step: auto follows the smallest disc
        if (ctx.scenario.solver.time_step.automatic) {
            const TimeStepChoice c = choose_time_step(ctx.scenario, ctx.particles);
            if (c.seconds != ctx.engine->settings().time_step) ctx.engine->set_time_step(c.seconds);
            use_time_step(ctx.health, c);
        }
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
