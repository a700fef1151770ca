// crushbox sweep and gather through the real binary (docs/sweeps.md): the grid's runs and beds, the
// tables against the runs' own summary.yaml, a second invocation skipping finished runs, a failing
// run reported while the others complete, a killed run resumed, and bad sweep files located.
#include <doctest/doctest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <map>
#include <regex>
#include <sstream>
#include <thread>

#include "cairo/cairo_pictures.hpp"
#include "model/number_format.hpp"
#include "model/physics_revision.hpp"
#include "run/checkpoint.hpp"
#include "run_binary.hpp"

using namespace scenario_test;
namespace fs = std::filesystem;

namespace {

// the first "  KEY: number" of a summary.yaml (pile 0's for per-pile figures)
double summary_figure(const std::string& summary, const std::string& key)
{
    INFO(summary);
    return number_after(read_text(summary), " " + key + ": ");
}

std::size_t row_of(const Table& t, const std::string& column, const std::string& value)
{
    for (std::size_t r = 0; r < t.size(); ++r)
        if (t.rows[r].at(t.col(column)) == value) return r;
    FAIL("no row with " << column << " = " << value);
    return 0;
}

std::string tiny_sweep() { return source("tests/scenario/files/tiny_sweep.yaml"); }

const char* folders[] = {"seed=1,piles.0.shape=flat", "seed=1,piles.0.shape=triangular", "seed=2,piles.0.shape=flat",
                         "seed=2,piles.0.shape=triangular"};

} // namespace

