#pragma once
// The cheap per-step health checks of docs/health.md; a failure stops the run with exit status 3.
#include <stdexcept>
#include <string>
#include <vector>

#include "model/particles.hpp"
#include "model/scenario_choices.hpp"
#include "model/pile_geometry.hpp"
#include "physics/contact_summary.hpp"

namespace crushbox {

class HealthError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// a pile as placed in the world, for the "disc inside a pile" check
struct PlacedPile {
    std::string name;
    const PileOutline* outline = nullptr;
    Eigen::Vector2d position{0, 0};   // m, the pile frame's origin (tip centre)
    Bounds bounds{};                  // m, pile frame
};

struct HealthLimits {
    double container_width = 0.4;          // m
    double container_height = 0.8;         // m: the side walls' height
    double ceiling = 10.0;                 // m: a disc above this has flown away
    double max_overlap_fraction = 1.0;     // of the smaller radius (box2d method; solver.max_overlap)
    double time_step = 0;                  // s, in use (for the energy check's message)
    double critical_time_step = 0;         // s, soft: sqrt(m / k) of the lightest disc; 0 = unknown
    Method method = Method::box2d;         // the run's: a message names only keys that method reads
};

// the soft method's energy may exceed what gravity and moving bodies put in by this factor of the
// scene's energy scale before the step is judged unstable: an explicit integrator above its stable
// step multiplies the energy each step, so the factor is passed within a few dozen steps
constexpr double energy_growth_limit = 10.0;

// whether the whole disc lies inside the pile's solid: its centre inside an outline loop and more than its
// radius from every face (a centre pressed in less deep is pushed back out by the pile's contact)
bool inside_pile(const PlacedPile& pile, const Eigen::Vector2d& centre, double radius);

// Throws HealthError naming the step, the particle and what to change.
void check_health(long long step, const Particles& particles, const ContactSummary& contacts,
                  const std::vector<PlacedPile>& piles, const HealthLimits& limits);

// Soft method: throws HealthError when kinetic plus elastic energy has grown past the reference by
// more than energy_growth_limit x (reference + |work done| + scale), i.e. energy made from nothing.
void check_energy(long long step, const EnergyBalance& energy, const HealthLimits& limits);

} // namespace crushbox
