#include "yaml/yaml_scenario.hpp"
#include "yaml/yaml_syntax.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "input/did_you_mean.hpp"
#include "model/text_join.hpp"


namespace crushbox {
namespace {

// what every reader shares: the problems found so far and where keys were written
struct ReadContext {
    SourceMap& where;
    std::vector<Problem>& problems;

    void fail(const std::string& path, const std::string& message) { problems.push_back(where.at(path, message)); }
};

std::string describe_node(const YAML::Node& n)
{
    if (n.IsNull()) return "nothing";
    if (n.IsMap()) return "a mapping";
    if (n.IsSequence()) return "a list";
    return "'" + n.Scalar() + "'";
}

// scalar conversions; false when the node does not hold the type
bool read_scalar(const YAML::Node& n, double& out)
{
    if (!n.IsScalar()) return false;
    try {
        out = n.as<double>();
    } catch (const YAML::Exception&) {
        return false;
    }
    return std::isfinite(out);
}

bool read_scalar(const YAML::Node& n, int& out)
{
    if (!n.IsScalar()) return false;
    try {
        out = n.as<int>();
    } catch (const YAML::Exception&) {
        return false;
    }
    return true;
}

bool read_scalar(const YAML::Node& n, long long& out)
{
    if (!n.IsScalar()) return false;
    try {
        out = n.as<long long>();
    } catch (const YAML::Exception&) {
        return false;
    }
    return true;
}

bool read_scalar(const YAML::Node& n, bool& out)
{
    if (!n.IsScalar()) return false;
    try {
        out = n.as<bool>();
    } catch (const YAML::Exception&) {
        return false;
    }
    return true;
}

bool read_scalar(const YAML::Node& n, std::string& out)
{
    if (n.IsNull()) {
        out.clear();
        return true;
    }
    if (!n.IsScalar()) return false;
    out = n.Scalar();
    return true;
}

const char* type_name(double) { return "a finite number"; }
const char* type_name(int) { return "an integer"; }
const char* type_name(long long) { return "an integer"; }
const char* type_name(bool) { return "true or false"; }
const char* type_name(const std::string&) { return "a string"; }

// walks a `describe` list over one YAML mapping
class Reader {
public:
    Reader(YAML::Node node, std::string path, ReadContext& ctx) : node_(std::move(node)), path_(std::move(path)), ctx_(ctx) {}

    template <class T> void operator()(const char* key, T& value, const KeyDoc& /*doc*/)
    {
        const std::string path = key_path(path_, key);
        YAML::Node child;
        if (!find(key, path, child)) return;
        // a key with choices is an enum (model/choice.hpp): its words are checked as it is read
        if constexpr (is_choice_v<T>) read_choice(child, value, path);
        else read_value(child, value, path);
    }

    template <class S> void section(const char* key, S& s, const char* /*meaning*/)
    {
        const std::string path = key_path(path_, key);
        YAML::Node child;
        if (!find(key, path, child)) return;
        if (child.IsNull()) return;
        if (!child.IsMap()) return ctx_.fail(path, not_allowed(describe_node(child), "a mapping of keys"));
        Reader sub(child, path, ctx_);
        s.describe(sub);
        sub.finish();
    }

    template <class S> void list(const char* key, std::vector<S>& items, const char* /*meaning*/)
    {
        const std::string path = key_path(path_, key);
        YAML::Node child;
        if (!find(key, path, child)) return;
        items.clear();
        if (child.IsNull()) return;
        if (!child.IsSequence()) return ctx_.fail(path, not_allowed(describe_node(child), "a list"));
        for (std::size_t i = 0; i < child.size(); ++i) {
            const std::string item_path = key_path(path, std::to_string(i));
            mark(item_path, child[i]);
            S item;
            if (!child[i].IsMap()) {
                ctx_.fail(item_path, not_allowed(describe_node(child[i]), "a mapping of keys"));
            } else {
                Reader sub(child[i], item_path, ctx_);
                item.describe(sub);
                sub.finish();
            }
            items.push_back(item);
        }
    }

    bool include(const char*, bool) { return true; }

