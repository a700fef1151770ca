#pragma once
// The Z-order (Morton) curve: points sorted by it stay close in the plane, so a tree built by
// inserting them one at a time in that order (Box2D's broad phase, box2d_broad_phase.cpp) gets compact
// nodes. Measured by bench/broad_phase_order.
#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace crushbox {

// the bits of x and y interleaved, x in the even bits (16 bits each)
inline std::uint64_t z_order_index(std::uint32_t x, std::uint32_t y)
{
    auto spread = [](std::uint64_t v) {
        v &= 0xFFFF;
        v = (v | (v << 8)) & 0x00FF00FF;
        v = (v | (v << 4)) & 0x0F0F0F0F;
        v = (v | (v << 2)) & 0x33333333;
        v = (v | (v << 1)) & 0x55555555;
        return v;
    };
    return spread(x) | (spread(y) << 1);
}

// the positions' indices in Z-order over their bounding box (a 65,536 x 65,536 grid; ties, one grid
// cell, in index order). A NaN coordinate counts as the box's lower edge.
inline std::vector<std::size_t> z_order(const std::vector<Eigen::Vector2d>& points)
{
    Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
    for (const Eigen::Vector2d& p : points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    const Eigen::Vector2d extent = hi - lo;
    const double sx = extent.x() > 0 ? 65535 / extent.x() : 0, sy = extent.y() > 0 ? 65535 / extent.y() : 0;
    auto cell = [](double v) { return v >= 0 && v <= 65535 ? std::uint32_t(v) : 0u; };
    std::vector<std::pair<std::uint64_t, std::size_t>> keyed(points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
        keyed[i] = {z_order_index(cell((points[i].x() - lo.x()) * sx), cell((points[i].y() - lo.y()) * sy)), i};
    std::sort(keyed.begin(), keyed.end());
    std::vector<std::size_t> order(points.size());
    for (std::size_t i = 0; i < keyed.size(); ++i) order[i] = keyed[i].second;
    return order;
}

} // namespace crushbox
