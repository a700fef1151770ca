#include "input/scenario_warnings.hpp"

#include <algorithm>

#include "input/key_list.hpp"
#include "model/number_format.hpp"

namespace crushbox {
namespace {

// keys of the other method: written (away from their default), but read by nothing
void ignored_by_method(const Scenario& s, const SourceMap& where, std::vector<Problem>& out)
{
    const Method chosen = s.solver.method;
    for (const KeyEntry& k : changed_keys(s)) {
        if (k.doc.method == Method::both || k.doc.method == chosen || !where.has(k.path)) continue;
        out.push_back(where.at(k.path, std::string("solver.method is ") + method_name(chosen) +
                                           ", which ignores this key (only method " + method_name(k.doc.method) +
                                           " reads it): it changes nothing"));
    }
}

// m, from the lowest vertex to the highest
double polygon_height(const PileSpec& p)
{
    if (p.vertices.empty()) return 0;
    double lo = p.vertices[0][1], hi = lo;
    for (const auto& v : p.vertices) lo = std::min(lo, v[1]), hi = std::max(hi, v[1]);
    return hi - lo;
}

// the final depth of each pile below its own ground, m; < 0 when unknown (to_tip_of an unknown pile)
std::vector<double> final_depths(const Scenario& s)
{
    std::vector<double> depth;
    for (const PileSpec& p : s.piles) {
        double d = p.depth;
        if (!p.to_tip_of.empty()) {
            d = -1;
            for (std::size_t j = 0; j < depth.size(); ++j)
                if (s.piles[j].name == p.to_tip_of) d = depth[j];
        }
        depth.push_back(d);
    }
    return depth;
}

void unlikely_scenes(const Scenario& s, const SourceMap& where, std::vector<Problem>& out)
{
    const std::vector<double> depth = final_depths(s);
    for (std::size_t i = 0; i < s.piles.size(); ++i) {
        const PileSpec& p = s.piles[i];
        const bool polygon = p.shape == PileShape::polygon;
        const double length = polygon ? polygon_height(p) : p.length;
        if (depth[i] < 0 || length >= depth[i] + p.start_gap) continue;
        const std::string at = "piles." + std::to_string(i) + ".";
        out.push_back(where.at(at + (polygon ? "vertices" : "length"),
                               (polygon ? "the outline is " + format_number(length) + " m tall"
                                        : format_number(length) + " m long") +
                                   ", shorter than the pile is driven (" +
                                                  format_number(depth[i]) + " m deep from " + format_number(p.start_gap) +
                                                  " m above the ground): its top will be buried (a pile at least " +
                                                  format_number(depth[i] + p.start_gap) + " m long)"));
    }

    // frames are saved at frames_at depths a pile passes; a depth no pile reaches saves nothing
    if (!where.has("output.frames_at") || s.piles.empty()) return;
    if (std::any_of(depth.begin(), depth.end(), [](double d) { return d < 0; })) return;
    const double deepest = *std::max_element(depth.begin(), depth.end());
    for (std::size_t i = 0; i < s.output.frames_at.size(); ++i)
        if (s.output.frames_at[i] > deepest + 1e-12)
            out.push_back(where.at("output.frames_at." + std::to_string(i),
                                   format_number(s.output.frames_at[i]) + " m is deeper than any pile is driven (" +
                                       format_number(deepest) + " m): no frame is saved there"));
}

} // namespace

std::vector<Problem> scenario_warnings(const Scenario& s, const SourceMap& where)
{
    std::vector<Problem> out;
    ignored_by_method(s, where, out);
    unlikely_scenes(s, where, out);
    return out;
}

} // namespace crushbox