TEST_CASE("sweep: 2 seeds x 2 shapes, a bed per seed, gathered against the runs' summary.yaml")
{
    const std::string dir = fresh_dir("sweep");
    const Result r = run_crushbox("sweep " + tiny_sweep() + " --jobs 2 --quiet --out " + dir);
    INFO(r.output);
    REQUIRE(r.status == 0);

    // the runs: 4 folders, each an ordinary finished run, from the bed of its seed
    const Table runs = read_csv(dir + "/runs.csv");
    REQUIRE(runs.size() == 4);
    CHECK(runs.columns == std::vector<std::string>{"index", "folder", "bed", "seed", "piles.0.shape"});
    for (const char* f : folders) {
        CAPTURE(f);
        CHECK(fs::exists(dir + "/" + f + "/summary.yaml"));
        CHECK(read_text(dir + "/" + f + "/exit_status") == "0\n");
        const std::string run_yaml = read_text(dir + "/" + f + "/run.yaml");
        const std::string seed = std::string(f).substr(5, 1);
        CHECK(run_yaml.find("/beds/seed=" + seed + "/bed.bed") != std::string::npos);
        CHECK(run_yaml.find("threads: 1") != std::string::npos);
    }
    CHECK(read_text(dir + "/" + folders[1] + "/run.yaml").find("shape: \"triangular\"") != std::string::npos);
    CHECK(fs::exists(dir + "/beds/seed=1/bed.bed"));
    CHECK(fs::exists(dir + "/beds/seed=2/bed.bed"));
    CHECK(read_csv(dir + "/beds.csv").size() == 2);

    // sweep.csv: one row per run, each figure that of its summary.yaml
    const Table sweep = read_csv(dir + "/sweep.csv");
    REQUIRE(sweep.size() == 4);
    CHECK(read_text(dir + "/sweep.csv").find("\n0,\"seed=1,piles.0.shape=flat\",1,flat,0,") != std::string::npos);
    // (read_csv does not take quoted cells apart: the folder, quoted, is two cells; index k is folders[k])
    for (std::size_t row = 0; row < 4; ++row) {
        const char* f = folders[row];
        CAPTURE(f);
        CHECK(sweep.num(row, "index") == row);
        CHECK(sweep.rows[row][sweep.col("exit_status") + 1] == "0");
        const std::string summary = dir + "/" + f + "/summary.yaml";
        for (const char* figure : {"final_total_N", "final_tip_N", "crushed", "particles_end", "ground_heave_m"})
            CHECK(std::atof(sweep.rows[row].at(sweep.col(figure) + 1).c_str()) == doctest::Approx(summary_figure(summary, figure)).epsilon(1e-12));
    }

    // groups.csv: mean, std (n - 1) and standard error of the two flat runs, by hand
    const double a = summary_figure(dir + "/" + folders[0] + "/summary.yaml", "final_total_N");
    const double b = summary_figure(dir + "/" + folders[2] + "/summary.yaml", "final_total_N");
    const double mean = (a + b) / 2, std = std::abs(a - b) / std::sqrt(2.0);   // two values: |a - b| / sqrt(2)
    const Table groups = read_csv(dir + "/groups.csv");
    CHECK(groups.columns == std::vector<std::string>{"piles.0.shape", "figure", "count", "mean", "std", "stderr"});
    bool found = false;
    for (std::size_t row = 0; row < groups.size(); ++row) {
        if (groups.rows[row][0] != "flat" || groups.rows[row][1] != "final_total_N") continue;
        found = true;
        CHECK(groups.num(row, "count") == 2);
        CHECK(groups.num(row, "mean") == doctest::Approx(mean));
        CHECK(groups.num(row, "std") == doctest::Approx(std));
        CHECK(groups.num(row, "stderr") == doctest::Approx(std / std::sqrt(2.0)));
    }
    CHECK(found);

    // the charts of the named figures, and the Markdown table
    for (const char* figure : {"final_total_N", "crushed"}) {
        const crushbox::PngInfo png = crushbox::inspect_png(dir + "/charts/" + figure + ".png");
        CHECK(png.ok);
        CHECK(png.distinct_colours > 2);
    }
    const std::string md = read_text(dir + "/sweep.md");
    CHECK(md.find("| piles.0.shape | n | final_total_N | crushed |") != std::string::npos);
    CHECK(md.find("| flat | 2 |") != std::string::npos);
    CHECK(md.find("| triangular | 2 |") != std::string::npos);

    // depth_profiles.csv: each shape's total resistance at 4 mm, the mean of its two beds' series rows
    {
        const std::string profiles = read_text(dir + "/depth_profiles.csv");
        for (const std::string shape : {"flat", "triangular"}) {
            double sum = 0;
            int n = 0;
            for (const char* f : folders) {
                if (std::string(f).find(shape) == std::string::npos) continue;
                const Table s = read_csv(dir + "/" + f + "/series.csv");
                for (std::size_t r = 0; r < s.size(); ++r)
                    if (std::abs(s.num(r, "depth_m") - 0.004) < 1e-9) sum += s.num(r, "total_N"), ++n;
            }
            REQUIRE(n == 2);
            const std::string key = shape + ",0.004,total_N,2,";
            const std::size_t at = profiles.find(key);
            REQUIRE(at != std::string::npos);
            CHECK(std::atof(profiles.c_str() + at + key.size()) == doctest::Approx(sum / 2).epsilon(1e-12));
        }
        CHECK(crushbox::inspect_png(dir + "/charts/depth_total_N.png").ok);
        CHECK(crushbox::inspect_png(dir + "/charts/depth_particles.png").ok);
    }

    // gather again by itself: the same tables
    const std::string before = read_text(dir + "/groups.csv");
    const Result g = run_crushbox("gather " + dir + " --quiet");
    CHECK(g.status == 0);
    CHECK(read_text(dir + "/groups.csv") == before);

    // a figure no finished run's summary.yaml has (here a pile these one-pile runs lack): a warning
    // naming it, the tables still written; with no run finished, no such warning (every figure is
    // missing then, and saying so figure by figure tells nothing)
    {
        const std::string spec = read_text(dir + "/sweep.yaml");
        const std::string typo = "figures: [second.final_total_N, ";
        std::string edited = spec;
        REQUIRE(edited.find("figures: [") != std::string::npos);
        edited.replace(edited.find("figures: ["), 10, typo);
        write_file(dir + "/sweep.yaml", edited);
        const Result warned = run_crushbox("gather " + dir + " --quiet");
        INFO(warned.output);
        CHECK(warned.status == 0);
        CHECK(warned.output.find("figures: 'second.final_total_N' is in no finished run's summary.yaml") != std::string::npos);
        CHECK(warned.output.find("'crushed' is in no") == std::string::npos);
        for (const char* f : folders) fs::rename(dir + "/" + f + "/summary.yaml", dir + "/" + f + "/summary.yaml.away");
        const Result none = run_crushbox("gather " + dir + " --quiet");
        INFO(none.output);
        CHECK(none.status == 0);
        CHECK(none.output.find("is in no finished run") == std::string::npos);
        for (const char* f : folders) fs::rename(dir + "/" + f + "/summary.yaml.away", dir + "/" + f + "/summary.yaml");
        write_file(dir + "/sweep.yaml", spec);
        REQUIRE(run_crushbox("gather " + dir + " --quiet").status == 0);
    }

    // a list shorter in one run than in another of its group: the items it lacks are 0 (no disc of
    // that generation), counted in the mean: flat, generation 2 of [100, 7, 3] and [100] is 1.5, n 2
    {
        const auto set_generations = [&](const char* folder, const std::string& list) {
            std::istringstream in(read_text(dir + "/" + folder + "/summary.yaml"));
            std::string text;
            for (std::string line; std::getline(in, line);)
                text += (line.find("generation_counts: ") != std::string::npos ? "    generation_counts: " + list : line) + "\n";
            write_file(dir + "/" + folder + "/summary.yaml", text);
        };
        set_generations(folders[0], "[100, 7, 3]");
        set_generations(folders[2], "[100]");
        REQUIRE(run_crushbox("gather " + dir + " --quiet").status == 0);
        const std::string g = read_text(dir + "/groups.csv");
        CHECK(g.find("\nflat,generation_counts.2,2,1.5,") != std::string::npos);
        CHECK(g.find("\nflat,generation_counts.1,2,3.5,") != std::string::npos);
        const Table swept = read_csv(dir + "/sweep.csv");
        CHECK(swept.num(2, "generation_counts.2") == 0);   // row 2: folders[2]
    }

    SUBCASE("a second invocation skips the finished runs and reruns only what is missing")
    {
        std::map<std::string, std::string> summaries;   // wall_s differs if a run ran again
        for (const char* f : folders) summaries[f] = read_text(dir + "/" + f + "/summary.yaml");
        fs::remove(dir + "/" + folders[3] + "/summary.yaml");
        const Result again = run_crushbox("sweep " + tiny_sweep() + " --jobs 2 --out " + dir);
        INFO(again.output);
        CHECK(again.status == 0);
        // 3 drives and the bed of seed 2, which the missing run needs; the bed of seed 1, whose drives
        // are both finished, is left out of the sweep (sweep_jobs.hpp, without_unneeded_beds)
        CHECK(again.output.find("4 runs and beds skipped") != std::string::npos);
        for (int k = 0; k < 3; ++k) CHECK(read_text(dir + "/" + folders[k] + "/summary.yaml") == summaries[folders[k]]);
        CHECK(fs::exists(dir + "/" + folders[3] + "/summary.yaml"));
    }
}

