#include "run/run_start.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "files/atomic_file.hpp"
#include "files/bed_file.hpp"
#include "files/text_file.hpp"
#include "input/sample_fit_check.hpp"
#include "model/input_error.hpp"
#include "model/number_format.hpp"
#include "model/physics_revision.hpp"
#include "model/sample_generation.hpp"

namespace crushbox {

namespace fs = std::filesystem;

namespace {

// the discs a run starts from; a bed file is read and checked here, before any output exists
Particles initial_particles(const Scenario& s, bool& from_bed, RunStart* start = nullptr)
{
    from_bed = s.sample.source == SampleSource::bed;
    if (s.sample.source == SampleSource::generate) {
        try {
            return generate_sample(generate_spec(s.sample.generate), s.container.width, s.container.height, std::uint64_t(s.seed)).discs;
        } catch (const std::invalid_argument& e) {
            throw InputError(Problem{s.file, 0, 0, "sample.generate", std::string(e.what()) + " (fewer or smaller discs, or a wider container)"});
        }
    }
    if (s.sample.source == SampleSource::discs) {
        Particles p;
        for (const auto& [x, y, r] : s.sample.discs) p.add(Disc{-1, x, y, r, 0, 0, 0, 0});
        return p;
    }
    const std::string path = scenario_relative(s, s.sample.bed);
    Bed bed = read_bed(path);
    if (const std::string why = bed_width_problem(bed.width, s); !why.empty()) throw InputError(Problem{path, 0, 0, "sample.bed", why});
    if (start) {
        start->bed_springs = bed.springs;
        start->bed_loads = bed.loads;
        start->from_state = bed.end_state;
        start->state_step = bed.step;
        start->state_time_s = bed.time_s;
        start->held = bed.piles;
    }
    return bed.discs;
}

// a folder must be creatable and writable; `create` = false removes what the probe made ("": the
// current folder)
bool writable_folder(const fs::path& folder, bool create)
{
    const fs::path dir = folder.empty() ? fs::path(".") : folder;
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
    // (bed_run.yaml: a sweep's record of the bed of a run it took from a study, docs/sweeps.md)
    for (const char* name : {"frames", "charts", "state", "summary.yaml", "particles_final.csv", "final.bed", "frames.pvd", "movie.mp4",
                             "drive.mp4", "bed_run.yaml"})
        fs::remove_all(fs::path(dir) / name);
}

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

// a checkpoint that this scenario cannot continue from (it was checked to be this scenario's)
void check_fits(const Scenario& s, const Checkpoint& c, const std::string& path)
{
    const int piles = int(s.piles.size());
    const bool fits = c.preparation.stage != PrepStage::done ? c.results.empty() && c.drive.pile == -1
                                                    : c.drive.pile >= 0 && c.drive.pile < piles &&
                                                          int(c.results.size()) == c.drive.pile;
    if (!fits)
        throw InputError(Problem{path, 0, 0, "", "the checkpoint's piles do not fit the scenario (run without --resume)"});
}

} // namespace

Scenario with_held_piles(const Scenario& s, const std::vector<HeldPile>& held)
{
    Scenario run = s;
    std::vector<PileSpec> piles;
    for (const HeldPile& h : held) piles.push_back(h.spec);
    run.piles.insert(run.piles.begin(), piles.begin(), piles.end());
    return run;
}

std::vector<Problem> check_start(const Scenario& s, const SourceMap& where)
{
    std::vector<Problem> problems;
    if (s.solver.method != Method::soft || s.solver.time_step.automatic) return problems;
    Particles discs;
    bool from_bed = false;
    RunStart bed;
    try {
        discs = initial_particles(s, from_bed, &bed);
    } catch (const InputError&) {
        return problems;   // the run reports it, with its line
    }
    const TimeStepChoice c = choose_time_step(with_held_piles(s, bed.held), discs);
    const double finest = std::ldexp(c.seconds, -s.solver.multirate_levels);   // docs/multirate.md
    if (!(c.critical_s > 0 && finest > c.critical_s)) return problems;
    // the critical step to three digits, rounded down for the limit
    const double unit = std::pow(10.0, std::floor(std::log10(c.critical_s)) - 2);
    const std::string critical = format_number(std::floor(c.critical_s / unit) * unit);
    const std::string levels = s.solver.multirate_levels > 0 ? " / 2^" + std::to_string(s.solver.multirate_levels) + " levels" : "";
    problems.push_back(where.at("solver.time_step",
                                format_number(c.seconds) + " s" + levels + " is above the critical step sqrt(m / k) = " + critical +
                                    " s of the lightest disc (radius " + format_number(c.smallest_radius_m) +
                                    " m) on its stiffest contact: the soft method's explicit integration would be "
                                    "unstable; at most " + critical + " s" + (levels.empty() ? "" : " x 2^" + std::to_string(s.solver.multirate_levels)) + ", or time_step: auto (solver.safety x the critical step)"));
    return problems;
}

std::string scenario_relative(const Scenario& s, const std::string& path)
{
    return (fs::path(s.folder) / path).lexically_normal().string();
}

Scenario checkpoint_identity(const Scenario& s)
{
    Scenario k = s;
    if (!k.sample.bed.empty()) {
        const std::string path = scenario_relative(s, s.sample.bed);
        // a bed that cannot be read keeps its path: the run reports it before anything is written
        if (fs::is_regular_file(path)) k.sample.bed = "bytes " + std::to_string(fingerprint(read_text_file(path)));
    }
    if (!k.preparation.save_bed.empty()) k.preparation.save_bed = "written";
    k.output.directory.clear();
    return k;
}

std::string resume_point(const Scenario& s, const Checkpoint& c)
{
    std::string where = "step " + std::to_string(c.step) + ", ";
    if (c.preparation.stage != PrepStage::done)
        return where + "preparation (" + word_of(c.preparation.stage) + ", t = " + format_number(c.time_s) + " s)";
    return where + "pile " + s.piles[c.drive.pile].name + " at depth " + format_number(reported_depth(c.drive.depth())) + " m";
}

RunStart read_run_start(const Scenario& s, const RunOptions& options, std::uint64_t scenario_id)
{
    RunStart start;
    if (const std::string bed = checkpoint_identity(s).sample.bed; bed.rfind("bytes ", 0) == 0) start.bed_bytes = bed;
    start.resuming = options.resume && fs::exists(checkpoint_path(options.out_dir));
    if (start.resuming) {
        start.resumed = read_checkpoint(options.out_dir);
        if (start.resumed.scenario_fingerprint != scenario_id)
            throw InputError(Problem{checkpoint_path(options.out_dir), 0, 0, "",
                                     "the checkpoint belongs to another scenario or other --set values (resume with "
                                     "the same ones, or run without --resume)"});
        // a run is one model's: another physics revision does not continue it
        const int made_at = physics_revision_named(read_text_file(options.out_dir + "/run.yaml"));
        if (made_at != physics_revision)
            throw InputError(Problem{options.out_dir + "/run.yaml", 0, 0, "",
                                     "this run was begun at physics revision " + std::to_string(made_at) + ", this build's is " +
                                         std::to_string(physics_revision) +
                                         " (model/physics_revision.hpp): another model does not continue it (run without --resume)"});
        // the piles a final.bed holds are the run's first piles (with_held_piles)
        if (s.sample.source == SampleSource::bed) {
            bool from_bed = false;
            RunStart bed;
            (void)initial_particles(s, from_bed, &bed);
            start.from_state = bed.from_state;
            start.state_step = bed.state_step;
            start.held = bed.held;
        }
        check_fits(with_held_piles(s, start.held), start.resumed, checkpoint_path(options.out_dir));
        return start;
    }
    if (options.resume && fs::exists(fs::path(options.out_dir) / "summary.yaml"))
        throw InputError(Problem{options.out_dir, 0, 0, "",
                                 "this run has finished (summary.yaml exists, no checkpoint): nothing to resume "
                                 "(run without --resume to start again)"});
    start.particles = initial_particles(s, start.from_bed, &start);
    if (!start.from_bed && !s.preparation.save_bed.empty() &&
        !writable_folder(fs::path(scenario_relative(s, s.preparation.save_bed)).parent_path(), false))
        throw InputError(Problem{s.file, 0, 0, "preparation.save_bed",
                                 "cannot write '" + scenario_relative(s, s.preparation.save_bed) +
                                     "' (a path in a writable folder)"});
    return start;
}

void open_run_folder(const RunOptions& options, const RunStart& start, const TimeStepChoice& time_step)
{
    auto notice = [&](const std::string& text) {
        if (options.notice) options.notice(text);
    };
    const fs::path summary_path = fs::path(options.out_dir) / "summary.yaml";
    if (options.resume && !start.resuming)
        notice("nothing to resume in " + options.out_dir + " (no checkpoint): the run starts from the beginning");
    if (!options.resume && fs::exists(summary_path))
        notice(options.out_dir + " holds a finished run: it is replaced");
    open_out_dir(options.out_dir);

    // the output files: new, or cut back to the checkpoint and continued
    const std::string dir = options.out_dir;
    if (start.resuming) {
        const Checkpoint& c = start.resumed;
        fs::resize_file(dir + "/series.csv", c.series_bytes);
        fs::resize_file(dir + "/crush_events.csv", c.crush_bytes);
        fs::resize_file(dir + "/preparation.csv", c.preparation_bytes);
        fs::remove(summary_path);   // of a run stopped unhealthy
        remove_frames_from(dir, c.frames_written);
    } else {
        clear_earlier_run(dir);
        write_file_atomically(dir + "/run.yaml", "# crushbox " + options.version + "\n" + physics_revision_prefix +
                                                     std::to_string(physics_revision) + "\n# command: " + options.command_line +
                                                     "\n# " + time_step.explain() + "\n" +
                                                     (start.bed_bytes.empty() ? "" : run_yaml_bed_prefix + start.bed_bytes + "\n") +
                                                     options.resolved_yaml);
    }
}

} // namespace crushbox
