// The grid of a sweep: every combination once, the first key slowest; folder names from the values,
// percent-encoded where a byte could not be in a file name; one bed per distinct value of `per`.
#include <doctest/doctest.h>

#include "sweep/sweep_grid.hpp"

using namespace crushbox;

namespace {

SweepSpec two_by_three()
{
    SweepSpec s;
    s.grid = {GridAxis{"seed", {"1", "2"}}, GridAxis{"piles.0.shape", {"flat", "open", "triangular"}}};
    return s;
}

} // namespace

TEST_CASE("grid: 2 x 3 values make 6 runs, the first key varying slowest")
{
    const SweepPlan plan = expand_grid(two_by_three());
    REQUIRE(plan.runs.size() == 6);   // 2 * 3
    CHECK(plan.beds.empty());
    const char* expected[] = {"seed=1,piles.0.shape=flat",       "seed=1,piles.0.shape=open",
                              "seed=1,piles.0.shape=triangular", "seed=2,piles.0.shape=flat",
                              "seed=2,piles.0.shape=open",       "seed=2,piles.0.shape=triangular"};
    for (int k = 0; k < 6; ++k) {
        CAPTURE(k);
        CHECK(plan.runs[k].index == k);
        CHECK(plan.runs[k].folder == expected[k]);
        CHECK(plan.runs[k].bed == -1);
        REQUIRE(plan.runs[k].settings.size() == 2);
        CHECK(plan.runs[k].settings[0].key == "seed");
        CHECK(plan.runs[k].settings[1].key == "piles.0.shape");
    }
    CHECK(plan.runs[4].settings[0].value == "2");
    CHECK(plan.runs[4].settings[1].value == "open");
}

TEST_CASE("grid: one bed per value of the per keys, shared by the drives with that value")
{
    SweepSpec s = two_by_three();
    s.has_bed = true;
    s.bed_per = {"seed"};
    const SweepPlan plan = expand_grid(s);
    REQUIRE(plan.beds.size() == 2);
    CHECK(plan.beds[0].folder == "beds/seed=1");
    CHECK(plan.beds[1].folder == "beds/seed=2");
    CHECK(plan.beds[1].bed_file() == "beds/seed=2/bed.bed");
    REQUIRE(plan.beds[0].settings.size() == 1);
    CHECK(plan.beds[0].settings[0].value == "1");
    for (const DriveRun& r : plan.runs) CHECK(r.bed == (r.settings[0].value == "1" ? 0 : 1));

    // no per keys: one bed for every drive
    s.bed_per.clear();
    const SweepPlan shared = expand_grid(s);
    REQUIRE(shared.beds.size() == 1);
    CHECK(shared.beds[0].folder == "beds/shared");
    CHECK(shared.beds[0].settings.empty());
    for (const DriveRun& r : shared.runs) CHECK(r.bed == 0);
}

TEST_CASE("folder names: kept characters stay, others are %XX")
{
    CHECK(encode_folder_part("piles.0.advance_per_step") == "piles.0.advance_per_step");
    CHECK(encode_folder_part("1.0e-5") == "1.0e-5");
    CHECK(encode_folder_part("+3") == "+3");
    // '/' is 0x2F, '=' 0x3D, ',' 0x2C, '%' 0x25, ':' 0x3A, ' ' 0x20 (ASCII)
    CHECK(encode_folder_part("beds/a.bed") == "beds%2Fa.bed");
    CHECK(encode_folder_part("a=b,c") == "a%3Db%2Cc");
    CHECK(encode_folder_part("50%") == "50%25");
    CHECK(encode_folder_part("x:y z") == "x%3Ay%20z");
    // so the name of a run stays one path component with exactly one '=' per key
    const std::string name = folder_name({Setting{"sample.bed", "../x.bed"}, Setting{"seed", "3"}});
    CHECK(name == "sample.bed=..%2Fx.bed,seed=3");
    CHECK(name.find('/') == std::string::npos);
}