TEST_CASE("sweep: a run with bad values fails with exit 2, is reported with its folder, the others complete")
{
    const std::string dir = fresh_dir("sweep_failing");
    const std::string file = write_file(dir + "/in/widths.yaml",
                                        "scenario: " + source("tests/scenario/files/tiny_drive.yaml") +
                                            "\ngrid:\n  piles.0.width: [0.016, 0.5, 0.012]\n");   // 0.5 m: wider than the box
    const Result r = run_crushbox("sweep " + file + " --jobs 2 --out " + dir + "/out");
    INFO(r.output);
    CHECK(r.status == 1);
    CHECK(r.output.find("run failed (exit 2, bad input): " + dir + "/out/piles.0.width=0.5") != std::string::npos);
    CHECK(r.output.find("wider than the container") != std::string::npos);
    // the progress line at the sweep's start, in the form of every line the program prints (docs/sweeps.md)
    CHECK(r.output.find("crushbox: sweep widths: 0/3 runs done, ") != std::string::npos);
    CHECK(fs::exists(dir + "/out/piles.0.width=0.016/summary.yaml"));
    CHECK(fs::exists(dir + "/out/piles.0.width=0.012/summary.yaml"));
    const Table sweep = read_csv(dir + "/out/sweep.csv");
    REQUIRE(sweep.size() == 3);
    CHECK(sweep.rows[row_of(sweep, "piles.0.width", "0.5")][sweep.col("exit_status")] == "2");
    CHECK(sweep.rows[row_of(sweep, "piles.0.width", "0.5")][sweep.col("final_total_N")] == "");
    CHECK(sweep.rows[row_of(sweep, "piles.0.width", "0.012")][sweep.col("exit_status")] == "0");
    const Table groups = read_csv(dir + "/out/groups.csv");   // no group_by: one group of the 2 finished runs
    CHECK(groups.columns.front() == "figure");
    CHECK(groups.num(row_of(groups, "figure", "final_total_N"), "count") == 2);
}

