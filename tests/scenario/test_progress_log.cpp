// The progress of a run when stderr is not a terminal (a log file, a cluster job; here a pipe):
// one plain line at each stage's start, then at each further 10 % of the stage (docs/command-line.md).
#include <doctest/doctest.h>

#include <regex>

#include "run_binary.hpp"

using namespace scenario_test;

namespace {

std::vector<std::string> lines_starting(const std::string& text, const std::string& prefix)
{
    std::vector<std::string> found;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        if (line.rfind(prefix, 0) == 0) found.push_back(line);
    return found;
}

} // namespace

TEST_CASE("progress: without a terminal, plain lines that name each stage's quantity and unit")
{
    const std::string out = fresh_dir("progress_log");
    const Result r = run_crushbox("run " + source("tests/scenario/files/tiny_drive.yaml") + " --out " + out);
    INFO(r.output);
    REQUIRE(r.status == 0);
    CHECK(r.output.find('\r') == std::string::npos);   // no line redrawn in place

    // tiny_drive.yaml: settle for at most 0.3 s, compact, unload, then pile p 0.02 m down
    const auto settle = lines_starting(r.output, "crushbox: settle t ");
    const auto compact = lines_starting(r.output, "crushbox: compact force ");
    const auto unload = lines_starting(r.output, "crushbox: unload t ");
    const auto drive = lines_starting(r.output, "crushbox: drive p depth ");
    REQUIRE(!settle.empty());
    REQUIRE(!compact.empty());
    // unload: the time since the top wall let go of the bed, against settle.max_time
    REQUIRE(!unload.empty());
    CHECK(unload.front().rfind("crushbox: unload t 0.00 / 0.30 s  particles 200", 0) == 0);
    CHECK(unload.size() <= 11);
    REQUIRE(!drive.empty());
    CHECK(settle.front().rfind("crushbox: settle t 0.00 / 0.30 s  particles 200", 0) == 0);
    CHECK(std::regex_search(compact.front(), std::regex(R"(^crushbox: compact force [0-9.e+]+ / [0-9.e+]+ N  particles)")));
    // the drive starts at -start_gap (tip above the ground) and ends at its depth
    CHECK(drive.front().rfind("crushbox: drive p depth -0.002 / 0.020 m", 0) == 0);
    CHECK(drive.back().rfind("crushbox: drive p depth 0.020 / 0.020 m", 0) == 0);
    // a start line and one per 10 % (11 at most; 60 s lines aside, which a run this short never reaches)
    CHECK(drive.size() >= 10);
    CHECK(drive.size() <= 12);
    CHECK(settle.size() <= 11);

    // --quiet: none of it
    const Result quiet = run_crushbox("run " + source("tests/scenario/files/tiny_drive.yaml") + " --quiet --out " + fresh_dir("progress_quiet"));
    CHECK(quiet.status == 0);
    CHECK(quiet.output.empty());
}
