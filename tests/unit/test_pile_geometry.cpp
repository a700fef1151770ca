// Pile outlines, faces and polygon checks, against closed forms.
#include "model/pile_geometry.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>

using crushbox::Face;
using Vec = Eigen::Vector2d;
using Loop = std::vector<Vec>;

namespace {

constexpr double kPi = 3.14159265358979323846;

int count_faces(const crushbox::PileOutline& out, Face face)
{
    int n = 0;
    for (const auto& loop_faces : out.faces) {
        for (Face f : loop_faces) n += (f == face) ? 1 : 0;
    }
    return n;
}

double outline_area(const crushbox::PileOutline& out)
{
    double a = 0.0; // m^2
    for (const Loop& loop : out.loops) a += crushbox::signed_area(loop);
    return a;
}

// inverted L: a 10 mm shaft with a 10 mm ledge to the right at the top; origin at the tip centre
Loop l_shape()
{
    return {{-0.005, 0.0}, {0.005, 0.0}, {0.005, 0.04}, {0.015, 0.04}, {0.015, 0.05}, {-0.005, 0.05}};
}

// comb with three 10 mm teeth hanging down from a 10 mm bar, 50 mm wide, 30 mm high
Loop comb()
{
    return {{0.00, 0.0},  {0.01, 0.0},  {0.01, 0.02}, {0.02, 0.02}, {0.02, 0.0},  {0.03, 0.0},
            {0.03, 0.02}, {0.04, 0.02}, {0.04, 0.0},  {0.05, 0.0},  {0.05, 0.03}, {0.00, 0.03}};
}

// five-pointed star, outer radius R, inner radius r, a point straight up
Loop star(double outer, double inner)
{
    Loop v;
    for (int k = 0; k < 10; ++k) {
        const double angle = kPi / 2 + k * kPi / 5; // rad
        const double r = (k % 2 == 0) ? outer : inner;
        v.push_back({r * std::cos(angle), r * std::sin(angle)});
    }
    return v;
}


} // namespace

TEST_CASE("flat pile: one tip edge at the bottom, area w L")
{
    const double w = 0.03, length = 0.6; // m, docs/scenario-keys.md defaults
    const auto out = crushbox::flat_pile(w, length);
    REQUIRE(out.loops.size() == 1);
    REQUIRE(out.faces[0].size() == 4);
    CHECK(count_faces(out, Face::tip) == 1);
    CHECK(count_faces(out, Face::outer_shaft) == 3);
    CHECK(count_faces(out, Face::inner_shaft) == 0);
    // the tip edge runs along y = 0 from -w/2 to w/2
    CHECK(out.faces[0][0] == Face::tip);
    CHECK(out.loops[0][0] == Vec(-w / 2, 0.0));
    CHECK(out.loops[0][1] == Vec(w / 2, 0.0));
    CHECK(outline_area(out) == doctest::Approx(w * length).epsilon(1e-14));
    const crushbox::Bounds b = crushbox::bounds(out);
    CHECK(b.min_x == -w / 2);
    CHECK(b.max_x == w / 2);
    CHECK(b.min_y == 0.0);
    CHECK(b.max_y == length);
}

TEST_CASE("open pile: two walls, each with one tip, one inner and two outer edges, area 2 t L")
{
    const double wi = 0.03, t = 0.001, length = 0.6; // m, docs/scenario-keys.md defaults
    const auto out = crushbox::open_pile(wi, t, length);
    REQUIRE(out.loops.size() == 2);
    CHECK(count_faces(out, Face::tip) == 2);
    CHECK(count_faces(out, Face::inner_shaft) == 2);
    CHECK(count_faces(out, Face::outer_shaft) == 4);
    for (std::size_t k = 0; k < 2; ++k) {
        const Loop& v = out.loops[k];
        CHECK(crushbox::signed_area(v) == doctest::Approx(t * length).epsilon(1e-12));
        for (std::size_t i = 0; i < v.size(); ++i) {
            const Vec& a = v[i];
            const Vec& b = v[(i + 1) % v.size()];
            // tip edges lie on y = 0; inner edges on x = +-wi/2, the wall face towards the axis
            if (out.faces[k][i] == Face::tip) {
                CHECK(a.y() == 0.0);
                CHECK(b.y() == 0.0);
                CHECK(std::abs(b.x() - a.x()) == doctest::Approx(t));
            }
            if (out.faces[k][i] == Face::inner_shaft) {
                CHECK(std::abs(a.x()) == doctest::Approx(wi / 2));
                CHECK(a.x() == b.x());
            }
        }
    }
    CHECK(outline_area(out) == doctest::Approx(2 * t * length).epsilon(1e-12));
    const crushbox::Bounds b = crushbox::bounds(out);
    CHECK(b.min_x == doctest::Approx(-(wi / 2 + t)));
    CHECK(b.max_x == doctest::Approx(wi / 2 + t));
}

