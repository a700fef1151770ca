#include "run.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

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
        summarize_contacts(ctx.engine->contacts(), ctx.particles, int(ctx.scenario.piles.size()), ctx.contacts);
    CsvWriter csv(ctx.out_dir + "/particles_final.csv", csv_columns("particles_final.csv"));
    const Particles& p = ctx.particles;
    for (std::size_t i = 0; i < p.size(); ++i)
        csv.row({p.id[i], p.x[i], p.y[i], p.radius[i], p.generation[i], p.vx[i], p.vy[i], p.omega[i],
                 ctx.contacts.load[i].coordination, ctx.contacts.load[i].p1});
}

void write_summary(const RunContext& ctx)
{
    std::string s = "piles:\n";
    if (ctx.results.empty()) s = "piles: []\n";
    for (const PileResult& r : ctx.results) {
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
         ", break: " + format_number(ctx.profile.break_s) + "}\n";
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
    es.threads = s.solver.threads;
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

// a checkpoint of the drive in progress, every output.checkpoint_every seconds of wall time
void save_checkpoint(RunContext& ctx, const DriveState& drive, std::uint64_t scenario_fingerprint)
{
    Checkpoint c;
    c.scenario_fingerprint = scenario_fingerprint;
    c.step = ctx.step;
    c.time_s = ctx.time_s;
    c.crushes = ctx.crushes;
    c.fines_kg = ctx.fines_kg;
    c.wall_s = ctx.wall_s();
    c.frames_written = ctx.frames_written;
    c.diagnostics = ctx.diagnostics;
    c.profile = ctx.profile;
    c.series_bytes = fs::file_size(ctx.out_dir + "/series.csv");
    c.crush_bytes = fs::file_size(ctx.out_dir + "/crush_events.csv");
    c.results = ctx.results;
    c.drive = drive;
    c.particles = ctx.particles;
    write_checkpoint(ctx.out_dir, c);
}

} // namespace

void run_scenario(const Scenario& s, const RunOptions& options)
{
    const std::uint64_t scenario_id = fingerprint(options.resolved_yaml);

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
        particles = std::move(resumed.particles);
    } else {
        if (options.resume && fs::exists(fs::path(options.out_dir) / "summary.yaml"))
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
    const TimeStepChoice time_step = choose_time_step(s, particles);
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
    if (resuming) {
        fs::resize_file(series_path, resumed.series_bytes);
        fs::resize_file(crush_path, resumed.crush_bytes);
    } else {
        clear_earlier_run(ctx.out_dir);
        write_file_atomically(ctx.out_dir + "/run.yaml", "# crushbox " + options.version + "\n# command: " +
                                                             options.command_line + "\n# " + time_step.explain() +
                                                             "\n" + options.resolved_yaml);
    }
    CsvWriter preparation;
    if (!resuming)
        preparation = CsvWriter(ctx.out_dir + "/preparation.csv", csv_columns("preparation.csv"));
    CsvWriter series(series_path, csv_columns("series.csv"), resuming);
    ctx.crush_log = CsvWriter(crush_path, csv_columns("crush_events.csv"), resuming);

    // the engine: container and discs
    ctx.engine = make_engine(engine_settings(s, time_step.seconds));
    add_container(*ctx.engine, s.container);
    for (std::size_t i = 0; i < ctx.particles.size(); ++i) ctx.engine->add_disc(ctx.particles.get(i), disc_material(s));
    if (s.solver.method == "soft") ctx.engine->set_shear_springs(bed_springs);

    // prepare (unless the sample is a prepared bed or the run resumes), then the piles one after another
    int first_pile = 0;
    DriveState drive;
    if (resuming) {
        ctx.step = resumed.step;
        ctx.time_s = resumed.time_s;
        ctx.crushes = resumed.crushes;
        ctx.fines_kg = resumed.fines_kg;
        ctx.frames_written = resumed.frames_written;
        ctx.diagnostics = resumed.diagnostics;
        ctx.profile = resumed.profile;
        ctx.started -= std::chrono::duration_cast<std::chrono::steady_clock::duration>(
            std::chrono::duration<double>(resumed.wall_s));
        ctx.results = resumed.results;
        for (int k = 0; k < int(ctx.results.size()); ++k) place_pile(ctx, k, ctx.results[k].tip_elevation_m);
        drive = resumed.drive;
        place_pile(ctx, drive.pile, drive.tip);
        first_pile = drive.pile;
    } else if (!from_bed) {
        prepare_sample(ctx, preparation);
        if (!s.preparation.save_bed.empty()) {
            const std::string path = scenario_relative(s, s.preparation.save_bed);
            if (fs::path(path).has_parent_path()) fs::create_directories(fs::path(path).parent_path());
            write_bed(path, Bed{s.container.width, s.container.height, ctx.particles, ctx.engine->shear_springs()});
        }
    }
    ctx.breakage_on = s.breakage.enabled;

    double last_checkpoint_s = ctx.wall_s();
    auto after_step = [&](const DriveState& d) {
        if (ctx.wall_s() - last_checkpoint_s < s.output.checkpoint_every) return;
        save_checkpoint(ctx, d, scenario_id);
        last_checkpoint_s = ctx.wall_s();
    };
    for (int k = first_pile; k < int(s.piles.size()); ++k) {
        if (!(resuming && k == first_pile)) drive = start_drive(ctx, k);
        continue_drive(ctx, drive, series, after_step);
    }

    write_particles_final(ctx);
    if (!frame_saved_at_end(ctx)) save_frame(ctx);   // the end, unless the last frames_at frame is it
    if (s.output.images) draw_charts(series_path, ctx.out_dir);
    write_summary(ctx);
    fs::remove(checkpoint_path(ctx.out_dir));
}

} // namespace crushbox
