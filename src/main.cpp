// The command line of SPEC section 1: run, check, render, --help, --version; exit statuses 0/1/2/3.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "health.hpp"
#include "input_error.hpp"
#include "cairo_pictures.hpp"
#include "atomic_file.hpp"
#include "run.hpp"
#include "stop_signal.hpp"
#include "scenario_check.hpp"
#include "yaml_scenario.hpp"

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
    "       crushbox render DIR\n"
    "       crushbox --help | COMMAND --help | --version\n";

const char* help_run =
    "crushbox run FILE.yaml [--out DIR] [--set KEY=VALUE]... [--quiet] [--resume]\n"
    "  Runs the scenario: prepares the sample (or reads its bed), drives the piles one after another,\n"
    "  writes run.yaml, preparation.csv, series.csv, crush_events.csv, particles_final.csv, summary.yaml.\n"
    "  --out DIR          output folder (default: output.directory, else runs/<name>)\n"
    "  --set KEY=VALUE    override one key: dotted path, list index as a number (piles.0.depth=0.15)\n"
    "  --quiet            print only errors\n"
    "  --resume           continue a killed run from its last checkpoint\n"
    "Exit status: 0 done, 2 bad input or an output that cannot be written (full disk), 3 the simulation\n"
    "became unhealthy (summary.yaml says where), 130 / 143 stopped by SIGINT / SIGTERM (resume with\n"
    "--resume), 1 anything else.\n";

const char* help_check =
    "crushbox check FILE.yaml [--set KEY=VALUE]...\n"
    "  Validates the scenario and prints it with every default filled in, as YAML. Exit 0 or 2.\n";

const char* help_render =
    "crushbox render DIR\n"
    "  Redraws the pictures of a run from its saved frames and CSV files.\n";

struct Arguments {
    std::string command, file, out;
    std::vector<std::string> sets;
    bool quiet = false, resume = false, help = false, version = false;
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
        else if (arg == "--out") {
            if (!value(a.out)) return bad_usage("--out needs a folder");
        } else if (arg.rfind("--out=", 0) == 0) a.out = arg.substr(6);
        else if (arg == "--set") {
            std::string kv;
            if (!value(kv)) return bad_usage("--set needs KEY=VALUE");
            a.sets.push_back(kv);
        } else if (arg.rfind("--set=", 0) == 0) a.sets.push_back(arg.substr(6));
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

// read, apply --set, validate: throws InputError with every problem
Scenario load_checked(const Arguments& a)
{
    SourceMap where;
    std::vector<Problem> problems;
    Scenario scenario = load_scenario(a.file, a.sets, where, problems);
    for (Problem& p : check_scenario(scenario, where)) problems.push_back(std::move(p));
    if (!problems.empty()) throw InputError(problems);
    return scenario;
}

int dispatch(const Arguments& a, int argc, char** argv)
{
    if (a.command == "check") {
        const Scenario s = load_checked(a);
        std::fputs(scenario_to_yaml(s).c_str(), stdout);
        return exit_done;
    }
    if (a.command == "run") {
        const Scenario s = load_checked(a);
        RunOptions o;
        o.out_dir = a.out.empty() ? default_out_dir(s) : a.out;
        o.resolved_yaml = scenario_to_yaml(s);
        o.version = CRUSHBOX_VERSION;
        o.command_line = command_line(argc, argv);
        o.quiet = a.quiet;
        o.resume = a.resume;
        if (!a.quiet) o.notice = [](const std::string& text) { std::fprintf(stderr, "crushbox: %s\n", text.c_str()); };
        install_stop_handlers();
        run_scenario(s, o);
        if (!a.quiet) std::fprintf(stderr, "crushbox: done: %s\n", o.out_dir.c_str());
        return exit_done;
    }
    const std::filesystem::path dir(a.file);
    if (!std::filesystem::is_directory(dir) ||
        (!std::filesystem::exists(dir / "frames") && !std::filesystem::exists(dir / "series.csv")))
        throw InputError(Problem{a.file, 0, 0, "", "not a run folder with frames/ or series.csv (the output folder of crushbox run)"});
    render_run(a.file);
    if (!a.quiet) std::fprintf(stderr, "crushbox: drew the pictures of %s\n", a.file.c_str());
    return exit_done;
}

} // namespace

int main(int argc, char** argv)
{
    Arguments a;
    if (const int status = parse(argc, argv, a); status >= 0) return status;
    if (a.version) return std::printf("crushbox %s\n", CRUSHBOX_VERSION), exit_done;
    if (a.command.empty()) {
        if (a.help) return std::fputs(usage, stdout), exit_done;
        return bad_usage("no command given");
    }
    if (a.command != "run" && a.command != "check" && a.command != "render")
        return bad_usage("unknown command '" + a.command + "' (run, check or render)");
    if (a.help) {
        std::fputs(a.command == "run" ? help_run : a.command == "check" ? help_check : help_render, stdout);
        return exit_done;
    }
    if (a.file.empty()) return bad_usage(a.command == "render" ? "render needs a run folder" : a.command + " needs a scenario file");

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
