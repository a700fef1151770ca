// The command line of docs/command-line.md: run, check, render, sweep, gather, --help, --version; exit statuses 0/1/2/3.
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "cairo/cairo_pictures.hpp"
#include "files/atomic_file.hpp"
#include "files/output_columns.hpp"
#include "input/key_reference.hpp"
#include "input/pile_report.hpp"
#include "input/sample_fit_check.hpp"
#include "input/scenario_check.hpp"
#include "input/scenario_warnings.hpp"
#include "model/input_error.hpp"
#include "physics/health.hpp"
#include "run/run.hpp"
#include "run/movie.hpp"
#include "run/run_start.hpp"
#include "run/stop_signal.hpp"
#include "sweep/gather.hpp"
#include "sweep/sweep_command.hpp"
#include "yaml/yaml_scenario.hpp"

#ifndef CRUSHBOX_VERSION
#define CRUSHBOX_VERSION "0.0.0"
#endif

namespace {

using namespace crushbox;

constexpr int exit_done = 0;
constexpr int exit_other = 1;
constexpr int exit_bad_input = 2;
constexpr int exit_unhealthy = 3;

const char* usage =
    "usage: crushbox run FILE.yaml [--out DIR] [--set KEY=VALUE]... [--quiet] [--resume]\n"
    "       crushbox check FILE.yaml [--set KEY=VALUE]...\n"
    "       crushbox render DIR [--movie]\n"
    "       crushbox sweep FILE.yaml [--jobs N] [--out DIR] [--beds-from DIR] [--only KEY=VALUES] [--quiet] [--slurm [--slurm-option=OPT]...]\n"
    "       crushbox gather DIR\n"
    "       crushbox keys [output]\n"
    "       crushbox --help | COMMAND --help | --version\n";

const char* help_run =
    "crushbox run FILE.yaml [--out DIR] [--set KEY=VALUE]... [--quiet] [--resume]\n"
    "  Runs the scenario: prepares the sample (or reads its bed), drives the piles one after another,\n"
    "  writes run.yaml, preparation.csv, series.csv, crush_events.csv, particles_final.csv, summary.yaml.\n"
    "  --out DIR          output folder (default: output.directory, else runs/<name>)\n"
    "  --set KEY=VALUE    override one key: dotted path, list index as a number (piles.0.depth=0.15)\n"
    "  --quiet            print only errors (no warnings, no progress)\n"
    "  --resume           continue a killed run from its last checkpoint\n"
    "Exit status: 0 done, 2 bad input or an output that cannot be written (full disk), 3 the simulation\n"
    "became unhealthy (summary.yaml says where), 130 / 143 stopped by SIGINT / SIGTERM (resume with\n"
    "--resume), 1 anything else.\n";

const char* help_check =
    "crushbox check FILE.yaml [--set KEY=VALUE]...\n"
    "  Validates the scenario and prints it with every default filled in, as YAML (a polygon pile's edges\n"
    "  and their faces as comments after it); warnings go to stderr. Exit 0 or 2.\n"
    "  Every key with its default, unit and meaning: crushbox keys (docs/scenario-keys.md).\n";

const char* help_keys =
    "crushbox keys [output]\n"
    "  Prints every scenario key with its default, unit, the method that uses it and its meaning, as\n"
    "  Markdown (docs/scenario-keys.md). With `output`: every output file and column with its unit\n"
    "  (docs/output-files.md).\n";

const char* help_render =
    "crushbox render DIR [--movie]\n"
    "  Redraws the pictures of a run from its saved frames and CSV files. With --movie, also joins the\n"
    "  frames' pictures (frames/NNNN.png, at output.frames_at and every output.frames_every) into\n"
    "  DIR/movie.mp4 (also named DIR/drive.mp4), 10 frames a second (needs Debian's ffmpeg).\n";

const char* help_sweep =
    "crushbox sweep FILE.yaml [--jobs N] [--out DIR] [--beds-from DIR] [--only KEY=VALUES] [--quiet] [--slurm [--slurm-option=OPT]...]\n"
    "  Runs every combination of the sweep file's grid as one ordinary run of its base scenario with\n"
    "  --set KEY=VALUE overrides, in DIR/<key=value,...>/ (DIR: --out, else runs/<sweep>); the bed runs\n"
    "  first, in DIR/beds/. Writes DIR/runs.csv (the list of runs), beds.csv, sweep.yaml, then the tables\n"
    "  of crushbox gather. Running it again skips finished runs and resumes those with a checkpoint.\n"
    "  Each run's exit status is in its folder's exit_status, its error messages in log.txt.\n"
    "  --jobs N           local workers, each run on one thread (default: the number of cores)\n"
    "  --out DIR          the sweep folder\n"
    "  --beds-from DIR    copy each bed it needs from another sweep folder DIR, where DIR made it finished\n"
    "                     at the same settings (the same bed scenario and keys, physics revision)\n"
    "  --only KEY=V1,V2   run only the grid's combinations whose KEY is one of the values, and their beds\n"
    "                     (repeatable: each must hold), e.g. --only seed=3,4 to add two beds to a study;\n"
    "                     the tables still show the whole grid. Local sweeps only\n"
    "  --quiet            no progress line; failed runs are still reported\n"
    "  --slurm            write bed.sbatch, runs.sbatch and gather.sbatch (job arrays) into DIR and submit\n"
    "                     them with sbatch instead of running locally; prints the job ids\n"
    "  --slurm-option=OPT an #SBATCH line for every script, e.g. --slurm-option=--time=04:00:00 (repeatable)\n"
    "Sweep file keys: sweep, scenario, bed {scenario, per}, grid, group_by, figures, study (docs/sweeps.md).\n"
    "Exit status: 0 every run succeeded (or the jobs were submitted), 2 bad sweep file or option,\n"
    "3 some run became unhealthy, 1 some other run failed or its bed did, 130 / 143 stopped by SIGINT /\n"
    "SIGTERM (passed on to the running runs; the same command again continues).\n";

const char* help_gather =
    "crushbox gather DIR\n"
    "  Tables and charts of a sweep folder (local or Slurm): sweep.csv (one row per run: the swept values,\n"
    "  exit_status, every summary.yaml figure), groups.csv (group_by keys, figure, count, mean, std,\n"
    "  stderr; std is the sample standard deviation, stderr = std / sqrt(count)), charts/<figure>.png\n"
    "  (mean +- 2 standard errors per group) and sweep.md (the groups as a Markdown table).\n"
    "  Only finished runs (summary.yaml, no checkpoint, exit status 0) enter the statistics. Exit 0 or 2.\n";

struct Arguments {
    std::string command, file, out;
    std::vector<std::string> sets;
    bool quiet = false, resume = false, movie = false, help = false, version = false;
    int jobs = 0;                              // sweep
    bool slurm = false;                        // sweep
    std::vector<std::string> slurm_options;    // sweep
    std::string beds_from;                     // sweep
    std::vector<std::string> only;             // sweep: KEY=VALUE[,VALUE...]
};

int bad_usage(const std::string& message)
{
    std::fprintf(stderr, "crushbox: error: %s\n%s", message.c_str(), usage);
    return exit_bad_input;
}

// returns -1 when parsing succeeded, else the exit status
int parse(int argc, char** argv, Arguments& a)
{
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        auto value = [&](std::string& out) {
            if (i + 1 >= argc) return false;
            out = argv[++i];
            return true;
        };
        if (arg == "--help" || arg == "-h") a.help = true;
        else if (arg == "--version") a.version = true;
        else if (arg == "--quiet" || arg == "-q") a.quiet = true;
        else if (arg == "--resume") a.resume = true;
        else if (arg == "--movie") a.movie = true;
        else if (arg == "--out") {
            if (!value(a.out)) return bad_usage("--out needs a folder");
        } else if (arg.rfind("--out=", 0) == 0) a.out = arg.substr(6);
        else if (arg == "--set") {
            std::string kv;
            if (!value(kv)) return bad_usage("--set needs KEY=VALUE");
            a.sets.push_back(kv);
        } else if (arg.rfind("--set=", 0) == 0) a.sets.push_back(arg.substr(6));
        else if (arg == "--jobs" || arg.rfind("--jobs=", 0) == 0) {
            std::string n = arg.size() > 6 ? arg.substr(7) : "";
            if (n.empty() && !value(n)) return bad_usage("--jobs needs a number");
            if (n.empty() || n.find_first_not_of("0123456789") != std::string::npos || std::stoi(n) < 1)
                return bad_usage("--jobs needs a whole number of workers, 1 or more (not '" + n + "')");
            a.jobs = std::stoi(n);
        } else if (arg == "--beds-from") {
            if (!value(a.beds_from)) return bad_usage("--beds-from needs a sweep folder");
        } else if (arg.rfind("--beds-from=", 0) == 0) a.beds_from = arg.substr(12);
        else if (arg == "--only" || arg.rfind("--only=", 0) == 0) {
            std::string o = arg.size() > 6 ? arg.substr(7) : "";
            if (o.empty() && !value(o)) return bad_usage("--only needs a grid key and its values, KEY=VALUE[,VALUE...]");
            a.only.push_back(o);
        }
        else if (arg == "--slurm") a.slurm = true;
        else if (arg == "--slurm-option" || arg.rfind("--slurm-option=", 0) == 0) {
            std::string o = arg.size() > 14 ? arg.substr(15) : "";
            if (o.empty() && !value(o)) return bad_usage("--slurm-option needs an sbatch option such as --time=01:00:00");
            if (o.empty() || o[0] != '-' || o.find('\n') != std::string::npos)
                return bad_usage("--slurm-option needs an sbatch option starting with - (not '" + o + "')");
            a.slurm_options.push_back(o);
        }
        else if (!arg.empty() && arg[0] == '-') return bad_usage("unknown option '" + arg + "'");
        else if (a.command.empty()) a.command = arg;
        else if (a.file.empty()) a.file = arg;
        else return bad_usage("unexpected argument '" + arg + "'");
    }
    return -1;
}

