// The speed/accuracy chart: the reference scene (bench/reference.yaml, a flat pile driven 6 cm into a
// compacted bed of 900 discs) run by the real crushbox binary over a grid of solver settings, each against
// the most refined run. A benchmark: it prints a table and writes files; it asserts nothing.
//
//   speed_accuracy [CRUSHBOX] [--quick] [--only NAME]
//
//   CRUSHBOX     the binary (default build/crushbox)
//   --quick      3 settings (reference, defaults, time_step 5e-5) driven 2 cm instead of 6: a smoke test
//   --only NAME  run one setting of the grid again; the table and chart are rebuilt from every run on disk
//
// The bed is made once by bench/reference_bed.yaml (results/reference.bed, kept while it exists), so every
// setting drives into the same bed. Each setting runs into results/runs/<setting>/ (quick: results/runs/quick/),
// with crushbox's output, its stdout and stderr (output.txt) and its exit status (bench_status.txt).
// From summary.yaml: final_tip_N, final_total_N, crushed, wall_s, max_overlap_fraction,
// force_balance_error_mean; exit status 3 (unhealthy) is recorded as failed, with crushbox's message.
// Errors are relative to the reference run: |tip - tip_ref| / |tip_ref|, the same for total and crushes.
// Writes results/speed_accuracy.csv and results/speed_accuracy.png (quick: *_quick.csv, *_quick.png).
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cairo_scatter.hpp"
#include "csv_writer.hpp"

namespace fs = std::filesystem;
using crushbox::CsvWriter;

namespace {

constexpr int exit_unhealthy = 3;   // crushbox's exit status for a run stopped by the health check
constexpr double quick_depth_m = 0.02;
constexpr double quick_final_average_m = 0.01;

// one point of the grid: every solver key the benchmark varies, with the scenario defaults
struct Setting {
    std::string name;
    double time_step = 1e-4;             // s
    int velocity_iterations = 8;
    int position_iterations = 3;
    double advance_per_step = 1e-5;      // m
    double min_fragment_radius = 2e-4;   // m
    bool continuous = false;
    int breakage_every = 1;              // steps
};

const char* reference_name = "reference";

std::vector<Setting> full_grid()
{
    auto with = [](std::string name, auto change) {
        Setting s;
        s.name = std::move(name);
        change(s);
        return s;
    };
    return {
        // the most refined run first: every other row is measured against it
        with(reference_name, [](Setting& s) { s.time_step = 1.25e-5, s.velocity_iterations = 30, s.position_iterations = 10, s.advance_per_step = 2.5e-6; }),
        with("defaults", [](Setting&) {}),
        with("dt_5e-5", [](Setting& s) { s.time_step = 5e-5; }),
        with("dt_2.5e-5", [](Setting& s) { s.time_step = 2.5e-5; }),
        with("dt_1.25e-5", [](Setting& s) { s.time_step = 1.25e-5; }),
        with("iterations_4_2", [](Setting& s) { s.velocity_iterations = 4, s.position_iterations = 2; }),
        with("iterations_16_6", [](Setting& s) { s.velocity_iterations = 16, s.position_iterations = 6; }),
        with("iterations_30_10", [](Setting& s) { s.velocity_iterations = 30, s.position_iterations = 10; }),
        with("advance_2e-5", [](Setting& s) { s.advance_per_step = 2e-5; }),
        with("advance_5e-6", [](Setting& s) { s.advance_per_step = 5e-6; }),
        with("min_fragment_5e-4", [](Setting& s) { s.min_fragment_radius = 5e-4; }),
        with("continuous", [](Setting& s) { s.continuous = true; }),
        with("breakage_every_10", [](Setting& s) { s.breakage_every = 10; }),
        with("dt_5e-5_advance_5e-6", [](Setting& s) { s.time_step = 5e-5, s.advance_per_step = 5e-6; }),
        with("dt_2.5e-5_advance_5e-6", [](Setting& s) { s.time_step = 2.5e-5, s.advance_per_step = 5e-6; }),
        with("dt_5e-5_iterations_16_6", [](Setting& s) { s.time_step = 5e-5, s.velocity_iterations = 16, s.position_iterations = 6; }),
    };
}

std::vector<Setting> quick_grid()
{
    std::vector<Setting> grid;
    for (const Setting& s : full_grid())
        if (s.name == reference_name || s.name == "defaults" || s.name == "dt_5e-5") grid.push_back(s);
    return grid;
}

// what one run left: crushbox's numbers, or why there are none
struct Result {
    std::string status = "not run";   // ok | failed (exit 3, unhealthy) | error N | not run
    std::string message;              // crushbox's last words when not ok
    double wall_s = NAN;              // s, summary.yaml (or measured here when the run stopped early)
    double tip_N = NAN, total_N = NAN;
    double crushed = NAN;
    double max_overlap = NAN, balance_error = NAN;
    bool ok() const { return status == "ok"; }
};

std::string number(double v)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.10g", v);
    return buffer;
}

