#pragma once
// Pile outlines in the pile frame (docs/scenario-keys.md, `piles`): origin at the tip centre
// (lowest point of the axis), y up, m. Each edge is tagged with the face it belongs to,
// so that contact forces can be summed per face. Also the user-input checks on polygon
// outlines, and the inside test of the health check (point_in_loop).
#include <Eigen/Core>
#include <string>
#include <vector>

namespace crushbox {

// the part of a pile an edge belongs to (series.csv: tip_N, outer_shaft_N, inner_shaft_N)
enum class Face { tip, outer_shaft, inner_shaft };

struct PileOutline {
    // simple polygons, counter-clockwise, pile frame, m; an open pile is two loops (its walls)
    std::vector<std::vector<Eigen::Vector2d>> loops;
    // faces[k][i] tags edge i of loop k (edge i joins vertex i and i+1 mod n)
    std::vector<std::vector<Face>> faces;
};

// rectangle [-w/2, w/2] x [0, length], m; bottom edge tip, the other three outer shaft
PileOutline flat_pile(double width, double length);

// two walls [-(wi/2 + t), -wi/2] and [wi/2, wi/2 + t] x [0, length], m;
// bottom edges tip, edges facing the axis inner shaft, the rest outer shaft
PileOutline open_pile(double inner_width, double wall_thickness, double length);

// apex at the origin; two tip faces, each tip_angle_deg from the vertical, reach x = +-w/2
// at h = (w/2) / tan(tip_angle); vertical sides from there up to y = length (m, from the apex)
PileOutline triangular_pile(double width, double tip_angle_deg, double length);

// user outline (m, counter-clockwise, origin at the tip centre). With tip_edges and
// inner_edges both empty, an edge whose outward normal points downward is tip and the
// others outer shaft; otherwise the listed edges are tip / inner shaft, the others outer shaft.
PileOutline polygon_pile(const std::vector<Eigen::Vector2d>& vertices,
                         const std::vector<int>& tip_edges,
                         const std::vector<int>& inner_edges);

// user-input check of a polygon outline: "" when valid, else what is wrong (what is allowed),
// e.g. "edges 1 and 3 cross (a simple outline is needed)"
std::string check_polygon(const std::vector<Eigen::Vector2d>& vertices);

// as above, and also the `faces` lists: edge indices in range, no edge both tip and inner shaft
std::string check_polygon(const std::vector<Eigen::Vector2d>& vertices,
                          const std::vector<int>& tip_edges,
                          const std::vector<int>& inner_edges);

// shoelace area, m^2; > 0 for a counter-clockwise loop
double signed_area(const std::vector<Eigen::Vector2d>& loop);

// true when p is strictly inside the loop (a point on the boundary is not inside)
bool point_in_loop(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& loop);

// m, the distance from p to the nearest point of the loop's boundary
double distance_to_loop(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& loop);

struct Bounds {
    double min_x, max_x, min_y, max_y; // m, pile frame
};

// axis-aligned box around all loops of an outline, m, pile frame
Bounds bounds(const PileOutline& outline);

} // namespace crushbox
