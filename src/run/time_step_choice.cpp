#include "run/time_step_choice.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "model/constants.hpp"
#include "model/number_format.hpp"
#include "physics/breakage_rule.hpp"
#include "physics/critical_time_step.hpp"
#include "run/physics_parameters.hpp"

namespace crushbox {
namespace {

double smallest_radius(const Particles& p)
{
    double r = std::numeric_limits<double>::infinity();
    for (double x : p.radius) r = std::min(r, x);
    return r;
}

double largest_radius(const Particles& p)
{
    double r = 0;
    for (double x : p.radius) r = std::max(r, x);
    return r;
}

TimeStepChoice soft_choice(const Scenario& s, const Particles& present)
{
    TimeStepChoice c;
    const double r = smallest_radius(present);
    double inertial_r = std::max(r, s.solver.min_inertial_radius);
    if (!std::isfinite(inertial_r)) inertial_r = s.sample.generate.radius;   // no discs: any step will do
    const double k = soft_stiffest_contact(s);
    const double mass = s.material.density * s.material.thickness * disc_area(inertial_r);
    c.critical_s = critical_time_step(mass, k);
    c.smallest_radius_m = inertial_r;
    c.seconds = s.solver.safety * c.critical_s;
    c.levels = s.solver.multirate_levels;
    if (c.levels > 0 && std::isfinite(r)) {
        // multi-rate (docs/multirate.md): the step of the heaviest disc, unless the lightest would then
        // need more levels than there are
        const double heaviest_r = std::max(largest_radius(present), s.solver.min_inertial_radius);
        const double heaviest = s.solver.safety * critical_time_step(s.material.density * s.material.thickness * disc_area(heaviest_r), k);
        c.seconds = std::min(heaviest, std::ldexp(c.seconds, c.levels));
        c.largest_radius_m = heaviest_r;
    }
    return c;
}

TimeStepChoice box2d_choice(const Scenario& s, const Particles& present)
{
    TimeStepChoice c;
    const double r = smallest_radius(present);
    c.seconds = box2d_largest_auto_step;
    if (std::isfinite(r)) {
        const StrengthModel strength = strength_model(s);
        const double mass = s.material.density * s.material.thickness * disc_area(r);
        const double force = crushing_force(r, strength);
        // P dt^2 / (iterations m) = fraction r
        const double dt = std::sqrt(box2d_sink_fraction * r * s.solver.velocity_iterations * mass / force);
        c.seconds = std::min(c.seconds, dt);
        c.smallest_radius_m = r;
    }
    return c;
}

} // namespace

std::string TimeStepChoice::explain() const
{
    if (!automatic) return "time_step " + format_number(seconds) + " s (given)";
    if (critical_s > 0 && largest_radius_m > 0)
        return "time_step auto = " + format_number(seconds) + " s (a disc of radius " + format_number(largest_radius_m) +
               " m), down to " + format_number(std::ldexp(seconds, -levels)) + " s in " + std::to_string(levels) +
               " multi-rate levels (critical step " + format_number(critical_s) + " s of a disc of radius " +
               format_number(smallest_radius_m) + " m)";
    if (critical_s > 0)
        return "time_step auto = " + format_number(seconds) + " s (critical step " + format_number(critical_s) +
               " s of a disc of radius " + format_number(smallest_radius_m) + " m)";
    return "time_step auto = " + format_number(seconds) + " s (rigid squeeze of a disc of radius " +
           format_number(smallest_radius_m) + " m)";
}

TimeStepChoice choose_time_step(const Scenario& s, const Particles& present)
{
    TimeStepChoice c;
    if (s.solver.time_step.automatic) c = s.solver.method == Method::soft ? soft_choice(s, present) : box2d_choice(s, present);
    else c.seconds = s.solver.time_step.seconds;
    c.automatic = s.solver.time_step.automatic;
    if (!c.automatic && s.solver.method == Method::soft) {
        // the critical step is worth knowing (health message) even when the step is given
        const TimeStepChoice critical = soft_choice(s, present);
        c.critical_s = critical.critical_s;
        c.smallest_radius_m = critical.smallest_radius_m;
    }
    return c;
}

} // namespace crushbox
