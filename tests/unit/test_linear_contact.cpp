// The soft method's contact law (src/physics/linear_contact.*) and its critical time step
// (src/physics/critical_time_step.*) on their own, against the formulas of PFC's linear model.
#include <doctest/doctest.h>

#include <cmath>

#include "physics/critical_time_step.hpp"
#include "physics/linear_contact.hpp"

using namespace crushbox;

namespace {

LinearContactInput touching(double overlap)
{
    LinearContactInput in;
    in.overlap = overlap;
    in.kn = 5e7;   // N/m, two paper discs of 1e8 in series
    in.ks = 5e7;
    in.mu = 0.7;
    in.dt = 1e-6;
    return in;
}

} // namespace

TEST_CASE("linear contact: two paper discs in series make 5e7 N/m, a disc on a paper wall 9.09e7")
{
    // 1e8 * 1e8 / 2e8 and 1e8 * 1e9 / 1.1e9 (the paper's stiffnesses, PFC's series rule)
    CHECK(series_stiffness(1e8, 1e8) == doctest::Approx(5e7).epsilon(1e-15));
    CHECK(series_stiffness(1e8, 1e9) == doctest::Approx(1e17 / 1.1e9).epsilon(1e-15));
}

TEST_CASE("linear contact: the normal force is kn times the overlap, nothing when apart")
{
    const LinearContactForce f = linear_contact(touching(1e-5));
    CHECK(f.normal_N == doctest::Approx(500.0).epsilon(1e-14));   // 5e7 N/m * 1e-5 m
    CHECK(f.shear_N == 0);
    CHECK_FALSE(f.sliding);
    CHECK(f.energy_J == doctest::Approx(0.5 * 5e7 * 1e-10).epsilon(1e-14));   // k d^2 / 2

    LinearContactInput apart = touching(-1e-6);
    apart.shear_N = 30;   // a spring that the parting releases
    const LinearContactForce g = linear_contact(apart);
    CHECK(g.normal_N == 0);
    CHECK(g.shear_N == 0);
}

TEST_CASE("linear contact: the shear spring grows by -ks vt dt and is capped at mu kn overlap")
{
    LinearContactInput in = touching(1e-5);   // mu Fn = 0.7 * 500 = 350 N
    in.vt = 0.2;                              // m/s: one step moves b 2e-7 m along the tangent
    in.shear_N = 100;
    const LinearContactForce f = linear_contact(in);
    CHECK(f.shear_N == doctest::Approx(100 - 5e7 * 0.2 * 1e-6).epsilon(1e-14));   // 100 - 10 N
    CHECK_FALSE(f.sliding);

    in.shear_N = -345;   // -345 - 10 = -355 N passes the limit of 350 N: slips at -350
    const LinearContactForce g = linear_contact(in);
    CHECK(g.shear_N == doctest::Approx(-350.0).epsilon(1e-14));
    CHECK(g.sliding);
    CHECK(g.energy_J == doctest::Approx(0.5 * 5e7 * 1e-10 + 0.5 * 350.0 * 350.0 / 5e7).epsilon(1e-14));

    // the soft solver passes 1 / (2 ks) it keeps per contact: the same energy without the division
    in.half_compliance = 0.5 / 5e7;
    const LinearContactForce h = linear_contact(in);
    CHECK(h.energy_J == doctest::Approx(g.energy_J).epsilon(1e-15));
    CHECK(h.shear_N == g.shear_N);
    in.half_compliance = 0;   // a wrong compliance shows: the shear spring's energy is gone
    CHECK(linear_contact(in).energy_J == doctest::Approx(0.5 * 5e7 * 1e-10).epsilon(1e-14));
}

TEST_CASE("linear contact: the dashpot is z times critical, 2 z sqrt(m k), against the normal velocity")
{
    CHECK(viscous_dashpot(0.0, 0.035, 5e7) == 0);
    CHECK(viscous_dashpot(0.1, 0.035, 5e7) == doctest::Approx(0.2 * std::sqrt(0.035 * 5e7)).epsilon(1e-14));
    LinearContactInput in = touching(1e-5);
    in.damping_c = 50;   // N s/m
    in.vn = -0.4;        // approaching at 0.4 m/s: the dashpot adds 20 N of push
    CHECK(linear_contact(in).normal_N == doctest::Approx(500 + 20).epsilon(1e-14));
    in.vn = 0.4;         // parting: 20 N less
    CHECK(linear_contact(in).normal_N == doctest::Approx(500 - 20).epsilon(1e-14));
}

TEST_CASE("local damping: PFC's F - alpha |F| sign(v)")
{
    CHECK(locally_damped(10, 1, 0.7) == doctest::Approx(3.0));     // pushing along the motion: 30 % left
    CHECK(locally_damped(10, -1, 0.7) == doctest::Approx(17.0));   // braking the motion: 70 % more
    CHECK(locally_damped(-10, 1, 0.7) == doctest::Approx(-17.0));
    CHECK(locally_damped(10, 0, 0.7) == 10);                       // at rest: nothing damped
    CHECK(locally_damped(10, 1, 0.0) == 10);
}

TEST_CASE("critical time step: sqrt(m / k) on the stiffest of the normal and doubled shear series stiffnesses")
{
    // a paper disc (1e8, 1e8) against paper walls (1e9, 1e9): normal 9.09e7, shear 2 x 9.09e7
    const double k = stiffest_contact({1e8, 1e8}, {{1e9, 1e9}});
    CHECK(k == doctest::Approx(2 * 1e17 / 1.1e9).epsilon(1e-14));
    // a soft shear spring leaves the normal one stiffest
    CHECK(stiffest_contact({1e8, 1e6}, {{1e9, 1e6}}) == doctest::Approx(1e17 / 1.1e9).epsilon(1e-14));
    // 3 mm paper disc, 2500 kg/m^3, 1 m thick: m = 0.0707 kg; sqrt(m / k) = 1.97e-5 s
    const double m = 2500 * 3.14159265358979323846 * 0.003 * 0.003;
    CHECK(critical_time_step(m, k) == doctest::Approx(1.97e-5).epsilon(2e-3));
}
