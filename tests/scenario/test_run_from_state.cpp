// Runs that go on from runs (docs/beds-and-resume.md): every finished run writes final.bed, its end
// state; a scenario whose sample.bed is a final.bed starts at that step and time with the bed's
// piles held where they stopped, and drives its own. For the soft method (whose state is all in the
// bed: discs and shear springs) a second pile driven from the first pile's final.bed must be the
// second pile of the run that drives both, bit for bit.
#include <doctest/doctest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "files/bed_file.hpp"
#include "run_binary.hpp"

using namespace scenario_test;
namespace fs = std::filesystem;

namespace {

const std::string two_piles = source("tests/scenario/files/state_two_piles.yaml");
const std::string first_pile = source("tests/scenario/files/state_first_pile.yaml");
const std::string second_pile = source("tests/scenario/files/state_second_pile.yaml");

std::string run_ok(const std::string& args)
{
    const Result r = run_crushbox(args + " --quiet");
    INFO(args << "\n" << r.output);
    REQUIRE(r.status == 0);
    return r.output;
}

// the rows of series.csv whose pile is `pile`, without the wall_s column (the only one that may differ)
std::string rows_of_pile(const std::string& dir, const std::string& pile)
{
    std::stringstream in(without_column(dir + "/series.csv", "wall_s"));
    std::string rows;
    for (std::string line; std::getline(in, line);)
        if (line.rfind(pile + ",", 0) == 0) rows += line + "\n";
    return rows;
}

// the crush_events.csv rows of `pile`
std::string crushes_of_pile(const std::string& dir, const std::string& pile)
{
    std::stringstream in(read_text(dir + "/crush_events.csv"));
    std::string rows;
    for (std::string line; std::getline(in, line);)
        if (line.find("," + pile + ",") != std::string::npos) rows += line + "\n";
    return rows;
}

} // namespace

