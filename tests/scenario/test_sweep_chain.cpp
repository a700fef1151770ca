// A sweep whose drives go on from another sweep's runs (bed.sweep, docs/sweeps.md "Going on from
// another sweep's runs"), through the real binary: the second pile of state_two_piles.yaml driven from
// the final.bed of a sweep of its first pile. Refused, naming the command, until that run is made;
// then each drive is the run `crushbox run` gives from that final.bed; its study keeps that run's
// run.yaml as the bed's and is taken from elsewhere; a final.bed without figures or a run made at
// other settings refused; both folders moved keep their runs; bad bed.sweep keys located.
#include <doctest/doctest.h>

#include <unistd.h>

#include "run_binary.hpp"

using namespace scenario_test;
namespace fs = std::filesystem;

namespace {

// the first piles: a sweep of state_first_pile.yaml (copied beside it, so that a test may change it)
// over two seeds and one value of another key
std::string first_sweep(const std::string& dir)
{
    write_file(dir + "/first_pile.yaml", read_text(source("tests/scenario/files/state_first_pile.yaml")));
    return write_file(dir + "/first.yaml",
                      "sweep: first_piles\n"
                      "scenario: first_pile.yaml\n"
                      "grid:\n"
                      "  seed: [1, 2]\n"
                      "  output.final_average: [0.002]\n");
}

std::string second_sweep(const std::string& dir, const std::string& bed = "{sweep: first.yaml, run: {output.final_average: 0.002}, per: [seed]}",
                         const std::string& seeds = "1, 2")
{
    return write_file(dir + "/second.yaml",
                      "sweep: second_piles\n"
                      "scenario: " + source("tests/scenario/files/state_second_pile.yaml") + "\n"
                      "bed: " + bed + "\n"
                      "grid:\n"
                      "  seed: [" + seeds + "]\n"
                      "figures: [second.tip_ratio, final_tip_N]\n"
                      "study: study\n");
}

const std::string first_run = "seed=1,output.final_average=0.002", first_run_2 = "seed=2,output.final_average=0.002";

} // namespace

