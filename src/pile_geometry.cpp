// Pile outlines, their faces, polygon checks and convex decomposition (see pile_geometry.hpp).
#include "pile_geometry.hpp"
#include "constants.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <utility>

namespace crushbox {

namespace {

using Vec = Eigen::Vector2d;
using Loop = std::vector<Vec>;

// relative: a turn with |cross| <= this * |e1| * |e2| counts as straight (collinear)
constexpr double kCollinearTolerance = 1e-12;
// an edge whose unit outward normal has n.y below minus this faces downward (tip)
constexpr double kDownwardNormal = 1e-9;

double cross(const Vec& a, const Vec& b) { return a.x() * b.y() - a.y() * b.x(); }

std::size_t next_index(std::size_t i, std::size_t n) { return (i + 1) % n; }

// side of c relative to the line a -> b: +1 left, -1 right, 0 on it (within the tolerance);
// also the turn at b along a -> b -> c: +1 convex in a CCW loop, -1 reflex, 0 straight
int orient(const Vec& a, const Vec& b, const Vec& c)
{
    const double v = cross(b - a, c - a);
    const double tol = kCollinearTolerance * (b - a).norm() * (c - a).norm();
    if (v > tol) return 1;
    if (v < -tol) return -1;
    return 0;
}

// p, known to be on the line a -> b, lies within the segment's box
bool within_box(const Vec& a, const Vec& b, const Vec& p)
{
    return p.x() >= std::min(a.x(), b.x()) && p.x() <= std::max(a.x(), b.x()) &&
           p.y() >= std::min(a.y(), b.y()) && p.y() <= std::max(a.y(), b.y());
}

bool on_segment(const Vec& a, const Vec& b, const Vec& p)
{
    return orient(a, b, p) == 0 && within_box(a, b, p);
}

// closed segments ab and cd share at least one point (crossing or touching)
bool segments_touch(const Vec& a, const Vec& b, const Vec& c, const Vec& d)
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
bool in_closed_triangle(const Vec& a, const Vec& b, const Vec& c, const Vec& p)
{
    return orient(a, b, p) >= 0 && orient(b, c, p) >= 0 && orient(c, a, p) >= 0;
}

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

// ear clipping of a simple CCW loop into CCW triangles of vertex indices; of the ears
// available at each step the fattest is cut, which keeps slivers away from Box2D
std::vector<std::vector<int>> triangulate(const Loop& loop)
{
    std::vector<int> left(loop.size());
    std::iota(left.begin(), left.end(), 0);
    std::vector<std::vector<int>> triangles;

    while (left.size() > 3) {
        const std::size_t m = left.size();
        std::size_t best = m;
        double best_quality = -1.0;
        bool dropped_straight = false;
        for (std::size_t i = 0; i < m; ++i) {
            const Vec& a = loop[left[(i + m - 1) % m]];
            const Vec& b = loop[left[i]];
            const Vec& c = loop[left[next_index(i, m)]];
            const int t = orient(a, b, c);

            // a straight vertex encloses no area: drop it
            if (t == 0 && (b - a).dot(c - b) > 0) {
                left.erase(left.begin() + static_cast<std::ptrdiff_t>(i));
                dropped_straight = true;
                break;
            }
            if (t <= 0) continue;

            // an ear holds no other remaining vertex, not even on its boundary
            bool ear = true;
            for (std::size_t k = 0; k < m && ear; ++k) {
                if (k == i || k == next_index(i, m) || k == (i + m - 1) % m) continue;
                if (in_closed_triangle(a, b, c, loop[left[k]])) ear = false;
            }
            if (!ear) continue;

            // quality: twice the area over the longest edge squared (1 for a fat triangle, 0 for a sliver)
            const double longest2 =
                std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
            const double quality = cross(b - a, c - b) / longest2;
            if (quality > best_quality) {
                best_quality = quality;
                best = i;
            }
        }
        if (dropped_straight) continue;

        // a simple loop always has an ear (two-ears theorem); check_polygon rules out the rest
        assert(best < m && "convex_pieces: loop is not simple");
        if (best == m) break;
        triangles.push_back({left[(best + m - 1) % m], left[best], left[next_index(best, m)]});
        left.erase(left.begin() + static_cast<std::ptrdiff_t>(best));
    }

    // the last three, unless they are straight
    if (left.size() == 3 && orient(loop[left[0]], loop[left[1]], loop[left[2]]) > 0) {
        triangles.push_back(left);
    }
    return triangles;
}

// corners of a piece (non-straight vertices); -1 when some vertex is reflex
int corner_count(const Loop& loop, const std::vector<int>& piece)
{
    const std::size_t m = piece.size();
    int corners = 0;
    for (std::size_t i = 0; i < m; ++i) {
        const int t = orient(loop[piece[(i + m - 1) % m]], loop[piece[i]], loop[piece[next_index(i, m)]]);
        if (t < 0) return -1;
        if (t > 0) ++corners;
    }
    return corners;
}

// p and q share the diagonal p[i] -> p[i+1] (q runs it the other way): one loop without it
std::vector<int> join(const std::vector<int>& p, std::size_t i, const std::vector<int>& q)
{
    [[maybe_unused]] const int a = p[i];
    const int b = p[next_index(i, p.size())];
    const std::size_t j = static_cast<std::size_t>(std::find(q.begin(), q.end(), b) - q.begin());
    assert(j < q.size() && q[next_index(j, q.size())] == a);

    // p from b round to a, then q from after a round to before b
    std::vector<int> joined;
    for (std::size_t k = 0; k < p.size(); ++k) joined.push_back(p[(i + 1 + k) % p.size()]);
    for (std::size_t k = 2; k < q.size(); ++k) joined.push_back(q[(j + k) % q.size()]);
    return joined;
}

// Hertel-Mehlhorn: remove diagonals while the merged piece stays convex and small enough
void merge_pieces(const Loop& loop, std::vector<std::vector<int>>& pieces, int max_vertices)
{
    bool merged = true;
    while (merged) {
        merged = false;

        // which piece owns each directed edge
        std::map<std::pair<int, int>, std::size_t> owner;
        for (std::size_t p = 0; p < pieces.size(); ++p) {
            for (std::size_t i = 0; i < pieces[p].size(); ++i) {
                owner[{pieces[p][i], pieces[p][next_index(i, pieces[p].size())]}] = p;
            }
        }

        // the first diagonal whose removal is allowed goes; then start over
        for (std::size_t p = 0; p < pieces.size() && !merged; ++p) {
            for (std::size_t i = 0; i < pieces[p].size() && !merged; ++i) {
                const int a = pieces[p][i];
                const int b = pieces[p][next_index(i, pieces[p].size())];
                const auto it = owner.find({b, a});
                if (it == owner.end() || it->second <= p) continue;
                std::vector<int> joined = join(pieces[p], i, pieces[it->second]);
                const int corners = corner_count(loop, joined);
                if (corners < 0 || corners > max_vertices) continue;
                pieces[p] = std::move(joined);
                pieces.erase(pieces.begin() + static_cast<std::ptrdiff_t>(it->second));
                merged = true;
            }
        }
    }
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

std::vector<std::vector<Eigen::Vector2d>> convex_pieces(const std::vector<Eigen::Vector2d>& loop,
                                                        int max_vertices)
{
    assert(max_vertices >= 3);
    assert(signed_area(loop) > 0);

    // triangles, then merged into convex pieces
    std::vector<std::vector<int>> pieces = triangulate(loop);
    merge_pieces(loop, pieces, max_vertices);

    // coordinates, without straight vertices
    std::vector<std::vector<Eigen::Vector2d>> out;
    for (const std::vector<int>& piece : pieces) {
        const std::size_t m = piece.size();
        Loop corners;
        for (std::size_t i = 0; i < m; ++i) {
            const Vec& v = loop[piece[i]];
            if (orient(loop[piece[(i + m - 1) % m]], v, loop[piece[next_index(i, m)]]) != 0) corners.push_back(v);
        }
        out.push_back(std::move(corners));
    }
    return out;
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
