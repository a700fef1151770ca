#pragma once
// Where the fragments of a broken disc go: the eight-disc Apollonian packing of
// docs/breakage.md (paper section 3, Fig. 1c), and the velocity each fragment inherits.
#include <Eigen/Core>
#include <vector>

#include "model/scenario_choices.hpp"

namespace crushbox {

// split: the crack plane contains P1, the two R/2 halves sit either side of it
// (the R/3 pair lies on the P1 axis); along: u and w swapped (the R/2 pair lies on the P1 axis).

struct Fragment {
    Eigen::Vector2d centre; // m
    double radius;          // m
};

struct FragmentSet {
    // Kept fragments in a fixed order (see brazilian_fragments).
    std::vector<Fragment> kept;
    // m^2: parent area minus the kept fragments' area (the 1/6 always dropped,
    // plus fragments left out for being smaller than the minimum radius).
    double fines_area = 0;
};

// The eight Apollonian fragments of docs/breakage.md for a parent disc of `radius` (m) at `centre` (m).
// `load_direction` is the direction of P1 (any nonzero vector, normalised inside). Frame: w axis along
// load_direction, u axis perpendicular (u = w rotated by -90 degrees, i.e. (w.y, -w.x)).
//   split: 2 x R/2 at (+-R/2, 0), 2 x R/3 at (0, +-2R/3), 4 x R/6 at (+-R/2, +-2R/3) in (u, w);
//   along: u and w swapped.
// Call a the axis of the R/2 pair (u for split, w for along) and b the axis of the R/3 pair.
// Order of the full list, as coordinates (a, b):
//   0: R/2 (+R/2, 0)      1: R/2 (-R/2, 0)
//   2: R/3 (0, +2R/3)     3: R/3 (0, -2R/3)
//   4: R/6 (+R/2, +2R/3)  5: R/6 (+R/2, -2R/3)  6: R/6 (-R/2, +2R/3)  7: R/6 (-R/2, -2R/3)
// Fragments with radius < min_fragment_radius (m) are not kept (the rest keep this order);
// their area goes to fines_area.
FragmentSet brazilian_fragments(const Eigen::Vector2d& centre, double radius,
                                const Eigen::Vector2d& load_direction, Orientation orientation,
                                double min_fragment_radius);

// The fragment's velocity (m/s) from the parent's rigid motion: v + omega x r, with
// parent_velocity in m/s, parent_omega in rad/s (counter-clockwise) and the offset in m
// (2D: omega x r = omega * (-r.y, r.x)).
Eigen::Vector2d fragment_velocity(const Eigen::Vector2d& parent_velocity, double parent_omega,
                                  const Eigen::Vector2d& offset_from_parent_centre);

} // namespace crushbox
