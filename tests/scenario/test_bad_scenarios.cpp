// Every file in tests/bad/ is a broken scenario. Its first line says what crushbox must answer:
//   # expect 2: fragment one | fragment two
// (exit status, then fragments that must all appear in the error output). None may crash,
// and none may leave an output folder behind.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <algorithm>

#include "run_binary.hpp"

using namespace scenario_test;
namespace fs = std::filesystem;

namespace {

struct Expectation {
    int status = -1;
    std::vector<std::string> fragments;
};

Expectation read_expectation(const std::string& path)
{
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);
    Expectation e;
    const std::string tag = "# expect ";
    REQUIRE_MESSAGE(line.rfind(tag, 0) == 0, path << ": first line must be '# expect STATUS: fragments'");
    const std::size_t colon = line.find(':');
    e.status = std::stoi(line.substr(tag.size(), colon - tag.size()));
    std::stringstream ss(line.substr(colon + 1));
    for (std::string f; std::getline(ss, f, '|');) {
        f.erase(0, f.find_first_not_of(' '));
        f.erase(f.find_last_not_of(' ') + 1);
        if (!f.empty()) e.fragments.push_back(f);
    }
    return e;
}

} // namespace

TEST_CASE("every bad scenario gives its message and exit status, and writes nothing")
{
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(source("tests/bad")))
        if (entry.path().extension() == ".yaml") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    CHECK(files.size() >= 15);

    for (const fs::path& file : files) {
        CAPTURE(file.filename().string());
        const Expectation e = read_expectation(file.string());
        const std::string out = fresh_dir("bad_" + file.stem().string());
        const Result r = run_crushbox("run " + file.string() + " --quiet --out " + out);
        CAPTURE(r.output);
        CHECK(r.status == e.status);
        for (const std::string& f : e.fragments) CHECK(r.output.find(f) != std::string::npos);
        // the error names the file (and, for a located problem, line and column)
        CHECK(r.output.find("crushbox: error: ") != std::string::npos);
        CHECK_FALSE(fs::exists(out));
    }
}

TEST_CASE("command line errors are bad input")
{
    CHECK(run_crushbox("").status == 2);
    CHECK(run_crushbox("frobnicate x.yaml").status == 2);
    CHECK(run_crushbox("run").status == 2);
    CHECK(run_crushbox("run " + source("scenarios/quick.yaml") + " --bogus").status == 2);
    const Result missing = run_crushbox("run /nonexistent/nothing.yaml");
    CHECK(missing.status == 2);
    CHECK(missing.output.find("/nonexistent/nothing.yaml") != std::string::npos);
    const Result set = run_crushbox("check " + source("scenarios/quick.yaml") + " --set solver.time_stp=1e-4");
    CHECK(set.status == 2);
    CHECK(set.output.find("did you mean 'time_step'") != std::string::npos);
    CHECK(set.output.find("--set solver.time_stp=1e-4") != std::string::npos);
}

TEST_CASE("--help and --version")
{
    const Result help = run_crushbox("--help");
    CHECK(help.status == 0);
    CHECK(help.output.find("crushbox run FILE.yaml") != std::string::npos);
    CHECK(run_crushbox("run --help").status == 0);
    const Result version = run_crushbox("--version");
    CHECK(version.status == 0);
    CHECK(version.output.find("crushbox ") == 0);
}

TEST_CASE("an unwritable output folder is bad input")
{
    const std::string blocker = fresh_dir("blocker");
    write_file(blocker + "/file", "not a folder");
    const Result r = run_crushbox("run " + source("scenarios/quick.yaml") + " --quiet --out " + blocker + "/file/run");
    CHECK(r.status == 2);
    CHECK(r.output.find("output.directory") != std::string::npos);
}

TEST_CASE("check prints a resolved scenario that reads back to itself")
{
    const Result first = run_crushbox("check " + source("scenarios/quick.yaml"));
    REQUIRE(first.status == 0);
    CHECK(first.output.find("velocity_iterations: 8") != std::string::npos);   // a default filled in
    CHECK(first.output.find("normal_stiffness: 1.0e+08") != std::string::npos);
    const std::string dir = fresh_dir("resolved");
    const Result second = run_crushbox("check " + write_file(dir + "/resolved.yaml", first.output));
    CHECK(second.status == 0);
    CHECK(second.output == first.output);
}

TEST_CASE("--set overrides a key and a list item")
{
    const Result r = run_crushbox("check " + source("scenarios/quick.yaml") +
                                  " --set solver.time_step=5e-5 --set piles.0.depth=0.015 --set output.frames_at=[0.01]");
    REQUIRE(r.status == 0);
    CHECK(r.output.find("time_step: 5.0e-05") != std::string::npos);
    CHECK(r.output.find("depth: 0.015") != std::string::npos);
    CHECK(r.output.find("frames_at: [0.01]") != std::string::npos);
    CHECK(run_crushbox("check " + source("scenarios/quick.yaml") + " --set piles.3.depth=1").status == 2);
}
