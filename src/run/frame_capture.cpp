#include "run/frame_capture.hpp"

#include <cstdio>
#include <filesystem>

#include "cairo/cairo_pictures.hpp"
#include "files/pvd_file.hpp"
#include "files/vtp_writer.hpp"
#include "model/number_format.hpp"
#include "model/pile_spec.hpp"

namespace crushbox {

Frame capture_frame(const RunContext& ctx, int index)
{
    const Particles& p = ctx.particles;
    Frame f;
    f.index = index;
    // the pile being driven, or at the end the last one driven
    if (ctx.active_pile >= 0) {
        f.depth_m = reported_depth(ctx.active_depth_m);
        f.pile = ctx.scenario.piles[ctx.active_pile].name;
    } else if (!ctx.results.empty()) {
        f.depth_m = ctx.results.back().depth_m;
        f.pile = ctx.results.back().name;
    }
    f.time_s = ctx.time_s;
    f.container_width = ctx.scenario.container.width;
    f.container_height = ctx.scenario.container.height;

    // discs, with the largest normal force of their last step
    const bool loads_current = ctx.contacts.load.size() == p.size();
    for (std::size_t i = 0; i < p.size(); ++i)
        f.discs.push_back(FrameDisc{p.id_of(i), p.x[i], p.y[i], p.radius[i], p.generation[i], p.vx[i], p.vy[i],
                                    loads_current ? ctx.contacts.load[i].p1 : 0.0});

    // force chains: centre to centre between discs, centre to contact point against a wall or pile
    auto centre = [&](std::int64_t id, Eigen::Vector2d& c) {
        const std::int64_t slot = p.slot_of(id);
        if (slot < 0) return false;
        c = Eigen::Vector2d(p.x[slot], p.y[slot]);
        return true;
    };
    for (const ContactForce& c : ctx.engine->contacts()) {
        if (!(c.normal_N > 0)) continue;
        FrameContact fc;
        fc.normal_N = c.normal_N;
        const bool a_disc = c.a.kind == BodyKind::disc, b_disc = c.b.kind == BodyKind::disc;
        if (a_disc && b_disc) {
            if (!centre(c.a.index, fc.a) || !centre(c.b.index, fc.b)) continue;
        } else if (a_disc || b_disc) {
            if (!centre(a_disc ? c.a.index : c.b.index, fc.a)) continue;
            fc.b = c.point;
        } else {
            continue;
        }
        f.contacts.push_back(fc);
    }

    // the container and the piles placed so far
    const double w = f.container_width, h = f.container_height;
    f.lines.push_back(FramePolyline{"container", {{0, h}, {0, 0}, {w, 0}, {w, h}}});
    for (const PlacedPile& pile : ctx.placed) {
        for (const auto& loop : pile.outline->loops) {
            FramePolyline line{pile.name, {}};
            for (const Eigen::Vector2d& v : loop) line.points.push_back(v + pile.position);
            line.points.push_back(loop.front() + pile.position);
            f.lines.push_back(line);
        }
        f.pile_axes.push_back(pile.position.x());
    }
    return f;
}

bool frame_saved_at_end(const RunContext& ctx)
{
    if (ctx.results.empty()) return false;
    if (ctx.frame_step == ctx.step) return true;   // the last step saved one (frames_at or frames_every)
    const PileResult& last = ctx.results.back();
    double advance = 0;   // m, the last pile's move in its last step
    for (const PileSpec& p : ctx.scenario.piles)
        if (p.name == last.name) advance = pile_move_per_step(p, ctx.engine->settings().time_step);
    // the drive saves the frame of depth f at the first step whose depth + 1e-12 >= f (pile_drive.cpp)
    for (double f : ctx.scenario.output.frames_at)
        if (f > last.depth_m - advance + 1e-12 && f <= last.depth_m + 1e-12) return true;
    return false;
}

void save_frame(RunContext& ctx)
{
    const OutputSpec& out = ctx.scenario.output;
    if (!out.vtk && !out.images) return;
    const int index = ctx.frames_written++;
    ctx.frame_step = ctx.step;
    const Frame frame = capture_frame(ctx, index);
    std::filesystem::create_directories(ctx.out_dir + "/frames");
    if (out.vtk) {
        char name[32];
        std::snprintf(name, sizeof name, "/frames/%04d.vtp", index);
        write_vtp(ctx.out_dir + name, frame);
        // ParaView's time series of the frames, in frames/ and (the same) at the run's top
        add_to_pvd(ctx.out_dir + "/frames/frames.pvd", index, frame.time_s, "");
        add_to_pvd(ctx.out_dir + "/frames.pvd", index, frame.time_s, "frames/");
    }
    if (out.images) draw_snapshots(frame, ctx.out_dir, index);
}

} // namespace crushbox
