#include "run/pile_drive.hpp"

#include <algorithm>
#include <cmath>

#include "model/ground_surface.hpp"
#include "model/input_error.hpp"
#include "model/number_format.hpp"
#include "model/pile_spec.hpp"
#include "run/frame_capture.hpp"
#include "run/physics_parameters.hpp"
#include "run/preparation.hpp"
#include "run/stage_loop.hpp"

namespace crushbox {
namespace {

constexpr double heave_near_widths = 1.0;   // heave is measured from 1 ...
constexpr double heave_far_widths = 3.0;    // ... to 3 pile widths either side of the axis

// mean of the soil's surface either side of the pile, away from its own footprint
double side_surface(const RunContext& ctx, double axis, double width, const std::vector<char>& soil)
{
    const double W = ctx.scenario.container.width;
    double column = 0;
    for (double r : ctx.particles.radius) column = std::max(column, 2 * r);
    if (column <= 0) return 0;
    const double left_lo = std::max(0.0, axis - heave_far_widths * width), left_hi = axis - heave_near_widths * width;
    const double right_lo = axis + heave_near_widths * width, right_hi = std::min(W, axis + heave_far_widths * width);
    double sum = 0;
    int bands = 0;
    if (left_hi - left_lo >= column) sum += mean_surface(ctx.particles, left_lo, left_hi, column, &soil), ++bands;
    if (right_hi - right_lo >= column) sum += mean_surface(ctx.particles, right_lo, right_hi, column, &soil), ++bands;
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
    if (p.shape == PileShape::open) return open_pile(p.width, p.wall_thickness, p.length);
    if (p.shape == PileShape::triangular) return triangular_pile(p.width, p.tip_angle, p.length);
    if (p.shape == PileShape::polygon) {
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
    ctx.engine->add_pile(k, ctx.outlines[k], origin, pile_material(spec));
    ctx.placed.push_back(PlacedPile{spec.name, &ctx.outlines[k], origin, bounds(ctx.outlines[k])});
}

DriveState start_drive(RunContext& ctx, int k)
{
    const PileSpec& spec = ctx.scenario.piles[k];
    const double half = pile_half_width(spec);
    DriveState d;
    d.pile = k;
    // the ground is the soil's surface: a grain in flight above the footprint is not the ground
    // (docs/limitations.md). The pile starts above every disc there all the same, so that it is never
    // placed around a grain, and its depth is negative until it reaches the soil; raised by a whole
    // number of series_every, so that its rows fall at the depths of every other run's rows (gather's
    // depth profiles, docs/sweeps.md)
    const std::vector<char> soil = soil_discs(ctx.particles);
    d.surface = ground_surface(ctx.particles, spec.x - half, spec.x + half, &soil);
    d.side_before = side_surface(ctx, spec.x, 2 * half, soil);
    const double above_soil = ground_surface(ctx.particles, spec.x - half, spec.x + half) - d.surface;
    const double every = ctx.scenario.output.series_every;
    d.tip_start = d.tip = d.surface + spec.start_gap + (above_soil > 0 ? every * std::ceil(above_soil / every) : 0.0);
    d.tip_final = d.surface - spec.depth;
    if (!spec.to_tip_of.empty())
        for (const PileResult& r : ctx.results)
            if (r.name == spec.to_tip_of) d.tip_final = r.tip_elevation_m;
    d.next_row = ctx.scenario.output.series_every;
    d.next_frame_advance = ctx.scenario.output.frames_every;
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
    r.ground_heave_m = side_surface(ctx, spec.x, 2 * pile_half_width(spec), soil_discs(ctx.particles)) - d.side_before;
    double diameters = 0;
    for (double radius : ctx.particles.radius) diameters += 2 * radius;
    r.mean_diameter_m = ctx.particles.size() ? diameters / double(ctx.particles.size()) : 0;
    return r;
}

namespace {

// a pile down at its speed (pile_move_per_step), a series.csv row every series_every, frames at the
// output.frames_at depths; it goes on from every step (the checkpoint step may be its last)
class Drive final : public Stage {
public:
    Drive(RunContext& ctx, DriveState& d, CsvWriter& series)
        : ctx_(ctx), d_(d), series_(series), spec_(ctx.scenario.piles[d.pile]), out_(ctx.scenario.output),
          steps_at_entry_(ctx.step), wall_at_entry_(ctx.wall_s()), particles_at_entry_(double(ctx.particles.size()))
    {
        ctx.active_pile = d.pile;
        ctx.stage = std::string(stage_name(StageKind::drive)) + " " + spec_.name;
    }
    StageKind kind() const override { return StageKind::drive; }
    bool more() const override { return d_.tip > d_.tip_final + 1e-12; }
    void before_step() override
    {
        const double dt = ctx_.engine->settings().time_step;
        const double from = d_.tip;
        d_.tip = std::max(d_.tip - pile_move_per_step(spec_, dt), d_.tip_final);
        d_.row.moved_m += from - d_.tip;
        d_.row.time_s += dt;
        const Eigen::Vector2d origin = pile_origin(ctx_, d_.pile, d_.tip);
        ctx_.engine->move_pile_to(d_.pile, origin);
        ctx_.placed.back().position = origin;
        ctx_.active_depth_m = d_.depth();
    }
    void after_step() override
    {
        const PileForces& f = ctx_.contacts.piles[d_.pile];
        d_.row.add(f);
        d_.recent.emplace_back(d_.advance(), f);
        // the steps of the last final_average of advance: (advance - final_average, advance]
        while (!d_.recent.empty() && d_.recent.front().first <= d_.advance() - out_.final_average + 1e-12) d_.recent.pop_front();
        if (d_.advance() + 1e-12 >= d_.next_row) {
            write_row();
            // the next multiple of series_every past this advance (one row per step at most)
            d_.next_row = out_.series_every * (std::floor(d_.advance() / out_.series_every + 1e-9) + 1);
        }
        // frames at the output.frames_at depths this pile passes, and every output.frames_every of
        // advance (one frame for a step that is both)
        const std::vector<double>& frames_at = out_.frames_at;
        bool saved = false;
        while (d_.next_frame < int(frames_at.size()) && d_.depth() + 1e-12 >= frames_at[d_.next_frame]) {
            save_frame(ctx_);
            ++d_.next_frame;
            saved = true;
        }
        if (out_.frames_every > 0 && d_.advance() + 1e-12 >= d_.next_frame_advance) {
            if (!saved) save_frame(ctx_);
            d_.next_frame_advance = out_.frames_every * (std::floor(d_.advance() / out_.frames_every + 1e-9) + 1);
        }
        show_progress();
    }
    bool finished() const override { return false; }

    // the rows since the last one, averaged
    void write_row()
    {
        const PileForces m = d_.row.mean();
        series_.row({spec_.name, ctx_.step, significant(ctx_.time_s, 10), reported_depth(d_.depth()), d_.tip, m.tip_N, m.outer_shaft_N, m.inner_shaft_N,
                     m.total_N(), ctx_.particles.size(), ctx_.crushes - d_.crushes_before, max_generation(ctx_.particles),
                     ctx_.wall_s(), d_.row.time_s > 0 ? significant(d_.row.moved_m / d_.row.time_s, 10) : 0.0,
                     (long long)ctx_.contacts.deep_overlaps, kinetic_energy(ctx_.particles, ctx_.breakage.areal_density)});
        d_.row = ForceSum{};
        ctx_.diagnostics.close_row();
    }

private:
    void show_progress()
    {
        const double wall = ctx_.wall_s();
        const long long steps = ctx_.step - steps_at_entry_;
        const double rate = steps / std::max(wall - wall_at_entry_, 1e-9);
        particle_steps_ += double(ctx_.particles.size());
        const double dt = ctx_.engine->settings().time_step, move = pile_move_per_step(spec_, dt);
        const double left = time_left(wall - wall_at_entry_, particle_steps_, double(steps), particles_at_entry_,
                                      double(ctx_.particles.size()), (d_.tip - d_.tip_final) / move);
        ctx_.progress.show(ProgressInfo{ctx_.stage, "depth", "m", "%.3f", d_.depth(), d_.surface - d_.tip_final,
                                        ctx_.particles.size(), ctx_.crushes, rate, wall, left, move / dt},
                           wall);
    }

    RunContext& ctx_;
    DriveState& d_;
    CsvWriter& series_;
    const PileSpec& spec_;
    const OutputSpec& out_;
    const long long steps_at_entry_;
    const double wall_at_entry_;
    const double particles_at_entry_;
    double particle_steps_ = 0;   // since entry: what the time left is scaled by
};

} // namespace

void continue_drive(RunContext& ctx, DriveState& d, CsvWriter& series, const std::function<void()>& run_hook)
{
    Drive drive(ctx, d, series);
    run_stage(ctx, drive, run_hook);
    if (d.row.steps) drive.write_row();
    ctx.progress.finish();

    ctx.results.push_back(pile_result(ctx, d));
    ctx.active_pile = -1;
}

} // namespace crushbox
