// Whole runs through the real binary: the output files of docs/output-files.md, determinism, and the
// pile-force checks that need no closed form beyond "nothing pushes back".
#include <doctest/doctest.h>

#include <cmath>

#include "run_binary.hpp"

using namespace scenario_test;

namespace {

Result run_file(const std::string& name, const std::string& out, const std::string& extra = "")
{
    return run_crushbox("run " + source("tests/scenario/files/" + name + ".yaml") + " --quiet --out " + out + " " + extra);
}


std::vector<std::string> columns_of(const std::string& path) { return read_csv(path).columns; }

} // namespace

TEST_CASE("run: every output file of docs/output-files.md, with its columns")
{
    const std::string out = fresh_dir("tiny_a");
    const Result r = run_file("tiny_drive", out);
    INFO(r.output);
    REQUIRE(r.status == 0);
    CHECK(columns_of(out + "/series.csv") ==
          std::vector<std::string>{"pile", "step", "time_s", "depth_m", "tip_elevation_m", "tip_N", "outer_shaft_N",
                                   "inner_shaft_N", "total_N", "particles", "crushed", "max_generation", "wall_s",
                                   "speed_m_s", "deep_overlaps", "kinetic_J"});
    CHECK(columns_of(out + "/preparation.csv") ==
          std::vector<std::string>{"stage", "time_s", "top_wall_y_m", "top_N", "bottom_N", "left_N", "right_N",
                                   "max_contact_N", "kinetic_J", "particles", "balance", "max_speed_m_s"});
    CHECK(columns_of(out + "/crush_events.csv") ==
          std::vector<std::string>{"step", "pile", "depth_m", "parent_id", "generation", "x_m", "y_m", "radius_m",
                                   "coordination", "max_force_N", "sigma_t_Pa", "strength_Pa", "fragments", "fines_kg",
                                   "cause"});
    CHECK(columns_of(out + "/particles_final.csv") ==
          std::vector<std::string>{"id", "x_m", "y_m", "radius_m", "generation", "vx_m_s", "vy_m_s", "omega_rad_s",
                                   "coordination", "max_force_N"});
    const std::string summary = read_text(out + "/summary.yaml");
    for (const char* key : {"final_tip_N", "final_outer_shaft_N", "final_inner_shaft_N", "final_total_N", "depth_m",
                            "steps", "particles_start", "particles_end", "crushed", "max_generation",
                            "generation_counts", "ground_heave_m", "wall_s", "steps_per_s", "fines_kg"})
        CHECK_MESSAGE(summary.find(std::string(key) + ":") != std::string::npos, key);
    const std::string resolved = read_text(out + "/run.yaml");
    CHECK(resolved.find("# crushbox ") == 0);
    // run.yaml reads back: with advance_per_step (tiny_drive.yaml's pile) it leaves `speed` out, which
    // the reader refuses beside advance_per_step
    CHECK(resolved.find("advance_per_step: 1.0e-05") != std::string::npos);
    CHECK(resolved.find("    speed:") == std::string::npos);
    const Result again = run_crushbox("check " + out + "/run.yaml");
    INFO(again.output);
    CHECK(again.status == 0);

    // the series reaches the depth; the particle count follows the crush events (8 fragments each here)
    const Table series = read_csv(out + "/series.csv");
    REQUIRE(series.size() > 5);
    CHECK(series.num(series.size() - 1, "depth_m") == doctest::Approx(0.02));
    const Table events = read_csv(out + "/crush_events.csv");
    long long made = 0;
    for (std::size_t i = 0; i < events.size(); ++i) made += (long long)events.num(i, "fragments") - 1;
    CHECK(series.num(series.size() - 1, "particles") == 200 + made);
    CHECK(read_csv(out + "/particles_final.csv").size() == std::size_t(200 + made));
}

