// The project's own references are what the program prints: docs/scenario-keys.md is `crushbox keys`,
// docs/output-files.md is `crushbox keys output` (rewrite both with `make docs` after changing a key or column).
#include <doctest/doctest.h>

#include "files/output_columns.hpp"
#include "model/summary_figures.hpp"
#include "model/text_join.hpp"
#include "yaml/yaml_summary.hpp"
#include "run_binary.hpp"

using namespace scenario_test;

namespace {

// the reference (keys prints nothing on stderr)
std::string keys_output(const std::string& args)
{
    const Result r = run_crushbox("keys " + args);
    REQUIRE(r.status == 0);
    return r.output;
}

} // namespace

TEST_CASE("keys: docs/scenario-keys.md is what crushbox keys prints (run make docs after changing a key)")
{
    const std::string printed = keys_output("");
    CHECK(printed == read_text(source("docs/scenario-keys.md")));
    // every key of the documented example has its row, with its default and the method that reads it
    CHECK(printed.find("| `solver.damping` | `0` |  | soft |") != std::string::npos);
    CHECK(printed.find("| `solver.velocity_iterations` | `8` |  | box2d |") != std::string::npos);
    CHECK(printed.find("| `piles.N.vertices` | `[]` | m | both | polygon |") != std::string::npos);
    CHECK(printed.find("| `sample.generate.radius_spread` |") != std::string::npos);
    CHECK(printed.find("| `output.final_average` | `0.03` | m |") != std::string::npos);
}

TEST_CASE("keys: docs/output-files.md is what crushbox keys output prints, every CSV column with its unit")
{
    const std::string printed = keys_output("output");
    CHECK(printed == read_text(source("docs/output-files.md")));
    CHECK(printed.find("| `tip_N` | N/m |") != std::string::npos);
    CHECK(printed.find("| `sigma_t_Pa` | Pa |") != std::string::npos);
    CHECK(run_crushbox("keys nonsense").status == 2);
}

TEST_CASE("keys: every column and summary figure a run writes is in the output reference")
{
    const std::string out = fresh_dir("reference_run");
    const Result r = run_crushbox("run " + source("tests/scenario/files/tiny_drive.yaml") + " --quiet --out " + out);
    INFO(r.output);
    REQUIRE(r.status == 0);
    const std::string reference = read_text(source("docs/output-files.md"));
    for (const char* file : {"preparation.csv", "series.csv", "crush_events.csv", "particles_final.csv"}) {
        CAPTURE(file);
        const std::vector<std::string> written = read_csv(out + "/" + file).columns;
        CHECK(written == crushbox::csv_columns(file));
        for (const std::string& column : written) CHECK(reference.find("| `" + column + "` |") != std::string::npos);
    }
    // summary.yaml: every key (the text before ':' on each line, list dashes and indent aside)
    std::istringstream summary(read_text(out + "/summary.yaml"));
    for (std::string line; std::getline(summary, line);) {
        std::size_t start = line.find_first_not_of(" -");
        const std::size_t colon = line.find(':');
        if (start == std::string::npos || colon == std::string::npos || colon < start) continue;
        const std::string key = line.substr(start, colon - start);
        CAPTURE(key);
        CHECK((key == "piles" || reference.find("| `" + key + "` |") != std::string::npos));
    }
    // and a sweep file's `figures` may name each of its figures (the names gather gives them)
    for (const auto& [name, value] : crushbox::read_summary_figures(out + "/summary.yaml")) {
        CAPTURE(name);
        CHECK(crushbox::is_summary_figure(name));
    }
}

TEST_CASE("keys: docs/outputs.md lists each CSV file's columns as the program writes them")
{
    // the overview table gives each file's header in one backquoted run: `stage,time_s,...`
    const std::string overview = read_text(source("docs/outputs.md"));
    for (const char* file : {"preparation.csv", "series.csv", "crush_events.csv", "particles_final.csv"}) {
        CAPTURE(file);
        const std::string header = crushbox::join_text(crushbox::csv_columns(file), ",");
        const std::size_t row = overview.find("| `" + std::string(file) + "` |");
        REQUIRE(row != std::string::npos);
        const std::size_t row_end = overview.find('\n', row);
        CHECK(overview.substr(row, row_end - row).find("`" + header + "`") != std::string::npos);
    }
}
