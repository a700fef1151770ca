#include "pile_drive.hpp"

#include <algorithm>
#include <deque>

#include "ground_surface.hpp"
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

// forces summed over steps, for the series rows and the final average
struct ForceSum {
    PileForces sum;
    long long steps = 0;
    void add(const PileForces& f)
    {
        sum.tip_N += f.tip_N;
        sum.outer_shaft_N += f.outer_shaft_N;
        sum.inner_shaft_N += f.inner_shaft_N;
        ++steps;
    }
    PileForces mean() const
    {
        if (!steps) return {};
        return PileForces{sum.tip_N / steps, sum.outer_shaft_N / steps, sum.inner_shaft_N / steps};
    }
};

} // namespace

PileOutline make_outline(const PileSpec& p)
{
    if (p.shape == "open") return open_pile(p.width, p.wall_thickness, p.length);
    if (p.shape == "triangular") return triangular_pile(p.width, p.tip_angle, p.length);
    if (p.shape == "polygon") {
        std::vector<Eigen::Vector2d> v;
        for (const auto& xy : p.vertices) v.emplace_back(xy[0], xy[1]);
        return polygon_pile(v, p.faces.tip, p.faces.inner_shaft);
    }
    return flat_pile(p.width, p.length);
}

void drive_pile(RunContext& ctx, int k, CsvWriter& series)
{
    const PileSpec& spec = ctx.scenario.piles[k];
    const PileOutline& outline = ctx.outlines[k];
    const Bounds b = bounds(outline);
    const double half = pile_half_width(spec);
    const double width = 2 * half;

    // start: tip start_gap above the local ground surface at the axis
    const double surface = ground_surface(ctx.particles, spec.x - half, spec.x + half);
    const double side_before = side_surface(ctx, spec.x, width);
    const double tip_start = surface + spec.start_gap;
    double tip_final = surface - spec.depth;
    if (!spec.to_tip_of.empty())
        for (const PileResult& r : ctx.results)
            if (r.name == spec.to_tip_of) tip_final = r.tip_elevation_m;

    double tip = tip_start;
    const Eigen::Vector2d origin_offset(0, -b.min_y);   // the frame's origin above the lowest point
    ctx.engine->add_pile(k, outline, Eigen::Vector2d(spec.x, tip) + origin_offset, spec.friction);
    ctx.placed.push_back(PlacedPile{spec.name, &outline, Eigen::Vector2d(spec.x, tip) + origin_offset, b});

    PileResult result;
    result.name = spec.name;
    result.particles_start = ctx.particles.size();
    const long long crushes_before = ctx.crushes;
    const long long steps_before = ctx.step;
    ctx.active_pile = k;
    ctx.stage = "drive " + spec.name;

    // drive, one advance per step, rows every series_every
    ForceSum row;
    std::deque<std::pair<double, PileForces>> recent;   // (advance m, forces) within final_average
    double next_row = spec.advance_per_step > 0 ? ctx.scenario.output.series_every : 0;
    const double total = tip_start - tip_final;
    auto write_row = [&]() {
        const PileForces m = row.mean();
        series.row({spec.name, ctx.step, ctx.time_s, surface - tip, tip, m.tip_N, m.outer_shaft_N, m.inner_shaft_N,
                    m.total_N(), ctx.particles.size(), ctx.crushes - crushes_before, max_generation(ctx.particles),
                    ctx.wall_s()});
        row = ForceSum{};
    };
    while (tip > tip_final + 1e-12) {
        tip = std::max(tip - spec.advance_per_step, tip_final);
        const Eigen::Vector2d position = Eigen::Vector2d(spec.x, tip) + origin_offset;
        ctx.engine->move_pile_to(k, position);
        ctx.placed.back().position = position;
        ctx.active_depth_m = surface - tip;
        advance_step(ctx);

        const PileForces& f = ctx.contacts.piles[k];
        row.add(f);
        const double advance = tip_start - tip;
        recent.emplace_back(advance, f);
        while (!recent.empty() && recent.front().first < advance - ctx.scenario.output.final_average - 1e-12)
            recent.pop_front();
        if (advance + 1e-12 >= next_row) {
            write_row();
            next_row += ctx.scenario.output.series_every;
        }
        const double wall = ctx.wall_s();
        const double rate = (ctx.step - steps_before) / std::max(wall, 1e-9);
        const double left = (total - advance) / spec.advance_per_step;
        ctx.progress.show(ProgressInfo{ctx.stage, surface - tip, surface - tip_final, ctx.particles.size(), ctx.crushes,
                                       ctx.step / std::max(wall, 1e-9), wall, rate > 0 ? left / rate : -1},
                          wall);
    }
    if (row.steps) write_row();
    ctx.progress.finish();

    // what the summary reports
    ForceSum last;
    for (const auto& [a, f] : recent) last.add(f);
    result.final_forces = last.mean();
    result.depth_m = surface - tip;
    result.tip_elevation_m = tip;
    result.steps = ctx.step - steps_before;
    result.particles_end = ctx.particles.size();
    result.crushed = ctx.crushes - crushes_before;
    result.max_generation = max_generation(ctx.particles);
    result.generation_counts.assign(result.max_generation + 1, 0);
    for (int g : ctx.particles.generation) ++result.generation_counts[g];
    result.ground_heave_m = side_surface(ctx, spec.x, width) - side_before;
    ctx.results.push_back(result);
    ctx.active_pile = -1;
}

} // namespace crushbox
