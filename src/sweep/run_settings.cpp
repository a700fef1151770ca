#include "sweep/run_settings.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include "model/physics_revision.hpp"
#include "yaml/yaml_scenario.hpp"

namespace crushbox {

namespace {

std::vector<std::string> lines_of(const std::string& text)
{
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

// the scenario's lines: comments out, the sample's `bed:` path replaced by a mark
std::string scenario_lines(const std::string& text)
{
    std::string kept;
    for (const std::string& line : lines_of(text)) {
        if (line.rfind("#", 0) == 0) continue;
        const std::size_t indent = line.find_first_not_of(' ');
        if (indent != std::string::npos && indent > 0 && line.compare(indent, 5, "bed: ") == 0)
            kept += line.substr(0, indent) + "bed: (the sweep's bed)\n";
        else
            kept += line + "\n";
    }
    return kept;
}

} // namespace

RunSettings settings_of_run_yaml(const std::string& text)
{
    RunSettings s;
    for (const std::string& line : lines_of(text))
        if (line.rfind(physics_revision_prefix, 0) == 0) s.physics_revision = std::atoi(line.c_str() + std::string(physics_revision_prefix).size());
    s.scenario = scenario_lines(text);
    return s;
}

RunSettings settings_of_run_folder(const std::string& dir)
{
    std::ifstream in(dir + "/run.yaml", std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return settings_of_run_yaml(text.str());
}

RunSettings settings_of_job(const SweepJob& job)
{
    // arguments: run SCENARIO --out DIR --quiet --set KEY=VALUE ... (sweep_jobs.hpp)
    std::vector<std::string> sets;
    for (std::size_t k = 2; k + 1 < job.arguments.size(); ++k)
        if (job.arguments[k] == "--set") sets.push_back(job.arguments[k + 1]);
    SourceMap where;
    std::vector<Problem> problems;
    RunSettings s;
    s.physics_revision = physics_revision;
    s.scenario = scenario_lines(scenario_to_yaml(load_scenario(job.arguments.at(1), sets, where, problems)));
    return s;
}

std::string settings_difference(const RunSettings& made, const RunSettings& wanted)
{
    if (made.physics_revision != wanted.physics_revision)
        return "physics revision " + std::to_string(made.physics_revision) + ", this build's " +
               std::to_string(wanted.physics_revision);
    const std::vector<std::string> a = lines_of(made.scenario), b = lines_of(wanted.scenario);
    for (std::size_t k = 0; k < std::max(a.size(), b.size()); ++k) {
        const std::string x = k < a.size() ? a[k] : "(none)", y = k < b.size() ? b[k] : "(none)";
        if (x != y) return "run.yaml line '" + x + "' against '" + y + "'";
    }
    return "";
}

} // namespace crushbox
