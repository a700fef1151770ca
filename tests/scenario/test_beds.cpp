// Beds through the binary (docs/beds-and-resume.md): a prepared sample saved once and driven into twice gives
// the same series; a bad bed stops the run with exit status 2 and the reason, writing nothing.
#include <doctest/doctest.h>

#include <cmath>

#include "run_binary.hpp"

using namespace scenario_test;
namespace fs = std::filesystem;

namespace {


Result drive_from(const std::string& bed, const std::string& out)
{
    return run_crushbox("run " + source("tests/scenario/files/tiny_from_bed.yaml") + " --quiet --out " + out +
                        " --set sample.bed=" + bed);
}

} // namespace

TEST_CASE("beds: one bed, two drives, the same series")
{
    const std::string dir = fresh_dir("beds");
    const std::string bed = dir + "/tiny.bed";
    const Result made = run_crushbox("run " + source("tests/scenario/files/tiny_bed.yaml") + " --quiet --out " + dir +
                                     "/prepare --set preparation.save_bed=" + bed);
    INFO(made.output);
    REQUIRE(made.status == 0);
    REQUIRE(fs::exists(bed));
    CHECK(read_text(bed).rfind("crushbox-bed 1\n", 0) == 0);

    const Result a = drive_from(bed, dir + "/a"), b = drive_from(bed, dir + "/b");
    INFO(a.output);
    REQUIRE(a.status == 0);
    REQUIRE(b.status == 0);
    CHECK(without_column(dir + "/a/series.csv", "wall_s") == without_column(dir + "/b/series.csv", "wall_s"));
    CHECK(read_text(dir + "/a/particles_final.csv") == read_text(dir + "/b/particles_final.csv"));
    // a run from a bed prepares nothing
    CHECK(read_csv(dir + "/a/preparation.csv").size() == 0);

    // a bed's ground under the first pile is known: a deeper pile is refused before the run, with
    // the depth that fits; the ground is the highest disc top over the pile's width, from the bed
    const Table discs = read_csv(dir + "/a/particles_final.csv");
    REQUIRE(discs.size() > 0);
    const Result deep = run_crushbox("run " + source("tests/scenario/files/tiny_from_bed.yaml") + " --quiet --out " + dir +
                                     "/deep --set sample.bed=" + bed + " --set piles.0.depth=0.11");
    CHECK(deep.status == 2);
    CHECK(deep.output.find("--set piles.0.depth=0.11: piles.0.depth: 0.11 m is deeper than the sample under the pile "
                           "(its ground is 0.0") != std::string::npos);
    CHECK_FALSE(fs::exists(dir + "/deep"));
    INFO(deep.output);
}

TEST_CASE("beds: truncated, foreign, NaN and outside beds are bad input")
{
    const std::string dir = fresh_dir("bad_beds");
    const std::string header = "crushbox-bed 1\ncontainer 0.08 0.12\nnext_id 2\ndiscs 2\n"
                               "columns id x_m y_m radius_m generation vx_m_s vy_m_s omega_rad_s\n";
    const std::string good_disc = "0 0.04 0.01 0.002 0 0 0 0\n";
    struct Case {
        const char* name;
        std::string text;
        const char* fragment;
    } cases[] = {
        {"truncated", header + good_disc, "truncated"},
        {"version", "crushbox-bed 9\n", "version 9"},
        {"foreign", "hello world\n", "crushbox-bed"},
        {"nan", header + good_disc + "1 nan 0.02 0.002 0 0 0 0\nend 2\n", "x"},
        {"outside", header + good_disc + "1 0.0795 0.02 0.002 0 0 0 0\nend 2\n", "outside the container"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.name);
        const std::string bed = write_file(dir + "/" + c.name + ".bed", c.text);
        const std::string out = dir + "/out_" + c.name;
        const Result r = drive_from(bed, out);
        CAPTURE(r.output);
        CHECK(r.status == 2);
        CHECK(r.output.find(c.fragment) != std::string::npos);
        CHECK(r.output.find(c.name + std::string(".bed")) != std::string::npos);
        CHECK_FALSE(fs::exists(out));
    }
}

