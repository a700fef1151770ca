#include "run.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <thread>

#include "atomic_file.hpp"
#include "bed_file.hpp"
#include "cairo_pictures.hpp"
#include "frame_capture.hpp"
#include "checkpoint.hpp"
#include "input_error.hpp"
#include "number_format.hpp"
#include "output_columns.hpp"
#include "pile_drive.hpp"
#include "preparation.hpp"
#include "run_context.hpp"
#include "run_state.hpp"
#include "stop_signal.hpp"
#include "sample_generation.hpp"
#include "time_step_choice.hpp"

namespace crushbox {

namespace fs = std::filesystem;

namespace {

std::string scenario_relative(const Scenario& s, const std::string& path)
{
    return (fs::path(s.folder) / path).lexically_normal().string();
}

// the discs a run starts from; a bed file is read and checked here, before any output exists
Particles initial_particles(const Scenario& s, bool& from_bed, std::vector<ShearSpring>* springs = nullptr)
{
    from_bed = s.sample.source == "bed";
    if (s.sample.source == "generate") {
        GenerateSpec g{s.sample.generate.count, s.sample.generate.radius, s.sample.generate.radius_spread,
                       s.sample.generate.pattern == "random"};
        try {
            return generate_sample(g, s.container.width, s.container.height, std::uint64_t(s.seed)).discs;
        } catch (const std::invalid_argument& e) {
            throw InputError(Problem{s.file, 0, 0, "sample.generate", std::string(e.what()) + " (fewer or smaller discs, or a wider container)"});
        }
    }
    if (s.sample.source == "discs") {
        Particles p;
        for (const auto& [x, y, r] : s.sample.discs) p.add(Disc{-1, x, y, r, 0, 0, 0, 0});
        return p;
    }
    const std::string path = scenario_relative(s, s.sample.bed);
    Bed bed = read_bed(path);
    if (std::abs(bed.width - s.container.width) > 1e-9 * s.container.width)
        throw InputError(Problem{path, 0, 0, "sample.bed",
                                 "the bed's container is " + format_number(bed.width) + " m wide, the scenario's " +
                                     format_number(s.container.width) + " m (they must match)"});
    if (springs) *springs = bed.springs;
    return bed.discs;
}

// a folder must be creatable and writable; `create` = false removes what the probe made
bool writable_folder(const fs::path& dir, bool create)
{
    std::error_code ec;
    const bool existed = fs::exists(dir);
    fs::create_directories(dir, ec);
    const std::string probe = (dir / ".crushbox-write-test").string();
    std::FILE* f = ec ? nullptr : std::fopen(probe.c_str(), "w");
    if (f) {
        std::fclose(f);
        fs::remove(probe);
    }
    if (!create && !existed) fs::remove_all(dir, ec);
    return f != nullptr;
}

void open_out_dir(const std::string& dir)
{
    if (!writable_folder(dir, true))
        throw InputError(Problem{dir, 0, 0, "output.directory",
                                 "cannot create or write the output folder (a writable folder is needed)"});
}

// what a fresh run replaces: the files of an earlier run in the same folder
void clear_earlier_run(const std::string& dir)
{
    for (const char* name : {"frames", "charts", "state", "summary.yaml", "particles_final.csv"})
        fs::remove_all(fs::path(dir) / name);
}

void write_particles_final(RunContext& ctx)
{
    if (ctx.contacts.load.size() != ctx.particles.size())
        ctx.engine->summarize(ctx.particles, int(ctx.scenario.piles.size()), ctx.contacts);
    CsvWriter csv(ctx.out_dir + "/particles_final.csv", csv_columns("particles_final.csv"));
    const Particles& p = ctx.particles;
    for (std::size_t i = 0; i < p.size(); ++i)
        csv.row({p.id[i], p.x[i], p.y[i], p.radius[i], p.generation[i], p.vx[i], p.vy[i], p.omega[i],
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
void write_summary(const RunContext& ctx, const std::vector<PileResult>& results, const std::string& stopped = "")
{
    std::string s = "piles:\n";
    if (results.empty()) s = "piles: []\n";
    for (const PileResult& r : results) {
        s += "  - name: \"" + r.name + "\"\n";
        s += "    final_tip_N: " + format_number(r.final_forces.tip_N) + "\n";
        s += "    final_outer_shaft_N: " + format_number(r.final_forces.outer_shaft_N) + "\n";
        s += "    final_inner_shaft_N: " + format_number(r.final_forces.inner_shaft_N) + "\n";
        s += "    final_total_N: " + format_number(r.final_forces.total_N()) + "\n";
        s += "    depth_m: " + format_number(r.depth_m) + "\n";
        s += "    steps: " + std::to_string(r.steps) + "\n";
        s += "    particles_start: " + std::to_string(r.particles_start) + "\n";
        s += "    particles_end: " + std::to_string(r.particles_end) + "\n";
        s += "    crushed: " + std::to_string(r.crushed) + "\n";
        s += "    max_generation: " + std::to_string(r.max_generation) + "\n";
        std::string counts;
        for (long long c : r.generation_counts) counts += (counts.empty() ? "" : ", ") + std::to_string(c);
        s += "    generation_counts: [" + counts + "]\n";
        s += "    ground_heave_m: " + format_number(r.ground_heave_m) + "\n";
    }
    const double wall = ctx.wall_s();
    s += "wall_s: " + format_number(wall) + "\n";
    s += "steps_per_s: " + format_number(ctx.step / std::max(wall, 1e-9)) + "\n";
    s += "fines_kg: " + format_number(ctx.fines_kg) + "\n";
    s += "steps: " + std::to_string(ctx.step) + "\n";
    s += "time_step_s: " + format_number(ctx.engine->settings().time_step) + "\n";
    s += "max_overlap_fraction: " + format_number(ctx.diagnostics.max_overlap_fraction) + "\n";
    s += "force_balance_error_mean: " + format_number(ctx.diagnostics.balance_error_mean()) + "\n";
    s += "force_balance_error_max: " + format_number(ctx.diagnostics.balance_error_max) + "\n";
    s += "profile_s: {solve: " + format_number(ctx.profile.solve_s) + ", gather: " + format_number(ctx.profile.gather_s) +
         ", break: " + format_number(ctx.profile.break_s) + ", rebuild: " + format_number(ctx.profile.rebuild_s) + "}\n";
    s += "threaded_steps: " + std::to_string(ctx.profile.threaded_steps) + "\n";
    if (!stopped.empty()) s += "stopped: {step: " + std::to_string(ctx.step) + ", reason: " + quoted(stopped) + "}\n";
    write_file_atomically(ctx.out_dir + "/summary.yaml", s);
}

} // namespace

ContactMaterial disc_material(const Scenario& s)
{
    return ContactMaterial(s.material.friction, s.material.normal_stiffness, s.material.shear_stiffness);
}

EngineSettings engine_settings(const Scenario& s, double time_step)
{
    EngineSettings es;
    es.method = s.solver.method;
    es.time_step = time_step;
    es.velocity_iterations = s.solver.velocity_iterations;
    es.position_iterations = s.solver.position_iterations;
    es.continuous = s.solver.continuous;
    es.length_unit = s.solver.length_unit;
    es.gravity = Eigen::Vector2d(s.gravity[0], s.gravity[1]);
    es.areal_density = s.material.density * s.material.thickness;
    es.damping = s.solver.damping;
    es.viscous_damping = s.solver.viscous_damping;
    es.min_inertial_radius = s.solver.min_inertial_radius;
    // 0: all cores (results do not depend on it)
    es.threads_from = std::size_t(s.solver.threads_from);
    es.threads = s.solver.threads > 0 ? s.solver.threads : int(std::max(1u, std::thread::hardware_concurrency()));
    return es;
}

BreakageModel breakage_model(const Scenario& s)
{
    BreakageModel b;
    b.strength = StrengthModel{s.breakage.max_coordination, s.breakage.strength_at_1mm, s.breakage.size_exponent,
                               s.material.thickness};
    b.orientation = s.breakage.orientation == "along" ? Orientation::along : Orientation::split;
    b.min_fragment_radius = s.breakage.min_fragment_radius;
    b.areal_density = s.material.density * s.material.thickness;
    b.material = disc_material(s);
    return b;
}

std::string default_out_dir(const Scenario& s)
{
    return s.output.directory.empty() ? "runs/" + s.name : s.output.directory;
}

namespace {

// frames/NNNN* written after the checkpoint: a resumed run writes them again
void remove_frames_from(const std::string& out_dir, int first_index)
{
    std::error_code ec;
    const fs::path dir = fs::path(out_dir) / "frames";
    if (!fs::is_directory(dir, ec)) return;
    std::vector<fs::path> stale;
    for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
        const std::string stem = e.path().stem().string();
        if (stem.size() < 4) continue;
        const std::string digits = stem.substr(stem.size() - 4);
        if (digits.find_first_not_of("0123456789") == std::string::npos && std::stoi(digits) >= first_index)
            stale.push_back(e.path());
    }
    for (const fs::path& p : stale) fs::remove(p, ec);
}

// where a resumed run goes on from, for the user
std::string resume_point(const Scenario& s, const Checkpoint& c)
{
    std::string where = "step " + std::to_string(c.step) + ", ";
    if (c.preparation.stage != "done")
        return where + "preparation (" + c.preparation.stage + ", t = " + format_number(c.time_s) + " s)";
    return where + "pile " + s.piles[c.drive.pile].name + " at depth " + format_number(c.drive.depth()) + " m";
}

// a checkpoint that this scenario cannot continue from (it was checked to be this scenario's)
void check_fits(const Scenario& s, const Checkpoint& c, const std::string& path)
{
    const int piles = int(s.piles.size());
    const bool fits = c.preparation.stage != "done" ? c.results.empty() && c.drive.pile == -1
                                                    : c.drive.pile >= 0 && c.drive.pile < piles &&
                                                          int(c.results.size()) == c.drive.pile;
    if (!fits)
        throw InputError(Problem{path, 0, 0, "", "the checkpoint's piles do not fit the scenario (run without --resume)"});
}

} // namespace

void run_scenario(const Scenario& s, const RunOptions& options)
{
    const std::uint64_t scenario_id = fingerprint(options.resolved_yaml);
    auto notice = [&](const std::string& text) {
        if (options.notice) options.notice(text);
    };
    const fs::path summary_path = fs::path(options.out_dir) / "summary.yaml";

    // everything that can be bad input is looked at before the folder is touched
    const bool resuming = options.resume && fs::exists(checkpoint_path(options.out_dir));
    Checkpoint resumed;
    bool from_bed = false;
    Particles particles;
    std::vector<ShearSpring> bed_springs;   // a soft bed's frictional stress
    if (resuming) {
        resumed = read_checkpoint(options.out_dir);
        if (resumed.scenario_fingerprint != scenario_id)
            throw InputError(Problem{checkpoint_path(options.out_dir), 0, 0, "",
                                     "the checkpoint belongs to another scenario or other --set values (resume with "
                                     "the same ones, or run without --resume)"});
        check_fits(s, resumed, checkpoint_path(options.out_dir));
    } else {
        if (options.resume && fs::exists(summary_path))
            throw InputError(Problem{options.out_dir, 0, 0, "",
                                     "this run has finished (summary.yaml exists, no checkpoint): nothing to resume "
                                     "(run without --resume to start again)"});
        particles = initial_particles(s, from_bed, &bed_springs);
        if (!from_bed && !s.preparation.save_bed.empty() &&
            !writable_folder(fs::path(scenario_relative(s, s.preparation.save_bed)).parent_path(), false))
            throw InputError(Problem{s.file, 0, 0, "preparation.save_bed",
                                     "cannot write '" + scenario_relative(s, s.preparation.save_bed) +
                                         "' (a path in a writable folder)"});
    }
    // time_step: auto follows the smallest disc present, so a resumed run takes the step it had
    const TimeStepChoice time_step = choose_time_step(s, resuming ? resumed.particles : particles);
    if (options.resume && !resuming)
        notice("nothing to resume in " + options.out_dir + " (no checkpoint): the run starts from the beginning");
    if (!options.resume && fs::exists(summary_path))
        notice(options.out_dir + " holds a finished run: it is replaced");
    open_out_dir(options.out_dir);

    RunContext ctx(s);
    ctx.out_dir = options.out_dir;
    ctx.particles = std::move(particles);
    ctx.progress.enable(options.progress && !options.quiet);
    ctx.health.container_width = s.container.width;
    ctx.health.container_height = s.container.height;
    ctx.health.max_overlap_fraction = s.solver.max_overlap;
    ctx.health.ceiling = 10 * s.container.height;
    ctx.health.time_step = time_step.seconds;
    ctx.health.critical_time_step = time_step.critical_s;
    ctx.breakage = breakage_model(s);
    for (const PileSpec& p : s.piles) ctx.outlines.push_back(make_outline(p));

    // the output files: new, or cut back to the checkpoint and continued
    const std::string series_path = ctx.out_dir + "/series.csv", crush_path = ctx.out_dir + "/crush_events.csv";
    const std::string preparation_path = ctx.out_dir + "/preparation.csv";
    if (resuming) {
        fs::resize_file(series_path, resumed.series_bytes);
        fs::resize_file(crush_path, resumed.crush_bytes);
        fs::resize_file(preparation_path, resumed.preparation_bytes);
        fs::remove(summary_path);   // of a run stopped unhealthy
        remove_frames_from(ctx.out_dir, resumed.frames_written);
    } else {
        clear_earlier_run(ctx.out_dir);
        write_file_atomically(ctx.out_dir + "/run.yaml", "# crushbox " + options.version + "\n# command: " +
                                                             options.command_line + "\n# " + time_step.explain() +
                                                             "\n" + options.resolved_yaml);
    }
    CsvWriter preparation(preparation_path, csv_columns("preparation.csv"), resuming);
    CsvWriter series(series_path, csv_columns("series.csv"), resuming);
    ctx.crush_log = CsvWriter(crush_path, csv_columns("crush_events.csv"), resuming);

    // the engine: container and discs, or the state of the checkpoint
    PreparationState prep;
    prep.stage = from_bed ? "done" : "start";
    DriveState drive;
    std::unique_ptr<Checkpoint> last;   // the state at the last checkpoint step
    if (resuming) {
        restore_run_state(ctx, resumed);
        prep = resumed.preparation;
        drive = resumed.drive;
        notice("resumed " + ctx.out_dir + " at " + resume_point(s, resumed));
        last = std::make_unique<Checkpoint>(std::move(resumed));
    } else {
        ctx.engine = make_engine(engine_settings(s, time_step.seconds));
        add_container(*ctx.engine, s.container);
        for (std::size_t i = 0; i < ctx.particles.size(); ++i) ctx.engine->add_disc(ctx.particles.get(i), disc_material(s));
        if (s.solver.method == "soft") ctx.engine->set_shear_springs(bed_springs);
    }

    // after every step: a signal stops the run with the last checkpoint; at every checkpoint step
    // (output.checkpoint_steps) the state is captured, written when output.checkpoint_every has
    // passed, and the engine rebuilt from it
    double last_written_s = ctx.wall_s();
    const long long grid = s.output.checkpoint_steps;
    auto after_step = [&]() {
        if (const int signal = stop_signal()) {
            if (!last)
                throw Stopped(signal, "stopped at step " + std::to_string(ctx.step) +
                                          (grid == 0 ? " (output.checkpoint_steps 0: no checkpoints)"
                                                     : ", before the first checkpoint step") + ": nothing to resume");
            write_checkpoint(ctx.out_dir, *last);
            throw Stopped(signal, "stopped at step " + std::to_string(ctx.step) + "; --resume goes on from " +
                                      resume_point(s, *last));
        }
        if (grid == 0 || ctx.step % grid != 0) return;
        auto c = std::make_unique<Checkpoint>(capture_run_state(ctx, prep, drive, scenario_id));
        if (ctx.wall_s() - last_written_s >= s.output.checkpoint_every) {
            write_checkpoint(ctx.out_dir, *c);
            last_written_s = ctx.wall_s();
        }
        rebuild_engine(ctx, *c);
        last = std::move(c);
    };

    try {
        // prepare (unless the sample is a prepared bed), then the piles one after another
        if (prep.stage != "done") {
            prepare_sample(ctx, preparation, prep, after_step);
            if (!s.preparation.save_bed.empty()) {
                const std::string path = scenario_relative(s, s.preparation.save_bed);
                if (fs::path(path).has_parent_path()) fs::create_directories(fs::path(path).parent_path());
                write_bed(path, Bed{s.container.width, s.container.height, ctx.particles, ctx.engine->shear_springs()});
            }
        }
        ctx.breakage_on = s.breakage.enabled;
        for (int k = int(ctx.results.size()); k < int(s.piles.size()); ++k) {
            if (drive.pile != k) drive = start_drive(ctx, k);
            continue_drive(ctx, drive, series, [&](const DriveState&) { after_step(); });
        }
    } catch (const HealthError& e) {
        // what the user needs to look at the failure: the summary so far, a last frame, the checkpoint
        std::vector<PileResult> results = ctx.results;
        if (ctx.active_pile >= 0 && drive.pile == ctx.active_pile) results.push_back(pile_result(ctx, drive));
        save_frame(ctx);
        write_summary(ctx, results, e.what());
        if (last) write_checkpoint(ctx.out_dir, *last);
        throw;
    }

    write_particles_final(ctx);
    if (!frame_saved_at_end(ctx)) save_frame(ctx);   // the end, unless the last frames_at frame is it
    if (s.output.images) draw_charts(series_path, ctx.out_dir);
    write_summary(ctx, ctx.results);
    std::error_code ec;
    fs::remove(checkpoint_path(ctx.out_dir), ec);
    fs::remove(fs::path(ctx.out_dir) / "state", ec);   // only when empty
}

} // namespace crushbox