TEST_CASE("triangular pile: two tip faces from the apex, area w L - (w/2) h")
{
    const double w = 0.03, angle = 45, length = 0.6; // m, deg, m: docs/scenario-keys.md defaults
    const double h = (w / 2) / std::tan(angle * kPi / 180); // m, apex to shoulders
    const auto out = crushbox::triangular_pile(w, angle, length);
    REQUIRE(out.loops.size() == 1);
    CHECK(count_faces(out, Face::tip) == 2);
    CHECK(count_faces(out, Face::outer_shaft) == 3);
    const Loop& v = out.loops[0];
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (out.faces[0][i] != Face::tip) continue;
        // each tip face joins the apex (0, 0) and a shoulder (+-w/2, h), at tip_angle from the vertical
        const Vec& a = v[i];
        const Vec& b = v[(i + 1) % v.size()];
        const Vec apex = a.norm() < b.norm() ? a : b;
        const Vec shoulder = a.norm() < b.norm() ? b : a;
        CHECK(apex.norm() == 0.0);
        CHECK(std::abs(shoulder.x()) == doctest::Approx(w / 2));
        CHECK(shoulder.y() == doctest::Approx(h));
        CHECK(std::atan2(std::abs(shoulder.x()), shoulder.y()) * 180 / kPi == doctest::Approx(angle));
    }
    // rectangle w L less the two missing triangles, 2 * (1/2)(w/2) h
    CHECK(outline_area(out) == doctest::Approx(w * length - (w / 2) * h).epsilon(1e-12));
    // a steeper 30 degree tip: h = (w/2) / tan 30
    const double h30 = (w / 2) / std::tan(30 * kPi / 180);
    CHECK(outline_area(crushbox::triangular_pile(w, 30, length)) ==
          doctest::Approx(w * length - (w / 2) * h30).epsilon(1e-12));
}

TEST_CASE("polygon pile: downward-facing edges of an L shape and a comb are tip")
{
    // L: the bottom (edge 0) and the underside of the ledge (edge 2) face down
    const auto l = crushbox::polygon_pile(l_shape(), {}, {});
    REQUIRE(l.faces[0].size() == 6);
    const std::vector<Face> l_expected{Face::tip, Face::outer_shaft, Face::tip,
                                       Face::outer_shaft, Face::outer_shaft, Face::outer_shaft};
    CHECK(l.faces[0] == l_expected);
    // area: shaft 0.01 x 0.04 plus top bar 0.02 x 0.01 = 6e-4 m^2
    CHECK(crushbox::signed_area(l_shape()) == doctest::Approx(6e-4).epsilon(1e-12));

    // comb: three tooth bottoms (0, 4, 8) and the two gap ceilings (2, 6) face down
    const auto c = crushbox::polygon_pile(comb(), {}, {});
    REQUIRE(c.faces[0].size() == 12);
    for (int i = 0; i < 12; ++i) {
        const bool tip = (i == 0 || i == 2 || i == 4 || i == 6 || i == 8);
        CHECK(c.faces[0][static_cast<std::size_t>(i)] == (tip ? Face::tip : Face::outer_shaft));
    }
    // area: 0.05 x 0.03 less two gaps 0.01 x 0.02 = 1.1e-3 m^2
    CHECK(crushbox::signed_area(comb()) == doctest::Approx(1.1e-3).epsilon(1e-12));
}