std::string shell_quote(const std::string& s)
{
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

std::string read_text(const fs::path& path)
{
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// the first `key: value` of a flat reading of summary.yaml (list dashes and indentation dropped)
std::map<std::string, std::string> read_keys(const fs::path& path)
{
    std::map<std::string, std::string> keys;
    std::istringstream in(read_text(path));
    for (std::string line; std::getline(in, line);) {
        std::size_t start = line.find_first_not_of(" -");
        if (start == std::string::npos) continue;
        const std::size_t colon = line.find(": ", start);
        if (colon == std::string::npos) continue;
        keys.emplace(line.substr(start, colon - start), line.substr(colon + 2));
    }
    return keys;
}

double key_number(const std::map<std::string, std::string>& keys, const std::string& key)
{
    const auto it = keys.find(key);
    return it == keys.end() ? NAN : std::atof(it->second.c_str());
}

// the line of crushbox's output that says why it stopped
std::string stop_message(const fs::path& output)
{
    std::istringstream in(read_text(output));
    std::string last, flagged;
    for (std::string line; std::getline(in, line);) {
        if (line.find_first_not_of(" \r\t") == std::string::npos) continue;
        last = line;
        if (line.find("crushbox: unhealthy:") != std::string::npos || line.find("crushbox: error:") != std::string::npos)
            flagged = line;
    }
    return flagged.empty() ? last : flagged;
}

// a run's result, from what it left in its folder
Result collect(const fs::path& dir)
{
    Result r;
    const auto status = read_keys(dir / "bench_status.txt");
    if (!status.count("exit_status")) return r;
    const int exit_status = std::atoi(status.at("exit_status").c_str());
    r.wall_s = key_number(status, "wall_s");
    if (exit_status != 0) {
        r.status = exit_status == exit_unhealthy ? "failed" : "error " + std::to_string(exit_status);
        r.message = stop_message(dir / "output.txt");
        return r;
    }
    const auto summary = read_keys(dir / "summary.yaml");
    if (!summary.count("final_total_N")) {
        r.status = "error (no summary)";
        return r;
    }
    r.status = "ok";
    r.tip_N = key_number(summary, "final_tip_N");
    r.total_N = key_number(summary, "final_total_N");
    r.crushed = key_number(summary, "crushed");
    r.wall_s = key_number(summary, "wall_s");
    r.max_overlap = key_number(summary, "max_overlap_fraction");
    r.balance_error = key_number(summary, "force_balance_error_mean");
    return r;
}

// runs crushbox into `dir` (emptied first); its exit status and wall time go to bench_status.txt
void run_crushbox(const std::string& binary, const fs::path& scenario, const fs::path& dir,
                  const std::vector<std::string>& sets)
{
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::string command = shell_quote(binary) + " run " + shell_quote(scenario.string()) + " --out " +
                          shell_quote(dir.string()) + " --quiet";
    for (const std::string& s : sets) command += " --set " + shell_quote(s);
    command += " > " + shell_quote((dir / "output.txt").string()) + " 2>&1";
    const auto start = std::chrono::steady_clock::now();
    const int raw = std::system(command.c_str());
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const int exit_status = raw != -1 && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    std::ofstream(dir / "bench_status.txt") << "exit_status: " << exit_status << "\nwall_s: " << number(wall) << "\n";
}

std::vector<std::string> overrides(const Setting& s, bool quick)
{
    std::vector<std::string> sets = {
        "solver.time_step=" + number(s.time_step),
        "solver.velocity_iterations=" + std::to_string(s.velocity_iterations),
        "solver.position_iterations=" + std::to_string(s.position_iterations),
        "solver.continuous=" + std::string(s.continuous ? "true" : "false"),
        "piles.0.advance_per_step=" + number(s.advance_per_step),
        "breakage.min_fragment_radius=" + number(s.min_fragment_radius),
        "breakage.every=" + std::to_string(s.breakage_every),
    };
    if (quick) {
        sets.push_back("piles.0.depth=" + number(quick_depth_m));
        sets.push_back("output.final_average=" + number(quick_final_average_m));
    }
    return sets;
}

double relative_error(double value, double reference)
{
    if (!std::isfinite(value) || !std::isfinite(reference) || reference == 0) return NAN;
    return std::abs(value - reference) / std::abs(reference);
}

struct Row {
    Setting setting;
    Result result;
    double err_tip = NAN, err_total = NAN, err_crushed = NAN;
};

Row make_row(const Setting& s, const Result& r, const std::optional<Result>& reference)
{
    Row row{s, r};
    if (r.ok() && reference && reference->ok()) {
        row.err_tip = relative_error(r.tip_N, reference->tip_N);
        row.err_total = relative_error(r.total_N, reference->total_N);
        row.err_crushed = relative_error(r.crushed, reference->crushed);
    }
    return row;
}

std::string cell(double v) { return std::isfinite(v) ? number(v) : std::string(); }

void print_header()
{
    std::printf("%-26s %-18s %9s %10s %10s %7s %8s %9s %8s %8s %8s\n", "setting", "status", "wall_s", "tip_N", "total_N",
                "crushed", "err_tip", "err_total", "err_crush", "overlap", "balance");
    std::fflush(stdout);
}

void print_row(const Row& row)
{
    const Result& r = row.result;
    auto f = [](double v, const char* format) {
        char buffer[32];
        if (!std::isfinite(v)) return std::string("-");
        std::snprintf(buffer, sizeof buffer, format, v);
        return std::string(buffer);
    };
    std::printf("%-26s %-18s %9s %10s %10s %7s %8s %9s %8s %8s %8s\n", row.setting.name.c_str(), r.status.c_str(),
                f(r.wall_s, "%.1f").c_str(), f(r.tip_N, "%.1f").c_str(), f(r.total_N, "%.1f").c_str(),
                f(r.crushed, "%.0f").c_str(), f(row.err_tip, "%.3f").c_str(), f(row.err_total, "%.3f").c_str(),
                f(row.err_crushed, "%.3f").c_str(), f(r.max_overlap, "%.3f").c_str(), f(r.balance_error, "%.3f").c_str());
    if (!r.ok() && !r.message.empty()) std::printf("    %s\n", r.message.c_str());
    std::fflush(stdout);
}

void write_csv(const fs::path& path, const std::vector<Row>& rows)
{
    CsvWriter csv(path.string(), {"setting", "time_step", "velocity_iterations", "position_iterations", "advance_per_step",
                                  "min_fragment_radius", "continuous", "breakage_every", "status", "wall_s", "tip_N",
                                  "total_N", "crushed", "err_tip", "err_total", "err_crushed", "max_overlap",
                                  "balance_error"});
    for (const Row& row : rows) {
        const Setting& s = row.setting;
        const Result& r = row.result;
        csv.row({s.name, s.time_step, s.velocity_iterations, s.position_iterations, s.advance_per_step,
                 s.min_fragment_radius, s.continuous ? "true" : "false", s.breakage_every, r.status, cell(r.wall_s),
                 cell(r.tip_N), cell(r.total_N), cell(r.crushed), cell(row.err_tip), cell(row.err_total),
                 cell(row.err_crushed), cell(r.max_overlap), cell(r.balance_error)});
    }
}

// which error a chart plots against wall time
enum class ChartError { total, crushed };

// wall time against an error; the non-dominated runs joined by a line
void write_chart(const fs::path& path, const std::vector<Row>& rows, bool quick, ChartError error)
{
    crushbox::ScatterChart chart;
    chart.title = std::string("Speed and accuracy: flat pile driven ") + (quick ? "2" : "6") +
                  " cm into 900 discs, against the most refined run";
    chart.x_label = "Wall time of the run (s)";
    chart.y_label = error == ChartError::total ? "Error in final total resistance |F - F_ref| / F_ref"
                                               : "Error in the number of crushes |n - n_ref| / n_ref";
    chart.failed_label = "failed (unhealthy)";
    std::vector<std::size_t> candidates;   // runs that can be on the front
    for (const Row& row : rows) {
        const Result& r = row.result;
        if (r.status == "not run" || !std::isfinite(r.wall_s)) continue;
        if (row.setting.name == reference_name) {
            if (r.ok()) chart.x_marks.emplace_back(r.wall_s, "reference");
            continue;
        }
        const double err = error == ChartError::total ? row.err_total : row.err_crushed;
        if (r.ok() && !std::isfinite(err)) continue;   // no reference to compare with
        crushbox::ScatterPoint p;
        p.label = row.setting.name;
        p.x = r.wall_s;
        p.failed = !r.ok();
        p.y = p.failed ? 0 : err;
        if (!p.failed) candidates.push_back(chart.points.size());
        chart.points.push_back(p);
    }
    // Pareto front: no other run is both faster (or as fast) and more accurate (or as accurate)
    std::sort(candidates.begin(), candidates.end(), [&](std::size_t a, std::size_t b) {
        const auto &pa = chart.points[a], &pb = chart.points[b];
        return pa.x < pb.x || (pa.x == pb.x && pa.y < pb.y);
    });
    double best = INFINITY;
    for (std::size_t i : candidates)
        if (chart.points[i].y < best) {
            chart.line.push_back(i);
            best = chart.points[i].y;
        }
    crushbox::draw_scatter_png(chart, path.string());
}

int usage(const char* message)
{
    std::fprintf(stderr, "speed_accuracy: %s\nusage: speed_accuracy [CRUSHBOX] [--quick] [--only NAME]\n", message);
    return 2;
}

} // namespace

int main(int argc, char** argv)
{
    std::string binary = "build/crushbox", only;
    bool quick = false;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--quick") quick = true;
        else if (arg == "--only") {
            if (++i >= argc) return usage("--only needs a setting name");
            only = argv[i];
        } else if (arg == "--help" || arg == "-h") {
            std::printf("usage: speed_accuracy [CRUSHBOX] [--quick] [--only NAME]\n");
            return 0;
        } else if (!arg.empty() && arg[0] == '-') return usage(("unknown option " + arg).c_str());
        else binary = arg;
    }
    if (!fs::exists(binary)) return usage(("no crushbox binary at " + binary).c_str());

    // the scenarios sit beside this source file (or in bench/ of the current folder)
    fs::path bench = fs::path(__FILE__).parent_path();
    if (!fs::exists(bench / "reference.yaml")) bench = "bench";
    const fs::path results = bench / "results";
    const fs::path runs = quick ? results / "runs" / "quick" : results / "runs";
    const std::vector<Setting> grid = quick ? quick_grid() : full_grid();
    std::vector<Setting> to_run;
    for (const Setting& s : grid)
        if (only.empty() || s.name == only) to_run.push_back(s);
    if (to_run.empty()) {
        std::string names;
        for (const Setting& s : grid) names += " " + s.name;
        return usage(("no setting named '" + only + "' (the grid:" + names + ")").c_str());
    }

    // the bed, once
    const fs::path bed = results / "reference.bed";
    if (!fs::exists(bed)) {
        std::printf("preparing the bed: %s -> %s\n", (bench / "reference_bed.yaml").c_str(), bed.c_str());
        std::fflush(stdout);
        run_crushbox(binary, bench / "reference_bed.yaml", results / "runs" / "reference_bed", {});
        const Result r = collect(results / "runs" / "reference_bed");
        if (r.status != "ok" && !fs::exists(bed)) {
            std::fprintf(stderr, "speed_accuracy: the bed run failed (%s): %s\n", r.status.c_str(), r.message.c_str());
            return 1;
        }
        std::printf("bed ready (%.1f s)\n", r.wall_s);
    } else {
        std::printf("bed: %s (delete it to prepare it again)\n", bed.c_str());
    }
    std::printf("%s: %zu setting(s)%s, runs in %s\n\n", binary.c_str(), to_run.size(),
                quick ? " driven 2 cm (--quick)" : "", runs.c_str());
    print_header();

    // the runs, the reference first; each row printed as it finishes
    std::optional<Result> reference;
    if (only != reference_name && fs::exists(runs / reference_name)) reference = collect(runs / reference_name);
    for (const Setting& s : to_run) {
        run_crushbox(binary, bench / "reference.yaml", runs / s.name, overrides(s, quick));
        const Result r = collect(runs / s.name);
        if (s.name == reference_name) reference = r;
        print_row(make_row(s, r, reference));
    }

    // the table and the chart, from every run of the grid on disk
    std::vector<Row> rows;
    int earlier = 0;
    for (const Setting& s : grid) {
        const Result r = collect(runs / s.name);
        if (r.status == "not run") continue;
        rows.push_back(make_row(s, r, reference));
        earlier += std::none_of(to_run.begin(), to_run.end(), [&](const Setting& t) { return t.name == s.name; });
    }
    const std::string suffix = quick ? "_quick" : "";
    const fs::path csv = results / ("speed_accuracy" + suffix + ".csv"), png = results / ("speed_accuracy" + suffix + ".png");
    write_csv(csv, rows);
    write_chart(png, rows, quick, ChartError::total);
    write_chart(results / ("speed_accuracy_crushes" + suffix + ".png"), rows, quick, ChartError::crushed);
    std::printf("\nwrote %s and %s (%zu rows, %d from earlier runs)\n", csv.c_str(), png.c_str(), rows.size(), earlier);
    return 0;
}
