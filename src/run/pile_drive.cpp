#include "pile_drive.hpp"

#include <algorithm>
#include <cmath>

#include "frame_capture.hpp"
#include "ground_surface.hpp"
#include "input_error.hpp"
#include "number_format.hpp"
#include "scenario_check.hpp"

namespace crushbox {
namespace {

constexpr double heave_near_widths = 1.0;   // heave is measured from 1 ...
constexpr double heave_far_widths = 3.0;    // ... to 3 pile widths either side of the axis

// mean of the surface either side of the pile, away from its own footprint
double side_surface(const RunContext& ctx, double axis, double width)
{
    const double W = ctx.scenario.container.width;
    double column = 0;
    for (double r : ctx.particles.radius) column = std::max(column, 2 * r);
    if (column <= 0) return 0;
    const double left_lo = std::max(0.0, axis - heave_far_widths * width), left_hi = axis - heave_near_widths * width;
    const double right_lo = axis + heave_near_widths * width, right_hi = std::min(W, axis + heave_far_widths * width);
    double sum = 0;
    int bands = 0;
    if (left_hi - left_lo >= column) sum += mean_surface(ctx.particles, left_lo, left_hi, column), ++bands;
    if (right_hi - right_lo >= column) sum += mean_surface(ctx.particles, right_lo, right_hi, column), ++bands;
    return bands ? sum / bands : 0;
}

} // namespace

void ForceSum::add(const PileForces& f)
{
    sum.tip_N += f.tip_N;
    sum.outer_shaft_N += f.outer_shaft_N;
    sum.inner_shaft_N += f.inner_shaft_N;
    ++steps;
}

PileForces ForceSum::mean() const
{
    if (!steps) return {};
    return PileForces{sum.tip_N / steps, sum.outer_shaft_N / steps, sum.inner_shaft_N / steps};
}

PileOutline make_outline(const PileSpec& p)
{
    if (p.shape == "open") return open_pile(p.width, p.wall_thickness, p.length);
    if (p.shape == "triangular") return triangular_pile(p.width, p.tip_angle, p.length);
    if (p.shape == "polygon") {
        return polygon_pile(pile_vertices(p), p.faces.tip, p.faces.inner_shaft);
    }
    return flat_pile(p.width, p.length);
}

// the pile frame's origin sits above the outline's lowest point, which is the tip
static Eigen::Vector2d pile_origin(const RunContext& ctx, int k, double tip)
{
    return Eigen::Vector2d(ctx.scenario.piles[k].x, tip - bounds(ctx.outlines[k]).min_y);
}

void place_pile(RunContext& ctx, int k, double tip)
{
    const PileSpec& spec = ctx.scenario.piles[k];
    const Eigen::Vector2d origin = pile_origin(ctx, k, tip);
    ctx.engine->add_pile(k, ctx.outlines[k], origin, ContactMaterial(spec.friction, spec.normal_stiffness, spec.shear_stiffness));
    ctx.placed.push_back(PlacedPile{spec.name, &ctx.outlines[k], origin, bounds(ctx.outlines[k]), convex_pieces_of(ctx.outlines[k])});
}

DriveState start_drive(RunContext& ctx, int k)
{
    const PileSpec& spec = ctx.scenario.piles[k];
    const double half = pile_half_width(spec);
    DriveState d;
    d.pile = k;
    d.surface = ground_surface(ctx.particles, spec.x - half, spec.x + half);
    d.side_before = side_surface(ctx, spec.x, 2 * half);
    d.tip_start = d.tip = d.surface + spec.start_gap;
    d.tip_final = d.surface - spec.depth;
    if (!spec.to_tip_of.empty())
        for (const PileResult& r : ctx.results)
            if (r.name == spec.to_tip_of) d.tip_final = r.tip_elevation_m;
    d.next_row = ctx.scenario.output.series_every;
    // a kinematic pile passes through the static floor: stop before it would
    if (d.tip_final < 0)
        throw InputError(Problem{ctx.scenario.file, 0, 0, "piles." + std::to_string(k) + (spec.to_tip_of.empty() ? ".depth" : ".to_tip_of"),
                                 "the tip would end " + format_number(-d.tip_final) + " m below the floor (ground at " +
                                     format_number(d.surface) + " m here): a smaller depth" + std::string(spec.to_tip_of.empty() ? "" : " of the pile it follows")});
    d.crushes_before = ctx.crushes;
    d.steps_before = ctx.step;
    d.particles_start = ctx.particles.size();
    place_pile(ctx, k, d.tip);
    return d;
}

PileResult pile_result(const RunContext& ctx, const DriveState& d)
{
    const PileSpec& spec = ctx.scenario.piles[d.pile];
    ForceSum last;
    for (const auto& [a, f] : d.recent) last.add(f);
    PileResult r;
    r.name = spec.name;
    r.final_forces = last.mean();
    r.depth_m = d.depth();
    r.tip_elevation_m = d.tip;
    r.steps = ctx.step - d.steps_before;
    r.particles_start = d.particles_start;
    r.particles_end = ctx.particles.size();
    r.crushed = ctx.crushes - d.crushes_before;
    r.max_generation = max_generation(ctx.particles);
    r.generation_counts.assign(r.max_generation + 1, 0);
    for (int g : ctx.particles.generation) ++r.generation_counts[g];
    r.ground_heave_m = side_surface(ctx, spec.x, 2 * pile_half_width(spec)) - d.side_before;
    return r;
}

void continue_drive(RunContext& ctx, DriveState& d, CsvWriter& series,
                    const std::function<void(const DriveState&)>& after_step)
{
    const int k = d.pile;
    const PileSpec& spec = ctx.scenario.piles[k];
    const OutputSpec& out = ctx.scenario.output;
    ctx.active_pile = k;
    ctx.stage = "drive " + spec.name;

    auto write_row = [&]() {
        const PileForces m = d.row.mean();
        series.row({spec.name, ctx.step, ctx.time_s, d.depth(), d.tip, m.tip_N, m.outer_shaft_N, m.inner_shaft_N,
                    m.total_N(), ctx.particles.size(), ctx.crushes - d.crushes_before, max_generation(ctx.particles),
                    ctx.wall_s()});
        d.row = ForceSum{};
        ctx.diagnostics.close_row();
    };

    // drive, one advance per step, rows every series_every
    const long long steps_at_entry = ctx.step;
    const double wall_at_entry = ctx.wall_s();
    const double particles_at_entry = double(ctx.particles.size());
    double particle_steps = 0;   // since entry: what the time left is scaled by
    while (d.tip > d.tip_final + 1e-12) {
        d.tip = std::max(d.tip - spec.advance_per_step, d.tip_final);
        const Eigen::Vector2d origin = pile_origin(ctx, k, d.tip);
        ctx.engine->move_pile_to(k, origin);
        ctx.placed.back().position = origin;
        ctx.active_depth_m = d.depth();
        advance_step(ctx);

        const PileForces& f = ctx.contacts.piles[k];
        d.row.add(f);
        d.recent.emplace_back(d.advance(), f);
        // the steps of the last final_average of advance: (advance - final_average, advance]
        while (!d.recent.empty() && d.recent.front().first <= d.advance() - out.final_average + 1e-12) d.recent.pop_front();
        if (d.advance() + 1e-12 >= d.next_row) {
            write_row();
            // the next multiple of series_every past this advance (one row per step at most)
            d.next_row = out.series_every * (std::floor(d.advance() / out.series_every + 1e-9) + 1);
        }
        // frames at the output.frames_at depths this pile passes
        const std::vector<double>& frames_at = out.frames_at;
        while (d.next_frame < int(frames_at.size()) && d.depth() + 1e-12 >= frames_at[d.next_frame]) {
            save_frame(ctx);
            ++d.next_frame;
        }
        if (after_step) after_step(d);

        const double wall = ctx.wall_s();
        const long long steps = ctx.step - steps_at_entry;
        const double rate = steps / std::max(wall - wall_at_entry, 1e-9);
        particle_steps += double(ctx.particles.size());
        const double left = time_left(wall - wall_at_entry, particle_steps, double(steps), particles_at_entry,
                                      double(ctx.particles.size()), (d.tip - d.tip_final) / spec.advance_per_step);
        ctx.progress.show(ProgressInfo{ctx.stage, "depth", "m", "%.3f", d.depth(), d.surface - d.tip_final,
                                       ctx.particles.size(), ctx.crushes, rate, wall, left},
                          wall);
    }
    if (d.row.steps) write_row();
    ctx.progress.finish();

    ctx.results.push_back(pile_result(ctx, d));
    ctx.active_pile = -1;
}

} // namespace crushbox