TEST_CASE("sweep: a run killed mid-drive is resumed from its checkpoint")
{
    const std::string dir = fresh_dir("sweep_resume");
    const std::string scenario = source("tests/scenario/files/resume_drive.yaml");
    const std::string file = write_file(dir + "/resume.yaml", "scenario: " + scenario + "\ngrid: {piles.0.depth: [0.03]}\n");
    const std::string run_dir = dir + "/out/piles.0.depth=0.03";

    // the run as the sweep starts it (its --set values), killed from outside mid-drive, right after
    // the checkpoint of step 14,000 (the drive runs from about step 9,970 to 25,970)
    const std::vector<std::string> args{"run", scenario, "--quiet", "--set", "solver.threads=1", "--set", "piles.0.depth=0.03"};
    std::vector<std::string> killed_args = args;
    killed_args.insert(killed_args.end(), {"--out", run_dir});
    const long long at = kill_after_checkpoint(killed_args, run_dir, 14000);
    REQUIRE(at >= 14000);
    REQUIRE_FALSE(fs::exists(run_dir + "/summary.yaml"));
    // the rows before the checkpoint, with the wall_s of the killed run (a run started afresh writes its own)
    const std::uintmax_t kept_bytes = crushbox::read_checkpoint(run_dir).series_bytes;
    const std::string kept_rows = read_text(run_dir + "/series.csv").substr(0, kept_bytes);
    REQUIRE(read_csv(run_dir + "/series.csv").size() > 10);

    const Result r = run_crushbox("sweep " + file + " --quiet --out " + dir + "/out");
    INFO(r.output);
    REQUIRE(r.status == 0);
    // resumed, not started again: the killed run's rows are still there, wall_s and all
    CHECK(read_text(run_dir + "/series.csv").substr(0, kept_bytes) == kept_rows);
    // and the resumed run is the one that was never killed
    const std::string whole = dir + "/whole";
    std::vector<std::string> whole_args = args;
    whole_args.insert(whole_args.end(), {"--out", whole});
    std::string command;
    for (const std::string& a : whole_args) command += " '" + a + "'";
    REQUIRE(run_crushbox(command.substr(1)).status == 0);
    CHECK(without_column(run_dir + "/series.csv", "wall_s") == without_column(whole + "/series.csv", "wall_s"));
    CHECK(read_text(run_dir + "/crush_events.csv") == read_text(whole + "/crush_events.csv"));
    CHECK(read_text(run_dir + "/particles_final.csv") == read_text(whole + "/particles_final.csv"));
    const Table series = read_csv(run_dir + "/series.csv");
    CHECK(series.num(series.size() - 1, "depth_m") == doctest::Approx(0.03).epsilon(0.02));
}

TEST_CASE("sweep: a run whose checkpoint is of another build's format is set aside and run afresh")
{
    const std::string dir = fresh_dir("sweep_old_checkpoint");
    REQUIRE(run_crushbox("sweep " + tiny_sweep() + " --jobs 2 --quiet --out " + dir).status == 0);
    const std::string run_dir = dir + "/" + folders[0];
    const std::string summary = read_text(run_dir + "/summary.yaml");
    // what an older build leaves when it is stopped mid-drive: a checkpoint of its own format version
    const std::string old = "crushbox-checkpoint " + std::to_string(crushbox::checkpoint_format_version - 1) + "\n";
    fs::create_directories(fs::path(crushbox::checkpoint_path(run_dir)).parent_path());
    write_file(crushbox::checkpoint_path(run_dir), old);
    REQUIRE(crushbox::checkpoint_file_version(run_dir) == crushbox::checkpoint_format_version - 1);

    const Result r = run_crushbox("sweep " + tiny_sweep() + " --jobs 2 --out " + dir);
    INFO(r.output);
    REQUIRE(r.status == 0);   // not "checkpoint version N is not supported" from a --resume
    CHECK(r.output.find(run_dir + " was made by another build (its checkpoint is of format version " +
                        std::to_string(crushbox::checkpoint_format_version - 1) + ", this build resumes version " +
                        std::to_string(crushbox::checkpoint_format_version) + "): set aside in " + dir + "/stale/" + folders[0]) !=
          std::string::npos);
    CHECK(read_text(crushbox::checkpoint_path(dir + "/stale/" + folders[0])) == old);
    // run again from its bed: finished, no checkpoint, the same numbers as the first time
    CHECK_FALSE(fs::exists(crushbox::checkpoint_path(run_dir)));
    CHECK(read_text(run_dir + "/exit_status") == "0\n");
    CHECK(summary_figure(run_dir + "/summary.yaml", "final_total_N") == number_after(summary, " final_total_N: "));
    // the others were finished and stay where they were
    CHECK_FALSE(fs::exists(dir + "/stale/" + std::string(folders[1])));
}

