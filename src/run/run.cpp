#include "run/run.hpp"

#include <filesystem>
#include <memory>

#include "box2d/engines.hpp"
#include "cairo/cairo_pictures.hpp"
#include "files/bed_file.hpp"
#include "files/output_columns.hpp"
#include "model/input_error.hpp"
#include "model/pile_spec.hpp"
#include "run/checkpoint.hpp"
#include "run/frame_capture.hpp"
#include "run/physics_parameters.hpp"
#include "run/pile_drive.hpp"
#include "run/preparation.hpp"
#include "run/run_context.hpp"
#include "run/run_start.hpp"
#include "run/run_state.hpp"
#include "run/run_summary.hpp"
#include "run/time_step_choice.hpp"

namespace crushbox {

namespace fs = std::filesystem;

namespace {

void write_particles_final(RunContext& ctx)
{
    if (ctx.contacts.load.size() != ctx.particles.size())
        ctx.engine->summarize(ctx.particles, int(ctx.scenario.piles.size()), ctx.contacts);
    CsvWriter csv(ctx.out_dir + "/particles_final.csv", csv_columns("particles_final.csv"));
    const Particles& p = ctx.particles;
    for (std::size_t i = 0; i < p.size(); ++i)
        csv.row({p.id_of(i), p.x[i], p.y[i], p.radius[i], p.generation[i], p.vx[i], p.vy[i], p.omega[i],
                 ctx.contacts.load[i].coordination, ctx.contacts.load[i].p1});
}

} // namespace

std::string default_out_dir(const Scenario& s)
{
    return s.output.directory.empty() ? "runs/" + s.name : s.output.directory;
}

namespace {

// the run's context for `s`: its limits, breakage model and pile outlines
void set_up(RunContext& ctx, const RunOptions& options, const TimeStepChoice& time_step)
{
    const Scenario& s = ctx.scenario;
    ctx.out_dir = options.out_dir;
    ctx.progress.enable(options.progress && !options.quiet);
    ctx.quiet = options.quiet;
    ctx.warn_sink = options.warn;
    ctx.health = health_limits(s, time_step);
    ctx.breakage = breakage_model(s);
    for (const PileSpec& p : s.piles) ctx.outlines.push_back(make_outline(p));
}

// a fresh engine: the container and the discs (and a soft bed's springs, a box2d final.bed's averaged loads)
void build_engine(RunContext& ctx, const RunStart& start, const TimeStepChoice& time_step)
{
    const Scenario& s = ctx.scenario;
    ctx.engine = make_engine(engine_settings(s, time_step.seconds));
    add_container(*ctx.engine, s.container);
    for (std::size_t i = 0; i < ctx.particles.size(); ++i) ctx.engine->add_disc(ctx.particles.get(i), disc_material(s));
    // a final.bed's piles, where they stopped, in the order a rebuild places them (run_state.cpp)
    for (std::size_t k = 0; k < start.held.size(); ++k) {
        ctx.results.push_back(held_result(start.held, k));
        place_pile(ctx, int(k), start.held[k].tip_elevation_m);
    }
    if (s.solver.method == Method::soft) ctx.engine->set_shear_springs(start.bed_springs);
    else ctx.engine->set_contact_loads(start.bed_loads);
}

// the prepared sample, written as a bed when preparation.save_bed asks
void save_bed(const RunContext& ctx)
{
    const Scenario& s = ctx.scenario;
    if (s.preparation.save_bed.empty()) return;
    const std::string path = scenario_relative(s, s.preparation.save_bed);
    if (fs::path(path).has_parent_path()) fs::create_directories(fs::path(path).parent_path());
    Bed bed;
    bed.width = s.container.width;
    bed.height = s.container.height;
    bed.discs = ctx.particles;
    bed.springs = ctx.engine->shear_springs();
    write_bed(path, bed);
}

// what the user needs to look at an unhealthy run: the summary so far, a last frame, the checkpoint
void write_failure(RunContext& ctx, const PreparationState& prep, const DriveState& drive, const std::string& reason,
                   const Checkpoint* last)
{
    std::vector<PileResult> results = ctx.results;
    if (ctx.active_pile >= 0 && drive.pile == ctx.active_pile) results.push_back(pile_result(ctx, drive));
    save_frame(ctx);
    write_summary(ctx, prep, results, reason);
    if (last) write_checkpoint(ctx.out_dir, *last);
}

// the run's end state as a bed (docs/beds-and-resume.md): discs, springs, step and time, and every
// pile where it stopped, so that another scenario goes on from here
void write_final_bed(const RunContext& ctx)
{
    Bed end;
    end.width = ctx.scenario.container.width;
    end.height = ctx.scenario.container.height;
    end.discs = ctx.particles;
    end.springs = ctx.engine->shear_springs();
    // the averaged loads of contacts between bodies still there (a crushed disc's linger until the
    // window forgets them, and are never asked for again: its id is not reused)
    for (const WindowedLoad& l : ctx.engine->contact_loads())
        if (ctx.particles.slots.contains(l.a.index) && (l.b.kind != BodyKind::disc || ctx.particles.slots.contains(l.b.index)))
            end.loads.push_back(l);
    end.end_state = true;
    end.step = ctx.step;
    end.time_s = ctx.time_s;
    for (std::size_t k = 0; k < ctx.results.size(); ++k) {
        HeldPile h;
        h.spec = ctx.scenario.piles[k];
        h.tip_elevation_m = ctx.results[k].tip_elevation_m;
        h.figures = figures_of(ctx, k);
        end.piles.push_back(std::move(h));
    }
    write_bed(ctx.out_dir + "/final.bed", end);
}

// a finished run: the final particles and state, the last frame, the charts, the summary; no checkpoint left
void write_finish(RunContext& ctx, const PreparationState& prep)
{
    write_particles_final(ctx);
    write_final_bed(ctx);
    if (!frame_saved_at_end(ctx)) save_frame(ctx);   // the end, unless the last frames_at frame is it
    if (ctx.scenario.output.images) {
        // the run's own file: one it cannot read back is crushbox's fault, not the user's input
        try {
            draw_charts(ctx.out_dir + "/series.csv", ctx.out_dir);
        } catch (const InputError& e) {
            throw std::runtime_error(format_location(e.problems().front()) + " (the run's own file, read back for its charts)");
        }
    }
    write_summary(ctx, prep, ctx.results);
    std::error_code ec;
    fs::remove(checkpoint_path(ctx.out_dir), ec);
    fs::remove(fs::path(ctx.out_dir) / "state", ec);   // only when empty
}

} // namespace

void run_scenario(const Scenario& scenario, const RunOptions& options)
{
    // everything that can be bad input is looked at before the folder is touched
    const std::uint64_t scenario_id = fingerprint(options.identity_yaml);
    RunStart start = read_run_start(scenario, options, scenario_id);
    // the run's piles: a final.bed's ahead of the scenario's own
    const Scenario s = with_held_piles(scenario, start.held);
    // time_step: auto follows the smallest disc present, so a resumed run takes the step it had
    const TimeStepChoice time_step = choose_time_step(s, start.resuming ? start.resumed.particles : start.particles);
    open_run_folder(options, start, time_step);

    RunContext ctx(s);
    set_up(ctx, options, time_step);
    CsvWriter preparation(ctx.out_dir + "/preparation.csv", csv_columns("preparation.csv"), start.resuming);
    CsvWriter series(ctx.out_dir + "/series.csv", csv_columns("series.csv"), start.resuming);
    ctx.crush_log = CsvWriter(ctx.out_dir + "/crush_events.csv", csv_columns("crush_events.csv"), start.resuming);

    // the engine and the stages' state: new, or the checkpoint's
    PreparationState prep;
    // a bed is prepared; the soft method settles it first all the same (relaxes_bed, preparation.hpp)
    // a run's end state goes on as it was, unsettled
    prep.stage = start.from_bed && (start.from_state || !relaxes_bed(s)) ? PrepStage::done : PrepStage::start;
    DriveState drive;
    std::unique_ptr<Checkpoint> last;
    if (start.resuming) {
        restore_run_state(ctx, start.resumed);
        // the held piles as the bed gives them (read again at the resume), not as the checkpoint
        for (std::size_t k = 0; k < start.held.size(); ++k) ctx.results[k] = held_result(start.held, k);
        prep = start.resumed.preparation;
        drive = start.resumed.drive;
        if (options.notice) options.notice("resumed " + ctx.out_dir + " at " + resume_point(s, start.resumed));
        last = std::make_unique<Checkpoint>(std::move(start.resumed));
    } else {
        ctx.particles = std::move(start.particles);
        build_engine(ctx, start, time_step);
        ctx.step = start.state_step;
        ctx.time_s = start.state_time_s;
    }
    ctx.first_step = start.state_step;
    CheckpointHook after_step(ctx, prep, drive, scenario_id, std::move(last));
    const std::function<void()> hook = [&] { after_step(); };

    // prepare (unless the sample is a prepared bed), then the piles one after another
    try {
        if (prep.stage != PrepStage::done) {
            prepare_sample(ctx, preparation, prep, hook);
            save_bed(ctx);
        }
        ctx.breakage_on = s.breakage.enabled;
        for (int k = int(ctx.results.size()); k < int(s.piles.size()); ++k) {
            if (drive.pile != k) drive = start_drive(ctx, k);
            continue_drive(ctx, drive, series, hook);
        }
    } catch (const HealthError& e) {
        write_failure(ctx, prep, drive, e.what(), after_step.last());
        throw;
    }
    write_finish(ctx, prep);
}

} // namespace crushbox
