#pragma once
// Where a disc touches another body, one small function per pair kind, in the style of
// linear_contact.hpp (plain numbers in, a plain struct out, no engine types): the unit normal from
// the disc (a) to the other body (b) and the overlap. The soft solver calls them on every candidate
// (soft_contact_forces.cpp); each returns false when the two are apart, and also in the one case with
// no normal (centres, or a centre and the nearest point, at the same place: the health check's case).
#include <algorithm>
#include <cmath>

namespace crushbox {

struct ContactGeometry {
    double nx = 0, ny = 1;    // unit normal, a to b
    double overlap = 0;       // m, > 0
};

// disc a (centre ax, ay, radius ra) and disc b
inline bool disc_disc_contact(double ax, double ay, double ra, double bx, double by, double rb, ContactGeometry& g)
{
    const double dx = bx - ax, dy = by - ay, reach = ra + rb;
    const double d2 = dx * dx + dy * dy;
    if (!(d2 < reach * reach) || d2 <= 0) return false;   // apart: no square root
    const double dist = std::sqrt(d2), inv = 1 / dist;
    g.nx = dx * inv, g.ny = dy * inv;
    g.overlap = reach - dist;
    return true;
}

// disc a (radius ra) and the nearest point of a body, (gx, gy) from its centre
inline bool disc_point_contact(double gx, double gy, double ra, ContactGeometry& g)
{
    const double g2 = gx * gx + gy * gy;
    if (!(g2 < ra * ra) || g2 <= 0) return false;
    const double gap = std::sqrt(g2), inv = 1 / gap;
    g.nx = gx * inv, g.ny = gy * inv;
    g.overlap = ra - gap;
    return true;
}

// disc a and an axis-aligned box [lo_x, hi_x] x [lo_y, hi_y] (a wall): the normal towards the box's
// nearest point. A wall is solid: a centre pressed past its face (a small fragment under a load
// that overlaps it more than its radius, docs/health.md) is pushed back out through the nearest
// face, with the overlap its radius plus the depth.
inline bool disc_box_contact(double ax, double ay, double ra, double lo_x, double lo_y, double hi_x, double hi_y,
                             ContactGeometry& g)
{
    const bool inside = ax > lo_x && ax < hi_x && ay > lo_y && ay < hi_y;
    if (!inside)
        return disc_point_contact(std::min(std::max(ax, lo_x), hi_x) - ax, std::min(std::max(ay, lo_y), hi_y) - ay, ra, g);
    // the nearest face (of equal ones: left, right, bottom, top); the normal points into the box
    double depth = ax - lo_x;
    g.nx = 1, g.ny = 0;
    if (hi_x - ax < depth) depth = hi_x - ax, g.nx = -1, g.ny = 0;
    if (ay - lo_y < depth) depth = ay - lo_y, g.nx = 0, g.ny = 1;
    if (hi_y - ay < depth) depth = hi_y - ay, g.nx = 0, g.ny = -1;
    g.overlap = ra + depth;
    return true;
}

// disc a and the segment from (p0x, p0y) along (sx, sy) (a pile edge), its end excluded: a vertex
// belongs to the edge that starts there, so a disc on a corner has one contact. `t` is where along
// the segment the nearest point is (<= 0: at its start). The pile's loops run counter-clockwise
// (pile_geometry.hpp), so the solid lies to the left of (sx, sy): a centre pressed past the face,
// but by less than its radius, is pushed back out along the face's outward normal with the overlap
// its radius plus the depth (docs/health.md); deeper, the disc is inside the pile and the health
// check stops the run.
inline bool disc_edge_contact(double ax, double ay, double ra, double p0x, double p0y, double sx, double sy,
                              ContactGeometry& g, double& t)
{
    const double len2 = sx * sx + sy * sy;
    t = ((ax - p0x) * sx + (ay - p0y) * sy) / len2;
    if (t >= 1) return false;
    // the signed distance from the face's line, > 0 on the soil side: (a - p0) . (sy, -sx) / |s|
    const double cross = (ax - p0x) * sy - (ay - p0y) * sx;
    if (cross < 0) {
        if (t <= 0) return false;   // behind the start vertex: the neighbouring edge's region
        const double len = std::sqrt(len2), depth = -cross / len;
        if (!(depth < ra)) return false;
        g.nx = -sy / len, g.ny = sx / len;   // into the solid
        g.overlap = ra + depth;
        return true;
    }
    const double s = std::max(t, 0.0);
    return disc_point_contact(p0x + s * sx - ax, p0y + s * sy - ay, ra, g);
}

} // namespace crushbox
