// Writing a resolved scenario back as YAML (`crushbox check`, run.yaml): every key, defaults filled in.
#include <yaml-cpp/yaml.h>

#include "number_format.hpp"
#include "yaml_scenario.hpp"

namespace crushbox {
namespace {

// writes a `describe` list into a YAML emitter
class Writer {
public:
    explicit Writer(YAML::Emitter& out) : out_(out) {}

    template <class T> void operator()(const char* key, const T& value, const char* = nullptr)
    {
        out_ << YAML::Key << key << YAML::Value;
        write(value);
    }
    template <class S> void section(const char* key, S& s)
    {
        out_ << YAML::Key << key << YAML::Value << YAML::BeginMap;
        s.describe(*this);
        out_ << YAML::EndMap;
    }
    template <class S> void list(const char* key, std::vector<S>& items)
    {
        out_ << YAML::Key << key << YAML::Value << YAML::BeginSeq;
        for (S& item : items) {
            out_ << YAML::BeginMap;
            item.describe(*this);
            out_ << YAML::EndMap;
        }
        out_ << YAML::EndSeq;
    }
    bool include(const char*, bool chosen) { return chosen; }

private:
    // "1.0e+08", not "1e+08": YAML 1.1 readers (PyYAML) take a float only with a dot
    void write(double v)
    {
        std::string text = format_number(v);
        const std::size_t e = text.find('e');
        if (e != std::string::npos && text.find('.') == std::string::npos) text.insert(e, ".0");
        out_ << text;
    }
    void write(int v) { out_ << v; }
    void write(long long v) { out_ << v; }
    void write(bool v) { out_ << (v ? "true" : "false"); }
    void write(const std::string& v) { out_ << YAML::DoubleQuoted << v; }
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
