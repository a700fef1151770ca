#include "model/pile_spec.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace crushbox {

std::vector<Eigen::Vector2d> pile_vertices(const PileSpec& p)
{
    std::vector<Eigen::Vector2d> points;
    for (const auto& v : p.vertices) points.emplace_back(v[0], v[1]);
    return points;
}

double pile_half_width(const PileSpec& p)
{
    if (p.shape == PileShape::open) return p.width / 2 + p.wall_thickness;
    if (p.shape == PileShape::polygon) {
        double half = 0;
        for (const auto& v : p.vertices) half = std::max(half, std::abs(v[0]));
        return half;
    }
    return p.width / 2;
}

double inertial_number(double speed, double width, double mean_diameter, double tip_N, double density)
{
    const double pressure = tip_N / width;   // Pa
    if (!(pressure > 0)) return std::numeric_limits<double>::infinity();
    return (speed / width) * mean_diameter / std::sqrt(pressure / density);
}

} // namespace crushbox
