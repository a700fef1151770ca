// Where a disc touches another body (src/physics/contact_geometry.hpp), against hand-computed
// normals and overlaps, and the deepest-overlap rule of a step's summary (contact_summary.hpp).
#include <doctest/doctest.h>

#include <cmath>

#include "physics/contact_geometry.hpp"
#include "physics/contact_summary.hpp"

using namespace crushbox;

TEST_CASE("contact geometry: two discs, a 3-4-5 triangle")
{
    // centres 5 mm apart along (3, 4)/5, radii 3 and 2.5 mm: overlap 0.5 mm
    ContactGeometry g;
    REQUIRE(disc_disc_contact(0.0, 0.0, 0.003, 0.003, 0.004, 0.0025, g));
    CHECK(g.nx == doctest::Approx(0.6));
    CHECK(g.ny == doctest::Approx(0.8));
    CHECK(g.overlap == doctest::Approx(0.0005));
    // just apart (5.5 mm needed, 5.6 mm apart), and the same centre (no normal)
    CHECK_FALSE(disc_disc_contact(0.0, 0.0, 0.003, 0.0056, 0.0, 0.0025, g));
    CHECK_FALSE(disc_disc_contact(0.1, 0.1, 0.003, 0.1, 0.1, 0.003, g));
}

TEST_CASE("contact geometry: a disc on a wall box, its face and its corner")
{
    ContactGeometry g;
    // a floor [-1, 1] x [-0.1, 0]: a 3 mm disc centred 2 mm above its top face, normal straight down
    REQUIRE(disc_box_contact(0.2, 0.002, 0.003, -1.0, -0.1, 1.0, 0.0, g));
    CHECK(g.nx == doctest::Approx(0.0));
    CHECK(g.ny == doctest::Approx(-1.0));
    CHECK(g.overlap == doctest::Approx(0.001));
    // off the box's corner (1, 0) by (1.2, 1.6) mm: 2 mm away, normal (-0.6, -0.8)
    REQUIRE(disc_box_contact(1.0012, 0.0016, 0.003, -1.0, -0.1, 1.0, 0.0, g));
    CHECK(g.nx == doctest::Approx(-0.6));
    CHECK(g.ny == doctest::Approx(-0.8));
    CHECK(g.overlap == doctest::Approx(0.001));
    CHECK_FALSE(disc_box_contact(0.2, 0.0031, 0.003, -1.0, -0.1, 1.0, 0.0, g));
}

TEST_CASE("contact geometry: a centre pressed into a wall box is pushed out through the nearest face")
{
    ContactGeometry g;
    // 1 mm under the floor's top face (and 99 mm above its bottom): overlap 3 + 1 mm, normal down
    REQUIRE(disc_box_contact(0.2, -0.001, 0.003, -1.0, -0.1, 1.0, 0.0, g));
    CHECK(g.nx == 0.0);
    CHECK(g.ny == -1.0);
    CHECK(g.overlap == doctest::Approx(0.004));
    // a left wall [-0.1, 0] x [0, 0.8], the centre 0.5 mm into it at mid-height: normal to the left
    REQUIRE(disc_box_contact(-0.0005, 0.4, 0.0002, -0.1, 0.0, 0.0, 0.8, g));
    CHECK(g.nx == -1.0);
    CHECK(g.ny == 0.0);
    CHECK(g.overlap == doctest::Approx(0.0007));
}

