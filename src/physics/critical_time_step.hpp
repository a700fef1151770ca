#pragma once
// The soft method's stable time step (solver.time_step: auto). An explicit central-difference
// integrator is stable for a mass m on a spring k while dt < 2 sqrt(m / k); PFC2D takes sqrt(m / k)
// as the critical step (PFC 2D manual, "Time step determination") and scales it by a safety factor.
// A disc's spin sees its shear springs at the radius: I / r^2 = m / 2 for a disc, so a shear
// stiffness ks acts like a translational 2 ks. The stiffest contact a disc can have is the
// largest of its normal and doubled shear series stiffnesses against a disc, a wall or a pile.
#include <vector>

namespace crushbox {

// one body kind's stiffnesses, N/m
struct Stiffness {
    double normal = 0;
    double shear = 0;
};

// N/m: the stiffest contact a disc of stiffness `disc` can make with any of `others` (itself included)
double stiffest_contact(const Stiffness& disc, const std::vector<Stiffness>& others);

// s: sqrt(m / k) for the lightest disc (mass m, kg, its inertial mass) on the stiffest contact k (N/m)
double critical_time_step(double lightest_mass_kg, double stiffest_N_per_m);

} // namespace crushbox
