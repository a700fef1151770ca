#include "yaml/yaml_summary.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <stdexcept>

#include "model/summary_figures.hpp"
#include "model/text_join.hpp"

namespace crushbox {

namespace {

// every number under `n`, named prefix, prefix.key (mappings) or prefix.index (lists)
void flatten(const YAML::Node& n, const std::string& prefix, Figures& out)
{
    if (n.IsScalar()) {
        try {
            const double v = n.as<double>();
            if (std::isfinite(v)) out.emplace_back(prefix, v);
        } catch (const YAML::Exception&) {   // a text: not a figure
        }
        return;
    }
    if (n.IsMap())
        for (auto it = n.begin(); it != n.end(); ++it) flatten(it->second, key_path(prefix, it->first.Scalar()), out);
    if (n.IsSequence())
        for (std::size_t i = 0; i < n.size(); ++i) flatten(n[i], key_path(prefix, std::to_string(i)), out);
}

} // namespace

Figures read_summary_figures(const std::string& path)
{
    YAML::Node root;
    try {
        root = YAML::LoadFile(path);
    } catch (const YAML::Exception& e) {
        throw std::runtime_error("cannot read " + path + ": " + e.msg);
    }
    if (!root.IsMap()) throw std::runtime_error(path + " is not a summary (a mapping of figures)");
    Figures figures;
    const YAML::Node piles = root["piles"];
    for (std::size_t k = 0; piles && piles.IsSequence() && k < piles.size(); ++k) {
        const YAML::Node pile = piles[k];
        if (!pile.IsMap()) continue;
        const std::string prefix = k == 0 ? "" : (pile["name"] ? pile["name"].Scalar() : "pile" + std::to_string(k));
        for (auto it = pile.begin(); it != pile.end(); ++it)
            if (it->first.Scalar() != "name")
                flatten(it->second, prefix.empty() ? it->first.Scalar() : prefix + "." + it->first.Scalar(), figures);
    }
    for (auto it = root.begin(); it != root.end(); ++it) {
        const std::string key = it->first.Scalar();
        if (key == "piles") continue;
        flatten(it->second, key == "steps" ? run_steps_name : key, figures);
    }
    return figures;
}

} // namespace crushbox
