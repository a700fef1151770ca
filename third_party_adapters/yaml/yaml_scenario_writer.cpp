// Writing a resolved scenario back as YAML (`crushbox check`, run.yaml): every key, defaults filled in,
// except a pile's keys of other shapes (no width for a polygon, no vertices for a flat pile).
#include <yaml-cpp/yaml.h>

#include <optional>

#include "model/number_format.hpp"
#include "yaml/yaml_scenario.hpp"

namespace crushbox {
namespace {

// writes a `describe` list into a YAML emitter
class Writer {
public:
    explicit Writer(YAML::Emitter& out) : out_(out) {}

    template <class T> void operator()(const char* key, const T& value, const KeyDoc& doc)
    {
        if (!applies(doc)) return;
        remember_shape(key, value);
        out_ << YAML::Key << key << YAML::Value;
        write(value);
    }
    template <class S> void section(const char* key, S& s, const char*)
    {
        // a section whose keys are all of another pile shape (faces of a flat pile) is left out
        Counter counter{shape_};
        s.describe(counter);
        if (counter.keys == 0) return;
        out_ << YAML::Key << key << YAML::Value << YAML::BeginMap;
        s.describe(*this);
        out_ << YAML::EndMap;
    }
    template <class S> void list(const char* key, std::vector<S>& items, const char*)
    {
        out_ << YAML::Key << key << YAML::Value << YAML::BeginSeq;
        for (S& item : items) {
            out_ << YAML::BeginMap;
            item.describe(*this);
            out_ << YAML::EndMap;
            shape_.reset();
        }
        out_ << YAML::EndSeq;
    }
    bool include(const char*, bool chosen) { return chosen; }

private:
    // pile keys of another shape are not written: they would not apply (`shape` comes first)
    struct Counter {
        std::optional<PileShape> shape;
        int keys = 0;
        template <class T> void operator()(const char*, const T&, const KeyDoc& doc) { keys += applies_to(doc, shape); }
        template <class S> void section(const char*, S& s, const char*) { s.describe(*this); }
        template <class S> void list(const char*, std::vector<S>&, const char*) { ++keys; }
        bool include(const char*, bool chosen) { return chosen; }
    };
    static bool applies_to(const KeyDoc& doc, const std::optional<PileShape>& shape)
    {
        return !shape || used_by_shape(doc, *shape);
    }
    bool applies(const KeyDoc& doc) const { return applies_to(doc, shape_); }
    void remember_shape(const char*, PileShape value) { shape_ = value; }
    template <class T> void remember_shape(const char*, const T&) {}

    void write(double v) { out_ << format_yaml_number(v); }
    void write(int v) { out_ << v; }
    void write(long long v) { out_ << v; }
    void write(bool v) { out_ << (v ? "true" : "false"); }
    void write(const std::string& v) { out_ << YAML::DoubleQuoted << v; }
    template <class E, class = std::enable_if_t<is_choice_v<E>>> void write(E v) { write(std::string(word_of(v))); }
    void write(const TimeStep& v)
    {
        if (v.automatic) out_ << "auto";
        else write(v.seconds);
    }
    template <class T> void write(const std::vector<T>& v)
    {
        out_ << YAML::Flow << YAML::BeginSeq;
        for (const T& x : v) write(x);
        out_ << YAML::EndSeq;
    }
    template <std::size_t N> void write(const std::array<double, N>& v)
    {
        out_ << YAML::Flow << YAML::BeginSeq;
        for (double x : v) write(x);
        out_ << YAML::EndSeq;
    }

    YAML::Emitter& out_;
    std::optional<PileShape> shape_;   // of the pile being written; none outside piles
};

} // namespace

std::string scenario_to_yaml(const Scenario& scenario)
{
    Scenario copy = scenario;
    YAML::Emitter out;
    out << YAML::BeginMap;
    Writer writer(out);
    copy.describe(writer);
    out << YAML::EndMap;
    return std::string(out.c_str()) + "\n";
}

} // namespace crushbox
