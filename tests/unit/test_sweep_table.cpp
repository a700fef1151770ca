// runs.csv: written and read back the same; folders with commas are quoted.
#include <doctest/doctest.h>

#include <fstream>

#include "sweep/sweep_table.hpp"
#include "test_support.hpp"

using namespace crushbox;

TEST_CASE("sweep table: the runs of a plan, written and read back")
{
    SweepSpec s;
    s.grid = {GridAxis{"seed", {"1", "2"}}, GridAxis{"piles.0.shape", {"flat", "open"}}};
    s.has_bed = true;
    s.bed_per = {"seed"};
    const SweepPlan plan = expand_grid(s);
    const SweepTable runs = runs_table(plan, s), beds = beds_table(plan, s);
    const std::string text = table_to_csv(runs);
    CHECK(text.rfind("index,folder,bed,seed,piles.0.shape\n"
                     "0,\"seed=1,piles.0.shape=flat\",\"beds/seed=1/bed.bed\",1,flat\n", 0) == 0);
    CHECK(table_to_csv(beds) == "index,folder,bed,seed\n0,\"beds/seed=1\",\"beds/seed=1/bed.bed\",1\n"
                                "1,\"beds/seed=2\",\"beds/seed=2/bed.bed\",2\n");

    test_support::TempDir dir;
    const std::string path = (dir.path / "runs.csv").string();
    std::ofstream(path) << text;
    const SweepTable back = read_table(path);
    CHECK(back.keys == runs.keys);
    REQUIRE(back.rows.size() == 4);
    for (std::size_t i = 0; i < 4; ++i) {
        CHECK(back.rows[i].index == runs.rows[i].index);
        CHECK(back.rows[i].folder == runs.rows[i].folder);
        CHECK(back.rows[i].bed == runs.rows[i].bed);
        CHECK(back.rows[i].values == runs.rows[i].values);
    }
}

TEST_CASE("CSV cells: quotes group commas, a doubled quote is a quote")
{
    CHECK(split_csv_line("a,\"b,c\",\"say \"\"hi\"\"\",") == std::vector<std::string>{"a", "b,c", "say \"hi\"", ""});
    CHECK(csv_cell("plain") == "plain");
    CHECK(csv_cell("a,b") == "\"a,b\"");
}

TEST_CASE("a file that is not a sweep table is refused with its name")
{
    test_support::TempDir dir;
    const std::string path = (dir.path / "x.csv").string();
    std::ofstream(path) << "a,b\n1,2\n";
    CHECK_THROWS_WITH_AS(read_table(path), doctest::Contains("x.csv:1"), std::runtime_error);
    std::ofstream(path) << "index,folder,bed,seed\n0,\"f\",\"\"\n";
    CHECK_THROWS_WITH_AS(read_table(path), doctest::Contains("x.csv:2"), std::runtime_error);
}