std::string command_line(int argc, char** argv)
{
    std::string s;
    for (int i = 0; i < argc; ++i) s += (i ? " " : "") + std::string(argv[i]);
    return s;
}

// read, apply --set, validate (then, when valid, the sample against the container and the piles):
// prints the warnings unless quiet, throws InputError with every problem; `where` is where each key was written
Scenario load_checked(const Arguments& a, SourceMap& where)
{
    std::vector<Problem> problems;
    Scenario scenario = load_scenario(a.file, a.sets, where, problems);
    add_new_keys(problems, check_scenario(scenario, where, saved_bed_of));
    if (!a.quiet)
        for (const Problem& w : scenario_warnings(scenario, where)) std::fprintf(stderr, "%s\n", format_warning(w).c_str());
    if (problems.empty()) problems = check_sample_fit(scenario, where);
    if (problems.empty()) problems = check_start(scenario, where);
    if (!problems.empty()) throw InputError(problems);
    return scenario;
}

int dispatch(const Arguments& a, int argc, char** argv)
{
    if (a.command == "keys") {
        std::fputs((a.file == "output" ? output_reference_markdown() : key_reference_markdown()).c_str(), stdout);
        return exit_done;
    }
    if (a.command == "check") {
        SourceMap where;
        const Scenario s = load_checked(a, where);
        std::fputs((scenario_to_yaml(s) + polygon_face_report(s)).c_str(), stdout);
        return exit_done;
    }
    if (a.command == "run") {
        SourceMap where;
        const Scenario s = load_checked(a, where);
        RunOptions o;
        o.out_dir = a.out.empty() ? default_out_dir(s) : a.out;
        o.resolved_yaml = scenario_to_yaml(s);
        o.identity_yaml = scenario_to_yaml(checkpoint_identity(s));
        o.version = CRUSHBOX_VERSION;
        o.command_line = command_line(argc, argv);
        o.quiet = a.quiet;
        o.resume = a.resume;
        if (!a.quiet) o.notice = [](const std::string& text) { std::fprintf(stderr, "crushbox: %s\n", text.c_str()); };
        o.warn = [&where](const std::string& key_path, const std::string& text) {
            std::fprintf(stderr, "%s\n", format_warning(where.at(key_path, text)).c_str());
        };
        install_stop_handlers();
        run_scenario(s, o);
        if (!a.quiet) std::fprintf(stderr, "crushbox: done: %s\n", o.out_dir.c_str());
        return exit_done;
    }
    if (a.command == "sweep") {
        if (!a.slurm_options.empty() && !a.slurm) throw InputError(Problem{"--slurm-option", 0, 0, "", "needs --slurm"});
        return sweep_command(SweepOptions{a.file, a.out, a.jobs, a.quiet, a.slurm, a.slurm_options, a.beds_from, a.only});
    }
    if (a.command == "gather") {
        const GatherResult g = gather(a.file);
        for (const std::string& w : g.warnings) std::fprintf(stderr, "crushbox: warning: %s\n", w.c_str());
        if (!a.quiet)
            std::fprintf(stderr, "crushbox: gathered %s: %d runs, %d finished, %d failed\n", a.file.c_str(), g.runs,
                         g.finished, g.failed);
        return exit_done;
    }
    const std::filesystem::path dir(a.file);
    if (!std::filesystem::is_directory(dir) ||
        (!std::filesystem::exists(dir / "frames") && !std::filesystem::exists(dir / "series.csv")))
        throw InputError(Problem{a.file, 0, 0, "", "not a run folder with frames/ or series.csv (the output folder of crushbox run)"});
    render_run(a.file);
    if (!a.quiet) std::fprintf(stderr, "crushbox: drew the pictures of %s\n", a.file.c_str());
    if (a.movie) {
        const int frames = make_movie(a.file);
        if (!a.quiet)
            std::fprintf(stderr, "crushbox: made %s/movie.mp4 (%d frames, %d a second)\n", a.file.c_str(), frames, movie_frames_per_s);
    }
    return exit_done;
}

