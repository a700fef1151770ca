#include "input/key_list.hpp"

#include "model/number_format.hpp"
#include "model/text_join.hpp"

namespace crushbox {
namespace {

// values as YAML text, as the writer of `crushbox check` puts them (strings bare, "" when empty)
std::string text(double v) { return format_yaml_number(v); }
std::string text(int v) { return std::to_string(v); }
std::string text(long long v) { return std::to_string(v); }
std::string text(bool v) { return v ? "true" : "false"; }
std::string text(const std::string& v) { return v.empty() ? "\"\"" : v; }
std::string text(const TimeStep& v) { return v.automatic ? "auto" : text(v.seconds); }
template <class E, class = std::enable_if_t<is_choice_v<E>>> std::string text(E v) { return word_of(v); }
template <class T> std::string text(const std::vector<T>& v);
template <std::size_t N> std::string text(const std::array<double, N>& v)
{
    return "[" + join_text(v, ", ", [](double x) { return text(x); }) + "]";
}
template <class T> std::string text(const std::vector<T>& v)
{
    return "[" + join_text(v, ", ", [](const T& x) { return text(x); }) + "]";
}

// walks a `describe` list into a KeyList
class Lister {
public:
    Lister(KeyList& out, std::string path, std::string item_label)
        : out_(out), path_(std::move(path)), item_label_(std::move(item_label))
    {
    }

    template <class T> void operator()(const char* key, const T& value, const KeyDoc& doc)
    {
        out_.keys.push_back(KeyEntry{key_path(path_, key), path_, doc, text(value)});
    }
    template <class S> void section(const char* key, S& s, const char* meaning)
    {
        const std::string path = key_path(path_, key);
        out_.sections.push_back(SectionEntry{path, meaning});
        Lister sub(out_, path, item_label_);
        s.describe(sub);
    }
    template <class S> void list(const char* key, std::vector<S>& items, const char* meaning)
    {
        const std::string path = key_path(path_, key);
        for (std::size_t i = 0; i < items.size(); ++i) {
            const std::string item = key_path(path, item_label_.empty() ? std::to_string(i) : item_label_);
            out_.sections.push_back(SectionEntry{item, meaning});
            Lister sub(out_, item, item_label_);
            items[i].describe(sub);
        }
    }
    bool include(const char*, bool) { return true; }

private:
    KeyList& out_;
    std::string path_;
    std::string item_label_;
};

} // namespace

KeyList list_keys(const Scenario& scenario, const std::string& item_label)
{
    Scenario copy = scenario;
    KeyList out;
    out.sections.push_back(SectionEntry{"", "the scenario's name, seed and gravity"});
    Lister lister(out, "", item_label);
    copy.describe(lister);
    return out;
}

std::vector<KeyEntry> changed_keys(const Scenario& scenario)
{
    Scenario defaults;
    defaults.piles.assign(scenario.piles.size(), PileSpec{});
    const KeyList set = list_keys(scenario), fresh = list_keys(defaults);
    std::vector<KeyEntry> changed;
    // the same describe() over the same number of piles: the lists match entry by entry
    for (std::size_t i = 0; i < set.keys.size() && i < fresh.keys.size(); ++i)
        if (set.keys[i].value != fresh.keys[i].value) changed.push_back(set.keys[i]);
    return changed;
}

const char* method_name(Method m)
{
    switch (m) {
    case Method::box2d: return "box2d";
    case Method::soft: return "soft";
    default: return "both";
    }
}

} // namespace crushbox
