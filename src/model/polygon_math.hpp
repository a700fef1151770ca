#pragma once
// Small exact-as-possible predicates on 2D polygons, shared by the pile outline checks
// (pile_geometry.cpp) and the convex decomposition (convex_pieces.cpp). Internal to src/.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

namespace crushbox::polygon {

using Vec = Eigen::Vector2d;
using Loop = std::vector<Vec>;

// relative: a turn with |cross| <= this * |e1| * |e2| counts as straight (collinear)
constexpr double kCollinearTolerance = 1e-12;
// an edge whose unit outward normal has n.y below minus this faces downward (tip)
constexpr double kDownwardNormal = 1e-9;

inline double cross(const Vec& a, const Vec& b) { return a.x() * b.y() - a.y() * b.x(); }

inline std::size_t next_index(std::size_t i, std::size_t n) { return (i + 1) % n; }

// side of c relative to the line a -> b: +1 left, -1 right, 0 on it (within the tolerance);
// also the turn at b along a -> b -> c: +1 convex in a CCW loop, -1 reflex, 0 straight
inline int orient(const Vec& a, const Vec& b, const Vec& c)
{
    const double v = cross(b - a, c - a);
    const double tol = kCollinearTolerance * (b - a).norm() * (c - a).norm();
    if (v > tol) return 1;
    if (v < -tol) return -1;
    return 0;
}

// p, known to be on the line a -> b, lies within the segment's box
inline bool within_box(const Vec& a, const Vec& b, const Vec& p)
{
    return p.x() >= std::min(a.x(), b.x()) && p.x() <= std::max(a.x(), b.x()) &&
           p.y() >= std::min(a.y(), b.y()) && p.y() <= std::max(a.y(), b.y());
}

inline bool on_segment(const Vec& a, const Vec& b, const Vec& p)
{
    return orient(a, b, p) == 0 && within_box(a, b, p);
}

// closed segments ab and cd share at least one point (crossing or touching)
inline bool segments_touch(const Vec& a, const Vec& b, const Vec& c, const Vec& d)
{
    const int o1 = orient(a, b, c);
    const int o2 = orient(a, b, d);
    const int o3 = orient(c, d, a);
    const int o4 = orient(c, d, b);
    if (o1 * o2 < 0 && o3 * o4 < 0) return true;
    return (o1 == 0 && within_box(a, b, c)) || (o2 == 0 && within_box(a, b, d)) ||
           (o3 == 0 && within_box(c, d, a)) || (o4 == 0 && within_box(c, d, b));
}

// p inside or on the counter-clockwise triangle abc
inline bool in_closed_triangle(const Vec& a, const Vec& b, const Vec& c, const Vec& p)
{
    return orient(a, b, p) >= 0 && orient(b, c, p) >= 0 && orient(c, a, p) >= 0;
}

} // namespace crushbox::polygon
