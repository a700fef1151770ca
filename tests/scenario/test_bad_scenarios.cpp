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
    // a folder is not an empty scenario (all defaults, the paper's whole scene) nor an empty sweep;
    // a refused run writes nothing
    const std::string folder = fresh_dir("folder_as_file");
    fs::create_directories(folder + "/scenario.yaml");
    for (const std::string command : {"check", "run", "sweep"}) {
        CAPTURE(command);
        const Result dir = run_crushbox(command + " " + folder + "/scenario.yaml" + (command == "check" ? "" : " --out " + folder + "/out"));
        REQUIRE(dir.status == 2);   // check first: a folder read as an empty scenario would run the paper's scene
        CHECK(dir.output.find(folder + "/scenario.yaml: a folder, not a") != std::string::npos);
        CHECK_FALSE(fs::exists(folder + "/out"));
    }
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
                                  " --set solver.time_step=5e-6 --set piles.0.depth=0.015 --set output.frames_at=[0.01]");
    REQUIRE(r.status == 0);
    CHECK(r.output.find("time_step: 5.0e-06") != std::string::npos);
    CHECK(r.output.find("depth: 0.015") != std::string::npos);
    CHECK(r.output.find("frames_at: [0.01]") != std::string::npos);
    CHECK(run_crushbox("check " + source("scenarios/quick.yaml") + " --set piles.3.depth=1").status == 2);
}

TEST_CASE("--set problems name the --set option, once, with the items that exist and a did-you-mean")
{
    const std::string check = "check " + source("scenarios/quick.yaml");
    const Result index = run_crushbox(check + " --set piles.3.depth=0.01");
    CHECK(index.status == 2);
    CHECK(index.output.find("crushbox: error: --set piles.3.depth=0.01: piles.3: no such list item (the list has 1 item, index 0)") !=
          std::string::npos);

    // an unreadable value keeps the default, and the default's own check says nothing more
    const Result abc = run_crushbox(check + " --set piles.0.depth=abc --set container.height=0.3");
    CHECK(abc.status == 2);
    CHECK(abc.output.find("piles.0.depth: 'abc' is not allowed (a finite number)") != std::string::npos);
    CHECK(abc.output.find("crushbox: error:") == abc.output.rfind("crushbox: error:"));   // one error only

    // a misspelt section that the --set made: the --set is named, not the file without a line
    const Result section = run_crushbox(check + " --set pile.0.depth=0.01");
    CHECK(section.status == 2);
    CHECK(section.output.find("crushbox: error: --set pile.0.depth=0.01: pile: unknown key (did you mean 'piles'?)") !=
          std::string::npos);

    // inside a --set whose value is a mapping: each problem names that --set, not a line of the file
    // (the marks of the value's nodes are in the --set's text)
    const Result map = run_crushbox(check + " --set 'container={widht: 0.4, height: abc}'");
    CHECK(map.status == 2);
    CHECK(map.output.find("crushbox: error: --set container={widht: 0.4, height: abc}: container.height: 'abc' is not allowed "
                          "(a finite number)") != std::string::npos);
    CHECK(map.output.find("crushbox: error: --set container={widht: 0.4, height: abc}: container.widht: unknown key") !=
          std::string::npos);
    CHECK(map.output.find("quick.yaml:") == std::string::npos);
    const Result twice = run_crushbox(check + " --set 'container={width: 0.4, width: 0.5}'");
    CHECK(twice.output.find("crushbox: error: --set container={width: 0.4, width: 0.5}: container.width: written twice") !=
          std::string::npos);
    // a key written twice in the file stays the file's, even where a --set gives that key's value
    const std::string dup = write_file(fresh_dir("twice_in_file") + "/twice.yaml",
                                       "name: twice\ncontainer: {width: 0.4, width: 0.5}\n");
    const Result file_twice = run_crushbox("check " + dup + " --set container.width=0.3");
    CHECK(file_twice.status == 2);
    CHECK(file_twice.output.find("twice.yaml:2:25: container.width: written twice in the same mapping (first at line 2, "
                                 "column 13") != std::string::npos);
    CHECK(file_twice.output.find("--set container.width=0.3: container.width: written twice") == std::string::npos);

    // swapped letters and a key's beginning are near misses too (in --set as in the file)
    const Result swapped = run_crushbox(check + " --set piles.0.widht=0.01");
    CHECK(swapped.output.find("--set piles.0.widht=0.01: piles.0.widht: unknown key (did you mean 'width'?)") != std::string::npos);
    const Result prefix = run_crushbox(check + " --set breakage.strength=1e6");
    CHECK(prefix.output.find("did you mean 'strength_at_1mm'?") != std::string::npos);
}

TEST_CASE("check on a polygon pile lists its outline edge by edge with each edge's face, and no width or length")
{
    const Result r = run_crushbox("check " + source("scenarios/polygon_example.yaml"));
    REQUIRE(r.status == 0);
    const std::string piles = r.output.substr(r.output.find("piles:"), r.output.find("output:") - r.output.find("piles:"));
    CHECK(piles.find("width:") == std::string::npos);
    CHECK(piles.find("length:") == std::string::npos);
    CHECK(piles.find("tip_angle:") == std::string::npos);
    // scenarios/polygon_example.yaml: the stepped outline, no faces given, so the downward edges 0, 2, 6 are tip
    CHECK(r.output.find("# piles.0 (stepped): a polygon 0.024 m wide and 0.3 m tall; its faces derived") != std::string::npos);
    CHECK(r.output.find("#   edge 0: (-0.005, 0) to (0.005, 0): tip\n") != std::string::npos);
    CHECK(r.output.find("#   edge 1: (0.005, 0) to (0.005, 0.01): outer_shaft\n") != std::string::npos);
    CHECK(r.output.find("#   edge 2: (0.005, 0.01) to (0.012, 0.01): tip\n") != std::string::npos);
    CHECK(r.output.find("#   edge 6: (-0.012, 0.01) to (-0.005, 0.01): tip\n") != std::string::npos);
    // a flat pile's check shows its width and length, and no vertices
    const Result flat = run_crushbox("check " + source("scenarios/quick.yaml"));
    CHECK(flat.output.find("    width: 0.02") != std::string::npos);
    CHECK(flat.output.find("vertices:") == std::string::npos);
}

TEST_CASE("a scenario without a name is named after its file, so its output folder is its own")
{
    const std::string dir = fresh_dir("nameless");
    const std::string text = "container: {width: 0.12, height: 0.2}\nsample: {generate: {count: 60, radius: 0.002}}\npiles: []\n";
    for (const std::string stem : {"first_try", "second.try"}) {
        const Result r = run_crushbox("check " + write_file(dir + "/" + stem + ".yaml", text));
        CAPTURE(r.output);
        REQUIRE(r.status == 0);
        CHECK(r.output.find("name: \"" + stem + "\"") != std::string::npos);
    }
    // a name in the file wins
    const Result named = run_crushbox("check " + write_file(dir + "/third.yaml", "name: mine\n" + text));
    CHECK(named.output.find("name: \"mine\"") != std::string::npos);
}
