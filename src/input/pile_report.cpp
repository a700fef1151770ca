#include "input/pile_report.hpp"

#include "input/scenario_check.hpp"
#include "model/number_format.hpp"
#include "model/pile_geometry.hpp"

namespace crushbox {
namespace {

const char* face_name(Face f)
{
    switch (f) {
    case Face::tip: return "tip";
    case Face::inner_shaft: return "inner_shaft";
    default: return "outer_shaft";
    }
}

std::string point(const Eigen::Vector2d& v) { return "(" + format_number(v.x()) + ", " + format_number(v.y()) + ")"; }

} // namespace

std::string polygon_face_report(const Scenario& s)
{
    std::string report;
    for (std::size_t i = 0; i < s.piles.size(); ++i) {
        const PileSpec& p = s.piles[i];
        if (p.shape != PileShape::polygon) continue;
        const std::vector<Eigen::Vector2d> vertices = pile_vertices(p);
        const PileOutline outline = polygon_pile(vertices, p.faces.tip, p.faces.inner_shaft);
        const Bounds b = bounds(outline);
        report += "# piles." + std::to_string(i) + " (" + p.name + "): a polygon " + format_number(b.max_x - b.min_x) +
                  " m wide and " + format_number(b.max_y - b.min_y) + " m tall; its faces " +
                  (p.faces.tip.empty() && p.faces.inner_shaft.empty() ? "derived (edges facing downward are tip)"
                                                                       : "from piles." + std::to_string(i) + ".faces") +
                  ":\n";
        const std::size_t n = vertices.size();
        for (std::size_t e = 0; e < n; ++e)
            report += "#   edge " + std::to_string(e) + ": " + point(vertices[e]) + " to " + point(vertices[(e + 1) % n]) +
                      ": " + face_name(outline.faces[0][e]) + "\n";
    }
    return report;
}

} // namespace crushbox