    // unknown keys: every key of the mapping that `describe` did not name; keys written twice
    void finish()
    {
        std::map<std::string, YAML::Mark> first_at;
        for (auto it = node_.begin(); it != node_.end(); ++it) {
            const std::string key = it->first.Scalar();
            const YAML::Mark m = it->first.Mark();
            if (auto [seen, fresh] = first_at.emplace(key, m); !fresh && m.line >= 0) {
                // the mapping itself written by a --set (not a --set that replaced one key's value)
                if (const std::string* set = path_.empty() ? nullptr : ctx_.where.set_by(path_)) {
                    ctx_.problems.push_back(Problem{*set, 0, 0, key_path(path_, key),
                                                    "written twice in the same mapping (only one is read: keep one of them)"});
                    continue;
                }
                ctx_.problems.push_back(Problem{ctx_.where.file, m.line + 1, m.column + 1, key_path(path_, key),
                                                "written twice in the same mapping (first at line " +
                                                    std::to_string(seen->second.line + 1) + ", column " +
                                                    std::to_string(seen->second.column + 1) +
                                                    "; only one is read: keep one of them)"});
                continue;
            }
            if (known_.count(key)) continue;
            const std::string path = key_path(path_, key);
            mark(path, it->first);
            const std::string best = closest_word(key, order_);
            ctx_.fail(path, "unknown key" + (best.empty() ? std::string() : " (did you mean '" + best + "'?)") +
                                " (allowed here: " + join_text(order_, ", ") + ")");
        }
    }

private:
    bool find(const char* key, const std::string& path, YAML::Node& child)
    {
        known_.insert(key);
        order_.push_back(key);
        for (auto it = node_.begin(); it != node_.end(); ++it) {
            if (it->first.Scalar() != key) continue;
            mark(path, it->second.IsNull() ? it->first : it->second);
            child = it->second;
            return true;
        }
        return false;
    }

    // where the file wrote `path`; a node a --set wrote has marks in that --set's text, not the file's:
    // a problem in it names the --set (SourceMap::at)
    void mark(const std::string& path, const YAML::Node& n)
    {
        if (ctx_.where.set_by(path)) return;
        const YAML::Mark m = n.Mark();
        if (m.line >= 0) ctx_.where.marks[path] = {m.line + 1, m.column + 1};
    }

    template <class T> void read_value(const YAML::Node& n, T& value, const std::string& path)
    {
        T parsed{};
        if (read_scalar(n, parsed)) value = parsed;
        else ctx_.fail(path, not_allowed(describe_node(n), type_name(value)));
    }

    // one of the enum's words (model/choice.hpp)
    template <class E> void read_choice(const YAML::Node& n, E& value, const std::string& path)
    {
        std::string word;
        if (!read_scalar(n, word)) return ctx_.fail(path, not_allowed(describe_node(n), "a word"));
        if (!parse_word(word, value)) ctx_.fail(path, "'" + word + "' is not allowed (one of: " + spaced(choice_list<E>()) + ")");
    }

    void read_value(const YAML::Node& n, TimeStep& value, const std::string& path)
    {
        if (n.IsScalar() && n.Scalar() == "auto") {
            value.automatic = true;
            return;
        }
        double seconds = 0;
        if (!read_scalar(n, seconds)) return ctx_.fail(path, not_allowed(describe_node(n), "a number of seconds > 0, or auto"));
        value = TimeStep{false, seconds};
    }

    template <class T> void read_value(const YAML::Node& n, std::vector<T>& value, const std::string& path)
    {
        if (!n.IsSequence()) return ctx_.fail(path, not_allowed(describe_node(n), "a list"));
        std::vector<T> parsed(n.size());
        for (std::size_t i = 0; i < n.size(); ++i) {
            const std::size_t before = ctx_.problems.size();
            read_value(n[i], parsed[i], key_path(path, std::to_string(i)));
            if (ctx_.problems.size() != before) return;
        }
        value = parsed;
    }

    template <std::size_t N> void read_value(const YAML::Node& n, std::array<double, N>& value, const std::string& path)
    {
        std::array<double, N> parsed{};
        bool ok = n.IsSequence() && n.size() == N;
        for (std::size_t i = 0; ok && i < N; ++i) ok = read_scalar(n[i], parsed[i]);
        if (ok) value = parsed;
        else ctx_.fail(path, not_allowed(describe_node(n), "a list of " + std::to_string(N) + " finite numbers"));
    }

    static std::string spaced(const char* allowed)
    {
        std::string s(allowed);
        std::replace(s.begin(), s.end(), '|', ' ');
        return s;
    }