TEST_CASE("sweep: a drive made at an older physics revision runs again, a bed made at the bed revision is kept")
{
    // model/physics_revision.hpp: revisions from bed_revision on moved only the piles, so a bed of
    // bed_revision is this build's bed while a drive of any other revision is not
    REQUIRE_MESSAGE(crushbox::bed_revision < crushbox::physics_revision,
                    "bed_revision is this build's revision: no older drive revision whose beds still hold (give this test another)");
    const std::string dir = fresh_dir("sweep_revisions");
    REQUIRE(run_crushbox("sweep " + tiny_sweep() + " --jobs 2 --quiet --out " + dir).status == 0);
    auto set_revision = [](const std::string& run_yaml, int revision) {
        const std::string prefix = crushbox::physics_revision_prefix;
        write_file(run_yaml, std::regex_replace(read_text(run_yaml), std::regex(prefix + "[0-9]+"), prefix + std::to_string(revision)));
    };
    const std::string old = std::to_string(crushbox::bed_revision), now = std::to_string(crushbox::physics_revision);
    // seed 1's bed and one of its drives as the bed revision's build made them
    set_revision(dir + "/beds/seed=1/run.yaml", crushbox::bed_revision);
    set_revision(dir + "/" + folders[0] + "/run.yaml", crushbox::bed_revision);
    const std::string bed = read_text(dir + "/beds/seed=1/bed.bed");

    const Result r = run_crushbox("sweep " + tiny_sweep() + " --jobs 2 --out " + dir);
    INFO(r.output);
    REQUIRE(r.status == 0);
    // the drive set aside and made again at this revision, into the same bed
    CHECK(r.output.find(dir + "/" + folders[0] + " was made at other settings (physics revision " + old + ", this build's " + now +
                        "): set aside in " + dir + "/stale/" + folders[0]) != std::string::npos);
    CHECK(read_text(dir + "/" + folders[0] + "/run.yaml").find(crushbox::physics_revision_prefix + now + "\n") != std::string::npos);
    // the bed kept: not set aside, not made again; its other drive kept too
    CHECK_FALSE(fs::exists(dir + "/stale/beds"));
    CHECK(read_text(dir + "/beds/seed=1/bed.bed") == bed);
    CHECK(read_text(dir + "/beds/seed=1/run.yaml").find(crushbox::physics_revision_prefix + old + "\n") != std::string::npos);
    CHECK_FALSE(fs::exists(dir + "/stale/" + std::string(folders[1])));
    // a bed of a revision before the beds' is not this build's bed: set aside with its drives
    set_revision(dir + "/beds/seed=2/run.yaml", crushbox::bed_revision - 1);
    const Result again = run_crushbox("sweep " + tiny_sweep() + " --jobs 2 --out " + dir);
    INFO(again.output);
    REQUIRE(again.status == 0);
    CHECK(again.output.find(dir + "/beds/seed=2 was made at other settings (physics revision " + std::to_string(crushbox::bed_revision - 1) +
                            ", this build's beds' " + old + ")") != std::string::npos);
    CHECK(fs::exists(dir + "/stale/" + std::string(folders[2])));
}

TEST_CASE("sweep --beds-from: a bed another sweep made at the same settings is copied, one made otherwise is made again")
{
    const std::string dir = fresh_dir("sweep_beds_from");
    const std::string first = dir + "/first", second = dir + "/second";
    REQUIRE(run_crushbox("sweep " + tiny_sweep() + " --jobs 2 --quiet --out " + first).status == 0);
    // seed 2's bed as another build's physics would have made it
    const std::string bed2 = first + "/beds/seed=2/run.yaml";
    std::string text = read_text(bed2);
    const std::size_t at = text.find("# physics revision ");
    REQUIRE(at != std::string::npos);
    write_file(bed2, text.replace(at, text.find('\n', at) - at, "# physics revision 0"));

    // another sweep of the same bed scenario per seed: flat drives on seeds 1 to 3
    const std::string file = write_file(dir + "/other.yaml", "sweep: other\nscenario: " + source("tests/scenario/files/tiny_from_bed.yaml") +
                                                                 "\nbed: {scenario: " + source("tests/scenario/files/tiny_bed.yaml") +
                                                                 ", per: [seed]}\ngrid:\n  seed: [1, 2, 3]\n  piles.0.shape: [flat]\n");
    const Result r = run_crushbox("sweep " + file + " --jobs 2 --out " + second + " --beds-from " + first);
    INFO(r.output);
    REQUIRE(r.status == 0);
    // seed 1's bed copied, not made: its run.yaml is the first sweep's, command line and all
    CHECK(r.output.find("the bed beds/seed=1 taken from " + first + "/beds/seed=1") != std::string::npos);
    CHECK(read_text(second + "/beds/seed=1/run.yaml") == read_text(first + "/beds/seed=1/run.yaml"));
    CHECK(read_text(second + "/beds/seed=1/bed.bed") == read_text(first + "/beds/seed=1/bed.bed"));
    // seed 2's was made at another revision, seed 3's is not there: both made here
    CHECK(r.output.find("the bed " + first + "/beds/seed=2 was made at other settings (physics revision 0") != std::string::npos);
    CHECK(read_text(second + "/beds/seed=2/run.yaml").find("--out " + second + "/beds/seed=2") != std::string::npos);
    CHECK(read_text(second + "/beds/seed=3/run.yaml").find("--out " + second + "/beds/seed=3") != std::string::npos);
    // a drive into the copied bed is the drive into the first sweep's
    CHECK(summary_figure(second + "/seed=1,piles.0.shape=flat/summary.yaml", "final_total_N") ==
          summary_figure(first + "/seed=1,piles.0.shape=flat/summary.yaml", "final_total_N"));

    // not a folder: exit 2, nothing run
    const Result bad = run_crushbox("sweep " + file + " --out " + dir + "/third --beds-from " + dir + "/nothing");
    CHECK(bad.status == 2);
    CHECK(bad.output.find(dir + "/nothing: --beds-from: not a folder") != std::string::npos);
    CHECK_FALSE(fs::exists(dir + "/third"));
    // and the option belongs to sweep
    CHECK(run_crushbox("gather " + first + " --beds-from " + first).status == 2);
}