TEST_CASE("sweep from another sweep's runs: refused until they are made, then each drive is the run from that final.bed, kept in a study")
{
    const std::string root = fresh_dir("chain_" + std::to_string(getpid()));
    const std::string sweeps = root + "/sweeps", runs = root + "/runs";
    fs::create_directories(sweeps);
    const std::string first = first_sweep(sweeps), second = second_sweep(sweeps);
    const std::string second_out = " --quiet --out " + runs + "/second_piles";

    // nothing made yet: refused (exit 2), each drive naming the run it needs and the command that makes it
    const Result none = run_crushbox("sweep " + second + second_out);
    INFO(none.output);
    CHECK(none.status == 2);
    for (const std::string& run : {first_run, first_run_2}) {
        CAPTURE(run);
        CHECK(none.output.find("second.yaml:3:") != std::string::npos);
        CHECK(none.output.find("bed.sweep: the drive seed=" + run.substr(5, 1) + " goes on from " + runs + "/first_piles/" + run +
                               "/final.bed, but it has not run; make it first: crushbox sweep " + sweeps + "/first.yaml --only seed=" +
                               run.substr(5, 1) + " --only output.final_average=0.002 --out " + runs + "/first_piles") != std::string::npos);
    }
    CHECK(!fs::exists(runs + "/second_piles"));   // nothing written: no runs.csv, sweep.yaml, nor the folder

    // the first pile of seed 1 made: seed 1 goes (--only), seed 2 is still refused
    REQUIRE(run_crushbox("sweep " + first + " --only seed=1 --quiet --out " + runs + "/first_piles").status == 0);
    const Result half = run_crushbox("sweep " + second + second_out);
    CHECK(half.status == 2);
    CHECK(half.output.find("the drive seed=2 goes on from") != std::string::npos);
    CHECK(half.output.find("the drive seed=1 goes on from") == std::string::npos);
    CHECK(!fs::exists(runs + "/second_piles/runs.csv"));
    const Result one = run_crushbox("sweep " + second + second_out + " --only seed=1");
    INFO(one.output);
    REQUIRE(one.status == 0);

    // the drive is the run from that final.bed (the sweep's --set solver.threads=1 given too)
    const std::string bed = runs + "/first_piles/" + first_run + "/final.bed", drive = runs + "/second_piles/seed=1";
    const Result direct = run_crushbox("run " + source("tests/scenario/files/state_second_pile.yaml") + " --quiet --out " + root +
                                       "/direct --set seed=1 --set solver.threads=1 --set sample.bed=" + bed);
    REQUIRE(direct.status == 0);
    CHECK(read_text(drive + "/run.yaml").find("bed: \"" + bed + "\"") != std::string::npos);
    CHECK(without_column(drive + "/series.csv", "wall_s") == without_column(root + "/direct/series.csv", "wall_s"));
    CHECK(read_text(drive + "/final.bed") == read_text(root + "/direct/final.bed"));
    // the second pile's ratio to the held first pile, as summary.yaml of the run from the bed gives it
    const double ratio = number_after(read_text(drive + "/summary.yaml"), "tip_ratio: ");
    CHECK(ratio > 0);
    CHECK(ratio == number_after(read_text(root + "/direct/summary.yaml"), "tip_ratio: "));
    // runs.csv names the bed relative to the sweep folder (the Slurm tasks read it as $SWEEP/<bed>)
    CHECK(read_text(runs + "/second_piles/runs.csv").find(",\"../first_piles/" + first_run + "/final.bed\",1") != std::string::npos);

    // the study keeps the run, and the first pile's run.yaml as its bed's
    const std::string study = sweeps + "/study";
    CHECK(read_text(study + "/seed=1/bed_run.yaml") == read_text(runs + "/first_piles/" + first_run + "/run.yaml"));
    CHECK(read_text(study + "/sweep.yaml").find("sweep: ../first.yaml") != std::string::npos);
    CHECK(run_crushbox("gather " + study).status == 0);
    // elsewhere, without the first sweep's folder (another machine): the run finished in the study is
    // taken, not refused, with its bed's run.yaml, so that a second sweep there keeps it too
    fs::rename(runs + "/first_piles", root + "/away");
    const std::string elsewhere_out = " --out " + root + "/elsewhere/second_piles --only seed=1";
    const Result elsewhere = run_crushbox("sweep " + second + elsewhere_out);
    INFO(elsewhere.output);
    CHECK(elsewhere.status == 0);
    CHECK(elsewhere.output.find("1 runs taken from the study") != std::string::npos);
    CHECK(read_text(root + "/elsewhere/second_piles/seed=1/summary.yaml") == read_text(drive + "/summary.yaml"));
    const Result again = run_crushbox("sweep " + second + elsewhere_out);
    INFO(again.output);
    CHECK(again.status == 0);
    CHECK(again.output.find("set aside") == std::string::npos);
    CHECK(again.output.find("warning") == std::string::npos);
    fs::rename(root + "/away", runs + "/first_piles");

    // the first pile of seed 1 made again since, to other bytes (here the same numbers written otherwise):
    // the drive begun from the old final.bed is set aside and runs again
    const std::string bed1 = read_text(bed), width = "\ncontainer 0.040000000000000001 ";
    REQUIRE(bed1.find(width) != std::string::npos);
    write_file(bed, std::string(bed1).replace(bed1.find(width), width.size(), "\ncontainer 0.04 "));
    const Result remade = run_crushbox("sweep " + second + " --out " + runs + "/second_piles --only seed=1");
    INFO(remade.output);
    CHECK(remade.status == 0);
    CHECK(remade.output.find("set aside") != std::string::npos);
    CHECK(remade.output.find("(begun from a final.bed of bytes ") != std::string::npos);
    CHECK(read_text(drive + "/run.yaml").find("# sample.bed bytes ") != std::string::npos);
    CHECK(without_column(drive + "/series.csv", "wall_s") == without_column(root + "/direct/series.csv", "wall_s"));

    // a failed first pile: said so
    fs::create_directories(runs + "/first_piles/" + first_run_2);
    write_file(runs + "/first_piles/" + first_run_2 + "/exit_status", "2\n");
    const Result failed = run_crushbox("sweep " + second + second_out + " --only seed=2");
    CHECK(failed.status == 2);
    CHECK(failed.output.find("but it failed (exit status 2); make it first") != std::string::npos);

    // seed 2's first pile made, but its final.bed without figures (format 3): refused, saying so
    REQUIRE(run_crushbox("sweep " + first + " --only seed=2 --quiet --out " + runs + "/first_piles").status == 0);
    const std::string bed2 = runs + "/first_piles/" + first_run_2 + "/final.bed", kept = read_text(bed2);
    write_file(bed2, "crushbox-bed 3" + kept.substr(kept.find('\n')));
    const Result old_format = run_crushbox("sweep " + second + second_out + " --only seed=2");
    CHECK(old_format.status == 2);
    CHECK(old_format.output.find("its final.bed is of format 3, which carries no figures of the pile it drove (a drive from it "
                                 "reports no ratios); remove that run's folder and make it again with this build: crushbox sweep ") !=
          std::string::npos);
    write_file(bed2, kept);
    // the first sweep's scenario changed since: that run is not this sweep's bed any more
    const std::string scenario = read_text(sweeps + "/first_pile.yaml");
    std::string other_settings = scenario;
    other_settings.replace(other_settings.find("series_every: 0.0005"), 20, "series_every: 0.0010");
    write_file(sweeps + "/first_pile.yaml", other_settings);
    const Result changed = run_crushbox("sweep " + second + second_out + " --only seed=2");
    CHECK(changed.status == 2);
    CHECK(changed.output.find("it was made at other settings than its sweep's now (run.yaml line '  series_every: 0.0005") !=
          std::string::npos);
    write_file(sweeps + "/first_pile.yaml", scenario);
    const Result both = run_crushbox("sweep " + second + second_out);
    INFO(both.output);
    CHECK(both.status == 0);
    CHECK(fs::exists(runs + "/second_piles/seed=2/summary.yaml"));
    CHECK(read_text(study + "/seed=2/bed_run.yaml") == read_text(runs + "/first_piles/" + first_run_2 + "/run.yaml"));

    // both sweep folders moved to another path (another machine): the drives are still at their
    // settings, their final.bed found in the other sweep's folder beside theirs, and not run again
    fs::rename(runs, root + "/moved");
    const Result moved = run_crushbox("sweep " + second + " --out " + root + "/moved/second_piles");
    INFO(moved.output);
    CHECK(moved.status == 0);
    CHECK(moved.output.find("set aside") == std::string::npos);
    CHECK(moved.output.find("2 of 2 runs finished (2 runs and beds skipped as finished before)") != std::string::npos);

    // a first pile finished without its final.bed (as a run taken from a study): refused, no command offered
    fs::remove(root + "/moved/first_piles/" + first_run_2 + "/final.bed");
    fs::remove_all(root + "/moved/second_piles/seed=2");
    fs::remove_all(study + "/seed=2");
    const Result no_bed = run_crushbox("sweep " + second + " --out " + root + "/moved/second_piles --only seed=2");
    CHECK(no_bed.status == 2);
    CHECK(no_bed.output.find("it finished without its final.bed there (a run taken from a study keeps none)") != std::string::npos);
    CHECK(no_bed.output.find("make it first") == std::string::npos);
}

