// Studies (docs/sweeps.md): a sweep with `study:` keeps each finished run's small files in the study
// folder; a later sweep, in another sweep folder (another day, another machine), takes the runs the
// study holds instead of running them and makes only the beds its new runs need; `crushbox gather
// STUDY` rebuilds the study's tables from what is there, byte for byte.
#include <doctest/doctest.h>

#include <unistd.h>

#include <algorithm>
#include <regex>

#include "run_binary.hpp"
#include "sweep/study_series.hpp"
#include "sweep/sweep_table.hpp"

using namespace scenario_test;
namespace fs = std::filesystem;

namespace {

// a sweep of tiny drives (tests/scenario/files/tiny_*.yaml) over `seeds` x two shapes into `study`
std::string sweep_file(const std::string& dir, const std::string& seeds, const std::string& extra_axis = "")
{
    return write_file(dir + "/study_sweep.yaml",
                      "sweep: tiny_study\n"
                      "scenario: " + source("tests/scenario/files/tiny_from_bed.yaml") + "\n"
                      "bed: {scenario: " + source("tests/scenario/files/tiny_bed.yaml") + ", per: [seed]}\n"
                      "grid:\n"
                      "  seed: [" + seeds + "]\n"
                      "  piles.0.shape: [flat, triangular]\n" + extra_axis +
                      "group_by: [piles.0.shape]\n"
                      "figures: [final_total_N, crushed]\n"
                      "study: study\n");
}

std::vector<std::string> names_in(const std::string& dir)
{
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

} // namespace

TEST_CASE("study: runs accumulate in the study across sweep folders, a held run is not run again, gather rebuilds the tables")
{
    const std::string root = fresh_dir("study_" + std::to_string(getpid()));
    const std::string study = root + "/study";

    // day 1: seed 1, both shapes
    const Result first = run_crushbox("sweep " + sweep_file(root, "1") + " --jobs 2 --out " + root + "/day1");
    INFO(first.output);
    REQUIRE(first.status == 0);
    CHECK(first.output.find("study " + study + ": 2 runs added, 2 of 2 finished") != std::string::npos);
    const std::string flat1 = "seed=1,piles.0.shape=flat";
    // only the small files of each run: no frames, particles, bed or checkpoint; the bed's run.yaml
    CHECK(names_in(study + "/" + flat1) ==
          std::vector<std::string>{"bed_run.yaml", "exit_status", "run.yaml", "series.csv", "summary.yaml"});
    CHECK(read_text(study + "/" + flat1 + "/bed_run.yaml") == read_text(root + "/day1/beds/seed=1/run.yaml"));
    CHECK(read_text(study + "/" + flat1 + "/summary.yaml") == read_text(root + "/day1/" + flat1 + "/summary.yaml"));
    // its series.csv with each decimal to 9 significant digits (sweep/study_series.hpp), row for row
    const std::string run_series = read_text(root + "/day1/" + flat1 + "/series.csv");
    const std::string kept_series = read_text(study + "/" + flat1 + "/series.csv");
    CHECK(kept_series == crushbox::study_series_text(run_series));
    CHECK(std::count(kept_series.begin(), kept_series.end(), '\n') == std::count(run_series.begin(), run_series.end(), '\n'));
    CHECK(kept_series.size() < run_series.size());
    CHECK_FALSE(fs::exists(study + "/beds"));
    const std::string study_yaml = read_text(study + "/sweep.yaml");
    CHECK(study_yaml.find("study:") == std::string::npos);   // gathering the study does not feed another
    CHECK(crushbox::read_table(study + "/runs.csv").rows.size() == 2);

    // day 2, another sweep folder: seeds 1 and 2; seed 1's runs come from the study and its bed is not made
    const Result second = run_crushbox("sweep " + sweep_file(root, "1, 2") + " --jobs 2 --out " + root + "/day2");
    INFO(second.output);
    REQUIRE(second.status == 0);
    CHECK(second.output.find("2 runs taken from the study") != std::string::npos);
    CHECK(second.output.find("study " + study + ": 2 runs added, 4 of 4 finished") != std::string::npos);
    CHECK_FALSE(fs::exists(root + "/day2/beds/seed=1"));
    CHECK(fs::exists(root + "/day2/beds/seed=2/bed.bed"));
    CHECK_FALSE(fs::exists(root + "/day2/" + flat1 + "/particles_final.csv"));   // taken, not run
    CHECK(read_text(root + "/day2/" + flat1 + "/summary.yaml") == read_text(study + "/" + flat1 + "/summary.yaml"));
    const crushbox::SweepTable runs = crushbox::read_table(study + "/runs.csv");
    REQUIRE(runs.rows.size() == 4);
    CHECK(runs.rows[0].folder == flat1);   // the study's rows first, in their order, then the new ones
    CHECK(runs.rows[3].folder == "seed=2,piles.0.shape=triangular");
    CHECK(runs.rows[3].index == 3);

    // the study's tables: the mean of the flat pile's two runs, from their summary.yaml
    const Table groups = read_csv(study + "/groups.csv");
    double flat_mean = 0;
    for (std::size_t r = 0; r < groups.size(); ++r)
        if (groups.rows[r][0] == "flat" && groups.rows[r][1] == "final_total_N") {
            CHECK(groups.num(r, "count") == 2);
            flat_mean = groups.num(r, "mean");
        }
    const double a = number_after(read_text(study + "/" + flat1 + "/summary.yaml"), " final_total_N: ");
    const double b = number_after(read_text(study + "/seed=2,piles.0.shape=flat/summary.yaml"), " final_total_N: ");
    CHECK(flat_mean == doctest::Approx((a + b) / 2).epsilon(1e-12));

    // gather on the study alone, as on a fresh clone of it: the same tables, byte for byte
    const std::string md = read_text(study + "/sweep.md"), csv = read_text(study + "/groups.csv");
    fs::remove(study + "/sweep.md");
    fs::remove(study + "/groups.csv");
    const Result gathered = run_crushbox("gather " + study);
    INFO(gathered.output);
    REQUIRE(gathered.status == 0);
    CHECK(read_text(study + "/sweep.md") == md);
    CHECK(read_text(study + "/groups.csv") == csv);
    CHECK(md.find("4 runs: 4 finished, 0 failed, 0 not run") != std::string::npos);

    // a held run made at other settings is not taken: the sweep runs it again and it replaces the
    // study's copy (a run.yaml of an older physics revision, and one with a key's value changed)
    const std::string tri1 = "seed=1,piles.0.shape=triangular";
    const std::string flat_yaml = read_text(study + "/" + flat1 + "/run.yaml");
    const std::string tri_yaml = read_text(study + "/" + tri1 + "/run.yaml");
    REQUIRE(flat_yaml.find("\n# physics revision ") != std::string::npos);
    const std::size_t friction = tri_yaml.find("friction: 0.7");
    REQUIRE(friction != std::string::npos);
    write_file(study + "/" + flat1 + "/run.yaml", std::regex_replace(flat_yaml, std::regex("# physics revision [0-9]+"), "# physics revision 0"));
    write_file(study + "/" + tri1 + "/run.yaml", std::string(tri_yaml).replace(friction, 13, "friction: 0.6"));
    const Result again = run_crushbox("sweep " + sweep_file(root, "1, 2") + " --jobs 2 --out " + root + "/day2b");
    INFO(again.output);
    REQUIRE(again.status == 0);
    CHECK(again.output.find("the study's " + flat1 + " was made at other settings (physics revision 0, this build's") != std::string::npos);
    CHECK(again.output.find("the study's " + tri1 + " was made at other settings (run.yaml line '") != std::string::npos);
    CHECK(again.output.find("2 runs taken from the study") != std::string::npos);   // seed 2's
    CHECK(fs::exists(root + "/day2b/beds/seed=1/bed.bed"));
    CHECK(fs::exists(root + "/day2b/" + flat1 + "/particles_final.csv"));   // run, not taken
    CHECK(again.output.find("study " + study + ": 2 runs added, 4 of 4 finished") != std::string::npos);
    CHECK(read_text(study + "/" + flat1 + "/run.yaml").find("# physics revision 0") == std::string::npos);
    CHECK(read_text(study + "/" + tri1 + "/run.yaml").find("friction: 0.6") == std::string::npos);
    // the same build and scenario give the same numbers: the replaced runs equal the first ones
    CHECK(read_text(study + "/" + flat1 + "/summary.yaml").find(" final_total_N: ") != std::string::npos);
    CHECK(number_after(read_text(study + "/" + flat1 + "/summary.yaml"), " final_total_N: ") == a);

    // and a finished run of a sweep folder made at other settings is not added to the study
    const std::string stale = root + "/day2b/" + flat1 + "/run.yaml";
    write_file(stale, std::regex_replace(read_text(stale), std::regex("# physics revision [0-9]+"), "# physics revision 0"));
    fs::remove_all(study + "/" + flat1);
    const Result regather = run_crushbox("gather " + root + "/day2b");
    INFO(regather.output);
    REQUIRE(regather.status == 0);
    CHECK(regather.output.find(flat1 + " was made at other settings than this build's") != std::string::npos);
    CHECK_FALSE(fs::exists(study + "/" + flat1));
    // a sweep folder whose scenario is gone (another machine's paths) still gathers, adding nothing
    const std::string day2b_yaml = root + "/day2b/sweep.yaml";
    const std::string scenario_path = source("tests/scenario/files/tiny_from_bed.yaml");
    std::string moved = read_text(day2b_yaml);
    REQUIRE(moved.find(scenario_path) != std::string::npos);
    write_file(day2b_yaml, moved.replace(moved.find(scenario_path), scenario_path.size(), root + "/gone.yaml"));
    const Result orphan = run_crushbox("gather " + root + "/day2b");
    INFO(orphan.output);
    CHECK(orphan.status == 0);
    CHECK(orphan.output.find("cannot read the sweep's scenario " + root + "/gone.yaml") != std::string::npos);

    // a sweep folder's own finished run made at other settings is not counted done: the sweep sets it
    // aside in stale/ and runs it again, and the study gets the new run
    const Result rerun = run_crushbox("sweep " + sweep_file(root, "1, 2") + " --jobs 2 --out " + root + "/day2b");
    INFO(rerun.output);
    REQUIRE(rerun.status == 0);
    CHECK(rerun.output.find(root + "/day2b/" + flat1 + " was made at other settings (physics revision 0, this build's") !=
          std::string::npos);
    CHECK(read_text(root + "/day2b/stale/" + flat1 + "/run.yaml").find("# physics revision 0") != std::string::npos);
    CHECK(read_text(root + "/day2b/" + flat1 + "/run.yaml").find("# physics revision 0") == std::string::npos);
    CHECK(fs::exists(root + "/day2b/" + flat1 + "/particles_final.csv"));   // run again, not taken
    CHECK(rerun.output.find("study " + study + ": 1 runs added, 4 of 4 finished") != std::string::npos);
    CHECK(number_after(read_text(study + "/" + flat1 + "/summary.yaml"), " final_total_N: ") == a);
    // the runs at the sweep's settings stay where they are
    CHECK_FALSE(fs::exists(root + "/day2b/stale/" + tri1));

    // a sweep of another grid cannot feed this study
    const Result other = run_crushbox("sweep " + sweep_file(root, "3", "  piles.0.width: [0.016]\n") + " --jobs 2 --out " + root + "/day3");
    CHECK(other.status == 2);
    CHECK(other.output.find("a study keeps the runs of one grid") != std::string::npos);
}

TEST_CASE("study: a run into a bed made at other settings is run again, and a sweep folder's stale bed is set aside with its drives")
{
    const std::string root = fresh_dir("study_beds_" + std::to_string(getpid()));
    const std::string study = root + "/study";
    const Result first = run_crushbox("sweep " + sweep_file(root, "1") + " --jobs 2 --out " + root + "/day1");
    INFO(first.output);
    REQUIRE(first.status == 0);
    const std::string flat1 = "seed=1,piles.0.shape=flat", tri1 = "seed=1,piles.0.shape=triangular";

    // the study's flat run was driven into a bed whose run.yaml says friction 0.6: not taken, run again
    // into a bed made anew; the triangular one is taken
    const std::string kept = study + "/" + flat1 + "/bed_run.yaml";
    const std::string bed_yaml = read_text(kept);
    const std::size_t friction = bed_yaml.find("friction: 0.7");
    REQUIRE(friction != std::string::npos);
    write_file(kept, std::string(bed_yaml).replace(friction, 13, "friction: 0.6"));
    const Result second = run_crushbox("sweep " + sweep_file(root, "1") + " --jobs 2 --out " + root + "/day2");
    INFO(second.output);
    REQUIRE(second.status == 0);
    CHECK(second.output.find("the study's " + flat1 + " was made at other settings (the bed's run.yaml line '") != std::string::npos);
    CHECK(second.output.find("1 runs taken from the study") != std::string::npos);
    CHECK(fs::exists(root + "/day2/beds/seed=1/bed.bed"));
    CHECK(fs::exists(root + "/day2/" + flat1 + "/particles_final.csv"));   // run, not taken
    CHECK(read_text(kept) == read_text(root + "/day2/beds/seed=1/run.yaml"));   // replaced
    // a study run without its bed's record is not taken either
    fs::remove(kept);
    const Result third = run_crushbox("sweep " + sweep_file(root, "1") + " --jobs 2 --out " + root + "/day3");
    INFO(third.output);
    CHECK(third.output.find("the study's " + flat1 + " was made at other settings (no record of the bed's settings)") !=
          std::string::npos);

    // day 1's folder again, its bed's run.yaml edited: the bed is set aside, and the two drives into it
    // follow, since their bed's record is gone with it
    const std::string day1_bed = root + "/day1/beds/seed=1/run.yaml";
    write_file(day1_bed, std::string(read_text(day1_bed)).replace(friction, 13, "friction: 0.6"));
    const Result again = run_crushbox("sweep " + sweep_file(root, "1") + " --jobs 2 --out " + root + "/day1");
    INFO(again.output);
    REQUIRE(again.status == 0);
    CHECK(again.output.find(root + "/day1/beds/seed=1 was made at other settings (run.yaml line '") != std::string::npos);
    CHECK(again.output.find(root + "/day1/" + tri1 + " was made at other settings (no record of the bed's settings)") !=
          std::string::npos);
    CHECK(read_text(root + "/day1/stale/beds/seed=1/run.yaml").find("friction: 0.6") != std::string::npos);
    CHECK(fs::exists(root + "/day1/stale/" + flat1 + "/summary.yaml"));
    // the study holds both at the sweep's settings (day 2 and 3 made the flat one again): taken, so the
    // bed is not made again
    CHECK(again.output.find("2 runs taken from the study") != std::string::npos);
    CHECK_FALSE(fs::exists(root + "/day1/beds/seed=1/bed.bed"));
    CHECK(read_text(root + "/day1/" + tri1 + "/summary.yaml") == read_text(study + "/" + tri1 + "/summary.yaml"));
}
