#include "preparation.hpp"
#include "constants.hpp"

#include <algorithm>
#include <cmath>

#include "ground_surface.hpp"

namespace crushbox {
namespace {

constexpr double row_interval_s = 1e-2;        // s of preparation between rows (SPEC section 3)
constexpr double wall_thickness_m = 0.02;      // m, thickness of the container's wall boxes

void write_row(RunContext& ctx, CsvWriter& csv, bool top_wall)
{
    const auto& w = ctx.contacts.wall_N;
    CsvWriter::Cell top_y = top_wall ? CsvWriter::Cell(ctx.engine->wall_position(Wall::top).y() - wall_thickness_m / 2)
                                     : CsvWriter::Cell("");
    csv.row({ctx.stage, ctx.time_s, top_y, w[int(Wall::top)], w[int(Wall::bottom)], w[int(Wall::left)],
             w[int(Wall::right)], ctx.contacts.max_contact_N, kinetic_energy(ctx.particles, ctx.breakage.areal_density),
             ctx.particles.size()});
}

// one preparation.csv row every row_interval_s of simulated time
void maybe_write_row(RunContext& ctx, CsvWriter& csv, PreparationState& st, bool top_wall)
{
    if (ctx.time_s + 1e-12 < st.next_row_s) return;
    st.next_row_s += row_interval_s;
    write_row(ctx, csv, top_wall);
}

// the progress line: the stage's quantity (name, unit, printf format) against its target
void show_progress(RunContext& ctx, const char* quantity, const char* unit, const char* format, double done, double target)
{
    const double wall = ctx.wall_s();
    ctx.progress.show(ProgressInfo{ctx.stage, quantity, unit, format, done, target, ctx.particles.size(), ctx.crushes,
                                   ctx.step / std::max(wall, 1e-9), wall, -1},
                      wall);
}

void start_settle(RunContext& ctx, PreparationState& st)
{
    // discs placed at rest are "slow" before they fall: judge speed only after the highest could land
    const double g = std::hypot(ctx.scenario.gravity[0], ctx.scenario.gravity[1]);
    const double drop_s = g > 0 ? std::sqrt(2 * ground_surface(ctx.particles, 0, ctx.scenario.container.width) / g) : 0;
    st.settle_end_s = ctx.time_s + ctx.scenario.preparation.settle.max_time;
    st.judge_from_s = ctx.time_s + drop_s;
    st.stage = "settle";
}

void settle(RunContext& ctx, CsvWriter& csv, PreparationState& st, const std::function<void()>& after_step)
{
    ctx.stage = "settle";
    while (ctx.time_s < st.settle_end_s) {
        advance_step(ctx);
        maybe_write_row(ctx, csv, st, false);
        const double max_time = ctx.scenario.preparation.settle.max_time;
        show_progress(ctx, "t", "s", "%.2f", ctx.time_s - (st.settle_end_s - max_time), max_time);
        if (ctx.time_s >= st.judge_from_s && max_speed(ctx.particles) < ctx.scenario.preparation.settle.speed_tolerance) break;
        if (ctx.time_s < st.settle_end_s) after_step();
    }
}

// the top wall starts one radius above the highest disc; friction goes for the compaction
void start_compact(RunContext& ctx, PreparationState& st)
{
    const CompactSettings& c = ctx.scenario.preparation.compact;
    const double largest_radius =
        ctx.particles.size() ? *std::max_element(ctx.particles.radius.begin(), ctx.particles.radius.end()) : 0;
    st.target_N = c.force_fraction * crushing_force(largest_radius, ctx.breakage.strength);
    st.top_wall_face_m = ground_surface(ctx.particles, 0, ctx.scenario.container.width) + largest_radius;
    add_top_wall(ctx, st.top_wall_face_m);
    if (c.frictionless) ctx.engine->set_frictionless(true), st.frictionless = true;
    st.stage = "compact";
}

// load: down until the largest contact force reaches the target
void compact(RunContext& ctx, CsvWriter& csv, PreparationState& st, const std::function<void()>& after_step)
{
    const CompactSettings& c = ctx.scenario.preparation.compact;
    const double width = ctx.scenario.container.width;
    const double dt = ctx.engine->settings().time_step;
    ctx.stage = "compact";
    auto loading = [&] { return ctx.contacts.max_contact_N < st.target_N && st.top_wall_face_m > 0; };
    while (loading()) {
        st.top_wall_face_m -= c.wall_speed * dt;
        ctx.engine->move_wall_to(Wall::top, Eigen::Vector2d(width / 2, st.top_wall_face_m + wall_thickness_m / 2));
        advance_step(ctx);
        maybe_write_row(ctx, csv, st, true);
        show_progress(ctx, "force", "N", "%.4g", ctx.contacts.max_contact_N, st.target_N);
        if (loading()) after_step();
    }
    // friction comes back before the wall rises (what it locks in stays in the bed) or after it is gone
    if (c.frictionless && c.restore_friction == "before_unload") ctx.engine->set_frictionless(false), st.frictionless = false;
    st.stage = "unload";
}

// unload: up until the wall carries nothing, then remove it
void unload(RunContext& ctx, CsvWriter& csv, PreparationState& st, const std::function<void()>& after_step)
{
    const CompactSettings& c = ctx.scenario.preparation.compact;
    const double width = ctx.scenario.container.width;
    const double dt = ctx.engine->settings().time_step;
    ctx.stage = "unload";
    for (;;) {
        st.top_wall_face_m += c.wall_speed * dt;
        ctx.engine->move_wall_to(Wall::top, Eigen::Vector2d(width / 2, st.top_wall_face_m + wall_thickness_m / 2));
        advance_step(ctx);
        maybe_write_row(ctx, csv, st, true);
        if (!(ctx.contacts.wall_N[int(Wall::top)] > 0)) break;
        after_step();
    }
    // the last row: the forces the unloaded sample leaves on the walls, as the wall goes
    write_row(ctx, csv, true);
    ctx.engine->remove_wall(Wall::top);
    if (st.frictionless) ctx.engine->set_frictionless(false), st.frictionless = false;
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

// each stage from where `st` stands: a resumed run enters the stage its checkpoint was made in
void prepare_sample(RunContext& ctx, CsvWriter& csv, PreparationState& st, const std::function<void()>& after_step)
{
    if (st.stage == "start") start_settle(ctx, st);
    if (st.stage == "settle") {
        settle(ctx, csv, st, after_step);
        if (ctx.scenario.preparation.compact.enabled) start_compact(ctx, st);
        else st.stage = "done";
    }
    if (st.stage == "compact") compact(ctx, csv, st, after_step);
    if (st.stage == "unload") unload(ctx, csv, st, after_step);
    st.stage = "done";
    ctx.progress.finish();
}

void add_top_wall(RunContext& ctx, double face_m)
{
    const double width = ctx.scenario.container.width;
    ctx.engine->add_wall(Wall::top, Eigen::Vector2d(-wall_thickness_m, face_m),
                         Eigen::Vector2d(width + wall_thickness_m, face_m + wall_thickness_m),
                         container_material(ctx.scenario.container), true);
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