TEST_CASE("sweep --only: a part of the grid and the beds it needs, then the rest by the same command without it")
{
    const std::string dir = fresh_dir("sweep_only");
    // seed 2's drives: its bed made, seed 1's not, seed 1's runs not run
    const Result part = run_crushbox("sweep " + tiny_sweep() + " --jobs 2 --quiet --out " + dir + " --only seed=2");
    INFO(part.output);
    REQUIRE(part.status == 0);
    CHECK(fs::exists(dir + "/beds/seed=2/bed.bed"));
    CHECK_FALSE(fs::exists(dir + "/beds/seed=1/run.yaml"));
    for (const char* f : folders) {
        CAPTURE(f);
        CHECK(fs::exists(dir + "/" + f + "/exit_status") == (std::string(f).rfind("seed=2", 0) == 0));
    }
    // the tables cover the whole grid: four runs, two finished
    CHECK(read_text(dir + "/sweep.md").find("4 runs: 2 finished, 0 failed, 2 not run") != std::string::npos);
    // the filter on a key the beds do not vary by, and two values of one key: seed 1's flat drive only
    const Result flat = run_crushbox("sweep " + tiny_sweep() + " --jobs 2 --quiet --out " + dir + " --only seed=1,2 --only piles.0.shape=flat");
    INFO(flat.output);
    REQUIRE(flat.status == 0);
    CHECK(fs::exists(dir + "/" + folders[0] + "/summary.yaml"));
    CHECK_FALSE(fs::exists(dir + "/" + folders[1] + "/run.yaml"));
    // the same command without --only: the rest, the same answers as a whole sweep's
    REQUIRE(run_crushbox("sweep " + tiny_sweep() + " --jobs 2 --quiet --out " + dir).status == 0);
    const std::string whole = fresh_dir("sweep_only_whole");
    REQUIRE(run_crushbox("sweep " + tiny_sweep() + " --jobs 2 --quiet --out " + whole).status == 0);
    for (const char* f : folders) {
        CAPTURE(f);
        CHECK(summary_figure(dir + "/" + f + "/summary.yaml", "final_total_N") ==
              summary_figure(whole + "/" + f + "/summary.yaml", "final_total_N"));
    }
    // bad --only: exit 2 naming what is allowed, nothing run
    struct Case {
        const char* only;
        const char* fragment;
    } cases[] = {{"sed=1", "--only: 'sed=1' is not KEY=VALUE[,VALUE...] with KEY a grid key (the grid's keys: seed, piles.0.shape)"},
                 {"seed", "--only: 'seed' is not KEY=VALUE"},
                 {"seed=1,7", "--only: seed: '7' is not one of the grid's values (1, 2)"}};
    for (const Case& c : cases) {
        CAPTURE(c.only);
        const Result r = run_crushbox("sweep " + tiny_sweep() + " --out " + dir + "/bad --only " + c.only);
        CAPTURE(r.output);
        CHECK(r.status == 2);
        CHECK(r.output.find(c.fragment) != std::string::npos);
        CHECK_FALSE(fs::exists(dir + "/bad"));
    }
    CHECK(run_crushbox("sweep " + tiny_sweep() + " --out " + dir + "/bad --only seed=1 --slurm").status == 2);
    CHECK(run_crushbox("gather " + dir + " --only seed=1").status == 2);
}

TEST_CASE("sweep: bad sweep files and options are errors at FILE:LINE:COLUMN, exit 2, nothing run")
{
    const std::string dir = fresh_dir("sweep_bad");
    const std::string drive = source("tests/scenario/files/tiny_drive.yaml");
    struct Case {
        const char* name;
        std::string text;
        const char* fragment;
    } cases[] = {
        {"unknown_key", "scenario: " + drive + "\ngrid: {seed: [1]}\ngroupby: [seed]\n", "unknown_key.yaml:3:1: groupby: unknown key (did you mean 'group_by'?)"},
        {"not_a_scenario_key", "scenario: " + drive + "\ngrid:\n  piles.0.widht: [0.01]\n",
         "not_a_scenario_key.yaml:3:3: grid.piles.0.widht: not a key of"},
        {"no_such_pile", "scenario: " + drive + "\ngrid:\n  piles.3.width: [0.01]\n", "no such list item"},
        {"missing_scenario", "scenario: nothing.yaml\ngrid: {seed: [1]}\n", "missing_scenario.yaml:1:11: scenario: no scenario file"},
        {"bed_needs_bed_source", "scenario: " + drive + "\nbed: {scenario: " + drive + "}\ngrid: {seed: [1]}\n",
         "bed: the base scenario"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.name);
        const std::string file = write_file(dir + "/" + c.name + ".yaml", c.text);
        const Result r = run_crushbox("sweep " + file + " --out " + dir + "/out_" + c.name);
        CAPTURE(r.output);
        CHECK(r.status == 2);
        CHECK(r.output.find(c.fragment) != std::string::npos);
        CHECK_FALSE(fs::exists(dir + "/out_" + c.name));
    }
    CHECK(run_crushbox("sweep " + tiny_sweep() + " --jobs 0").status == 2);
    CHECK(run_crushbox("sweep " + tiny_sweep() + " --slurm-option=--time=1").status == 2);
    CHECK(run_crushbox("run " + drive + " --jobs 2").status == 2);
    const Result not_sweep = run_crushbox("gather " + dir);
    CHECK(not_sweep.status == 2);
    CHECK(not_sweep.output.find("not a sweep folder") != std::string::npos);
    CHECK(run_crushbox("sweep --help").output.find("--slurm-option=OPT") != std::string::npos);
    CHECK(run_crushbox("gather --help").output.find("groups.csv") != std::string::npos);
}

