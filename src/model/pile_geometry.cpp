// Pile outlines, their faces and the polygon checks (see pile_geometry.hpp); convex pieces: convex_pieces.cpp.
#include "model/pile_geometry.hpp"
#include "model/constants.hpp"
#include "model/polygon_math.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <utility>

namespace crushbox {

namespace {

using namespace polygon;

// faces of a loop: edges whose outward normal points downward are tip, the others outer shaft
std::vector<Face> downward_faces(const Loop& loop)
{
    std::vector<Face> faces(loop.size(), Face::outer_shaft);
    for (std::size_t i = 0; i < loop.size(); ++i) {
        const Vec edge = loop[next_index(i, loop.size())] - loop[i];
        // outward normal of a CCW loop is the edge turned clockwise: (dy, -dx)
        const double normal_y = -edge.x() / edge.norm();
        if (normal_y < -kDownwardNormal) faces[i] = Face::tip;
    }
    return faces;
}

} // namespace

PileOutline flat_pile(double width, double length)
{
    assert(width > 0 && length > 0);
    const double half = 0.5 * width; // m
    PileOutline out;
    out.loops.push_back({{-half, 0.0}, {half, 0.0}, {half, length}, {-half, length}});
    out.faces.push_back({Face::tip, Face::outer_shaft, Face::outer_shaft, Face::outer_shaft});
    return out;
}

PileOutline open_pile(double inner_width, double wall_thickness, double length)
{
    assert(inner_width > 0 && wall_thickness > 0 && length > 0);
    const double inner = 0.5 * inner_width;           // m, axis to the inside of a wall
    const double outer = inner + wall_thickness;      // m, axis to the outside of a wall
    PileOutline out;

    // left wall: bottom, inside (facing the axis), top, outside
    out.loops.push_back({{-outer, 0.0}, {-inner, 0.0}, {-inner, length}, {-outer, length}});
    out.faces.push_back({Face::tip, Face::inner_shaft, Face::outer_shaft, Face::outer_shaft});

    // right wall: bottom, outside, top, inside (facing the axis)
    out.loops.push_back({{inner, 0.0}, {outer, 0.0}, {outer, length}, {inner, length}});
    out.faces.push_back({Face::tip, Face::outer_shaft, Face::outer_shaft, Face::inner_shaft});
    return out;
}

PileOutline triangular_pile(double width, double tip_angle_deg, double length)
{
    assert(width > 0 && tip_angle_deg > 0 && tip_angle_deg < 90);
    const double half = 0.5 * width;                                     // m
    const double tip_height = half / std::tan(tip_angle_deg * pi / 180.0); // m, apex to shoulders
    assert(length > tip_height);

    // apex, right shoulder, right top, left top, left shoulder
    PileOutline out;
    out.loops.push_back({{0.0, 0.0}, {half, tip_height}, {half, length}, {-half, length}, {-half, tip_height}});
    out.faces.push_back({Face::tip, Face::outer_shaft, Face::outer_shaft, Face::outer_shaft, Face::tip});
    return out;
}

PileOutline polygon_pile(const std::vector<Eigen::Vector2d>& vertices,
                         const std::vector<int>& tip_edges,
                         const std::vector<int>& inner_edges)
{
    assert(check_polygon(vertices, tip_edges, inner_edges).empty());
    PileOutline out;
    out.loops.push_back(vertices);

    // without explicit faces the downward-facing edges are tip
    if (tip_edges.empty() && inner_edges.empty()) {
        out.faces.push_back(downward_faces(vertices));
        return out;
    }

    // explicit faces; indices out of range were rejected by check_polygon
    const int n = static_cast<int>(vertices.size());
    std::vector<Face> faces(vertices.size(), Face::outer_shaft);
    for (int e : tip_edges) {
        if (e >= 0 && e < n) faces[static_cast<std::size_t>(e)] = Face::tip;
    }
    for (int e : inner_edges) {
        if (e >= 0 && e < n) faces[static_cast<std::size_t>(e)] = Face::inner_shaft;
    }
    out.faces.push_back(std::move(faces));
    return out;
}

std::string check_polygon(const std::vector<Eigen::Vector2d>& vertices)
{
    const std::size_t n = vertices.size();
    if (n < 3) return "polygon has " + std::to_string(n) + " vertices (at least 3 needed)";

    // finite coordinates
    for (std::size_t i = 0; i < n; ++i) {
        if (!vertices[i].allFinite()) {
            return "vertex " + std::to_string(i) + " is not a finite number (finite x, y in m needed)";
        }
    }

    // edges of non-zero length, relative to the size of the outline
    Vec lo = vertices[0];
    Vec hi = vertices[0];
    for (const Vec& v : vertices) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
    }
    const double size = (hi - lo).norm(); // m
    for (std::size_t i = 0; i < n; ++i) {
        if ((vertices[next_index(i, n)] - vertices[i]).norm() <= kCollinearTolerance * size) {
            return "zero-length edge " + std::to_string(i) + " (vertices " + std::to_string(i) + " and " +
                   std::to_string(next_index(i, n)) + " coincide; distinct vertices needed)";
        }
    }

