// Tests of the eight-fragment Apollonian packing (docs/breakage.md, paper Fig. 1c) against its closed form.
#include "physics/breakage_geometry.hpp"

#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <utility>
#include <vector>

using crushbox::brazilian_fragments;
using crushbox::Fragment;
using crushbox::FragmentSet;
using crushbox::fragment_velocity;
using crushbox::Orientation;

namespace {

constexpr double k_pi = 3.14159265358979323846; // pi, to double precision
constexpr double k_tol = 1e-12;                  // relative tolerance, in parent radii or parent areas
constexpr double k_keep_all = 0.0;               // m, min_fragment_radius that keeps every fragment
constexpr std::size_t k_fragment_count = 8;      // docs/breakage.md table

// parent radii (m) and centres (m) covering the paper's 3 mm discs, fragments, and a unit disc
const std::vector<double> k_radii{3e-3, 1e-3, 1.0, 7.5e-4};
const std::vector<Eigen::Vector2d> k_centres{{0.0, 0.0}, {0.2, 0.35}, {-0.013, 0.4}};

// P1 directions, unnormalised on purpose, axis-aligned and not
const std::vector<Eigen::Vector2d> k_directions{
    {0.0, 1.0}, {1.0, 0.0}, {0.0, -2.5}, {3.0, 4.0}, {-1.0, 1.0}, {0.3, -0.7}, {-5.0, -0.2}};

const std::array<Orientation, 2> k_orientations{Orientation::split, Orientation::along};

double area(double radius) // m^2 from m
{
    return k_pi * radius * radius;
}

// tangent pairs by index of the documented order (0,1 R/2; 2,3 R/3; 4..7 R/6 as (a, b) = ++, +-, -+, --):
// the two R/2 halves touch; each R/2 touches both R/3; each R/6 touches its R/2 and its R/3 neighbour
const std::vector<std::pair<int, int>> k_tangent_pairs{
    {0, 1},
    {0, 2}, {0, 3}, {1, 2}, {1, 3},
    {4, 0}, {4, 2}, {5, 0}, {5, 3}, {6, 1}, {6, 2}, {7, 1}, {7, 3},
};

} // namespace

TEST_CASE("breakage_geometry: all eight fragments fit, do not overlap, and touch as the packing says")
{
    for (double R : k_radii)
        for (const Eigen::Vector2d& c : k_centres)
            for (const Eigen::Vector2d& d : k_directions)
                for (Orientation o : k_orientations) {
                    CAPTURE(R);
                    CAPTURE(d.x());
                    CAPTURE(d.y());
                    CAPTURE(static_cast<int>(o));
                    const FragmentSet set = brazilian_fragments(c, R, d, o, k_keep_all);
                    const std::vector<Fragment>& f = set.kept;
                    REQUIRE(f.size() == k_fragment_count);

                    // radii in the documented order (docs/breakage.md table)
                    const std::array<double, 8> radius{R / 2, R / 2, R / 3, R / 3, R / 6, R / 6, R / 6, R / 6};
                    for (std::size_t i = 0; i < f.size(); ++i) CHECK(f[i].radius == doctest::Approx(radius[i]).epsilon(k_tol));

                    // inside the parent, and every fragment tangent to the parent boundary
                    for (const Fragment& g : f) {
                        const double from_centre = (g.centre - c).norm(); // m
                        CHECK(from_centre + g.radius <= R * (1 + k_tol));
                        CHECK(std::abs(R - (from_centre + g.radius)) < k_tol * R);
                    }

                    // no two overlap
                    for (std::size_t i = 0; i < f.size(); ++i)
                        for (std::size_t j = i + 1; j < f.size(); ++j)
                            CHECK((f[i].centre - f[j].centre).norm() >= f[i].radius + f[j].radius - k_tol * R);

                    // the listed neighbours are tangent (paper Fig. 1c)
                    for (const auto& [i, j] : k_tangent_pairs) {
                        const double gap = (f[i].centre - f[j].centre).norm() - (f[i].radius + f[j].radius); // m
                        CHECK(std::abs(gap) < k_tol * R);
                    }

                    // kept area 5/6 of the parent (1/2 + 2/9 + 1/9), fines the other 1/6 (docs/breakage.md)
                    double kept = 0;                // m^2
                    Eigen::Vector2d moment(0, 0);   // m^3, area-weighted centre sum
                    for (const Fragment& g : f) {
                        kept += area(g.radius);
                        moment += area(g.radius) * g.centre;
                    }
                    CHECK(kept == doctest::Approx(5.0 / 6.0 * area(R)).epsilon(k_tol));
                    CHECK(set.fines_area == doctest::Approx(1.0 / 6.0 * area(R)).epsilon(k_tol));

                    // symmetric packing: the area centroid is the parent centre
                    CHECK((moment / kept - c).norm() < k_tol * R);

                    // split: the R/3 pair on the P1 axis; along: the R/2 pair on it (docs/breakage.md)
                    const Eigen::Vector2d w = d.normalized();
                    const std::size_t on_axis = o == Orientation::split ? 2 : 0;
                    const Eigen::Vector2d diff = f[on_axis].centre - f[on_axis + 1].centre; // m
                    const double cross = diff.x() * w.y() - diff.y() * w.x();              // m
                    CHECK(std::abs(cross) < k_tol * R);
                    const Eigen::Vector2d across = f[(on_axis + 2) % 4].centre - f[(on_axis + 2) % 4 + 1].centre; // m
                    CHECK(std::abs(across.dot(w)) < k_tol * R);
                }
}