// glibc returns large freed blocks to the system and takes fresh pages for the next ones. A box2d
// run throws its Box2D world away at every checkpoint step (exact resume, docs/beds-and-resume.md)
// and builds one of the same size, so each rebuild would fault its arrays in again (the soft engine
// is not rebuilt: it exports its state). Kept in the process, freed memory is reused: on the quick
// scenario 1,050 page faults instead of 8,120 (/usr/bin/time), the same files either way.
void keep_freed_memory()
{
#ifdef __GLIBC__
    mallopt(M_MMAP_THRESHOLD, 32 << 20);   // blocks below 32 MB (glibc's upper limit) from the heap
    mallopt(M_TRIM_THRESHOLD, 1 << 30);    // and the heap's free top kept up to 1 GB
#endif
}

// The soft method's threads (solver.threads) wait for each other at every step. libgomp's default
// is to spin for a while first, which is fastest on idle cores but stalls a step for a whole time
// slice whenever another program has a core: the quick scenario on 2 threads (every step threaded)
// beside one busy core did not finish preparing in 15 min with the default, and took 58 s waiting
// passively (20 s on one thread; docs/performance.md). libgomp reads OMP_WAIT_POLICY as it loads,
// before main, so a run started without it (or with it empty, which libgomp takes as unset) starts
// itself again with it set to passive; a user's own OMP_WAIT_POLICY (active on cores of its own) is kept.
void wait_passively(char** argv, bool quiet)
{
    if (const char* own = std::getenv("OMP_WAIT_POLICY"); own && *own) return;
    if (setenv("OMP_WAIT_POLICY", "passive", 1) != 0) return;
    execv("/proc/self/exe", argv);   // returns only when it fails (no /proc): libgomp's default stays
    if (!quiet)
        std::fprintf(stderr, "crushbox: note: could not start again with OMP_WAIT_POLICY=passive (/proc/self/exe: %s); "
                             "threads spin while they wait: set OMP_WAIT_POLICY yourself (docs/performance.md)\n",
                     std::strerror(errno));
}

} // namespace

