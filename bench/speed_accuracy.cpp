// The speed/accuracy chart: the reference scene (bench/reference.yaml, a flat 2 cm pile driven 4 cm into a
// compacted bed of 900 discs) run by the real crushbox binary with both contact methods over a grid of
// solver settings (bench/speed_accuracy_grid.hpp), each on several beds, each run measured against its
// method's converged reference on the same bed. A benchmark: it prints tables and writes files; it
// asserts nothing.
//
//   speed_accuracy [CRUSHBOX] [--quick] [--only NAME] [--beds N]
//
//   CRUSHBOX     the binary (default build/crushbox)
//   --quick      each method's reference and one setting, driven 1 cm, on 2 beds: a smoke test
//   --only NAME  run one setting again (on every bed); the tables and charts are rebuilt from every run on disk
//   --beds N     beds (seeds 1..N, default 3)
//
// Beds: per seed and method, bench/reference_bed.yaml with --set seed=N and the method (results/beds/,
// kept while they exist): a soft bed holds the soft overlaps of its compaction, which a box2d bed
// would turn into forces above the crushing force. Each setting runs on each bed into
// results/runs/<setting>/seed<N>/ (quick: results/runs/quick/...), one run at a time, one thread.
// Errors per bed against that bed's reference: |x - x_ref| / |x_ref| for the final tip and total
// resistance and the crush count; a setting's error is their mean over the beds, its band their
// smallest and largest; its wall time the median of its runs (one per bed). The reference's check:
// the refined run's change against the bed-to-bed spread (standard deviation / mean) of the reference.
// Writes results/speed_accuracy.csv (one row per setting), speed_accuracy_runs.csv (one per run),
// speed_accuracy_reference.csv, speed_accuracy.png and speed_accuracy_crushes.png (quick: *_quick.*).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "bench_runs.hpp"
#include "cairo/cairo_scatter.hpp"
#include "files/csv_writer.hpp"
#include "speed_accuracy_grid.hpp"

namespace fs = std::filesystem;
using bench::Result;
using bench::number;
using crushbox::CsvWriter;
using speed_accuracy::Role;
using speed_accuracy::Setting;