TEST_CASE("contact geometry: a disc on a pile edge, a vertex belonging to the edge that starts there")
{
    ContactGeometry g;
    double t = 0;
    // the edge from (0.01, 0) to (0, 0), along -x: a counter-clockwise loop's upper face, the solid
    // below it. A disc 1 mm above its middle, t = 0.5
    REQUIRE(disc_edge_contact(0.005, 0.001, 0.003, 0.01, 0.0, -0.01, 0.0, g, t));
    CHECK(t == doctest::Approx(0.5));
    CHECK(g.ny == doctest::Approx(-1.0));
    CHECK(g.overlap == doctest::Approx(0.002));
    // beyond its end: the next edge's (t >= 1), none here
    CHECK_FALSE(disc_edge_contact(-0.0005, 0.001, 0.003, 0.01, 0.0, -0.01, 0.0, g, t));
    CHECK(t >= 1);
    // before its start: the start vertex, 1.5 mm right and 2 mm up (2.5 mm away), t < 0
    REQUIRE(disc_edge_contact(0.0115, 0.002, 0.003, 0.01, 0.0, -0.01, 0.0, g, t));
    CHECK(t < 0);
    CHECK(g.nx == doctest::Approx(-0.6));
    CHECK(g.ny == doctest::Approx(-0.8));
    CHECK(g.overlap == doctest::Approx(0.0005));
}

TEST_CASE("contact geometry: a centre pressed past a pile face is pushed back out, until the whole disc is in")
{
    ContactGeometry g;
    double t = 0;
    // the same upper face: a 3 mm disc whose centre is 1 mm into the solid keeps its contact, normal
    // into the solid (the force pushes it back up), overlap its radius plus the depth
    REQUIRE(disc_edge_contact(0.005, -0.001, 0.003, 0.01, 0.0, -0.01, 0.0, g, t));
    CHECK(g.nx == doctest::Approx(0.0));
    CHECK(g.ny == doctest::Approx(-1.0));
    CHECK(g.overlap == doctest::Approx(0.004));
    // (the old rule, the nearest point, pointed the normal up: the force pulled the disc in)
    // deeper than its radius: wholly inside, no contact (the health check's tunnelled disc)
    CHECK_FALSE(disc_edge_contact(0.005, -0.0031, 0.003, 0.01, 0.0, -0.01, 0.0, g, t));
    // inside, but behind the start vertex: the neighbouring edge's region, not this one's
    CHECK_FALSE(disc_edge_contact(0.0105, -0.001, 0.003, 0.01, 0.0, -0.01, 0.0, g, t));
    // the flat pile's tip (pile_geometry.cpp: (-w/2, 0) -> (w/2, 0), the solid above): a 0.09 mm
    // fragment whose centre was pressed 0.01 mm up into it is pushed down
    REQUIRE(disc_edge_contact(0.0, 0.00001, 0.00009, -0.015, 0.0, 0.03, 0.0, g, t));
    CHECK(g.ny == doctest::Approx(1.0));
    CHECK(g.overlap == doctest::Approx(0.0001));
}

TEST_CASE("contact summary: the deepest overlap, of equal ones the first in the walk, however the walk is split")
{
    // a walk in order: 0.2 (place 1), 0.5 (place 3), 0.5 (place 6), 0.1 (place 8)
    StepForces one;
    one.add_overlap(0.2, 1, 2);
    one.add_overlap(0.5, 3, 4);
    one.add_overlap(0.5, 6, 7);
    one.add_overlap(0.1, 8, 9);
    CHECK(one.max_overlap_fraction == 0.5);
    CHECK(one.overlap_ids[0] == 3);
    CHECK(one.deep_overlaps == 0);
    // deeper than the smaller radius counts as deep (deep_overlap_fraction), equal to it does not
    one.add_overlap(1.0, 10, 11);
    one.add_overlap(1.25, 12, 13);
    CHECK(one.deep_overlaps == 1);
    CHECK(one.overlap_ids[0] == 12);

    // the same contacts in two parts (places 0-4 and 5-9), merged in either order
    for (bool later_first : {false, true}) {
        CAPTURE(later_first);
        DeepestOverlap early{0, -1}, late{0, -1};
        early.offer(0.2, 1);
        early.offer(0.5, 3);
        late.offer(0.5, 6);
        late.offer(0.1, 8);
        DeepestOverlap all{0, -1};
        all.merge(later_first ? late : early);
        all.merge(later_first ? early : late);
        CHECK(all.fraction == 0.5);
        CHECK(all.at == 3);
    }
    // nothing deeper than the start: none
    DeepestOverlap none{0.7, -1};
    none.offer(0.7, 2);
    none.offer(0.3, 4);
    CHECK(none.at == -1);
}