TEST_CASE("from state: the second pile driven from the first pile's final.bed is the two-pile run's second pile, bit for bit")
{
    const std::string both = fresh_dir("state_both_" + std::to_string(getpid()));
    const std::string first = fresh_dir("state_first_" + std::to_string(getpid()));
    const std::string second = fresh_dir("state_second_" + std::to_string(getpid()));
    run_ok("run " + two_piles + " --out " + both);
    run_ok("run " + first_pile + " --out " + first);

    // the first run's end: its step and time, the first pile held at its tip, the springs with it
    const crushbox::Bed end = crushbox::read_bed(first + "/final.bed");
    REQUIRE(end.end_state);
    REQUIRE(end.piles.size() == 1);
    CHECK(end.piles[0].spec.name == "first");
    CHECK(end.piles[0].spec.x == 0.012);
    CHECK(end.piles[0].spec.width == 0.008);
    const Table first_series = read_csv(first + "/series.csv");
    const std::size_t last = first_series.size() - 1;
    CHECK(end.step == (long long)first_series.num(last, "step"));
    CHECK(end.piles[0].tip_elevation_m == doctest::Approx(first_series.num(last, "tip_elevation_m")).epsilon(1e-15));
    CHECK(end.discs.size() == std::size_t(first_series.num(last, "particles")));
    std::size_t pile_springs = 0;
    for (const crushbox::ShearSpring& s : end.springs) pile_springs += s.b.kind == crushbox::BodyKind::pile;
    CHECK(end.springs.size() > 30);   // the bed's frictional state travels with it: its contacts' springs
    CHECK(pile_springs >= 1);         // and the discs' grip on the held pile

    run_ok("run " + second_pile + " --out " + second + " --set sample.bed=" + first + "/final.bed");
    // the second pile's rows (step, time, depth, tip, forces, particles, crushes ...) and crushes
    const std::string expected = rows_of_pile(both, "second");
    CHECK(std::count(expected.begin(), expected.end(), '\n') >= 20);
    CHECK(rows_of_pile(second, "second") == expected);
    CHECK(rows_of_pile(second, "first").empty());   // the held pile is not driven again
    CHECK_FALSE(crushes_of_pile(both, "second").empty());
    CHECK(crushes_of_pile(second, "second") == crushes_of_pile(both, "second"));
    // and the end: the same discs and springs, both piles held in the last final.bed
    CHECK(read_text(second + "/final.bed") == read_text(both + "/final.bed"));
    CHECK(read_text(second + "/particles_final.csv") == read_text(both + "/particles_final.csv"));
    // summary.yaml lists the held pile first, `held: true`, with the figures its own run reported (the
    // bed carries them), then the pile this run drove: the piles of the run that drove both
    const std::string summary = read_text(second + "/summary.yaml");
    const std::string both_summary = read_text(both + "/summary.yaml");
    const std::string first_summary = read_text(first + "/summary.yaml");
    auto piles_part = [](std::string text) {
        text = text.substr(0, text.find("\nwall_s:"));
        for (auto at = text.find("    held: true\n"); at != std::string::npos; at = text.find("    held: true\n")) text.erase(at, 15);
        return text;
    };
    CHECK(summary.find("name: \"first\"\n    held: true\n") != std::string::npos);
    CHECK(summary.find("held: true") == summary.rfind("held: true"));   // the held pile's only
    CHECK(piles_part(first_summary).size() > 200);
    CHECK(piles_part(summary).rfind(piles_part(first_summary), 0) == 0);
    CHECK(piles_part(summary) == piles_part(both_summary));
    CHECK(piles_part(both_summary).rfind(piles_part(first_summary), 0) == 0);
    // the second pile's forces over the first's, in the run that drove both and where first is held
    const std::string second_part = both_summary.substr(both_summary.find("name: \"second\""));
    CHECK(number_after(second_part, "tip_ratio: ") ==
          doctest::Approx(number_after(second_part, "final_tip_N: ") / number_after(both_summary, "final_tip_N: ")).epsilon(1e-15));
    CHECK(number_after(second_part, "total_ratio: ") ==
          doctest::Approx(number_after(second_part, "final_total_N: ") / number_after(both_summary, "final_total_N: ")).epsilon(1e-15));
    CHECK(both_summary.find("tip_ratio") == both_summary.rfind("tip_ratio"));   // the second pile's only
    CHECK(number_after(summary, "tip_ratio: ") == number_after(both_summary, "tip_ratio: "));
    CHECK(number_after(summary, "total_ratio: ") == number_after(both_summary, "total_ratio: "));
    // its step count is its own: the second pile's steps, not the first run's too (no preparation)
    CHECK(number_after(summary, "\nsteps: ") == number_after(summary.substr(summary.find("name: \"second\"")), "    steps: "));
    // no preparation: a run's end state goes on as it was
    CHECK(read_csv(second + "/preparation.csv").rows.empty());

    // and on again, driving nothing: both piles held, the second with the ratios to the first its
    // run reported (its final.bed names the pile it followed)
    const std::string third = fresh_dir("state_third_" + std::to_string(getpid()));
    run_ok("run " + second_pile + " --out " + third + " --set sample.bed=" + second + "/final.bed --set piles=[]");
    const std::string held_both = read_text(third + "/summary.yaml");
    CHECK(held_both.find("name: \"second\"\n    held: true\n") != std::string::npos);
    CHECK(piles_part(held_both) == piles_part(both_summary));
}

TEST_CASE("from state: a run from a final.bed resumes exactly, its held pile read again from the bed")
{
    const std::string first = fresh_dir("state_resume_first_" + std::to_string(getpid()));
    const std::string whole = fresh_dir("state_resume_whole_" + std::to_string(getpid()));
    const std::string killed = fresh_dir("state_resume_killed_" + std::to_string(getpid()));
    run_ok("run " + first_pile + " --out " + first);
    const std::string bed = " --set sample.bed=" + first + "/final.bed";
    run_ok("run " + second_pile + " --out " + whole + bed);
    const long long from = crushbox::read_bed(first + "/final.bed").step;
    // checkpoint steps every 1000 steps, each written; killed after the third of the drive
    const std::string often = " --set output.checkpoint_every=1e-9";
    std::vector<std::string> args = {"run", second_pile, "--quiet", "--out", killed, "--set",
                                     "sample.bed=" + first + "/final.bed", "--set", "output.checkpoint_every=1e-9"};
    const long long at = kill_after_checkpoint(args, killed, (from / 1000 + 3) * 1000);
    REQUIRE(at > from);
    run_ok("run " + second_pile + " --resume --out " + killed + bed + often);
    CHECK(without_column(killed + "/series.csv", "wall_s") == without_column(whole + "/series.csv", "wall_s"));
    CHECK(read_text(killed + "/final.bed") == read_text(whole + "/final.bed"));
    // summary.yaml's piles too: the held one's figures from the bed read again, not the checkpoint's
    auto piles_part = [](const std::string& text) { return text.substr(0, text.find("\nwall_s:")); };
    const std::string resumed = read_text(killed + "/summary.yaml");
    CHECK(resumed.find("name: \"first\"\n    held: true\n") != std::string::npos);
    CHECK(piles_part(resumed) == piles_part(read_text(whole + "/summary.yaml")));
}