namespace {

constexpr double quick_depth_m = 0.01;
constexpr double quick_final_average_m = 0.005;
const std::vector<std::string> methods = {"box2d", "soft"};   // the beds' (families: speed_accuracy_grid.hpp)

std::vector<std::string> overrides(const Setting& s, bool quick)
{
    std::vector<std::string> sets = {
        "solver.method=" + s.method,
        "solver.time_step=" + number(speed_accuracy::time_step(s)),
        "piles.0.advance_per_step=" + number(speed_accuracy::advance_per_step(s)),
        "breakage.every=" + std::to_string(s.breakage_every),
    };
    if (s.method == "box2d") sets.push_back("breakage.load_window=" + number(s.load_window));
    if (s.method == "soft") {
        sets.push_back("solver.damping=" + number(s.damping));
        sets.push_back("solver.min_inertial_radius=" + number(s.min_inertial_radius));
        sets.push_back("solver.threads=1");
    } else {
        sets.push_back("solver.velocity_iterations=" + std::to_string(s.velocity_iterations));
        sets.push_back("solver.position_iterations=" + std::to_string(s.position_iterations));
        sets.push_back("solver.continuous=" + std::string(s.continuous ? "true" : "false"));
    }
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

double median(std::vector<double> v)
{
    v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
    if (v.empty()) return NAN;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// mean, smallest and largest of the finite values
struct Band {
    double mean = NAN, lo = NAN, hi = NAN;
    int n = 0;
};

Band band(const std::vector<double>& v)
{
    Band b;
    double sum = 0;
    for (double x : v) {
        if (!std::isfinite(x)) continue;
        b.lo = b.n ? std::min(b.lo, x) : x, b.hi = b.n ? std::max(b.hi, x) : x;
        sum += x, ++b.n;
    }
    if (b.n) b.mean = sum / b.n;
    return b;
}

// sample standard deviation over mean of the finite values (the bed-to-bed spread)
double spread(const std::vector<double>& v)
{
    const Band b = band(v);
    if (b.n < 2 || b.mean == 0) return NAN;
    double ss = 0;
    for (double x : v)
        if (std::isfinite(x)) ss += (x - b.mean) * (x - b.mean);
    return std::sqrt(ss / (b.n - 1)) / std::abs(b.mean);
}

// one setting over the beds
struct Row {
    Setting setting;
    std::vector<Result> runs;       // one per bed
    std::vector<Result> references; // its method's reference, per bed
    int failed = 0, done = 0;
    double wall_s = NAN;            // median over its runs
    Band err_tip, err_total, err_crushed;
};

Row make_row(const Setting& s, const std::vector<Result>& runs, const std::vector<Result>& references)
{
    Row row{s, runs, references};
    std::vector<double> walls, tip, total, crushed;
    for (std::size_t b = 0; b < runs.size(); ++b) {
        const Result& r = runs[b];
        if (r.status == "not run") continue;
        ++row.done;
        walls.push_back(r.wall_s);
        if (!r.ok()) {
            ++row.failed;
            continue;
        }
        if (!references[b].ok()) continue;
        tip.push_back(relative_error(r.tip_N, references[b].tip_N));
        total.push_back(relative_error(r.total_N, references[b].total_N));
        crushed.push_back(relative_error(r.crushed, references[b].crushed));
    }
    row.wall_s = median(walls);
    row.err_tip = band(tip), row.err_total = band(total), row.err_crushed = band(crushed);
    return row;
}

std::string cell(double v) { return std::isfinite(v) ? number(v) : std::string(); }

std::string fixed(double v, const char* format)
{
    if (!std::isfinite(v)) return "-";
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, format, v);
    return buffer;
}

void print_run(const Setting& s, int seed, const Result& r)
{
    std::printf("%-34s seed %d  %-10s %7s s  tip %8s N  total %8s N  crushed %5s  overlap %6s\n", s.name.c_str(), seed,
                r.status.c_str(), fixed(r.wall_s, "%.1f").c_str(), fixed(r.tip_N, "%.0f").c_str(),
                fixed(r.total_N, "%.0f").c_str(), fixed(r.crushed, "%.0f").c_str(), fixed(r.max_overlap, "%.3f").c_str());
    if (!r.ok() && !r.message.empty()) std::printf("    %s\n", r.message.c_str());
    std::fflush(stdout);
}

std::string band_text(const Band& b)
{
    return fixed(b.mean, "%.3f") + " [" + fixed(b.lo, "%.3f") + ", " + fixed(b.hi, "%.3f") + "]";
}

void print_rows(const std::vector<Row>& rows)
{
    std::printf("\n%-34s %9s %8s %26s %26s %6s\n", "setting", "median_s", "dt_s", "err_crushed mean [min, max]",
                "err_total mean [min, max]", "failed");
    for (const Row& row : rows)
        std::printf("%-34s %9s %8.3g %26s %26s %3d/%d\n", row.setting.name.c_str(), fixed(row.wall_s, "%.1f").c_str(),
                    speed_accuracy::time_step(row.setting), band_text(row.err_crushed).c_str(),
                    band_text(row.err_total).c_str(), row.failed, row.done);
}

void write_rows_csv(const fs::path& path, const std::vector<Row>& rows)
{
    CsvWriter csv(path.string(),
                  {"setting", "method", "role", "time_step", "advance_per_step", "pile_speed", "safety", "damping",
                   "min_inertial_radius", "velocity_iterations", "position_iterations", "continuous", "breakage_every",
                   "load_window", "beds_of",
                   "beds", "failed", "median_wall_s", "err_crushed_mean", "err_crushed_min", "err_crushed_max",
                   "err_total_mean", "err_total_min", "err_total_max", "err_tip_mean", "err_tip_min", "err_tip_max"});
    for (const Row& row : rows) {
        const Setting& s = row.setting;
        const bool soft = s.method == "soft";
        const char* role = s.role == Role::reference ? "reference" : s.role == Role::refined ? "refined" : "setting";
        csv.row({s.name, s.method, role, speed_accuracy::time_step(s), speed_accuracy::advance_per_step(s), s.speed,
                 soft ? cell(s.safety) : "", soft ? cell(s.damping) : "", soft ? cell(s.min_inertial_radius) : "",
                 soft ? "" : std::to_string(s.velocity_iterations), soft ? "" : std::to_string(s.position_iterations),
                 soft ? "" : (s.continuous ? "true" : "false"), s.breakage_every, soft ? "" : cell(s.load_window),
                 s.beds_of(), row.done, row.failed, cell(row.wall_s),
                 cell(row.err_crushed.mean), cell(row.err_crushed.lo), cell(row.err_crushed.hi),
                 cell(row.err_total.mean), cell(row.err_total.lo), cell(row.err_total.hi), cell(row.err_tip.mean),
                 cell(row.err_tip.lo), cell(row.err_tip.hi)});
    }
}

void write_runs_csv(const fs::path& path, const std::vector<Row>& rows)
{
    CsvWriter csv(path.string(), {"setting", "seed", "status", "wall_s", "tip_N", "total_N", "crushed", "max_overlap",
                                  "balance_error", "ref_tip_N", "ref_total_N", "ref_crushed"});
    for (const Row& row : rows)
        for (std::size_t b = 0; b < row.runs.size(); ++b) {
            const Result &r = row.runs[b], &ref = row.references[b];
            if (r.status == "not run") continue;
            csv.row({row.setting.name, int(b + 1), r.status, cell(r.wall_s), cell(r.tip_N), cell(r.total_N),
                     cell(r.crushed), cell(r.max_overlap), cell(r.balance_error), cell(ref.tip_N), cell(ref.total_N),
                     cell(ref.crushed)});
        }
}

// each method's reference check: the refined run's change against the reference's bed-to-bed spread
void write_reference_check(const fs::path& path, const std::vector<Row>& rows)
{
    CsvWriter csv(path.string(), {"method", "beds", "reference_crushed_mean", "reference_total_N_mean",
                                  "crushed_bed_spread", "total_bed_spread", "refined_crushed_change",
                                  "refined_total_change", "crushed_converged", "total_converged"});
    std::printf("\nreference check (refined = half the reference's time step, same pile speed):\n");
    for (const std::string& method : speed_accuracy::families()) {
        const Row* refined = nullptr;
        for (const Row& row : rows)
            if (row.setting.family() == method && row.setting.role == Role::refined) refined = &row;
        if (!refined) continue;
        std::vector<double> crushed, total;
        for (const Result& r : refined->references)
            if (r.ok()) crushed.push_back(r.crushed), total.push_back(r.total_N);
        const double crushed_spread = spread(crushed), total_spread = spread(total);
        const Band c = refined->err_crushed, t = refined->err_total;
        auto verdict = [](double change, double noise) {
            return !std::isfinite(change) || !std::isfinite(noise) ? std::string("unknown")
                                                                    : change < noise ? "yes" : "no";
        };
        csv.row({method, int(crushed.size()), cell(band(crushed).mean), cell(band(total).mean), cell(crushed_spread),
                 cell(total_spread), cell(c.mean), cell(t.mean), verdict(c.mean, crushed_spread),
                 verdict(t.mean, total_spread)});
        std::printf("  %-12s crushes: refining changes them by %s (mean over beds), bed-to-bed spread %s; "
                    "total resistance: %s against %s\n",
                    method.c_str(), fixed(c.mean, "%.3f").c_str(), fixed(crushed_spread, "%.3f").c_str(),
                    fixed(t.mean, "%.3f").c_str(), fixed(total_spread, "%.3f").c_str());
    }
}

// which error a chart plots against wall time
enum class ChartError { total, crushed };

// wall time against an error, one series per method, each with its Pareto front over its settings
void write_chart(const fs::path& path, const std::vector<Row>& rows, bool quick, int beds, ChartError error)
{
    crushbox::ScatterChart chart;
    chart.title = std::string("Flat pile driven ") + (quick ? "1" : "4") + " cm at " +
                  number(speed_accuracy::pile_speed) + " m/s into 900 discs, " + std::to_string(beds) +
                  " beds: error against each method's reference";
    chart.x_label = "Wall time of the run, median over the beds (s, one core)";
    chart.y_label = error == ChartError::total ? "Error in final total resistance |F - F_ref| / F_ref (mean, min-max)"
                                               : "Error in the number of crushes |n - n_ref| / n_ref (mean, min-max)";
    chart.failed_label = "failed on a bed (unhealthy)";
    chart.series = {{"box2d", 0x1f77b4, crushbox::MarkerShape::circle, {}},
                    {"box2d, load window 1 contact time", 0x2ca02c, crushbox::MarkerShape::circle, {}},
                    {"soft", 0xe66100, crushbox::MarkerShape::square, {}}};
    const std::vector<std::string>& families = speed_accuracy::families();
    std::vector<std::vector<std::size_t>> candidates(families.size());   // runs that can be on a front
    for (const Row& row : rows) {
        if (!row.done || !std::isfinite(row.wall_s)) continue;
        const std::size_t series =
            std::size_t(std::find(families.begin(), families.end(), row.setting.family()) - families.begin());
        if (row.setting.role == Role::reference) {
            chart.x_marks.emplace_back(row.wall_s, row.setting.name);
            continue;
        }
        const Band& err = error == ChartError::total ? row.err_total : row.err_crushed;
        if (!row.failed && !std::isfinite(err.mean)) continue;   // no reference to compare with
        crushbox::ScatterPoint p;
        p.label = row.setting.name.substr(row.setting.family().size() + 1);
        p.x = row.wall_s;
        p.series = series;
        p.failed = row.failed > 0;
        p.y = p.failed ? 0 : err.mean;
        p.y_lo = p.failed ? 0 : err.lo, p.y_hi = p.failed ? 0 : err.hi;
        if (!p.failed && row.setting.role == Role::setting) candidates[series].push_back(chart.points.size());
        chart.points.push_back(p);
    }
    // each method's Pareto front: no other of its runs is both faster (or as fast) and more accurate
    for (std::size_t m = 0; m < families.size(); ++m) {
        std::vector<std::size_t>& c = candidates[m];
        std::sort(c.begin(), c.end(), [&](std::size_t a, std::size_t b) {
            const auto &pa = chart.points[a], &pb = chart.points[b];
            return pa.x < pb.x || (pa.x == pb.x && pa.y < pb.y);
        });
        double best = INFINITY;
        for (std::size_t i : c)
            if (chart.points[i].y < best) {
                chart.series[m].line.push_back(i);
                best = chart.points[i].y;
            }
    }
    crushbox::draw_scatter_png(chart, path.string());
}

int usage(const char* message)
{
    std::fprintf(stderr, "speed_accuracy: %s\nusage: speed_accuracy [CRUSHBOX] [--quick] [--only NAME] [--beds N]\n",
                 message);
    return 2;
}

// the bed of one seed and method, made once
bool prepare_bed(const std::string& binary, const fs::path& bench, const fs::path& results, const std::string& method,
                 int seed, const fs::path& bed)
{
    if (fs::exists(bed)) return true;
    std::printf("preparing the %s bed of seed %d -> %s\n", method.c_str(), seed, bed.c_str());
    std::fflush(stdout);
    const fs::path dir = results / "runs" / "beds" / (method + "_seed" + std::to_string(seed));
    bench::run_crushbox(binary, bench / "reference_bed.yaml", dir,
                        {"seed=" + std::to_string(seed), "solver.method=" + method, "solver.threads=1",
                         "preparation.save_bed=" + fs::absolute(bed).string()});
    const Result r = bench::collect(dir);
    if (!fs::exists(bed)) {
        std::fprintf(stderr, "speed_accuracy: the bed run failed (%s): %s\n", r.status.c_str(), r.message.c_str());
        return false;
    }
    std::printf("  bed ready (%.1f s)\n", r.wall_s);
    return true;
}

} // namespace

int main(int argc, char** argv)
{
    std::string binary = "build/crushbox", only;
    bool quick = false;
    int beds = 3;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--quick") quick = true;
        else if (arg == "--only" || arg == "--beds") {
            if (++i >= argc) return usage((arg + " needs a value").c_str());
            if (arg == "--only") only = argv[i];
            else beds = std::atoi(argv[i]);
            if (arg == "--beds" && beds < 1) return usage("--beds needs a whole number >= 1");
        } else if (arg == "--help" || arg == "-h") {
            std::printf("usage: speed_accuracy [CRUSHBOX] [--quick] [--only NAME] [--beds N]\n");
            return 0;
        } else if (!arg.empty() && arg[0] == '-') return usage(("unknown option " + arg).c_str());
        else binary = arg;
    }
    if (!fs::exists(binary)) return usage(("no crushbox binary at " + binary).c_str());
    if (quick && beds == 3) beds = 2;

