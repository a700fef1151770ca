// The eight-fragment Apollonian packing of a broken disc (docs/breakage.md, paper Fig. 1c).
#include "physics/breakage_geometry.hpp"
#include "model/constants.hpp"

#include <array>
#include <cassert>
#include <cmath>

namespace crushbox {

namespace {


// one fragment of the packing in units of the parent radius, in the (a, b) frame of the header
struct UnitFragment {
    double a;      // centre along the axis of the R/2 pair, in parent radii
    double b;      // centre along the axis of the R/3 pair, in parent radii
    double radius; // in parent radii
};

constexpr double k_half = 1.0 / 2.0;          // R/2 fragments, and their offset
constexpr double k_third = 1.0 / 3.0;         // R/3 fragments
constexpr double k_sixth = 1.0 / 6.0;         // R/6 fragments
constexpr double k_third_offset = 2.0 / 3.0;  // offset of the R/3 fragments (and of the R/6 along b)

// docs/breakage.md table, in the fixed order documented in the header
constexpr std::array<UnitFragment, 8> k_packing{{
    {+k_half, 0.0, k_half},
    {-k_half, 0.0, k_half},
    {0.0, +k_third_offset, k_third},
    {0.0, -k_third_offset, k_third},
    {+k_half, +k_third_offset, k_sixth},
    {+k_half, -k_third_offset, k_sixth},
    {-k_half, +k_third_offset, k_sixth},
    {-k_half, -k_third_offset, k_sixth},
}};


} // namespace

FragmentSet brazilian_fragments(const Eigen::Vector2d& centre, double radius,
                                const Eigen::Vector2d& load_direction, Orientation orientation,
                                double min_fragment_radius)
{
    assert(radius > 0.0);
    assert(load_direction.squaredNorm() > 0.0);

    // the (u, w) frame: w along P1, u = w rotated by -90 degrees
    const Eigen::Vector2d w = load_direction.normalized();
    const Eigen::Vector2d u(w.y(), -w.x());

    // split puts the R/2 pair on u and the R/3 pair on w; along swaps them
    const bool split = orientation == Orientation::split;
    const Eigen::Vector2d& a_axis = split ? u : w;
    const Eigen::Vector2d& b_axis = split ? w : u;

    // place each fragment; the small ones go to the fines
    FragmentSet set;
    set.kept.reserve(k_packing.size());
    double kept_area = 0.0; // m^2
    for (const UnitFragment& f : k_packing) {
        const double r = f.radius * radius; // m
        if (r < min_fragment_radius) continue;
        const Eigen::Vector2d offset = radius * (f.a * a_axis + f.b * b_axis); // m
        set.kept.push_back(Fragment{centre + offset, r});
        kept_area += disc_area(r);
    }
    set.fines_area = disc_area(radius) - kept_area;
    return set;
}

Eigen::Vector2d fragment_velocity(const Eigen::Vector2d& parent_velocity, double parent_omega,
                                  const Eigen::Vector2d& offset_from_parent_centre)
{
    // rigid-body velocity at the fragment centre: v + omega x r
    const Eigen::Vector2d& r = offset_from_parent_centre;
    return parent_velocity + parent_omega * Eigen::Vector2d(-r.y(), r.x());
}

} // namespace crushbox