TEST_CASE("sweep --slurm: the shipped paper_shapes sweep, submitted to a stand-in sbatch")
{
    // a stand-in for Slurm's sbatch on the PATH: it logs its arguments and answers a job id
    // (tests/slurm/test_slurm.sh runs the same against a real Slurm)
    const std::string dir = fresh_dir("sweep_slurm");
    write_file(dir + "/bin/sbatch", "#!/bin/sh\necho \"$@\" >> " + dir + "/calls.txt\necho 4242\n");
    fs::permissions(dir + "/bin/sbatch", fs::perms::owner_all);
    const std::string command = "env PATH=" + dir + "/bin:$PATH " + std::string(CRUSHBOX_BIN) + " sweep " +
                                source("scenarios/sweeps/paper_shapes.yaml") + " --out " + dir +
                                "/out --slurm --slurm-option=--time=12:00:00 --slurm-option=--partition=long > /dev/null 2>&1";
    const int status = std::system(command.c_str());
    REQUIRE(WEXITSTATUS(status) == 0);

    // 8 beds, 24 drives (8 seeds x 3 shapes), nothing run here
    CHECK(read_csv(dir + "/out/beds.csv").size() == 8);
    CHECK(read_csv(dir + "/out/runs.csv").size() == 24);
    CHECK_FALSE(fs::exists(dir + "/out/beds/seed=1"));
    const std::string bed = read_text(dir + "/out/bed.sbatch"), runs = read_text(dir + "/out/runs.sbatch");
    CHECK(bed.find("#SBATCH --array=0-7\n") != std::string::npos);
    CHECK(runs.find("#SBATCH --array=0-23\n") != std::string::npos);
    CHECK(runs.find("#SBATCH --time=12:00:00\n#SBATCH --partition=long\n") != std::string::npos);
    CHECK(runs.find("/scenarios/flat_tip.yaml'") != std::string::npos);
    CHECK(bed.find("/scenarios/paper_bed.yaml'") != std::string::npos);
    CHECK(fs::exists(dir + "/out/gather.sbatch"));

    // three submissions: the beds, the drives after them, gather after the drives
    std::ifstream calls(dir + "/calls.txt");
    std::vector<std::string> lines;
    for (std::string line; std::getline(calls, line);) lines.push_back(line);
    REQUIRE(lines.size() == 3);
    CHECK(lines[0] == "--parsable " + dir + "/out/bed.sbatch");
    CHECK(lines[1] == "--parsable --dependency=afterok:4242 --kill-on-invalid-dep=yes " + dir + "/out/runs.sbatch");
    CHECK(lines[2] == "--parsable --dependency=afterany:4242 " + dir + "/out/gather.sbatch");
}

TEST_CASE("sweep --slurm: every shipped sweep file of scenarios/sweeps/ plans and submits (its keys are its scenarios'), or waits for the runs it goes on from")
{
    const std::string dir = fresh_dir("sweep_shipped");
    write_file(dir + "/bin/sbatch", "#!/bin/sh\necho 4242\n");
    fs::permissions(dir + "/bin/sbatch", fs::perms::owner_all);
    int checked = 0;
    for (const auto& entry : fs::directory_iterator(source("scenarios/sweeps"))) {
        if (entry.path().extension() != ".yaml") continue;
        const std::string name = entry.path().stem().string(), out = dir + "/" + name;
        CAPTURE(name);
        const Result r = run_command("env PATH=" + dir + "/bin:$PATH " + std::string(CRUSHBOX_BIN) + " sweep " + entry.path().string() +
                                     " --out " + out + " --slurm");
        INFO(r.output);
        ++checked;
        // a sweep going on from another sweep's runs (bed.sweep) waits for them, its folder not written:
        // submitted once they are made
        if (read_text(entry.path().string()).find("\n  sweep: ") != std::string::npos) {
            CHECK(r.status == 2);
            CHECK(r.output.find("but it has not run; make it first: crushbox sweep ") != std::string::npos);
            CHECK(!fs::exists(out));
            continue;
        }
        CHECK(r.status == 0);
        CHECK(read_csv(out + "/runs.csv").size() >= 8);   // the fewest: a second pile on 8 beds
    }
    CHECK(checked >= 7);
}

