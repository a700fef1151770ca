#pragma once
// The time step a run uses: solver.time_step when it is a number, else chosen from the discs
// present (solver.time_step: auto, the default), chosen again after each breakage pass that made
// fragments, and recorded in run.yaml (the first) and summary.yaml (the last).
//
// soft:  safety x the critical step sqrt(m / k) of the lightest disc present (moving with the
//        inertia of at least solver.min_inertial_radius) on its stiffest possible contact
//        (src/physics/critical_time_step.hpp). With solver.multirate_levels L, that of the heaviest
//        disc, at most 2^L x the lightest's (docs/multirate.md).
// box2d: a rigid contact behaves like a spring of velocity_iterations m / dt^2 (README, How it
//        works): a pile pushes P dt^2 / (iterations m) into a disc before the contact carries P. The
//        step is the largest at which that is at most box2d_sink_fraction of the smallest disc's
//        radius, P its crushing force, and at most 1e-4 s. At 1e-6 m of platen per step the
//        contact force then grows by under 1 % of P per step for a 1 mm disc (README).
#include <string>

#include "model/particles.hpp"
#include "model/scenario.hpp"

namespace crushbox {

constexpr double box2d_sink_fraction = 0.2;     // of the smallest radius, box2d with time_step: auto
constexpr double box2d_largest_auto_step = 1e-4;   // s

struct TimeStepChoice {
    double seconds = 0;             // s, the step used
    bool automatic = false;
    double critical_s = 0;          // s, soft: the critical step; box2d: 0
    double smallest_radius_m = 0;   // m, the disc the choice was made for (its inertial radius, soft)
    int levels = 0;                 // soft: solver.multirate_levels; the finest step is seconds / 2^levels
    double largest_radius_m = 0;    // m, soft, auto with levels: the disc the coarsest step is for
    std::string explain() const;    // one line for run.yaml
};

TimeStepChoice choose_time_step(const Scenario& scenario, const Particles& present);

} // namespace crushbox
