// A pile's move per step, its speed and the inertial number of a drive (src/model/pile_spec.hpp),
// against the hand computations of docs/pile-speed.md.
#include <doctest/doctest.h>

#include <cmath>

#include "model/pile_spec.hpp"

using namespace crushbox;

TEST_CASE("pile speed: speed x the step whatever the step, and advance_per_step per step over the fixed step")
{
    PileSpec p;
    p.speed = 0.25;
    CHECK(pile_move_per_step(p, 2e-6) == doctest::Approx(5e-7));
    CHECK(pile_move_per_step(p, 2.8e-7) == doctest::Approx(7e-8));   // a smaller step after crushing: the same speed
    SolverSettings solver;
    CHECK(pile_speed(p, solver) == 0.25);

    // the paper's form: 1e-6 m per step at a fixed 2e-6 s is 0.5 m/s, and the step's length does not enter the move
    p.advance_per_step = 1e-6;
    solver.time_step = TimeStep{false, 2e-6};
    CHECK(pile_move_per_step(p, 2e-6) == 1e-6);
    CHECK(pile_speed(p, solver) == doctest::Approx(0.5));
}

TEST_CASE("pile speed: the inertial number of the paper's flat pile at 0.5 and 0.1 m/s")
{
    // docs/pile-speed.md: B = 0.03 m, d = 0.006 m, rho = 2500 kg/m^3, tip 20 kN/m -> p = 6.67e5 Pa,
    // sqrt(p / rho) = 16.33 m/s; I = (0.5 / 0.03) 0.006 / 16.33 = 6.12e-3, and a fifth of that at 0.1 m/s
    const double at_half = inertial_number(0.5, 0.03, 0.006, 20000, 2500);
    CHECK(at_half == doctest::Approx(0.1 / std::sqrt(20000 / 0.03 / 2500)));
    CHECK(at_half == doctest::Approx(6.12e-3).epsilon(1e-3));
    CHECK(inertial_number(0.1, 0.03, 0.006, 20000, 2500) == doctest::Approx(at_half / 5));
    // four times the pressure halves it (I ~ 1 / sqrt(p))
    CHECK(inertial_number(0.5, 0.03, 0.006, 80000, 2500) == doctest::Approx(at_half / 2));
    // a tip that carries nothing: no confining pressure, no finite number
    CHECK(std::isinf(inertial_number(0.5, 0.03, 0.006, 0, 2500)));
    CHECK(std::isinf(inertial_number(0.5, 0.03, 0.006, -5, 2500)));
}
