#include "preparation.hpp"
#include "constants.hpp"

#include <algorithm>
#include <cmath>

#include "ground_surface.hpp"

namespace crushbox {
namespace {

constexpr double row_interval_s = 1e-2;        // s of preparation between rows (SPEC section 3)
constexpr double wall_thickness_m = 0.02;      // m, thickness of the container's wall boxes

// one preparation.csv row every row_interval_s of simulated time
struct RowClock {
    double next_s = 0;
    void maybe_write(RunContext& ctx, CsvWriter& csv, bool top_wall)
    {
        if (ctx.time_s + 1e-12 < next_s) return;
        next_s += row_interval_s;
        write(ctx, csv, top_wall);
    }
    void write(RunContext& ctx, CsvWriter& csv, bool top_wall)
    {
        const auto& w = ctx.contacts.wall_N;
        CsvWriter::Cell top_y = top_wall ? CsvWriter::Cell(ctx.engine->wall_position(Wall::top).y() - wall_thickness_m / 2)
                                         : CsvWriter::Cell("");
        csv.row({ctx.stage, ctx.time_s, top_y, w[int(Wall::top)], w[int(Wall::bottom)], w[int(Wall::left)],
                 w[int(Wall::right)], ctx.contacts.max_contact_N, kinetic_energy(ctx.particles, ctx.breakage.areal_density),
                 ctx.particles.size()});
    }
};

// the progress line: the stage's quantity (name, unit, printf format) against its target
void show_progress(RunContext& ctx, const char* quantity, const char* unit, const char* format, double done, double target)
{
    const double wall = ctx.wall_s();
    ctx.progress.show(ProgressInfo{ctx.stage, quantity, unit, format, done, target, ctx.particles.size(), ctx.crushes,
                                   ctx.step / std::max(wall, 1e-9), wall, -1},
                      wall);
}

void settle(RunContext& ctx, CsvWriter& csv, RowClock& rows)
{
    const SettleSettings& s = ctx.scenario.preparation.settle;
    ctx.stage = "settle";
    const double end_s = ctx.time_s + s.max_time;
    // discs placed at rest are "slow" before they fall: judge speed only after the highest could land
    const double g = std::hypot(ctx.scenario.gravity[0], ctx.scenario.gravity[1]);
    const double drop_s = g > 0 ? std::sqrt(2 * ground_surface(ctx.particles, 0, ctx.scenario.container.width) / g) : 0;
    const double judge_from_s = ctx.time_s + drop_s;
    while (ctx.time_s < end_s) {
        advance_step(ctx);
        rows.maybe_write(ctx, csv, false);
        show_progress(ctx, "t", "s", "%.2f", ctx.time_s - (end_s - s.max_time), s.max_time);
        if (ctx.time_s >= judge_from_s && max_speed(ctx.particles) < s.speed_tolerance) break;
    }
}

void compact(RunContext& ctx, CsvWriter& csv, RowClock& rows)
{
    const CompactSettings& c = ctx.scenario.preparation.compact;
    const double width = ctx.scenario.container.width;
    const double dt = ctx.engine->settings().time_step;
    const double largest_radius =
        ctx.particles.size() ? *std::max_element(ctx.particles.radius.begin(), ctx.particles.radius.end()) : 0;
    const double target_N = c.force_fraction * crushing_force(largest_radius, ctx.breakage.strength);

    // the top wall starts one radius above the highest disc
    const double surface = ground_surface(ctx.particles, 0, width);
    double bottom_face = surface + largest_radius;
    ctx.engine->add_wall(Wall::top, Eigen::Vector2d(-wall_thickness_m, bottom_face),
                         Eigen::Vector2d(width + wall_thickness_m, bottom_face + wall_thickness_m),
                         container_material(ctx.scenario.container), true);
    if (c.frictionless) ctx.engine->set_frictionless(true);

    // load: down until the largest contact force reaches the target
    ctx.stage = "compact";
    while (ctx.contacts.max_contact_N < target_N && bottom_face > 0) {
        bottom_face -= c.wall_speed * dt;
        ctx.engine->move_wall_to(Wall::top, Eigen::Vector2d(width / 2, bottom_face + wall_thickness_m / 2));
        advance_step(ctx);
        rows.maybe_write(ctx, csv, true);
        show_progress(ctx, "force", "N", "%.4g", ctx.contacts.max_contact_N, target_N);
    }

    // unload: up until the wall carries nothing, then remove it; friction comes back before the
    // wall rises (what it locks in stays in the bed) or after it is gone
    const bool restore_before = c.restore_friction == "before_unload";
    if (c.frictionless && restore_before) ctx.engine->set_frictionless(false);
    ctx.stage = "unload";
    do {
        bottom_face += c.wall_speed * dt;
        ctx.engine->move_wall_to(Wall::top, Eigen::Vector2d(width / 2, bottom_face + wall_thickness_m / 2));
        advance_step(ctx);
        rows.maybe_write(ctx, csv, true);
    } while (ctx.contacts.wall_N[int(Wall::top)] > 0);
    // the last row: the forces the unloaded sample leaves on the walls, as the wall goes
    rows.write(ctx, csv, true);
    ctx.engine->remove_wall(Wall::top);
    if (c.frictionless && !restore_before) ctx.engine->set_frictionless(false);
}

} // namespace

double kinetic_energy(const Particles& p, double areal_density)
{
    double e = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double r = p.radius[i];
        const double m = areal_density * disc_area(r);
        e += 0.5 * m * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]) + 0.25 * m * r * r * p.omega[i] * p.omega[i];
    }
    return e;
}

double max_speed(const Particles& p)
{
    double v2 = 0;
    for (std::size_t i = 0; i < p.size(); ++i) v2 = std::max(v2, p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]);
    return std::sqrt(v2);
}

void prepare_sample(RunContext& ctx, CsvWriter& csv)
{
    RowClock rows;
    settle(ctx, csv, rows);
    if (ctx.scenario.preparation.compact.enabled) compact(ctx, csv, rows);
    ctx.progress.finish();
}

// the container: floor and two side walls, boxes outside [0, width] x [0, height]
ContactMaterial container_material(const ContainerSpec& c)
{
    return ContactMaterial(c.friction, c.normal_stiffness, c.shear_stiffness);
}

void add_container(Engine& engine, const ContainerSpec& c)
{
    const double t = wall_thickness_m;
    const ContactMaterial m = container_material(c);
    engine.add_wall(Wall::bottom, {-t, -t}, {c.width + t, 0}, m, false);
    engine.add_wall(Wall::left, {-t, 0}, {0, c.height}, m, false);
    engine.add_wall(Wall::right, {c.width, 0}, {c.width + t, c.height}, m, false);
}

} // namespace crushbox
