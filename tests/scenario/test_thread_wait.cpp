// The soft method's threads wait passively unless the user chose otherwise (src/main.cpp,
// wait_passively; docs/performance.md): libgomp reads OMP_WAIT_POLICY as it loads, so `crushbox run`
// started without it starts itself again with it set. libgomp's OMP_DISPLAY_ENV=verbose prints its
// settings as it loads: GOMP_SPINCOUNT is 0 under the passive policy, more without one (libgomp's
// default, 300000: it spins first) and under active.
#include <doctest/doctest.h>

#include <string>

#include "run_binary.hpp"

using namespace scenario_test;

namespace {

// the GOMP_SPINCOUNT values libgomp printed, one per time it loaded
std::string spin_counts(const std::string& output)
{
    std::string counts;
    const std::string key = "GOMP_SPINCOUNT = '";
    for (std::size_t at = output.find(key); at != std::string::npos; at = output.find(key, at + 1)) {
        const std::size_t from = at + key.size();
        counts += (counts.empty() ? "" : " ") + output.substr(from, output.find('\'', from) - from);
    }
    return counts;
}

} // namespace

TEST_CASE("threads: a run without OMP_WAIT_POLICY waits passively, one with it keeps the user's")
{
    const std::string run = "run " + source("tests/scenario/files/soft_settle.yaml") + " --quiet --set solver.threads=1 " +
                            "--set preparation.settle.max_time=0.01 --out " + fresh_dir("thread_wait");
    const Result plain = run_crushbox(run, "env -u OMP_WAIT_POLICY OMP_DISPLAY_ENV=verbose");
    INFO(plain.output);
    REQUIRE(plain.status == 0);
    // loaded twice: first with libgomp's default (it spins), then, started again, passive
    const std::string twice = spin_counts(plain.output);
    REQUIRE(twice.find(' ') != std::string::npos);
    CHECK(twice.substr(0, twice.find(' ')) != "0");
    CHECK(twice.substr(twice.find(' ') + 1) == "0");

    const Result active = run_crushbox(run, "OMP_WAIT_POLICY=active OMP_DISPLAY_ENV=verbose");
    INFO(active.output);
    REQUIRE(active.status == 0);
    const std::string counts = spin_counts(active.output);
    CHECK(counts.find(' ') == std::string::npos);   // loaded once: not started again
    CHECK(counts != "0");
    CHECK_FALSE(counts.empty());

    // set but empty, which libgomp takes as unset: started again passive, as without it
    const Result empty = run_crushbox(run, "OMP_WAIT_POLICY= OMP_DISPLAY_ENV=verbose");
    INFO(empty.output);
    REQUIRE(empty.status == 0);
    const std::string again = spin_counts(empty.output);
    REQUIRE(again.find(' ') != std::string::npos);
    CHECK(again.substr(again.find(' ') + 1) == "0");

    // check does not start again (it runs no threads)
    const Result check = run_crushbox("check " + source("tests/scenario/files/soft_settle.yaml"),
                                      "env -u OMP_WAIT_POLICY OMP_DISPLAY_ENV=verbose");
    const std::string once = spin_counts(check.output);
    CHECK(once.find(' ') == std::string::npos);
    CHECK(once != "0");
    CHECK_FALSE(once.empty());
}