    YAML::Node node_;
    std::string path_;
    ReadContext& ctx_;
    std::set<std::string> known_;
    std::vector<std::string> order_;
};

// a --set KEY=VALUE: walk the dotted path (list indices as numbers) and put the parsed value there
void apply_override(YAML::Node& root, const std::string& text, ReadContext& ctx)
{
    const std::string label = "--set " + text;
    const std::size_t eq = text.find('=');
    if (eq == std::string::npos || eq == 0) {
        ctx.problems.push_back(Problem{label, 0, 0, "", "expected KEY=VALUE with a dotted key such as solver.time_step=5e-4"});
        return;
    }
    const std::string key = text.substr(0, eq);
    YAML::Node value;
    try {
        value = YAML::Load(text.substr(eq + 1));
    } catch (const YAML::Exception& e) {
        ctx.problems.push_back(Problem{label, 0, 0, key, "the value is not valid YAML (" + e.msg + ")"});
        return;
    }
    std::vector<std::string> parts;
    std::stringstream ss(key);
    for (std::string part; std::getline(ss, part, '.');) parts.push_back(part);

    YAML::Node node = root;
    std::string walked;
    for (std::size_t i = 0; i < parts.size(); ++i) {
        const std::string& part = parts[i];
        const bool last = i + 1 == parts.size();
        walked = key_path(walked, part);
        if (node.IsSequence()) {
            const bool numeric = !part.empty() && std::all_of(part.begin(), part.end(), ::isdigit);
            const std::size_t index = numeric ? std::stoul(part) : 0;
            if (!numeric || index >= node.size()) {
                const std::size_t n = node.size();
                const std::string items = n == 0   ? "the list is empty"
                                          : n == 1 ? "the list has 1 item, index 0"
                                                   : "the list has " + std::to_string(n) + " items, indices 0 to " +
                                                         std::to_string(n - 1);
                ctx.problems.push_back(Problem{label, 0, 0, walked, "no such list item (" + items + ")"});
                return;
            }
            if (last) node[index] = value;
            else node.reset(node[index]);
            continue;
        }
        if (!node.IsMap() && !node.IsNull()) {
            ctx.problems.push_back(Problem{label, 0, 0, walked, "cannot set a key inside a plain value"});
            return;
        }
        if (last) {
            node[part] = value;
        } else {
            if (!node[part]) {
                // a list the file leaves at its default (piles: one pile) is built as that many items
                const std::string& next = parts[i + 1];
                const bool index_next = !next.empty() && std::all_of(next.begin(), next.end(), ::isdigit);
                YAML::Node fresh(index_next ? YAML::NodeType::Sequence : YAML::NodeType::Map);
                if (index_next) fresh.push_back(YAML::Node(YAML::NodeType::Map));
                node[part] = fresh;
                // a problem found in what this --set made (a misspelt section) names the --set
                ctx.where.overrides[walked] = label;
                if (index_next) ctx.where.overrides[key_path(walked, "0")] = label;
            }
            node.reset(node[part]);
        }
    }
    ctx.where.overrides[key] = label;
}

} // namespace

Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides, SourceMap& where,
                       std::vector<Problem>& problems)
{
    where.file = path;
    ReadContext ctx{where, problems};

    // the file itself
    YAML::Node root = load_yaml_file(path, "scenario");
    if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
    if (!root.IsMap()) throw InputError(Problem{path, 1, 1, "", "a scenario is a mapping of keys (name, solver, piles, ...)"});

    for (const std::string& o : overrides) apply_override(root, o, ctx);

    Scenario scenario;
    Reader reader(root, "", ctx);
    scenario.describe(reader);
    reader.finish();

    // which sample source the file chose (scenario_check reports more than one)
    for (const auto& [source, key] : {std::pair{SampleSource::generate, "generate"}, std::pair{SampleSource::discs, "discs"},
                                      std::pair{SampleSource::bed, "bed"}})
        if (where.has(std::string("sample.") + key)) scenario.sample.source = source;

    // without a name the scenario is named after its file (runs/<file name>/), never after another's
    if (!where.has("name")) scenario.name = std::filesystem::path(path).stem().string();
    scenario.file = path;
    scenario.folder = std::filesystem::path(path).parent_path().string();
    return scenario;
}

std::string saved_bed_of(const std::string& scenario_file)
{
    try {
        const YAML::Node save = YAML::LoadFile(scenario_file)["preparation"]["save_bed"];
        return save && save.IsScalar() ? save.Scalar() : "";
    } catch (const std::exception&) {
        return "";   // not a scenario this can read: it makes no bed
    }
}

} // namespace crushbox
