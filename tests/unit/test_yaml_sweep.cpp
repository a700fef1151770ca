// Reading sweep files: every key, defaults, and each kind of mistake located at FILE:LINE:COLUMN.
#include <doctest/doctest.h>

#include <fstream>

#include "model/input_error.hpp"
#include "test_support.hpp"
#include "yaml/yaml_sweep.hpp"

using namespace crushbox;

namespace {

std::string write(const test_support::TempDir& dir, const std::string& text)
{
    const std::string path = (dir.path / "s.yaml").string();
    std::ofstream(path) << text;
    return path;
}

// the formatted problems of a sweep file that must not load
std::string problems_of(const std::string& text)
{
    test_support::TempDir dir;
    SourceMap where;
    try {
        load_sweep(write(dir, text), where);
    } catch (const InputError& e) {
        std::string s;
        for (const Problem& p : e.problems()) s += format_problem(p) + "\n";
        return s;
    }
    return "";
}

} // namespace

TEST_CASE("sweep file: every key read, in order")
{
    test_support::TempDir dir;
    SourceMap where;
    const SweepSpec s = load_sweep(write(dir, "sweep: shapes\n"
                                              "scenario: ../flat_tip.yaml\n"
                                              "bed: {scenario: ../paper_bed.yaml, per: [seed]}\n"
                                              "grid:\n"
                                              "  seed: [1, 2, 3]\n"
                                              "  piles.0.shape: [flat, open]\n"
                                              "  piles.0.advance_per_step: [1.0e-5]\n"
                                              "group_by: [piles.0.shape]\n"
                                              "figures: [final_total_N, crushed, second.final_tip_N]\n"),
                                   where);
    CHECK(s.name == "shapes");
    CHECK(s.scenario == "../flat_tip.yaml");
    CHECK(s.folder == dir.path.string());
    CHECK(s.has_bed);
    CHECK(s.bed_scenario == "../paper_bed.yaml");
    CHECK(s.bed_per == std::vector<std::string>{"seed"});
    REQUIRE(s.grid.size() == 3);
    CHECK(s.grid[0].key == "seed");
    CHECK(s.grid[0].values == std::vector<std::string>{"1", "2", "3"});
    CHECK(s.grid[2].values == std::vector<std::string>{"1.0e-5"});   // as written, not reformatted
    CHECK(s.group_by == std::vector<std::string>{"piles.0.shape"});
    CHECK(s.figures.size() == 3);
    CHECK(where.marks.at("grid.piles.0.shape") == std::pair<int, int>{6, 3});

    // written back and read again, the same sweep
    std::ofstream((dir.path / "t.yaml").string()) << sweep_to_yaml(s);
    SourceMap w2;
    const SweepSpec back = load_sweep((dir.path / "t.yaml").string(), w2);
    CHECK(back.name == s.name);
    CHECK(back.bed_per == s.bed_per);
    CHECK(back.grid[1].values == s.grid[1].values);
    CHECK(back.figures == s.figures);
}

TEST_CASE("sweep file: defaults: the name is the file's stem, no bed, no groups, final_total_N")
{
    test_support::TempDir dir;
    SourceMap where;
    const SweepSpec s = load_sweep(write(dir, "scenario: a.yaml\ngrid: {seed: [1]}\n"), where);
    CHECK(s.name == "s");
    CHECK_FALSE(s.has_bed);
    CHECK(s.group_by.empty());
    CHECK(s.figures == std::vector<std::string>{"final_total_N"});
}

TEST_CASE("sweep file: mistakes are reported together, each at its line and column")
{
    const std::string p = problems_of("sweep: shapes\n"
                                      "scenaro: a.yaml\n"                            // 2: misspelt
                                      "grid:\n"
                                      "  seed: [1, 2, 1]\n"                          // 4: 1 twice
                                      "  piles.0.shape: [flat, 'a,b']\n"             // 5: a comma
                                      "  solver.time_step: 1e-4\n"                   // 6: not a list
                                      "group_by: [shape]\n"                          // 7: not a grid key
                                      "figures: [final_totl_N]\n");                  // 8: misspelt
    CAPTURE(p);
    CHECK(p.find("s.yaml:2:1: scenaro: unknown key (did you mean 'scenario'?)") != std::string::npos);
    CHECK(p.find("scenario: missing") != std::string::npos);
    CHECK(p.find("s.yaml:4:16: grid.seed.2: '1' is in this list twice") != std::string::npos);
    CHECK(p.find("s.yaml:5:25: grid.piles.0.shape.1: 'a,b' holds a space, comma") != std::string::npos);
    CHECK(p.find("s.yaml:6:21: grid.solver.time_step: '1e-4' is not allowed (a non-empty list of values)") != std::string::npos);
    CHECK(p.find("s.yaml:7:12: group_by.0: 'shape' is not a grid key") != std::string::npos);
    CHECK(p.find("s.yaml:8:11: figures.0: 'final_totl_N' is not a summary.yaml figure (did you mean 'final_total_N'?)") !=
          std::string::npos);
}

TEST_CASE("sweep file: a bad name, a bed without scenario, per keys outside the grid, syntax")
{
    const std::string p = problems_of("sweep: a/b\nscenario: x.yaml\nbed: {per: [seed]}\ngrid: {n: [1]}\n");
    CAPTURE(p);
    CHECK(p.find("s.yaml:1:8: sweep: 'a/b' cannot be a folder name") != std::string::npos);
    CHECK(p.find("bed.scenario: missing") != std::string::npos);
    CHECK(p.find("s.yaml:3:13: bed.per.0: 'seed' is not a grid key (one of: n)") != std::string::npos);
    CHECK(problems_of("grid: [1\n").find("YAML syntax error") != std::string::npos);
    CHECK(problems_of("- 1\n").find("a sweep file is a mapping") != std::string::npos);
}
