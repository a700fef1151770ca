// The paper study in the repository (studies/paper/, docs/sweeps.md "Studies"): `crushbox gather`
// on each committed study, in a copy, writes the tables the study holds, byte for byte, and
// docs/reproduction.md shows each study's sweep.md as it is (tools/study_tables.sh puts it there).
#include <doctest/doctest.h>

#include <unistd.h>

#include "run_binary.hpp"

using namespace scenario_test;
namespace fs = std::filesystem;

TEST_CASE("study tables: gather on each committed study rebuilds its tables, and docs/reproduction.md shows them")
{
    const std::string doc = read_text(source("docs/reproduction.md"));
    int studies = 0;
    for (const auto& entry : fs::directory_iterator(source("studies/paper"))) {
        if (!entry.is_directory() || !fs::exists(entry.path() / "runs.csv")) continue;
        const std::string name = entry.path().filename().string();
        CAPTURE(name);
        const std::string copy = fresh_dir("study_tables_" + name + "_" + std::to_string(getpid()));
        fs::copy(entry.path(), copy, fs::copy_options::recursive);
        fs::remove(copy + "/sweep.md");
        fs::remove(copy + "/groups.csv");
        const Result r = run_crushbox("gather " + copy + " --quiet");
        INFO(r.output);
        REQUIRE(r.status == 0);
        const std::string table = read_text(copy + "/sweep.md");
        CHECK(table == read_text(entry.path().string() + "/sweep.md"));
        CHECK(read_text(copy + "/groups.csv") == read_text(entry.path().string() + "/groups.csv"));
        CHECK(doc.find("<!-- study " + name + " -->\n" + table + "<!-- end of study " + name + " -->\n") != std::string::npos);
        ++studies;
    }
    // none yet is not a failure of the tables, but say so in the test's output
    if (studies == 0) std::printf("study tables: no study in studies/paper has runs yet\n");
}
