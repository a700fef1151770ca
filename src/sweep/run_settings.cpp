#include "sweep/run_settings.hpp"

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <vector>

#include "files/text_file.hpp"
#include "model/physics_revision.hpp"
#include "run/checkpoint.hpp"
#include "run/run_start.hpp"
#include "yaml/yaml_scenario.hpp"

namespace crushbox {

namespace fs = std::filesystem;

namespace {

std::vector<std::string> lines_of(const std::string& text)
{
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

// an indented `bed: ` (sample.bed) or `save_bed: ` (preparation.save_bed) line's key, or "" for any other line
std::string bed_key_of(const std::string& line)
{
    const std::size_t indent = line.find_first_not_of(' ');
    if (indent == std::string::npos || indent == 0) return "";
    for (const char* key : {"bed: ", "save_bed: "})
        if (line.compare(indent, std::string(key).size(), key) == 0) return key;
    return "";
}

// the scenario's lines: comments out, the bed paths replaced by a mark
std::string scenario_lines(const std::string& text)
{
    std::string kept;
    for (const std::string& line : lines_of(text)) {
        if (line.rfind("#", 0) == 0) continue;
        const std::string key = bed_key_of(line);
        if (!key.empty())
            kept += line.substr(0, line.find_first_not_of(' ')) + key + "(the sweep's bed)\n";
        else
            kept += line + "\n";
    }
    return kept;
}

// the path in a run.yaml's sample `bed: "PATH"` line ("" when there is none or it is not quoted)
std::string sample_bed_path(const std::string& run_yaml)
{
    for (const std::string& line : lines_of(run_yaml)) {
        if (bed_key_of(line) != "bed: ") continue;
        const std::size_t open = line.find('"'), close = line.rfind('"');
        if (open != std::string::npos && close > open) return line.substr(open + 1, close - open - 1);
    }
    return "";
}

} // namespace

std::string as_bed_settings(const RunSettings& bed)
{
    return "bed physics revision " + std::to_string(bed_revision_of(bed.physics_revision)) + "\n" + bed.scenario;
}

RunSettings settings_of_run_yaml(const std::string& text)
{
    RunSettings s;
    s.physics_revision = physics_revision_named(text);
    s.scenario = scenario_lines(text);
    for (const std::string& line : lines_of(text))
        if (line.rfind(run_yaml_bed_prefix, 0) == 0) s.bed_bytes = line.substr(std::string(run_yaml_bed_prefix).size());
    return s;
}

std::string bed_run_yaml_of(const std::string& dir)
{
    const std::string bed = sample_bed_path(read_text_file((fs::path(dir) / "run.yaml").string()));
    if (bed.empty()) return "";
    const fs::path beside = fs::path(bed).parent_path() / "run.yaml";
    if (fs::exists(beside)) return beside.string();
    // sweep folders moved whole (another machine, another path; tools/park.sh): its own bed of that
    // name, or the run of that name in the other sweep's folder beside its own
    const fs::path made_in = fs::path(bed).parent_path(), sweep_dir = fs::path(dir).parent_path();
    const fs::path here = made_in.parent_path().filename() == "beds"
                              ? sweep_dir / "beds" / made_in.filename() / "run.yaml"
                              : sweep_dir.parent_path() / made_in.parent_path().filename() / made_in.filename() / "run.yaml";
    if (fs::exists(here)) return here.string();
    // a run taken from a study, which keeps its bed's run.yaml beside it
    const fs::path kept = fs::path(dir) / bed_run_file;
    return fs::exists(kept) ? kept.string() : "";
}

namespace {

// the settings of `dir`/run.yaml, with the bed's from `bed_run_yaml` ("": none)
RunSettings settings_with_bed(const std::string& dir, const std::string& bed_run_yaml)
{
    RunSettings s = settings_of_run_yaml(read_text_file(dir + "/run.yaml"));
    if (!bed_run_yaml.empty()) s.bed = as_bed_settings(settings_of_run_yaml(read_text_file(bed_run_yaml)));
    return s;
}

} // namespace

RunSettings settings_of_run_folder(const std::string& dir) { return settings_with_bed(dir, bed_run_yaml_of(dir)); }

RunSettings settings_of_study_run(const std::string& dir)
{
    const fs::path bed = fs::path(dir) / bed_run_file;
    return settings_with_bed(dir, fs::exists(bed) ? bed.string() : "");
}

RunSettings settings_of_job(const SweepJob& job, const std::vector<SweepJob>& jobs)
{
    // arguments: run SCENARIO --out DIR --quiet --set KEY=VALUE ... (sweep_jobs.hpp)
    std::vector<std::string> sets;
    for (std::size_t k = 2; k + 1 < job.arguments.size(); ++k)
        if (job.arguments[k] == "--set") sets.push_back(job.arguments[k + 1]);
    SourceMap where;
    std::vector<Problem> problems;
    RunSettings s;
    s.physics_revision = job.is_bed ? bed_revision_of(physics_revision) : physics_revision;
    s.bed_job = job.is_bed;
    s.scenario = scenario_lines(scenario_to_yaml(load_scenario(job.arguments.at(1), sets, where, problems)));
    if (!job.bed_settings.empty()) {
        s.bed = job.bed_settings;
        s.compare_bed_bytes = true;
        if (fs::is_regular_file(job.bed)) s.bed_bytes = "bytes " + std::to_string(fingerprint(read_text_file(job.bed)));
    }
    else if (!job.is_bed && job.depends_on >= 0) s.bed = as_bed_settings(settings_of_job(jobs.at(std::size_t(job.depends_on)), jobs));
    return s;
}

std::string settings_difference(const RunSettings& made, const RunSettings& wanted)
{
    // a bed job's wanted revision is its bed revision: the made one counts as a bed's too
    const int made_revision = wanted.bed_job ? bed_revision_of(made.physics_revision) : made.physics_revision;
    if (made_revision != wanted.physics_revision)
        return "physics revision " + std::to_string(made.physics_revision) + ", this build's " + (wanted.bed_job ? "beds' " : "") +
               std::to_string(wanted.physics_revision);
    auto first_difference = [](const std::string& x, const std::string& y) -> std::string {
        const std::vector<std::string> a = lines_of(x), b = lines_of(y);
        for (std::size_t k = 0; k < std::max(a.size(), b.size()); ++k) {
            const std::string p = k < a.size() ? a[k] : "(none)", q = k < b.size() ? b[k] : "(none)";
            if (p != q) return "line '" + p + "' against '" + q + "'";
        }
        return "";
    };
    if (const std::string d = first_difference(made.scenario, wanted.scenario); !d.empty()) return "run.yaml " + d;
    if (made.bed.empty() != wanted.bed.empty())
        return made.bed.empty() ? "no record of the bed's settings" : "a bed's settings where the sweep has no bed";
    if (const std::string d = first_difference(made.bed, wanted.bed); !d.empty()) return "the bed's run.yaml " + d;
    if (wanted.compare_bed_bytes && !made.bed_bytes.empty() && !wanted.bed_bytes.empty() && made.bed_bytes != wanted.bed_bytes)
        return "begun from a final.bed of " + made.bed_bytes + ", the one there now of " + wanted.bed_bytes + " (its run made again since)";
    return "";
}

} // namespace crushbox