int main(int argc, char** argv)
{
    keep_freed_memory();
    Arguments a;
    if (const int status = parse(argc, argv, a); status >= 0) return status;
    if (a.version) return std::printf("crushbox %s\n", CRUSHBOX_VERSION), exit_done;
    if (a.command == "run" && !a.help) wait_passively(argv, a.quiet);
    if (a.command.empty()) {
        if (a.help) return std::fputs(usage, stdout), exit_done;
        return bad_usage("no command given");
    }
    if (a.command != "run" && a.command != "check" && a.command != "render" && a.command != "sweep" && a.command != "gather" &&
        a.command != "keys")
        return bad_usage("unknown command '" + a.command + "' (run, check, render, sweep, gather or keys)");
    if (a.help) {
        std::fputs(a.command == "run"      ? help_run
                   : a.command == "check"  ? help_check
                   : a.command == "sweep"  ? help_sweep
                   : a.command == "gather" ? help_gather
                   : a.command == "keys"   ? help_keys
                                           : help_render,
                   stdout);
        return exit_done;
    }
    if ((a.jobs > 0 || a.slurm || !a.slurm_options.empty() || !a.beds_from.empty() || !a.only.empty()) && a.command != "sweep")
        return bad_usage("--jobs, --beds-from, --only, --slurm and --slurm-option belong to crushbox sweep");
    if (a.movie && a.command != "render") return bad_usage("--movie belongs to crushbox render");
    if ((!a.sets.empty() || a.resume) && a.command != "run" && a.command != "check")
        return bad_usage("--set and --resume belong to crushbox run (a sweep sets its values in the sweep file's grid)");
    if (a.command == "keys" && !a.file.empty() && a.file != "output")
        return bad_usage("keys takes nothing, or 'output'");
    if (a.file.empty() && a.command != "keys")
        return bad_usage(a.command == "render" || a.command == "gather" ? a.command + " needs a folder"
                         : a.command == "sweep" ? "sweep needs a sweep file" : a.command + " needs a scenario file");

    try {
        return dispatch(a, argc, argv);
    } catch (const InputError& e) {
        for (const Problem& p : e.problems()) std::fprintf(stderr, "%s\n", format_problem(p).c_str());
        return exit_bad_input;
    } catch (const WriteError& e) {
        std::fprintf(stderr, "\ncrushbox: error: %s (the last checkpoint, if any, is left as it was)\n", e.what());
        return exit_bad_input;
    } catch (const Stopped& e) {
        std::fprintf(stderr, "\ncrushbox: %s\n", e.what());
        return e.exit_status();
    } catch (const HealthError& e) {
        std::fprintf(stderr, "\ncrushbox: unhealthy: %s\n", e.what());
        return exit_unhealthy;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "crushbox: error: %s\n", e.what());
        return exit_other;
    }
}