    // neighbouring edges must not fold back onto each other
    for (std::size_t i = 0; i < n; ++i) {
        const Vec& a = vertices[i];
        const Vec& b = vertices[next_index(i, n)];
        const Vec& c = vertices[next_index(i + 1, n)];
        if (orient(a, b, c) == 0 && (b - a).dot(c - b) < 0) {
            return "edges " + std::to_string(i) + " and " + std::to_string(next_index(i, n)) +
                   " overlap (a simple outline is needed)";
        }
    }

    // edges that are not neighbours must not meet at all
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = i + 2; j < n; ++j) {
            if (i == 0 && j == n - 1) continue;
            if (segments_touch(vertices[i], vertices[next_index(i, n)], vertices[j], vertices[next_index(j, n)])) {
                return "edges " + std::to_string(i) + " and " + std::to_string(j) +
                       " cross (a simple outline is needed)";
            }
        }
    }

    if (signed_area(vertices) <= 0) return "vertices are clockwise (counter-clockwise needed)";
    return "";
}

std::string check_polygon(const std::vector<Eigen::Vector2d>& vertices,
                          const std::vector<int>& tip_edges,
                          const std::vector<int>& inner_edges)
{
    const std::string outline = check_polygon(vertices);
    if (!outline.empty()) return outline;

    // every listed edge exists
    const int n = static_cast<int>(vertices.size());
    const std::string allowed = " (edges 0.." + std::to_string(n - 1) + " allowed)";
    for (int e : tip_edges) {
        if (e < 0 || e >= n) return "tip edge " + std::to_string(e) + " does not exist" + allowed;
    }
    for (int e : inner_edges) {
        if (e < 0 || e >= n) return "inner_shaft edge " + std::to_string(e) + " does not exist" + allowed;
    }

    // one face per edge
    for (int e : tip_edges) {
        if (std::find(inner_edges.begin(), inner_edges.end(), e) != inner_edges.end()) {
            return "edge " + std::to_string(e) + " is listed as both tip and inner_shaft (one face per edge)";
        }
    }
    return "";
}

double signed_area(const std::vector<Eigen::Vector2d>& loop)
{
    double twice = 0.0; // m^2
    for (std::size_t i = 0; i < loop.size(); ++i) twice += cross(loop[i], loop[next_index(i, loop.size())]);
    return 0.5 * twice;
}

bool point_in_loop(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& loop)
{
    // even-odd rule with a ray towards +x; a point on an edge is not inside
    bool inside = false;
    for (std::size_t i = 0; i < loop.size(); ++i) {
        const Vec& a = loop[i];
        const Vec& b = loop[next_index(i, loop.size())];
        if (on_segment(a, b, p)) return false;
        if ((a.y() > p.y()) != (b.y() > p.y())) {
            const double x_cross = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y()); // m
            if (p.x() < x_cross) inside = !inside;
        }
    }
    return inside;
}

double distance_to_loop(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& loop)
{
    double nearest = std::numeric_limits<double>::infinity();   // m
    for (std::size_t i = 0; i < loop.size(); ++i) {
        const Vec& a = loop[i];
        const Vec s = loop[next_index(i, loop.size())] - a;
        const double t = std::clamp((p - a).dot(s) / s.squaredNorm(), 0.0, 1.0);
        nearest = std::min(nearest, (a + t * s - p).norm());
    }
    return nearest;
}

Bounds bounds(const PileOutline& outline)
{
    constexpr double inf = std::numeric_limits<double>::infinity();
    Vec lo{inf, inf}, hi{-inf, -inf}; // m
    for (const Loop& loop : outline.loops) {
        for (const Vec& v : loop) {
            lo = lo.cwiseMin(v);
            hi = hi.cwiseMax(v);
        }
    }
    return {lo.x(), hi.x(), lo.y(), hi.y()};
}

} // namespace crushbox