// Box2D's own state between steps (contact order, warm-start impulses) is not in a final.bed, so a
// box2d run from one starts its solver cold, as a run does at each checkpoint step. With a
// checkpoint step at every step (output.checkpoint_steps: 1) both runs rebuild Box2D at every step,
// and then everything else the second pile depends on must come through the bed: the discs and
// their motion, the held pile, and the breakage load window's averages (breakage.load_window).
TEST_CASE("from state: with box2d rebuilt at every step, the second pile from the first pile's final.bed is the two-pile run's")
{
    const std::string both = fresh_dir("state_box2d_both_" + std::to_string(getpid()));
    const std::string first = fresh_dir("state_box2d_first_" + std::to_string(getpid()));
    const std::string second = fresh_dir("state_box2d_second_" + std::to_string(getpid()));
    const std::string box2d = " --set solver.method=box2d --set output.checkpoint_steps=1";
    run_ok("run " + two_piles + box2d + " --set piles.0.depth=0.01 --out " + both);
    run_ok("run " + first_pile + box2d + " --set piles.0.depth=0.01 --out " + first);
    const crushbox::Bed end = crushbox::read_bed(first + "/final.bed");
    CHECK(end.loads.size() > 100);   // the contacts' averaged loads travel with the bed
    CHECK(end.springs.empty());      // (box2d has no shear springs)
    run_ok("run " + second_pile + box2d + " --out " + second + " --set sample.bed=" + first + "/final.bed");
    const std::string expected = rows_of_pile(both, "second");
    CHECK(std::count(expected.begin(), expected.end(), '\n') >= 20);
    CHECK(rows_of_pile(second, "second") == expected);
    CHECK_FALSE(crushes_of_pile(both, "second").empty());
    CHECK(crushes_of_pile(second, "second") == crushes_of_pile(both, "second"));
    CHECK(read_text(second + "/final.bed") == read_text(both + "/final.bed"));
    CHECK(read_text(second + "/particles_final.csv") == read_text(both + "/particles_final.csv"));
}

// The box2d path of a drive from a final.bed at its default checkpoint steps, cheap enough for the
// sanitizer pass (the test above rebuilds Box2D at every step): the bed's averaged loads read into the
// engine, the held pile placed in Box2D's world beside the driven one, both piles' contacts summed.
// A held pile left out of the world would leave its hole open while the second pile pushes the bed
// towards it, and the grains flow in.
TEST_CASE("from state: box2d drives a second pile from the first pile's final.bed, the held pile standing in its world")
{
    const std::string first = fresh_dir("state_box2d_held_first_" + std::to_string(getpid()));
    const std::string second = fresh_dir("state_box2d_held_second_" + std::to_string(getpid()));
    run_ok("run " + first_pile + " --set solver.method=box2d --set piles.0.depth=0.01 --out " + first);
    const crushbox::Bed end = crushbox::read_bed(first + "/final.bed");
    CHECK(end.loads.size() > 100);
    REQUIRE(end.piles.size() == 1);
    const crushbox::HeldPile& held = end.piles[0];
    run_ok("run " + second_pile + " --set solver.method=box2d --out " + second + " --set sample.bed=" + first + "/final.bed");
    const std::string rows = rows_of_pile(second, "second");
    CHECK(std::count(rows.begin(), rows.end(), '\n') >= 20);
    CHECK(read_text(second + "/summary.yaml").find("name: \"first\"\n    held: true\n") != std::string::npos);
    // no disc centre inside the held pile's footprint: x within half its width of its axis, above its tip
    const Table discs = read_csv(second + "/particles_final.csv");
    CHECK(discs.size() >= 120);
    int inside = 0;
    for (std::size_t i = 0; i < discs.size(); ++i)
        if (std::abs(discs.num(i, "x_m") - held.spec.x) < held.spec.width / 2 && discs.num(i, "y_m") > held.tip_elevation_m) ++inside;
    CHECK(inside == 0);
}

