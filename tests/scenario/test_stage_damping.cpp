// The soft method's local damping by stage (docs/preparation.md): settling, compaction and
// unloading run under preparation.damping, the pile drives under solver.damping, and neither leaks
// into the other's stage.
#include <doctest/doctest.h>

#include "run_binary.hpp"

using namespace scenario_test;

namespace {

// soft_resume's small bed settled and driven into, with extra --set arguments; its output folder
std::string run_with(const std::string& name, const std::string& extra)
{
    const std::string out = fresh_dir(name);
    const Result r = run_crushbox("run " + source("tests/scenario/files/soft_resume.yaml") + " --quiet --out " + out +
                                  " --set output.checkpoint_every=60 " + extra);
    INFO(r.output);
    REQUIRE(r.status == 0);
    return out;
}

} // namespace

TEST_CASE("soft: preparation runs under preparation.damping and the drive under solver.damping")
{
    const std::string base = run_with("stage_damping_base", "--set preparation.damping=0.7 --set solver.damping=0");
    const std::string drive = run_with("stage_damping_drive", "--set preparation.damping=0.7 --set solver.damping=0.5");
    const std::string prep = run_with("stage_damping_prep", "--set preparation.damping=0.3 --set solver.damping=0");
    // the drive's damping leaves the preparation as it was, bit for bit, and changes the drive
    CHECK(read_text(base + "/preparation.csv") == read_text(drive + "/preparation.csv"));
    CHECK(without_column(base + "/series.csv", "wall_s") != without_column(drive + "/series.csv", "wall_s"));
    // the preparation's damping changes the preparation
    CHECK(read_text(base + "/preparation.csv") != read_text(prep + "/preparation.csv"));
}
