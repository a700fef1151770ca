#include "run/run_state.hpp"
#include "run/time_step_choice.hpp"

#include <filesystem>

#include "box2d/engines.hpp"
#include "files/atomic_file.hpp"
#include "run/physics_parameters.hpp"
#include "run/run.hpp"
#include "run/run_start.hpp"
#include "run/stop_signal.hpp"

namespace crushbox {
namespace {

// the size of an output file; a missing file means the folder was removed under the run
std::uintmax_t size_of(const std::string& path)
{
    std::error_code ec;
    const std::uintmax_t n = std::filesystem::file_size(path, ec);
    if (ec) throw WriteError("cannot write " + path + ": the output folder or the file was removed during the run");
    return n;
}

} // namespace

Checkpoint capture_run_state(const RunContext& ctx, const PreparationState& preparation, const DriveState& drive,
                             std::uint64_t scenario_fingerprint)
{
    Checkpoint c;
    c.scenario_fingerprint = scenario_fingerprint;
    c.step = ctx.step;
    c.time_s = ctx.time_s;
    c.crushes = ctx.crushes;
    c.fines_kg = ctx.fines_kg;
    c.escaped = ctx.escaped;
    c.escaped_kg = ctx.escaped_kg;
    c.wall_s = ctx.wall_s();
    c.frames_written = ctx.frames_written;
    c.diagnostics = ctx.diagnostics;
    c.profile = ctx.profile;
    c.series_bytes = size_of(ctx.out_dir + "/series.csv");
    c.crush_bytes = size_of(ctx.out_dir + "/crush_events.csv");
    c.preparation_bytes = size_of(ctx.out_dir + "/preparation.csv");
    c.preparation = preparation;
    // what the preparation's loops test after this step
    c.preparation.max_contact_N = ctx.contacts.max_contact_N;
    c.preparation.top_wall_N = ctx.contacts.wall_N[int(Wall::top)];
    c.results = ctx.results;
    c.drive = drive;
    c.springs = ctx.engine->shear_springs();
    c.loads = ctx.engine->contact_loads();
    c.particles = ctx.particles;
    return c;
}

void rebuild_engine(RunContext& ctx, const Checkpoint& c)
{
    const auto started = std::chrono::steady_clock::now();
    const Scenario& s = ctx.scenario;
    // time_step: auto is a function of the discs present, so the rebuilt engine takes the step in force
    ctx.engine = make_engine(engine_settings(s, choose_time_step(s, c.particles).seconds));
    add_container(*ctx.engine, s.container);
    const PrepStage stage = c.preparation.stage;
    if (stage == PrepStage::compact || stage == PrepStage::unload) add_top_wall(ctx, c.preparation.top_wall_face_m);
    if (c.preparation.frictionless) ctx.engine->set_frictionless(true);
    const ContactMaterial material = disc_material(s);
    for (std::size_t i = 0; i < ctx.particles.size(); ++i) ctx.engine->add_disc(ctx.particles.get(i), material);
    ctx.placed.clear();
    for (int k = 0; k < int(ctx.results.size()); ++k) place_pile(ctx, k, ctx.results[k].tip_elevation_m);
    if (stage == PrepStage::done && c.drive.pile >= 0) place_pile(ctx, c.drive.pile, c.drive.tip);
    ctx.engine->set_shear_springs(c.springs);
    ctx.engine->set_contact_loads(c.loads);
    ctx.profile.rebuild_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
}

void restore_run_state(RunContext& ctx, const Checkpoint& c)
{
    ctx.step = c.step;
    ctx.time_s = c.time_s;
    ctx.crushes = c.crushes;
    ctx.fines_kg = c.fines_kg;
    ctx.escaped = c.escaped;
    ctx.escaped_kg = c.escaped_kg;
    ctx.frames_written = c.frames_written;
    ctx.diagnostics = c.diagnostics;
    ctx.profile = c.profile;
    ctx.started -= std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(c.wall_s));
    ctx.results = c.results;
    ctx.particles = c.particles;
    ctx.contacts.max_contact_N = c.preparation.max_contact_N;
    ctx.contacts.wall_N[int(Wall::top)] = c.preparation.top_wall_N;
    rebuild_engine(ctx, c);
}

CheckpointHook::CheckpointHook(RunContext& ctx, const PreparationState& preparation, const DriveState& drive,
                               std::uint64_t scenario_fingerprint, std::unique_ptr<Checkpoint> last)
    : ctx_(ctx), preparation_(preparation), drive_(drive), scenario_fingerprint_(scenario_fingerprint),
      last_(std::move(last)), last_written_s_(ctx.wall_s())
{
}

void CheckpointHook::operator()()
{
    const long long grid = ctx_.scenario.output.checkpoint_steps;
    if (const int signal = stop_signal()) {
        if (!last_)
            throw Stopped(signal, "stopped at step " + std::to_string(ctx_.step) +
                                      (grid == 0 ? " (output.checkpoint_steps 0: no checkpoints)"
                                                 : ", before the first checkpoint step") + ": nothing to resume");
        write_checkpoint(ctx_.out_dir, *last_);
        throw Stopped(signal, "stopped at step " + std::to_string(ctx_.step) + "; --resume goes on from " +
                                  resume_point(ctx_.scenario, *last_));
    }
    if (grid == 0 || ctx_.step % grid != 0) return;
    auto c = std::make_unique<Checkpoint>(capture_run_state(ctx_, preparation_, drive_, scenario_fingerprint_));
    if (ctx_.wall_s() - last_written_s_ >= ctx_.scenario.output.checkpoint_every) {
        write_checkpoint(ctx_.out_dir, *c);
        last_written_s_ = ctx_.wall_s();
    }
    // box2d: thrown away and built anew, as a resumed run builds it; soft: its state is the capture's
    if (!ctx_.engine->state_exported()) rebuild_engine(ctx_, *c);
    last_ = std::move(c);
}

} // namespace crushbox