TEST_CASE("sweep: SIGTERM stops the sweep and its runs (exit 143), and the same command again finishes it")
{
    const std::string dir = fresh_dir("sweep_stop");
    const std::string file = write_file(dir + "/stop.yaml", "scenario: " + source("tests/scenario/files/resume_drive.yaml") +
                                                                 "\ngrid: {piles.0.depth: [0.03, 0.025]}\n");
    const std::string out = dir + "/out";
    const pid_t pid = fork();
    if (pid == 0) {
        std::freopen("/dev/null", "w", stderr);
        execl(CRUSHBOX_BIN, CRUSHBOX_BIN, "sweep", file.c_str(), "--jobs", "1", "--out", out.c_str(), (char*)nullptr);
        _exit(127);
    }
    const std::string first = out + "/piles.0.depth=0.03";
    bool running = false;
    for (int i = 0; i < 600 && !running; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        running = fs::exists(first + "/series.csv") && read_csv(first + "/series.csv").size() > 5;
    }
    REQUIRE(running);
    kill(pid, SIGTERM);
    int status = 0;
    waitpid(pid, &status, 0);
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 143);   // 128 + SIGTERM (15)
    CHECK_FALSE(fs::exists(first + "/summary.yaml"));
    CHECK_FALSE(fs::exists(out + "/piles.0.depth=0.025"));   // with one worker, not started yet
    CHECK(read_text(first + "/exit_status") != "0\n");

    const Result again = run_crushbox("sweep " + file + " --jobs 1 --quiet --out " + out);
    INFO(again.output);
    CHECK(again.status == 0);
    CHECK(fs::exists(first + "/summary.yaml"));
    CHECK(fs::exists(out + "/piles.0.depth=0.025/summary.yaml"));
}

TEST_CASE("gather: a two-pile sweep's depth profiles hold each pile's curves, the second under its own label")
{
    const std::string dir = fresh_dir("sweep_two_piles_" + std::to_string(getpid()));
    const std::string file = write_file(dir + "/two.yaml",
                                        "sweep: two_piles\n"
                                        "scenario: " + source("tests/scenario/files/state_two_piles.yaml") + "\n"
                                        "grid:\n"
                                        "  seed: [1, 2]\n"
                                        "figures: [final_total_N, second.final_total_N]\n");
    const Result r = run_crushbox("sweep " + file + " --jobs 2 --quiet --out " + dir + "/out");
    INFO(r.output);
    REQUIRE(r.status == 0);
    const std::string profiles = read_text(dir + "/out/depth_profiles.csv");
    // each pile's total at the deepest regular row that both runs reached (a pile's last row is where
    // it stopped, which differs by bed; a pile over grains in flight starts higher, by whole rows): the
    // mean of the two runs' series rows of that pile at that depth
    for (const std::string pile : {"first", "second"}) {
        CAPTURE(pile);
        std::map<std::string, double> rows[2];   // total_N by depth_m as series.csv writes it, per seed
        for (int seed = 1; seed <= 2; ++seed) {
            const Table s = read_csv(dir + "/out/seed=" + std::to_string(seed) + "/series.csv");
            std::vector<std::size_t> own;
            for (std::size_t k = 0; k < s.size(); ++k)
                if (s.rows[k][0] == pile) own.push_back(k);
            REQUIRE(own.size() > 3);
            own.pop_back();   // where it stopped
            for (std::size_t k : own) rows[seed - 1][s.rows[k][s.col("depth_m")]] = s.num(k, "total_N");
        }
        std::string depth;
        for (const auto& [d, total] : rows[0])
            if (rows[1].count(d) && (depth.empty() || std::atof(d.c_str()) > std::atof(depth.c_str()))) depth = d;
        REQUIRE_FALSE(depth.empty());
        REQUIRE(std::atof(depth.c_str()) > 0);   // in the soil, where the pile meets resistance
        const std::string label = pile == "first" ? "all runs" : "all runs / second";
        const std::string key = "\n" + label + "," + depth + ",total_N,2,";
        CAPTURE(key);
        const std::size_t at = profiles.find(key);
        REQUIRE(at != std::string::npos);
        CHECK(std::atof(profiles.c_str() + at + key.size()) == doctest::Approx((rows[0][depth] + rows[1][depth]) / 2).epsilon(1e-12));
    }
    CHECK(crushbox::inspect_png(dir + "/out/charts/depth_tip_N.png").ok);
}