// A final.bed of format 3 (crushbox before piles carried their figures) still goes on: its pile held
// as before, but summary.yaml cannot report what the bed does not carry, so it lists the driven
// pile alone, without ratios.
TEST_CASE("from state: a format 3 final.bed is driven from as before, its held pile left out of summary.yaml")
{
    const std::string first = fresh_dir("state_v3_first_" + std::to_string(getpid()));
    const std::string now = fresh_dir("state_v3_now_" + std::to_string(getpid()));
    const std::string old = fresh_dir("state_v3_old_" + std::to_string(getpid()));
    run_ok("run " + first_pile + " --out " + first);
    // the same bed as format 3 writes it: the version, and no figures section
    std::string text = read_text(first + "/final.bed");
    REQUIRE(text.rfind("crushbox-bed 4\n", 0) == 0);
    text.replace(0, 14, "crushbox-bed 3");
    const auto figures = text.find("\nfigures 1\n");
    REQUIRE(figures != std::string::npos);
    text.erase(figures + 1, text.find("\nend ", figures) - figures);
    write_file(first + "/v3.bed", text);
    run_ok("run " + second_pile + " --out " + now + " --set sample.bed=" + first + "/final.bed");
    run_ok("run " + second_pile + " --out " + old + " --set sample.bed=" + first + "/v3.bed");
    // the same drive, the same end (its final.bed carries no figures for the pile it held)
    CHECK(rows_of_pile(old, "second") == rows_of_pile(now, "second"));
    CHECK(read_text(old + "/particles_final.csv") == read_text(now + "/particles_final.csv"));
    CHECK_FALSE(crushbox::read_bed(old + "/final.bed").piles[0].figures);
    CHECK(crushbox::read_bed(old + "/final.bed").piles[1].figures);
    const std::string summary = read_text(old + "/summary.yaml");
    CHECK(summary.find("name: \"first\"") == std::string::npos);
    CHECK(summary.find("name: \"second\"") != std::string::npos);
    CHECK(summary.find("tip_ratio") == std::string::npos);
    CHECK(read_text(now + "/summary.yaml").find("tip_ratio") != std::string::npos);
}

TEST_CASE("from state: a pile named after a held one, or following a pile the bed does not hold, is refused with exit 2")
{
    const std::string first = fresh_dir("state_refused_" + std::to_string(getpid()));
    run_ok("run " + first_pile + " --out " + first);
    const std::string bed = " --set sample.bed=" + first + "/final.bed";

    const Result same_name = run_crushbox("check " + second_pile + bed + " --set piles.0.name=first");
    CHECK(same_name.status == 2);
    CHECK(same_name.output.find("piles.0.name") != std::string::npos);
    CHECK(same_name.output.find("'first' is the name of a pile the bed holds") != std::string::npos);

    const Result unknown = run_crushbox("check " + second_pile + bed + " --set piles.0.to_tip_of=third");
    CHECK(unknown.status == 2);
    CHECK(unknown.output.find("piles.0.to_tip_of") != std::string::npos);
    CHECK(unknown.output.find("'third' names no earlier pile") != std::string::npos);
    CHECK(unknown.output.find("the bed holds: first") != std::string::npos);

    // on a prepared bed, which holds no piles, to_tip_of must name an earlier pile of the scenario
    crushbox::Bed prepared = crushbox::read_bed(first + "/final.bed");
    prepared.end_state = false;
    prepared.piles.clear();
    prepared.springs.clear();
    crushbox::write_bed(first + "/prepared.bed", prepared);
    const Result plain = run_crushbox("check " + second_pile + " --set sample.bed=" + first + "/prepared.bed");
    CHECK(plain.status == 2);
    CHECK(plain.output.find("'first' names no earlier pile (the name of a pile listed before this one)") != std::string::npos);
}