TEST_CASE("breakage_geometry: split with P1 vertical gives the fragment table in x, y")
{
    // w = (0, 1), u = (w.y, -w.x) = (1, 0): (u, w) is (x, y) (docs/breakage.md table)
    const double R = 3e-3;                  // m
    const Eigen::Vector2d c(0.1, 0.2);      // m
    const FragmentSet set = brazilian_fragments(c, R, {0.0, 1.0}, Orientation::split, k_keep_all);
    REQUIRE(set.kept.size() == k_fragment_count);
    const std::array<Eigen::Vector2d, 8> expected{{
        {R / 2, 0}, {-R / 2, 0}, {0, 2 * R / 3}, {0, -2 * R / 3},
        {R / 2, 2 * R / 3}, {R / 2, -2 * R / 3}, {-R / 2, 2 * R / 3}, {-R / 2, -2 * R / 3},
    }};
    for (std::size_t i = 0; i < expected.size(); ++i) CHECK((set.kept[i].centre - c - expected[i]).norm() < k_tol * R);
}

TEST_CASE("breakage_geometry: along with P1 along +x swaps u and w")
{
    // w = (1, 0), u = (0, -1); along puts the R/2 pair at w = +-R/2, the R/3 pair at u = +-2R/3
    const double R = 1e-3;                  // m
    const Eigen::Vector2d c(0, 0);          // m
    const FragmentSet set = brazilian_fragments(c, R, {2.0, 0.0}, Orientation::along, k_keep_all);
    REQUIRE(set.kept.size() == k_fragment_count);
    const std::array<Eigen::Vector2d, 8> expected{{
        {R / 2, 0}, {-R / 2, 0}, {0, -2 * R / 3}, {0, 2 * R / 3},
        {R / 2, -2 * R / 3}, {R / 2, 2 * R / 3}, {-R / 2, -2 * R / 3}, {-R / 2, 2 * R / 3},
    }};
    for (std::size_t i = 0; i < expected.size(); ++i) CHECK((set.kept[i].centre - expected[i]).norm() < k_tol * R);
}

TEST_CASE("breakage_geometry: load direction is normalised inside")
{
    const double R = 7.5e-4;                // m
    const Eigen::Vector2d c(0.05, 0.07);    // m
    for (Orientation o : k_orientations) {
        const FragmentSet unit = brazilian_fragments(c, R, Eigen::Vector2d(0.6, 0.8), o, k_keep_all);
        const FragmentSet scaled = brazilian_fragments(c, R, Eigen::Vector2d(60.0, 80.0), o, k_keep_all);
        REQUIRE(unit.kept.size() == scaled.kept.size());
        for (std::size_t i = 0; i < unit.kept.size(); ++i)
            CHECK((unit.kept[i].centre - scaled.kept[i].centre).norm() < k_tol * R);
    }
}

TEST_CASE("breakage_geometry: fragments below min_fragment_radius join the fines")
{
    // R = 1 mm: R/6 = 1.667e-4 m < 2e-4 m is dropped, R/2 and R/3 (3.333e-4 m) kept (docs/scenario-keys.md default)
    const double R = 1e-3;                  // m
    const double min_radius = 2e-4;         // m, breakage.min_fragment_radius default
    const Eigen::Vector2d c(0.2, 0.1);      // m
    for (Orientation o : k_orientations) {
        const FragmentSet set = brazilian_fragments(c, R, {1.0, 2.0}, o, min_radius);
        REQUIRE(set.kept.size() == 4);
        CHECK(set.kept[0].radius == doctest::Approx(R / 2).epsilon(k_tol));
        CHECK(set.kept[1].radius == doctest::Approx(R / 2).epsilon(k_tol));
        CHECK(set.kept[2].radius == doctest::Approx(R / 3).epsilon(k_tol));
        CHECK(set.kept[3].radius == doctest::Approx(R / 3).epsilon(k_tol));

        // fines: the 1/6 always dropped plus four R/6 discs of 1/36 each
        CHECK(set.fines_area == doctest::Approx(area(R) * (1.0 / 6.0 + 4.0 / 36.0)).epsilon(k_tol));
    }

    // a minimum above R/2 keeps nothing: the whole parent is fines
    const FragmentSet none = brazilian_fragments(c, R, {0.0, 1.0}, Orientation::split, R);
    CHECK(none.kept.empty());
    CHECK(none.fines_area == doctest::Approx(area(R)).epsilon(k_tol));
}

TEST_CASE("breakage_geometry: fragment velocity is the parent's rigid motion v + omega x r")
{
    // omega x r in 2D = omega * (-r.y, r.x) (docs/breakage.md)
    const Eigen::Vector2d v(0.3, -1.2);     // m/s
    const double omega = 40.0;              // rad/s
    const Eigen::Vector2d r(2e-3, -1e-3);   // m
    const Eigen::Vector2d got = fragment_velocity(v, omega, r);
    CHECK(got.x() == doctest::Approx(0.3 + 40.0 * 1e-3));    // 0.34 m/s
    CHECK(got.y() == doctest::Approx(-1.2 + 40.0 * 2e-3));   // -1.12 m/s

    // no rotation: every fragment moves with the parent
    const Eigen::Vector2d still = fragment_velocity(v, 0.0, r);
    CHECK((still - v).norm() == doctest::Approx(0.0));

    // at the parent centre the velocity is v whatever omega
    CHECK((fragment_velocity(v, omega, Eigen::Vector2d::Zero()) - v).norm() == doctest::Approx(0.0));
}
