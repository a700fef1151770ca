// The commands the README and docs/ show (```sh blocks) stay runnable: each `build/crushbox run` or
// `check` line is checked with `crushbox check` (its scenario file and --set overrides; a run's
// --out, --resume and --quiet dropped; a paper bed of scenarios/beds/ or a run's final.bed that a
// fresh clone has not made yet is the one error allowed), `keys` is run, the other subcommands answer --help and name
// files that exist, and each `make TARGET` names a target of the Makefile.
#include <doctest/doctest.h>

#include <filesystem>
#include <regex>
#include <sstream>
#include <vector>

#include "run_binary.hpp"

using namespace scenario_test;
namespace fs = std::filesystem;

namespace {

// the lines of the ```sh blocks of a Markdown file, trailing comments removed
std::vector<std::string> shell_lines(const std::string& path)
{
    std::vector<std::string> out;
    std::istringstream in(read_text(path));
    bool inside = false;
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("```", 0) == 0) {
            inside = !inside && line.rfind("```sh", 0) == 0;
            continue;
        }
        if (!inside) continue;
        const std::size_t hash = line.find(" #");
        if (hash != std::string::npos) line = line.substr(0, hash);
        while (!line.empty() && line.back() == ' ') line.pop_back();
        if (!line.empty()) out.push_back(line);
    }
    return out;
}

std::vector<std::string> words(const std::string& line)
{
    std::istringstream in(line);
    std::vector<std::string> w;
    for (std::string x; in >> x;) w.push_back(x);
    return w;
}

} // namespace

TEST_CASE("docs: every crushbox and make command shown in README.md and docs/ is valid")
{
    std::vector<std::string> files = {source("README.md"), source("scenarios/soft/README.md")};
    for (const auto& e : fs::directory_iterator(source("docs")))
        if (e.path().extension() == ".md") files.push_back(e.path().string());
    const std::string makefile = read_text(source("Makefile"));
    int checked = 0;
    for (const std::string& file : files)
        for (const std::string& line : shell_lines(file)) {
            CAPTURE(file);
            CAPTURE(line);
            const std::vector<std::string> w = words(line);
            if (w[0] == "make") {
                for (std::size_t i = 1; i < w.size() && w[i].find('=') == std::string::npos; ++i)
                    CHECK(std::regex_search(makefile, std::regex("(^|\\n)" + w[i] + ":")));
                ++checked;
                continue;
            }
            if (w[0] != "build/crushbox" || w.size() < 2) continue;
            const std::string& command = w[1];
            if (command == "run" || command == "check") {
                REQUIRE(w.size() >= 3);
                std::string args = "check " + source(w[2]);
                for (std::size_t i = 3; i < w.size(); ++i) {
                    if (w[i] == "--out") ++i;                                   // the run's folder
                    else if (w[i] == "--resume" || w[i] == "--quiet") continue;
                    else args += " " + w[i];
                }
                const Result r = run_crushbox(args);
                INFO(r.output);
                // a paper scenario's bed (scenarios/beds/, not in the repository), or a run's final.bed
                // (runs/NAME/), is made by a command shown before it; on a fresh clone only its absence
                // may be wrong
                const bool bed_not_made = r.output.find("sample.bed: bed file") != std::string::npos &&
                                          (r.output.find("scenarios/beds/") != std::string::npos ||
                                           std::regex_search(r.output, std::regex("runs/[A-Za-z0-9_.-]+/final\\.bed"))) &&
                                          r.output.find("does not exist") != std::string::npos;
                CHECK((r.status == 0 || (r.status == 2 && bed_not_made)));
            } else if (command == "keys") {
                CHECK(run_crushbox("keys").status == 0);
            } else {
                // render, sweep, gather: the subcommand exists; a file it names exists
                CHECK(run_crushbox(command + " --help").status == 0);
                if (command == "sweep") CHECK(fs::exists(source(w[2])));
            }
            ++checked;
        }
    CHECK(checked >= 10);
}
