// The figures of a summary.yaml as gather names them.
#include <doctest/doctest.h>

#include <fstream>
#include <map>

#include "test_support.hpp"
#include "yaml/yaml_summary.hpp"

using namespace crushbox;

TEST_CASE("summary figures: pile 0 by name, further piles prefixed, lists and maps flattened, run.steps")
{
    test_support::TempDir dir;
    const std::string path = (dir.path / "summary.yaml").string();
    std::ofstream(path) << "piles:\n"
                           "  - name: \"first\"\n"
                           "    final_total_N: 1500.5\n"
                           "    steps: 100\n"
                           "    generation_counts: [10, 4]\n"
                           "  - name: \"second\"\n"
                           "    final_total_N: 700\n"
                           "wall_s: 2.5\n"
                           "steps: 350\n"
                           "profile_s: {solve: 1.5, gather: 0.5, break: 0.25}\n"
                           "stopped: {step: 300, reason: \"a disc left the container\"}\n";
    const Figures figures = read_summary_figures(path);
    std::map<std::string, double> f(figures.begin(), figures.end());
    CHECK(figures.front().first == "final_total_N");   // file order
    CHECK(f.at("final_total_N") == 1500.5);
    CHECK(f.at("steps") == 100);
    CHECK(f.at("generation_counts.0") == 10);
    CHECK(f.at("generation_counts.1") == 4);
    CHECK(f.at("second.final_total_N") == 700);
    CHECK(f.at("wall_s") == 2.5);
    CHECK(f.at("run.steps") == 350);
    CHECK(f.at("profile_s.break") == 0.25);
    CHECK(f.at("stopped.step") == 300);
    CHECK(f.count("name") == 0);
    CHECK(f.count("stopped.reason") == 0);   // a text is not a figure
    CHECK(f.size() == 11);
}
