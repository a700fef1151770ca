#pragma once
// The geometry a pile's scenario keys give before any outline is built: a polygon's vertices as
// points, and the pile's half width (the container check, the ground surface under it, the heave);
// and how far it moves in a step.
#include <Eigen/Core>
#include <vector>

#include "model/scenario.hpp"

namespace crushbox {

// A polygon pile's `vertices` as points, m, pile frame.
std::vector<Eigen::Vector2d> pile_vertices(const PileSpec& pile);

// Half the outer width of a pile, m.
double pile_half_width(const PileSpec& pile);

// How far the pile moves in a step of `time_step` s (m): speed x time_step, or advance_per_step
// where the scenario gives the paper's per-step form (docs/pile-speed.md).
inline double pile_move_per_step(const PileSpec& pile, double time_step)
{
    return pile.advance_per_step > 0 ? pile.advance_per_step : pile.speed * time_step;
}

// The pile's speed (m/s): its `speed`, or advance_per_step over the fixed time step it requires.
inline double pile_speed(const PileSpec& pile, const SolverSettings& solver)
{
    return pile.advance_per_step > 0 ? pile.advance_per_step / solver.time_step.seconds : pile.speed;
}

// The inertial number of a drive, I = (v / B) d / sqrt(p / rho) (GDR MiDi 2004, "On dense granular
// flows", Eur. Phys. J. E 14: a flow is quasi-static below about 1e-3): the shear rate near the tip
// taken as the speed v over the pile's outer width B, d the mean grain diameter, p the tip
// pressure (tip force per unit thickness / B, Pa), rho the grains' density. Infinite where the
// tip carries nothing (docs/pile-speed.md).
double inertial_number(double speed, double width, double mean_diameter, double tip_N, double density);

} // namespace crushbox
