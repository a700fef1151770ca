#include "physics/health.hpp"

#include <cmath>

#include "model/number_format.hpp"

namespace crushbox {
namespace {

[[noreturn]] void fail(long long step, std::int64_t id, const std::string& what, const std::string& change)
{
    throw HealthError("step " + std::to_string(step) + ": disc " + std::to_string(id) + " " + what + "; " + change);
}

// what to change, in the keys of the run's method (docs/health.md)
const char* hint(const HealthLimits& limits, const char* box2d, const char* soft)
{
    return limits.method == Method::soft ? soft : box2d;
}

} // namespace

bool inside_pile(const PlacedPile& pile, const Eigen::Vector2d& centre, double r)
{
    const Eigen::Vector2d local = centre - pile.position;
    if (local.x() <= pile.bounds.min_x + r || local.x() >= pile.bounds.max_x - r || local.y() <= pile.bounds.min_y + r ||
        local.y() >= pile.bounds.max_y - r)
        return false;
    for (const auto& loop : pile.outline->loops)
        if (point_in_loop(local, loop) && distance_to_loop(local, loop) > r) return true;
    return false;
}

void check_health(long long step, const Particles& p, const ContactSummary& contacts,
                  const std::vector<PlacedPile>& piles, const HealthLimits& limits)
{
    for (std::size_t i = 0; i < p.size(); ++i) {
        // non-finite state
        if (!std::isfinite(p.x[i]) || !std::isfinite(p.y[i]) || !std::isfinite(p.vx[i]) || !std::isfinite(p.vy[i]) ||
            !std::isfinite(p.omega[i]))
            fail(step, p.id_of(i), "has a NaN or infinite position or velocity",
                 hint(limits, "lower solver.time_step or raise solver.velocity_iterations",
                      "lower solver.time_step (with time_step: auto, solver.safety)"));
        // outside the container: wholly through a wall (its centre more than its radius past the wall's
        // inner face: the walls push back a centre pressed in less deep). A disc over the top of a side
        // wall was removed before this check (physics/escapes.hpp).
        const double r = p.radius[i];
        if (p.x[i] < -r || p.x[i] > limits.container_width + r || p.y[i] < -r || p.y[i] > limits.ceiling)
            fail(step, p.id_of(i),
                 "left the container (centre at " + format_number(p.x[i]) + ", " + format_number(p.y[i]) + " m)",
                 hint(limits, "lower solver.time_step or turn on solver.continuous",
                      "lower solver.time_step (with time_step: auto, solver.safety) or raise container.normal_stiffness"));
        // inside a pile: tunnelled through one of its faces, the whole disc in (docs/health.md; a disc pressed
        // in beyond its strength was crushed to fines before this check, pile_crushing.hpp)
        for (const PlacedPile& pile : piles)
            if (inside_pile(pile, Eigen::Vector2d(p.x[i], p.y[i]), r))
                fail(step, p.id_of(i), "is inside pile '" + pile.name + "' (it tunnelled through a face)",
                     hint(limits, "turn on solver.continuous, or lower the pile's speed or solver.time_step",
                          "lower the pile's speed or solver.time_step (with time_step: auto, solver.safety), or "
                          "raise the pile's normal_stiffness"));
    }
    // overlap deeper than the rigid solver should allow (box2d: a rigid contact overlaps only by the
    // solver's slack, so a deep one is a failure; the soft method's deep overlaps are the contact law's
    // answer to a small fragment under a large load, counted, not stopped: docs/health.md)
    if (limits.method == Method::box2d && contacts.max_overlap_fraction > limits.max_overlap_fraction)
        fail(step, contacts.overlap_ids[0],
             "overlaps disc " + std::to_string(contacts.overlap_ids[1]) + " by " +
                 format_number(100 * contacts.max_overlap_fraction) + " % of the smaller radius (limit " +
                 format_number(100 * limits.max_overlap_fraction) + " %)",
             "lower solver.time_step (the rigid contacts stiffen as 1 / dt^2), raise solver.velocity_iterations, "
             "or raise breakage.min_fragment_radius (large mass ratios); solver.max_overlap sets the limit");
}

void check_energy(long long step, const EnergyBalance& e, const HealthLimits& limits)
{
    const double now = e.kinetic_J + e.elastic_J;
    const double allowed = energy_growth_limit * (std::abs(e.reference_J) + std::abs(e.work_J) + e.scale_J);
    if (std::isfinite(now) && now - e.reference_J - e.work_J <= allowed) return;
    std::string stable;
    if (limits.critical_time_step > 0)
        stable = " (the step is " + format_number(limits.time_step) + " s; the critical step sqrt(m / k) is " +
                 format_number(limits.critical_time_step) + " s)";
    throw HealthError("step " + std::to_string(step) + ": the discs' energy grew from " + format_number(e.reference_J) +
                      " J to " + format_number(now) + " J in " + std::to_string(e.reference_step) +
                      " steps while gravity and the moving bodies did " + format_number(e.work_J) +
                      " J of work: the integration is unstable" + stable +
                      "; lower solver.time_step, or use time_step: auto with solver.safety <= 0.5");
}

} // namespace crushbox
