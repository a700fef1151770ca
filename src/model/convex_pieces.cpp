// Convex decomposition of a simple counter-clockwise loop (pile_geometry.hpp): ear clipping into
// triangles, then Hertel-Mehlhorn merging while pieces stay convex and within Box2D's 8 vertices.
#include <algorithm>
#include <cassert>
#include <cmath>
#include <map>
#include <numeric>
#include <vector>

#include "model/pile_geometry.hpp"
#include "model/polygon_math.hpp"

namespace crushbox {

using namespace polygon;

namespace {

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

} // namespace crushbox