TEST_CASE("beds: the soft method settles a box2d bed before its drive, the box2d method does not")
{
    // a box2d bed holds the rigid solver's overlaps; soft contacts would release them as springs
    // into a drive without local damping (docs/preparation.md). A soft run from it settles it first,
    // under preparation.damping, until at rest; settle.max_time 0 turns that off
    const std::string dir = fresh_dir("beds_relax");
    const std::string bed = dir + "/tiny.bed";
    const Result made = run_crushbox("run " + source("tests/scenario/files/tiny_bed.yaml") + " --quiet --out " + dir +
                                     "/prepare --set preparation.save_bed=" + bed);
    REQUIRE(made.status == 0);
    auto drive = [&](const std::string& name, const std::string& extra) {
        const Result r = run_crushbox("run " + source("tests/scenario/files/tiny_from_bed.yaml") + " --quiet --out " + dir +
                                      "/" + name + " --set sample.bed=" + bed + " --set piles.0.depth=0.002"
                                      " --set piles.0.advance_per_step=0 --set solver.time_step=auto " + extra);
        INFO(r.output);
        REQUIRE(r.status == 0);
        return read_csv(dir + "/" + name + "/preparation.csv");
    };
    const Table soft = drive("soft", "--set solver.method=soft");
    REQUIRE(soft.size() >= 1);
    const std::size_t last = soft.size() - 1;
    for (std::size_t i = 0; i < soft.size(); ++i) CHECK(soft.rows[i][soft.col("stage")] == "settle");   // no compaction
    CHECK(soft.num(last, "max_speed_m_s") < 1e-3);                // at rest
    CHECK(std::abs(soft.num(last, "balance") - 1) <= 0.005);
    CHECK(drive("soft_off", "--set solver.method=soft --set preparation.settle.max_time=0").size() == 0);
    CHECK(drive("box2d", "").size() == 0);
}

// Every shipped scenario that reads a bed of scenarios/beds/ names, while that bed is missing, the
// shipped scenario that makes it (src/input/bed_maker.hpp): the scenarios copied without beds/.
TEST_CASE("beds: a missing paper bed's error names the shipped scenario that makes it")
{
    const fs::path copy = fresh_dir("bed_makers");
    fs::create_directories(copy);
    fs::copy(source("scenarios"), copy / "scenarios", fs::copy_options::recursive);
    fs::remove_all(copy / "scenarios" / "beds");
    int named = 0;
    for (const auto& entry : fs::recursive_directory_iterator(copy / "scenarios")) {
        if (entry.path().extension() != ".yaml" || entry.path().parent_path().filename() == "sweeps") continue;
        const Result r = run_crushbox("check " + entry.path().string());
        if (r.output.find("/beds/") == std::string::npos || r.output.find("does not exist") == std::string::npos)
            continue;
        INFO(entry.path().string() << ": " << r.output);
        CHECK(r.status == 2);
        const std::string tag = "make it first: crushbox run ";
        const auto at = r.output.find(tag);
        REQUIRE(at != std::string::npos);
        const std::string maker = r.output.substr(at + tag.size(), r.output.find(',', at) - at - tag.size());
        CHECK(fs::exists(maker));
        // the maker saves the very bed the reader misses
        const auto bed_at = r.output.find("bed file '") + 10;
        const std::string bed = fs::path(r.output.substr(bed_at, r.output.find('\'', bed_at) - bed_at)).filename();
        CHECK(read_text(maker).find("save_bed: beds/" + bed) != std::string::npos);
        ++named;
    }
    // the box2d, soft and quasi-static pile scenarios and the 26,000-disc drive read a paper bed
    CHECK(named >= 8);
}