    // the scenarios sit beside this source file (or in bench/ of the current folder)
    fs::path bench = fs::path(__FILE__).parent_path();
    if (!fs::exists(bench / "reference.yaml")) bench = "bench";
    const fs::path results = bench / "results";
    const fs::path runs = quick ? results / "runs" / "quick" : results / "runs";
    const std::vector<Setting> grid = quick ? speed_accuracy::quick_grid() : speed_accuracy::full_grid();
    std::vector<Setting> to_run;
    for (const Setting& s : grid)
        if (only.empty() || s.name == only) to_run.push_back(s);
    if (to_run.empty()) {
        std::string names;
        for (const Setting& s : grid) names += " " + s.name;
        return usage(("no setting named '" + only + "' (the grid:" + names + ")").c_str());
    }

    // the beds, once per seed and method
    auto bed_path = [&](const std::string& method, int seed) {
        return results / "beds" / (method + "_seed" + std::to_string(seed) + ".bed");
    };
    fs::create_directories(results / "beds");
    for (int seed = 1; seed <= beds; ++seed)
        for (const std::string& method : methods)
            if (!prepare_bed(binary, bench, results, method, seed, bed_path(method, seed))) return 1;
    std::printf("%s: %zu setting(s) on %d beds%s, pile %g m/s, runs in %s\n\n", binary.c_str(), to_run.size(), beds,
                quick ? " driven 1 cm (--quick)" : "", speed_accuracy::pile_speed, runs.c_str());

