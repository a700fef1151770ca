#include "yaml/yaml_sweep.hpp"
#include "yaml/yaml_syntax.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "input/did_you_mean.hpp"
#include "model/summary_figures.hpp"
#include "model/text_join.hpp"

namespace crushbox {

namespace {

// characters a grid value may not hold: it is a bare CSV cell and a word of the Slurm task script
constexpr const char* forbidden_in_values = " \t\r\n,\"'`$\\;&|<>(){}[]#*?!~";

bool is_key_path(const std::string& s)
{
    if (s.empty() || s.front() == '.' || s.back() == '.' || s.find("..") != std::string::npos) return false;
    return std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum((unsigned char)c) || c == '_' || c == '.'; });
}

bool is_folder_word(const std::string& s)
{
    if (s.empty() || s == "." || s == "..") return false;
    return std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum((unsigned char)c) || c == '_' || c == '.' || c == '-'; });
}

std::string describe(const YAML::Node& n)
{
    if (n.IsNull()) return "nothing";
    if (n.IsMap()) return "a mapping";
    if (n.IsSequence()) return "a list";
    return "'" + n.Scalar() + "'";
}

class SweepReader {
public:
    SweepReader(const std::string& path, SourceMap& where) : path_(path), where_(where) {}

    void fail(const YAML::Node& at, const std::string& key_path, const std::string& message)
    {
        const YAML::Mark m = at.Mark();
        problems_.push_back(Problem{path_, m.line >= 0 ? m.line + 1 : 0, m.line >= 0 ? m.column + 1 : 0, key_path, message});
    }
    void mark(const std::string& key_path, const YAML::Node& n)
    {
        const YAML::Mark m = n.Mark();
        if (m.line >= 0) where_.marks[key_path] = {m.line + 1, m.column + 1};
    }

    // the keys of a mapping, each known or reported once
    std::map<std::string, YAML::Node> keys(const YAML::Node& map, const std::string& path,
                                           const std::vector<std::string>& known)
    {
        std::map<std::string, YAML::Node> found;
        for (auto it = map.begin(); it != map.end(); ++it) {
            const std::string key = it->first.Scalar();
            const std::string key_path = path.empty() ? key : path + "." + key;
            if (std::find(known.begin(), known.end(), key) == known.end()) {
                const std::string best = closest_word(key, known);
                fail(it->first, key_path, "unknown key" + (best.empty() ? "" : " (did you mean '" + best + "'?)") +
                                              " (allowed here: " + join_text(known, ", ") + ")");
                continue;
            }
            mark(key_path, it->second.IsNull() ? it->first : it->second);
            found[key] = it->second;
        }
        return found;
    }

    bool text(const YAML::Node& n, const std::string& key_path, std::string& out)
    {
        if (!n.IsScalar() || n.Scalar().empty()) {
            fail(n, key_path, not_allowed(describe(n), "a text"));
            return false;
        }
        out = n.Scalar();
        return true;
    }

    // a list of distinct words, each one of `allowed` when it is given
    std::vector<std::string> words(const YAML::Node& n, const std::string& key_path,
                                   const std::vector<std::string>* allowed, const char* allowed_what)
    {
        std::vector<std::string> out;
        if (!n.IsSequence()) {
            fail(n, key_path, not_allowed(describe(n), "a list"));
            return out;
        }
        for (std::size_t i = 0; i < n.size(); ++i) {
            const std::string item_path = key_path + "." + std::to_string(i);
            std::string w;
            if (!text(n[i], item_path, w)) continue;
            if (allowed && std::find(allowed->begin(), allowed->end(), w) == allowed->end())
                fail(n[i], item_path, "'" + w + "' is not " + allowed_what + " (one of: " + join_text(*allowed, ", ") + ")");
            else if (std::count(out.begin(), out.end(), w)) fail(n[i], item_path, "'" + w + "' is named twice");
            else out.push_back(w);
        }
        return out;
    }