TEST_CASE("sweep from another sweep's runs: bad bed keys are located and say what is allowed")
{
    const std::string root = fresh_dir("chain_bad_" + std::to_string(getpid()));
    first_sweep(root);
    write_file(root + "/chained.yaml", "sweep: chained\nscenario: " + source("tests/scenario/files/state_second_pile.yaml") +
                                           "\nbed: {sweep: second.yaml, per: [seed]}\ngrid:\n  seed: [1]\n");
    struct Case {
        std::string bed, seeds, message;
    } cases[] = {
        {"{scenario: x.yaml, sweep: first.yaml, per: [seed]}", "1", "bed.sweep: give bed.scenario (a bed scenario the sweep runs) or bed.sweep"},
        {"{scenario: x.yaml, run: {seed: 1}}", "1", "bed.run: only with bed.sweep"},
        {"{sweep: first.yaml, run: [1], per: [seed]}", "1", "bed.run: a list is not allowed (a mapping of the other sweep's grid keys"},
        {"{sweep: none.yaml, per: [seed]}", "1", "bed.sweep: no sweep file '" + root + "/none.yaml'"},
        {"{sweep: first.yaml, per: [seed]}", "1", "bed.run: gives no value of output.final_average, a grid key of " + root + "/first.yaml"},
        {"{sweep: first.yaml, run: {output.final_average: 0.003}, per: [seed]}", "1",
         "bed.run.output.final_average: '0.003' is not one of its values in " + root + "/first.yaml (0.002)"},
        {"{sweep: first.yaml, run: {output.final_average: 0.002, piles.0.x: 1}, per: [seed]}", "1",
         "bed.run.piles.0.x: not a grid key of " + root + "/first.yaml (its keys: seed, output.final_average)"},
        {"{sweep: first.yaml, run: {output.final_average: 0.002, seed: 1}, per: [seed]}", "1", "bed.run.seed: also in bed.per"},
        {"{sweep: first.yaml, run: {output.final_average: 0.002}, per: [seed]}", "1, 3",
         "grid.seed: '3' is not one of its values in " + root + "/first.yaml (1, 2), whose runs the drives go on from"},
        {"{sweep: chained.yaml, per: [seed]}", "1", "goes on from another sweep's runs itself (its bed.sweep): one link only"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.bed);
        second_sweep(root, c.bed, c.seeds);
        const Result r = run_crushbox("sweep " + root + "/second.yaml --out " + root + "/runs/second");
        INFO(r.output);
        CHECK(r.status == 2);
        CHECK(r.output.find(c.message) != std::string::npos);
    }
    // a per key the other sweep's grid does not have: the second sweep's grid has one more key
    write_file(root + "/second.yaml", "sweep: second_piles\nscenario: " + source("tests/scenario/files/state_second_pile.yaml") +
                                          "\nbed: {sweep: first.yaml, run: {output.final_average: 0.002}, per: [seed, piles.0.x]}\n"
                                          "grid:\n  seed: [1]\n  piles.0.x: [0.027]\n");
    const Result r = run_crushbox("sweep " + root + "/second.yaml --out " + root + "/runs/second");
    INFO(r.output);
    CHECK(r.status == 2);
    CHECK(r.output.find("bed.per: 'piles.0.x' is not a grid key of " + root + "/first.yaml") != std::string::npos);
    // a sweep of the other one's name: both would write one folder
    write_file(root + "/self.yaml", "sweep: first_piles\nscenario: " + source("tests/scenario/files/state_second_pile.yaml") +
                                        "\nbed: {sweep: first.yaml, run: {output.final_average: 0.002}, per: [seed]}\ngrid:\n  seed: [1]\n");
    const Result self = run_crushbox("sweep " + root + "/self.yaml --out " + root + "/runs/first_piles/");
    INFO(self.output);
    CHECK(self.status == 2);
    CHECK(self.output.find("bed.sweep: " + root + "/first.yaml writes to this sweep's own folder " + root + "/runs/first_piles (this sweep's --out") !=
          std::string::npos);
}