    // the runs, one at a time, the references first (the grid lists them first)
    auto run_dir = [&](const Setting& s, int seed) { return runs / s.name / ("seed" + std::to_string(seed)); };
    for (const Setting& s : to_run)
        for (int seed = 1; seed <= beds; ++seed) {
            std::vector<std::string> sets = overrides(s, quick);
            sets.push_back("sample.bed=" + fs::absolute(bed_path(s.beds_of(), seed)).string());
            bench::run_crushbox(binary, bench / "reference.yaml", run_dir(s, seed), sets);
            print_run(s, seed, bench::collect(run_dir(s, seed)));
        }

    // the tables and the charts, from every run of the grid on disk
    std::map<std::string, std::vector<Result>> reference;   // per method, per bed
    for (const Setting& s : grid)
        if (s.role == Role::reference)
            for (int seed = 1; seed <= beds; ++seed) reference[s.family()].push_back(bench::collect(run_dir(s, seed)));
    std::vector<Row> rows;
    for (const Setting& s : grid) {
        std::vector<Result> results_per_bed;
        for (int seed = 1; seed <= beds; ++seed) results_per_bed.push_back(bench::collect(run_dir(s, seed)));
        Row row = make_row(s, results_per_bed, reference[s.family()]);
        if (row.done) rows.push_back(row);
    }
    print_rows(rows);
    const std::string suffix = quick ? "_quick" : "";
    write_rows_csv(results / ("speed_accuracy" + suffix + ".csv"), rows);
    write_runs_csv(results / ("speed_accuracy_runs" + suffix + ".csv"), rows);
    write_reference_check(results / ("speed_accuracy_reference" + suffix + ".csv"), rows);
    write_chart(results / ("speed_accuracy" + suffix + ".png"), rows, quick, beds, ChartError::total);
    write_chart(results / ("speed_accuracy_crushes" + suffix + ".png"), rows, quick, beds, ChartError::crushed);
    std::printf("\nwrote %s/speed_accuracy%s.{csv,png}, speed_accuracy_crushes%s.png, speed_accuracy_runs%s.csv, "
                "speed_accuracy_reference%s.csv (%zu settings)\n",
                results.c_str(), suffix.c_str(), suffix.c_str(), suffix.c_str(), suffix.c_str(), rows.size());
    return 0;
}