    void grid(const YAML::Node& n, SweepSpec& spec)
    {
        if (!n.IsMap() || n.size() == 0) return fail(n, "grid", not_allowed(describe(n), "a mapping of scenario keys to lists of values"));
        for (auto it = n.begin(); it != n.end(); ++it) {
            const std::string key = it->first.Scalar();
            const std::string key_path = "grid." + key;
            mark(key_path, it->first);
            if (!is_key_path(key)) {
                fail(it->first, key_path, "not a dotted scenario key (letters, digits, _ and . such as piles.0.shape)");
                continue;
            }
            if (std::any_of(spec.grid.begin(), spec.grid.end(), [&](const GridAxis& a) { return a.key == key; })) {
                fail(it->first, key_path, "the key is in the grid twice");
                continue;
            }
            const YAML::Node values = it->second;
            if (!values.IsSequence() || values.size() == 0) {
                fail(values.IsNull() ? it->first : values, key_path, not_allowed(describe(values), "a non-empty list of values"));
                continue;
            }
            GridAxis axis{key, {}};
            for (std::size_t i = 0; i < values.size(); ++i) {
                const std::string item_path = key_path + "." + std::to_string(i);
                std::string v;
                if (!value(values[i], item_path, v)) continue;
                if (std::count(axis.values.begin(), axis.values.end(), v))
                    fail(values[i], item_path, "'" + v + "' is in this list twice");
                else
                    axis.values.push_back(v);
            }
            spec.grid.push_back(axis);
        }
    }

    // a grid value: a plain scalar without the characters a CSV cell or a script word cannot hold
    bool value(const YAML::Node& n, const std::string& key_path, std::string& out)
    {
        if (!n.IsScalar() || n.Scalar().empty()) {
            fail(n, key_path, not_allowed(describe(n), "a plain value: a number, a word, true or false"));
            return false;
        }
        out = n.Scalar();
        if (out.find_first_of(forbidden_in_values) == std::string::npos) return true;
        fail(n, key_path, "'" + out + "' holds a space, comma, quote or shell character (values are CSV cells and "
                          "script words: letters, digits and . _ + - / : = % @)");
        return false;
    }

    // bed: {scenario: FILE, per: [...]} or {sweep: FILE, run: {KEY: VALUE, ...}, per: [...]}
    void bed(const YAML::Node& n, const std::vector<std::string>& grid_keys, SweepSpec& spec)
    {
        if (!n.IsMap()) {
            spec.has_bed = true;   // the base scenario's check below still applies
            return fail(n, "bed", not_allowed(describe(n), "a mapping {scenario: ..., per: [...]} or {sweep: ..., run: {...}, per: [...]}"));
        }
        auto b = keys(n, "bed", {"scenario", "sweep", "run", "per"});
        if (b.count("scenario") && b.count("sweep"))
            fail(b["sweep"], "bed.sweep", "give bed.scenario (a bed scenario the sweep runs) or bed.sweep (another sweep whose runs' "
                                          "final.bed the drives go on from), not both");
        else if (b.count("sweep"))
            text(b["sweep"], "bed.sweep", spec.bed_sweep);
        else if (!b.count("scenario"))
            fail(n, "bed.scenario", "missing: the scenario that prepares and saves the bed (or bed.sweep: another sweep whose runs' "
                                    "final.bed the drives go on from)");
        else {
            spec.has_bed = true;
            text(b["scenario"], "bed.scenario", spec.bed_scenario);
        }
        if (b.count("run") && !b.count("sweep")) fail(b["run"], "bed.run", "only with bed.sweep (the values of that sweep's run)");
        else if (b.count("run") && !b["run"].IsMap())
            fail(b["run"], "bed.run", not_allowed(describe(b["run"]), "a mapping of the other sweep's grid keys to one value each"));
        else if (b.count("run"))
            for (auto it = b["run"].begin(); it != b["run"].end(); ++it) {
                const std::string key = it->first.Scalar(), key_path = "bed.run." + key;
                mark(key_path, it->first);
                std::string v;
                if (!is_key_path(key)) fail(it->first, key_path, "not a dotted scenario key (letters, digits, _ and . such as piles.0.shape)");
                else if (value(it->second, key_path, v)) spec.bed_run.push_back(Setting{key, v});
            }
        if (b.count("per")) spec.bed_per = words(b["per"], "bed.per", &grid_keys, "a grid key");
    }