TEST_CASE("polygon pile: explicit faces override the automatic ones")
{
    const auto l = crushbox::polygon_pile(l_shape(), {0}, {3});
    const std::vector<Face> expected{Face::tip, Face::outer_shaft, Face::outer_shaft,
                                     Face::inner_shaft, Face::outer_shaft, Face::outer_shaft};
    CHECK(l.faces[0] == expected);
    // only inner edges listed: nothing is tip
    const auto inner_only = crushbox::polygon_pile(l_shape(), {}, {1});
    CHECK(count_faces(inner_only, Face::tip) == 0);
    CHECK(count_faces(inner_only, Face::inner_shaft) == 1);
}

TEST_CASE("check_polygon rejects bad outlines and accepts good ones")
{
    CHECK(crushbox::check_polygon(l_shape()).empty());
    CHECK(crushbox::check_polygon(comb()).empty());
    CHECK(crushbox::check_polygon(star(0.02, 0.008)).empty());

    // too few vertices
    CHECK(crushbox::check_polygon({{0, 0}, {1, 0}}) == "polygon has 2 vertices (at least 3 needed)");

    // bow-tie: edge 0 (0,0)-(1,1) crosses edge 2 (1,0)-(0,1)
    CHECK(crushbox::check_polygon({{0, 0}, {1, 1}, {1, 0}, {0, 1}}) == "edges 0 and 2 cross (a simple outline is needed)");

    // the L shape run backwards
    Loop cw = l_shape();
    std::reverse(cw.begin(), cw.end());
    CHECK(crushbox::check_polygon(cw) == "vertices are clockwise (counter-clockwise needed)");

    // a repeated vertex makes edge 2 zero-length
    Loop twice = l_shape();
    twice.insert(twice.begin() + 3, twice[2]);
    CHECK(crushbox::check_polygon(twice).rfind("zero-length edge 2", 0) == 0);

    // a vertex touching a non-neighbouring edge is not a simple outline
    CHECK(crushbox::check_polygon({{0, 0}, {2, 0}, {2, 2}, {1, 0}, {0, 2}}).find("cross") != std::string::npos);

    // a spike folding back along its own edge
    CHECK(crushbox::check_polygon({{0, 0}, {2, 0}, {1, 0}, {1, 1}}).find("overlap") != std::string::npos);

    // a non-finite coordinate
    CHECK(crushbox::check_polygon({{0, 0}, {1, 0}, {NAN, 1}}).find("vertex 2") != std::string::npos);
}

TEST_CASE("check_polygon with faces: indices in range, one face per edge")
{
    CHECK(crushbox::check_polygon(l_shape(), {0, 2}, {3}).empty());
    CHECK(crushbox::check_polygon(l_shape(), {6}, {}) == "tip edge 6 does not exist (edges 0..5 allowed)");
    CHECK(crushbox::check_polygon(l_shape(), {}, {-1}) == "inner_shaft edge -1 does not exist (edges 0..5 allowed)");
    CHECK(crushbox::check_polygon(l_shape(), {1}, {1}) ==
          "edge 1 is listed as both tip and inner_shaft (one face per edge)");
    // the outline itself is checked first
    CHECK(crushbox::check_polygon({{0, 0}, {1, 0}}, {5}, {}) == "polygon has 2 vertices (at least 3 needed)");
}

TEST_CASE("point_in_loop: strict inside")
{
    const Loop l = l_shape();
    CHECK(crushbox::point_in_loop({0.0, 0.02}, l));     // in the shaft
    CHECK(crushbox::point_in_loop({0.01, 0.045}, l));   // in the ledge
    CHECK_FALSE(crushbox::point_in_loop({0.01, 0.02}, l)); // under the ledge, outside
    CHECK_FALSE(crushbox::point_in_loop({0.0, -0.001}, l)); // below the tip
    CHECK_FALSE(crushbox::point_in_loop({0.0, 0.0}, l));    // on the tip edge
    CHECK_FALSE(crushbox::point_in_loop({0.005, 0.04}, l)); // on the reflex corner
    CHECK_FALSE(crushbox::point_in_loop({0.015, 0.045}, l)); // on the right edge of the ledge
    // star: the centre is inside, the notch between two points is outside
    const Loop s = star(0.02, 0.008);
    CHECK(crushbox::point_in_loop({0.0, 0.0}, s));
    CHECK_FALSE(crushbox::point_in_loop({0.0, -0.012}, s)); // below the centre, between the two lower points
}
