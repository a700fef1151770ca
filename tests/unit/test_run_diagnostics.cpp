// What a drive averages and reports, against hand computations: ForceSum (series rows, the final
// average; src/run/pile_drive.cpp), RunDiagnostics (the force balance; src/run/step.cpp) and the
// deepest overlap of summarize_contacts (src/physics/contact_summary.cpp).
#include <doctest/doctest.h>

#include "physics/contact_summary.hpp"
#include "run/pile_drive.hpp"
#include "test_support.hpp"

using namespace crushbox;
using test_support::disc_at;

TEST_CASE("ForceSum: a series row is the mean of its steps' forces, face by face")
{
    ForceSum row;
    CHECK(row.mean().tip_N == 0);   // no step: zeros, not a division by zero
    row.add(PileForces{10, 1, 0});
    row.add(PileForces{20, 3, 2});
    row.add(PileForces{60, 5, 4});
    const PileForces m = row.mean();
    CHECK(row.steps == 3);
    CHECK(m.tip_N == doctest::Approx(30));          // (10 + 20 + 60) / 3
    CHECK(m.outer_shaft_N == doctest::Approx(3));   // (1 + 3 + 5) / 3
    CHECK(m.inner_shaft_N == doctest::Approx(2));   // (0 + 2 + 4) / 3
    CHECK(m.total_N() == doctest::Approx(35));
}

TEST_CASE("RunDiagnostics: the balance error of a row is |walls - load| / load, over the row's sums")
{
    RunDiagnostics d;
    // row 1: walls carry 90 + 110 N while weight + piles are 100 + 100 N: error 0
    d.add_step(90, 80, 20);
    d.add_step(110, 80, 20);
    d.close_row();
    // row 2: walls 150 N against 80 + 20 = 100 N: error 0.5
    d.add_step(150, 80, 20);
    d.close_row();
    // a row with no load is not counted
    d.close_row();
    CHECK(d.balance_rows == 2);
    CHECK(d.balance_error_max == doctest::Approx(0.5));
    CHECK(d.balance_error_mean() == doctest::Approx(0.25));   // (0 + 0.5) / 2
    CHECK(d.window_walls_N == 0);
    CHECK(d.window_load_N == 0);
}

TEST_CASE("summarize_contacts: the deepest disc-disc overlap relative to the smaller radius")
{
    Particles p;
    p.add(disc_at(0, 0.0, 0.0, 0.002));
    p.add(disc_at(1, 0.0029, 0.0, 0.001));    // centres 2.9 mm apart, radii 2 + 1 mm: overlap 0.1 mm
    p.add(disc_at(2, -0.0039, 0.0, 0.002));   // 3.9 mm from disc 0, radii 2 + 2: overlap 0.1 mm
    std::vector<ContactForce> contacts(2);
    contacts[0].a = BodyRef{BodyKind::disc, 0, Face::tip};
    contacts[0].b = BodyRef{BodyKind::disc, 1, Face::tip};
    contacts[0].normal_N = 5;
    contacts[1].a = BodyRef{BodyKind::disc, 2, Face::tip};
    contacts[1].b = BodyRef{BodyKind::disc, 0, Face::tip};
    contacts[1].normal_N = 7;
    ContactSummary s;
    summarize_contacts(contacts, p, 0, s);
    // 0.1 mm over the 1 mm disc (0.1) beats 0.1 mm over a 2 mm disc (0.05)
    CHECK(s.max_overlap_fraction == doctest::Approx(0.1));
    CHECK(s.overlap_ids[0] == 0);
    CHECK(s.overlap_ids[1] == 1);
    CHECK(s.max_contact_N == doctest::Approx(7));
    CHECK(s.load[0].coordination == 2);
}