    void figures(const YAML::Node& n, SweepSpec& spec)
    {
        spec.figures = words(n, "figures", nullptr, "");
        std::vector<std::string> known(pile_figures.begin(), pile_figures.end());
        known.insert(known.end(), run_figures.begin(), run_figures.end());
        for (std::size_t i = 0; n.IsSequence() && i < n.size(); ++i) {
            if (!n[i].IsScalar() || is_summary_figure(n[i].Scalar())) continue;
            const std::string best = closest_word(n[i].Scalar(), known);
            fail(n[i], "figures." + std::to_string(i),
                 "'" + n[i].Scalar() + "' is not a summary.yaml figure" + (best.empty() ? "" : " (did you mean '" + best + "'?)") +
                     " (one of: " + join_text(known, ", ") + "; a further pile's as <pile name>.<figure>)");
        }
    }

    SweepSpec read(const YAML::Node& root)
    {
        SweepSpec spec;
        spec.file = path_;
        spec.folder = std::filesystem::path(path_).parent_path().string();
        spec.name = std::filesystem::path(path_).stem().string();
        auto top = keys(root, "", {"sweep", "scenario", "bed", "grid", "group_by", "figures", "study"});

        if (top.count("sweep") && text(top["sweep"], "sweep", spec.name) && !is_folder_word(spec.name))
            fail(top["sweep"], "sweep", "'" + spec.name + "' cannot be a folder name (letters, digits, . _ -)");
        if (!top.count("scenario")) fail(root, "scenario", "missing: the base scenario every run starts from (a path relative to this file)");
        else text(top["scenario"], "scenario", spec.scenario);
        if (!top.count("grid")) fail(root, "grid", "missing: a mapping of scenario keys to lists of values");
        else grid(top["grid"], spec);

        std::vector<std::string> grid_keys;
        for (const GridAxis& a : spec.grid) grid_keys.push_back(a.key);
        if (top.count("bed")) bed(top["bed"], grid_keys, spec);
        if (top.count("group_by")) spec.group_by = words(top["group_by"], "group_by", &grid_keys, "a grid key");
        if (top.count("figures")) figures(top["figures"], spec);
        if (top.count("study")) text(top["study"], "study", spec.study);
        return spec;
    }

    std::vector<Problem> problems_;

private:
    std::string path_;
    SourceMap& where_;
};

} // namespace

SweepSpec load_sweep(const std::string& path, SourceMap& where)
{
    where.file = path;
    YAML::Node root = load_yaml_file(path, "sweep");
    if (!root.IsMap()) throw InputError(Problem{path, 1, 1, "", "a sweep file is a mapping of keys (sweep, scenario, bed, grid, group_by, figures, study)"});
    SweepReader reader(path, where);
    SweepSpec spec = reader.read(root);
    if (!reader.problems_.empty()) throw InputError(reader.problems_);
    return spec;
}

std::string sweep_to_yaml(const SweepSpec& spec)
{
    YAML::Emitter out;
    out << YAML::BeginMap;
    out << YAML::Key << "sweep" << YAML::Value << spec.name;
    out << YAML::Key << "scenario" << YAML::Value << spec.scenario;
    if (spec.has_bed) {
        out << YAML::Key << "bed" << YAML::Value << YAML::BeginMap;
        out << YAML::Key << "scenario" << YAML::Value << spec.bed_scenario;
        out << YAML::Key << "per" << YAML::Value << YAML::Flow << spec.bed_per;
        out << YAML::EndMap;
    }
    if (!spec.bed_sweep.empty()) {
        out << YAML::Key << "bed" << YAML::Value << YAML::BeginMap;
        out << YAML::Key << "sweep" << YAML::Value << spec.bed_sweep;
        out << YAML::Key << "run" << YAML::Value << YAML::Flow << YAML::BeginMap;
        for (const Setting& x : spec.bed_run) out << YAML::Key << x.key << YAML::Value << x.value;
        out << YAML::EndMap;
        out << YAML::Key << "per" << YAML::Value << YAML::Flow << spec.bed_per;
        out << YAML::EndMap;
    }
    out << YAML::Key << "grid" << YAML::Value << YAML::BeginMap;
    for (const GridAxis& a : spec.grid) out << YAML::Key << a.key << YAML::Value << YAML::Flow << a.values;
    out << YAML::EndMap;
    out << YAML::Key << "group_by" << YAML::Value << YAML::Flow << spec.group_by;
    out << YAML::Key << "figures" << YAML::Value << YAML::Flow << spec.figures;
    if (!spec.study.empty()) out << YAML::Key << "study" << YAML::Value << spec.study;
    out << YAML::EndMap;
    return std::string(out.c_str()) + "\n";
}

} // namespace crushbox