TEST_CASE("run: same scenario, seed and binary give the same files")
{
    const std::string a = fresh_dir("tiny_a2"), b = fresh_dir("tiny_b");
    REQUIRE(run_file("tiny_drive", a).status == 0);
    REQUIRE(run_file("tiny_drive", b).status == 0);
    CHECK(without_column(a + "/series.csv", "wall_s") == without_column(b + "/series.csv", "wall_s"));
    CHECK(read_text(a + "/crush_events.csv") == read_text(b + "/crush_events.csv"));
    CHECK(read_text(a + "/particles_final.csv") == read_text(b + "/particles_final.csv"));
    CHECK(read_text(a + "/preparation.csv") == read_text(b + "/preparation.csv"));
    // another seed is another sample
    const std::string c = fresh_dir("tiny_c");
    REQUIRE(run_file("tiny_drive", c, "--set seed=2").status == 0);
    CHECK(read_text(a + "/particles_final.csv") != read_text(c + "/particles_final.csv"));
}

TEST_CASE("run: a pile moving through nothing feels no force")
{
    const std::string out = fresh_dir("empty");
    REQUIRE(run_file("empty_drive", out).status == 0);
    const Table series = read_csv(out + "/series.csv");
    REQUIRE(series.size() > 40);
    std::size_t in_air = 0;
    for (std::size_t i = 0; i < series.size(); ++i) {
        if (series.num(i, "depth_m") > -0.001) continue;   // the tip still a millimetre or more above the discs
        ++in_air;
        CHECK(series.num(i, "tip_N") == 0);
        CHECK(series.num(i, "outer_shaft_N") == 0);
        CHECK(series.num(i, "total_N") == 0);
    }
    CHECK(in_air >= 45);
}

TEST_CASE("run: with friction 0 everywhere the shaft carries no vertical force")
{
    const std::string out = fresh_dir("frictionless");
    const Result r = run_file("frictionless_drive", out);
    INFO(r.output);
    REQUIRE(r.status == 0);
    const Table series = read_csv(out + "/series.csv");
    double tip = 0, shaft = 0;
    for (std::size_t i = 0; i < series.size(); ++i) {
        tip += std::abs(series.num(i, "tip_N"));
        shaft += std::abs(series.num(i, "outer_shaft_N"));
    }
    CHECK(tip > 0);
    // shaft faces are vertical: a frictionless contact on them pushes horizontally (float normals: 1e-6)
    CHECK(shaft <= 1e-6 * tip);
}

TEST_CASE("run: depths are written without round-off: series.csv, crush_events.csv, summary.yaml")
{
    // tiny_drive's pile starts 2 mm above the ground (start_gap) and moves 1e-5 m a step, a row every
    // 2 mm of advance: its depths are 0, 0.002, 0.004, ... exactly, not sums of advances such as
    // 0.0009999999999994458 or -7.8e-16 (model/number_format.hpp, reported_depth)
    const std::string out = fresh_dir("tiny_depths");
    const Result r = run_file("tiny_drive", out);
    INFO(r.output);
    REQUIRE(r.status == 0);
    const Table series = read_csv(out + "/series.csv");
    REQUIRE(series.size() >= 10);
    const std::size_t depth = series.col("depth_m");
    bool zero_seen = false;
    for (const auto& row : series.rows) {
        CAPTURE(row[depth]);
        CHECK(row[depth].size() <= 7);   // "-0.002", "0.0135": nothing like 0.0009999999999994458
        zero_seen = zero_seen || row[depth] == "0";
    }
    CHECK(zero_seen);
    const Table crushes = read_csv(out + "/crush_events.csv");
    for (const auto& row : crushes.rows) CHECK(row[crushes.col("depth_m")].size() <= 12);
    CHECK(read_text(out + "/summary.yaml").find("    depth_m: 0.02\n") != std::string::npos);
    // the time (5e-5 s steps) and the speed (1e-5 m a step: 0.2 m/s) without their round-off
    // (the last row may end short: the pile stops at its depth)
    for (std::size_t r = 0; r + 1 < series.size(); ++r) {
        CAPTURE(series.rows[r][series.col("time_s")]);
        CHECK(series.rows[r][series.col("time_s")].size() <= 8);      // e.g. 0.60875
        CHECK(series.rows[r][series.col("speed_m_s")] == "0.2");
    }
}
