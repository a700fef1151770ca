#include "run/run.hpp"

#include <filesystem>
#include <memory>
#include <optional>

#include "box2d/engines.hpp"
#include "cairo/cairo_pictures.hpp"
#include "files/atomic_file.hpp"
#include "files/bed_file.hpp"
#include "files/output_columns.hpp"
#include "model/input_error.hpp"
#include "model/number_format.hpp"
#include "model/pile_spec.hpp"
#include "model/text_join.hpp"
#include "run/checkpoint.hpp"
#include "run/frame_capture.hpp"
#include "run/physics_parameters.hpp"
#include "run/pile_drive.hpp"
#include "run/preparation.hpp"
#include "run/run_context.hpp"
#include "run/run_start.hpp"
#include "run/run_state.hpp"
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

// a YAML double-quoted scalar
std::string quoted(const std::string& text)
{
    std::string q = "\"";
    for (char c : text) {
        if (c == '"' || c == '\\') q += '\\';
        if (c == '\n') q += "\\n";
        else q += c;
    }
    return q + "\"";
}

// `results`: the piles driven (and, for a stopped run, the one it stopped in); `stopped`: why, or ""
void write_summary(const RunContext& ctx, const PreparationState& prep, const std::vector<PileResult>& results,
                   const std::string& stopped = "")
{
    std::string s = "piles:\n";
    bool any = false;
    for (std::size_t k = 0; k < results.size(); ++k) {
        const PileResult& r = results[k];   // the piles in order, as they were driven
        if (r.held && !r.carried) continue; // a final.bed's pile whose figures the bed does not carry
        any = true;
        s += "  - name: \"" + r.name + "\"\n";
        if (r.held) s += "    held: true\n";   // driven by the run that wrote the final.bed: its figures
        s += "    final_tip_N: " + format_number(r.final_forces.tip_N) + "\n";
        s += "    final_outer_shaft_N: " + format_number(r.final_forces.outer_shaft_N) + "\n";
        s += "    final_inner_shaft_N: " + format_number(r.final_forces.inner_shaft_N) + "\n";
        s += "    final_total_N: " + format_number(r.final_forces.total_N()) + "\n";
        s += "    depth_m: " + format_number(reported_depth(r.depth_m)) + "\n";
        s += "    steps: " + std::to_string(r.steps) + "\n";
        s += "    particles_start: " + std::to_string(r.particles_start) + "\n";
        s += "    particles_end: " + std::to_string(r.particles_end) + "\n";
        s += "    crushed: " + std::to_string(r.crushed) + "\n";
        s += "    max_generation: " + std::to_string(r.max_generation) + "\n";
        s += "    generation_counts: [" + join_text(r.generation_counts, ", ", [](long long c) { return std::to_string(c); }) + "]\n";
        s += "    ground_heave_m: " + format_number(r.ground_heave_m) + "\n";
        const PileSpec& spec = ctx.scenario.piles[k];
        const double speed = r.held ? r.carried_speed_m_s : pile_speed(spec, ctx.scenario.solver);
        const double inertial = inertial_number(speed, 2 * pile_half_width(spec), r.mean_diameter_m, r.final_forces.tip_N,
                                                ctx.scenario.material.density);
        s += "    speed_m_s: " + format_number(speed) + "\n";
        // a pile driven to the tip of an earlier one (of this run, or held with its figures): its final
        // forces over that pile's
        const std::string& follows = r.held ? r.carried_follows : spec.to_tip_of;
        for (std::size_t j = 0; j < k; ++j)
            if (!follows.empty() && results[j].name == follows && (!results[j].held || results[j].carried)) {
                const PileForces& mine = r.final_forces;
                const PileForces& theirs = results[j].final_forces;
                // (left out where that pile's force is 0)
                auto ratio = [&](const char* name, double a, double b) {
                    if (b != 0) s += std::string("    ") + name + ": " + format_number(a / b) + "\n";
                };
                ratio("tip_ratio", mine.tip_N, theirs.tip_N);
                ratio("outer_shaft_ratio", mine.outer_shaft_N, theirs.outer_shaft_N);
                ratio("total_ratio", mine.total_N(), theirs.total_N());
            }
        s += "    inertial_number: " + (std::isfinite(inertial) ? format_number(inertial) : std::string(".inf")) + "\n";
    }
    if (!any) s = "piles: []\n";
    const double wall = ctx.wall_s();
    s += "wall_s: " + format_number(wall) + "\n";
    const long long steps = ctx.step - ctx.first_step;   // this run's (a run from a final.bed starts at its step)
    s += "steps_per_s: " + format_number(double(steps) / std::max(wall, 1e-9)) + "\n";
    s += "fines_kg: " + format_number(ctx.fines_kg) + "\n";
    s += "escaped_discs: " + std::to_string(ctx.escaped) + "\n";
    s += "escaped_kg: " + format_number(ctx.escaped_kg) + "\n";
    s += "steps: " + std::to_string(steps) + "\n";
    s += "time_step_s: " + format_number(ctx.engine->settings().time_step) + "\n";
    s += "max_overlap_fraction: " + format_number(ctx.diagnostics.max_overlap_fraction) + "\n";
    s += "deep_overlaps_max: " + std::to_string(ctx.diagnostics.max_deep_overlaps) + "\n";
    s += "force_balance_error_mean: " + format_number(ctx.diagnostics.balance_error_mean()) + "\n";
    s += "force_balance_error_max: " + format_number(ctx.diagnostics.balance_error_max) + "\n";
    s += "profile_s: {solve: " + format_number(ctx.profile.solve_s) + ", gather: " + format_number(ctx.profile.gather_s) +
         ", break: " + format_number(ctx.profile.break_s) + ", rebuild: " + format_number(ctx.profile.rebuild_s) + "}\n";
    s += "threaded_steps: " + std::to_string(ctx.profile.threaded_steps) + "\n";
    std::string unsettled;
    if (prep.settle_unsettled) unsettled += "settle";
    if (prep.unload_unsettled) unsettled += std::string(unsettled.empty() ? "" : ", ") + "unload";
    s += "unsettled_stages: [" + unsettled + "]\n";
    if (!stopped.empty()) s += "stopped: {step: " + std::to_string(ctx.step) + ", reason: " + quoted(stopped) + "}\n";
    write_file_atomically(ctx.out_dir + "/summary.yaml", s);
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

// a final.bed's pile (of `held`, the bed's) as this run's result: placed at its tip, not driven; the
// figures of its drive where the bed carries them (version 4)
PileResult held_result(const std::vector<HeldPile>& held, std::size_t k)
{
    const HeldPile& h = held[k];
    PileResult r;
    r.name = h.spec.name;
    r.held = true;
    r.tip_elevation_m = h.tip_elevation_m;
    if (!h.figures) return r;
    const DrivenFigures& f = *h.figures;
    r.carried = true;
    r.carried_speed_m_s = f.speed_m_s;
    r.final_forces = PileForces{f.tip_N, f.outer_shaft_N, f.inner_shaft_N};
    r.depth_m = f.depth_m;
    r.steps = f.steps;
    r.particles_start = std::size_t(f.particles_start);
    r.particles_end = std::size_t(f.particles_end);
    r.crushed = f.crushed;
    r.max_generation = f.max_generation;
    r.generation_counts = f.generation_counts;
    r.ground_heave_m = f.ground_heave_m;
    r.mean_diameter_m = f.mean_diameter_m;
    if (f.follows >= 0) r.carried_follows = held[std::size_t(f.follows)].spec.name;
    return r;
}

// what final.bed keeps of a pile of this run: its figures, as summary.yaml gives them; a held pile's
// as its bed carried them (none where it carried none)
std::optional<DrivenFigures> figures_of(const RunContext& ctx, std::size_t k)
{
    const PileResult& r = ctx.results[k];
    if (r.held && !r.carried) return std::nullopt;
    DrivenFigures f;
    f.tip_N = r.final_forces.tip_N;
    f.outer_shaft_N = r.final_forces.outer_shaft_N;
    f.inner_shaft_N = r.final_forces.inner_shaft_N;
    f.depth_m = r.depth_m;
    f.steps = r.steps;
    f.particles_start = (long long)r.particles_start;
    f.particles_end = (long long)r.particles_end;
    f.crushed = r.crushed;
    f.max_generation = r.max_generation;
    f.generation_counts = r.generation_counts;
    f.ground_heave_m = r.ground_heave_m;
    f.mean_diameter_m = r.mean_diameter_m;
    f.speed_m_s = r.held ? r.carried_speed_m_s : pile_speed(ctx.scenario.piles[k], ctx.scenario.solver);
    const std::string& follows = r.held ? r.carried_follows : ctx.scenario.piles[k].to_tip_of;
    for (std::size_t j = 0; j < ctx.results.size() && !follows.empty(); ++j)
        if (ctx.results[j].name == follows) f.follows = int(j);
    return f;
}

// a fresh engine: the container and the discs (and a soft bed's springs)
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
