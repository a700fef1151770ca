// The crushbox command of each run of a sweep.
#include <doctest/doctest.h>

#include "sweep/sweep_jobs.hpp"

using namespace crushbox;

TEST_CASE("sweep jobs: beds first, each drive on one thread with its grid values and its bed")
{
    SweepSpec s;
    s.grid = {GridAxis{"seed", {"1", "2"}}, GridAxis{"piles.0.shape", {"flat"}}};
    s.has_bed = true;
    s.bed_per = {"seed"};
    const SweepPlan plan = expand_grid(s);
    const SweepPaths paths{"/w/it's", "/s/drive.yaml", "/s/bed.yaml", {}};
    const std::vector<SweepJob> jobs = sweep_jobs(beds_table(plan, s), runs_table(plan, s), paths);
    REQUIRE(jobs.size() == 4);   // 2 beds, then 2 drives

    CHECK(jobs[0].is_bed);
    CHECK(jobs[0].dir == "/w/it's/beds/seed=1");
    CHECK(jobs[0].arguments == std::vector<std::string>{"run", "/s/bed.yaml", "--out", "/w/it's/beds/seed=1", "--quiet",
                                                        "--set", "solver.threads=1", "--set", "seed=1", "--set",
                                                        "preparation.save_bed='/w/it''s/beds/seed=1/bed.bed'"});
    CHECK(jobs[0].depends_on == -1);

    CHECK_FALSE(jobs[3].is_bed);
    CHECK(jobs[3].folder == "seed=2,piles.0.shape=flat");
    CHECK(jobs[3].arguments == std::vector<std::string>{"run", "/s/drive.yaml", "--out", "/w/it's/seed=2,piles.0.shape=flat",
                                                        "--quiet", "--set", "solver.threads=1", "--set", "seed=2", "--set",
                                                        "piles.0.shape=flat", "--set",
                                                        "sample.bed='/w/it''s/beds/seed=2/bed.bed'"});
    CHECK(jobs[3].depends_on == 1);   // the bed of seed 2
    CHECK(jobs[2].depends_on == 0);
}

TEST_CASE("sweep jobs: a drive from a bed is not given the grid's sample keys, its bed run is")
{
    // a drive with sample.bed and sample.generate.* set would be refused (one sample source only)
    SweepSpec s;
    s.grid = {GridAxis{"sample.generate.pattern", {"random"}}, GridAxis{"solver.damping", {"0.3"}}};
    s.has_bed = true;
    s.bed_per = {"sample.generate.pattern"};
    const SweepPlan plan = expand_grid(s);
    const SweepPaths paths{"/w", "/s/drive.yaml", "/s/bed.yaml", {}};
    const std::vector<SweepJob> jobs = sweep_jobs(beds_table(plan, s), runs_table(plan, s), paths);
    REQUIRE(jobs.size() == 2);
    CHECK(jobs[0].arguments == std::vector<std::string>{"run", "/s/bed.yaml", "--out", "/w/beds/sample.generate.pattern=random",
                                                        "--quiet", "--set", "solver.threads=1", "--set",
                                                        "sample.generate.pattern=random", "--set",
                                                        "preparation.save_bed='/w/beds/sample.generate.pattern=random/bed.bed'"});
    CHECK(jobs[1].folder == "sample.generate.pattern=random,solver.damping=0.3");
    CHECK(jobs[1].arguments == std::vector<std::string>{"run", "/s/drive.yaml", "--out",
                                                        "/w/sample.generate.pattern=random,solver.damping=0.3", "--quiet", "--set",
                                                        "solver.threads=1", "--set", "solver.damping=0.3", "--set",
                                                        "sample.bed='/w/beds/sample.generate.pattern=random/bed.bed'"});
}
