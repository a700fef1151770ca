#pragma once
// The contact engine as crushbox's model sees it: SI units, Eigen types, no Box2D types.
// Two implement it: third_party_adapters/box2d/box2d_engine.cpp (solver.method box2d: Box2D's rigid
// contacts) and src/physics/soft_engine.cpp (solver.method soft: PFC's linear
// contacts of src/physics/linear_contact.hpp; Box2D only finds its candidate pairs).
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "model/bodies.hpp"
#include "model/scenario_choices.hpp"
#include "model/particles.hpp"
#include "model/pile_geometry.hpp"
#include "physics/load_window.hpp"

namespace crushbox {

struct ContactSummary;   // contact_summary.hpp

// the force on b of a contact: normal force along the unit normal (a to b) and the signed
// tangential force along (normal.y, -normal.x)
inline Eigen::Vector2d contact_force_on_b(double normal_N, double tangent_N, const Eigen::Vector2d& normal)
{
    return normal_N * normal + tangent_N * Eigen::Vector2d(normal.y(), -normal.x());
}

// a loaded contact after a step, from the regular solve only (never the TOI sub-steps)
struct ContactForce {
    BodyRef a, b;
    double normal_N = 0;                  // N per thickness, >= 0 (impulse / dt)
    double tangent_N = 0;                 // N, signed along the tangent (normal.y, -normal.x)
    Eigen::Vector2d point{0, 0};          // m
    Eigen::Vector2d normal{0, 1};         // unit, from a to b
    Eigen::Vector2d force_on_b() const { return contact_force_on_b(normal_N, tangent_N, normal); }
};

// what one body brings to its contacts; a contact combines its two bodies' (linear_contact.hpp)
struct ContactMaterial {
    double friction = 0.7;                // Coulomb coefficient
    double normal_stiffness = 1e8;        // N/m, soft; box2d: the contact time of breakage.load_window
    double shear_stiffness = 1e8;         // N/m, soft only
    ContactMaterial() = default;
    ContactMaterial(double mu) : friction(mu) {}   // a friction alone (box2d needs no more)
    ContactMaterial(double mu, double kn, double ks) : friction(mu), normal_stiffness(kn), shear_stiffness(ks) {}
};

// the soft method's energy bookkeeping, for the health check of docs/health.md: with damping and
// friction the discs' energy can only fall short of what gravity and moving bodies put in
struct EnergyBalance {
    double kinetic_J = 0;       // J, 1/2 m v^2 + 1/2 I w^2 (inertial masses, mid-step velocities)
    double elastic_J = 0;       // J, in the contact springs
    double work_J = 0;          // J, done on the discs by gravity and moving walls and piles since the reference
    double reference_J = 0;     // J, kinetic + elastic at the reference (taken again when bodies change)
    double scale_J = 0;         // J, sum of m |g| r: the energy of lifting every disc by its radius
    long long reference_step = 0;   // steps since the reference
};

struct EngineSettings {
    Method method = Method::box2d;
    double time_step = 1e-4;              // s
    int velocity_iterations = 8;
    int position_iterations = 3;
    bool continuous = false;
    double length_unit = 1e-3;            // m per engine length unit
    Eigen::Vector2d gravity{0, -9.81};    // m/s^2
    double areal_density = 2500;          // kg/m^2: density x thickness
    double damping = 0.7;                 // soft: PFC local damping coefficient
    double viscous_damping = 0;           // soft: normal viscous damping, fraction of critical
    double min_inertial_radius = 0;       // m, soft: smaller discs move with this radius's inertia
    int multirate_levels = 0;             // soft: at most this many levels of halved steps (docs/multirate.md)
    double safety = 0.2;                  // soft: a disc's stable step is safety x sqrt(m / stiffest_contact)
    double stiffest_contact = 0;          // N/m, soft: the stiffest contact any disc can make
    double stiffest_disc_contact = 0;     // N/m, soft multi-rate by contact: the stiffest two discs can make; 0 = stiffest_contact
    int judge_sub_steps = -1;             // soft multi-rate: max_coordination, to keep a finer disc's most critical sub-step; -1 = off
    double load_window = 0;               // box2d: breakage loads averaged over this many contact times (load_window.hpp); 0 = one step
    int threads = 1;                      // soft: worker threads
    std::size_t threads_from = 50000;     // soft: candidate pairs from which a step uses the threads
};

class Engine {
public:
    virtual ~Engine() = default;

    // bodies; frictions are Coulomb coefficients (Box2D mixes two as sqrt(mu_a mu_b), soft takes the smaller)
    virtual void add_disc(const Disc& disc, const ContactMaterial& material) = 0;
    virtual void remove_disc(std::int64_t id) = 0;
    // an axis-aligned box wall from lo to hi (m); `moving` walls are kinematic (the top wall)
    virtual void add_wall(Wall wall, Eigen::Vector2d lo, Eigen::Vector2d hi, const ContactMaterial& material,
                          bool moving) = 0;
    virtual void remove_wall(Wall wall) = 0;
    // a kinematic pile: outline in the pile frame, origin placed at `position` (m)
    virtual void add_pile(int pile, const PileOutline& outline, Eigen::Vector2d position,
                          const ContactMaterial& material) = 0;

    // kinematic targets: the body reaches `position` (m) at the end of the next step
    virtual void move_wall_to(Wall wall, Eigen::Vector2d position) = 0;
    virtual void move_pile_to(int pile, Eigen::Vector2d position) = 0;
    virtual Eigen::Vector2d wall_position(Wall wall) const = 0;
    virtual Eigen::Vector2d pile_position(int pile) const = 0;

    // friction 0 everywhere (compaction), or back to the values the bodies were made with
    virtual void set_frictionless(bool frictionless) = 0;

    virtual void step() = 0;
    // the contacts of the last step that carried a normal force (touching but unloaded ones are left out)
    virtual const std::vector<ContactForce>& contacts() const = 0;
    // the model's summary of those contacts for `particles` (contact_summary.hpp); an engine may walk
    // its own records instead of contacts() (soft: no list is built unless someone asks for it)
    virtual void summarize(const Particles& particles, int pile_count, ContactSummary& summary) const;
    // copies position, velocity and spin of every disc of `particles` (found by id) from the engine
    virtual void read_discs(Particles& particles) const = 0;
    virtual const EngineSettings& settings() const = 0;
    // a new time step from the next step on (time_step: auto, when fragments appear)
    virtual void set_time_step(double seconds) = 0;
    // soft: PFC's local damping coefficient from the next step on (preparation.damping, solver.damping);
    // box2d has none
    virtual void set_local_damping(double) {}

    // the state a step carries to the next beyond the discs: soft, the shear springs (sorted);
    // box2d, none (its warm-start impulses are not exported)
    virtual std::vector<ShearSpring> shear_springs() const { return {}; }
    virtual void set_shear_springs(const std::vector<ShearSpring>&) {}
    // box2d with breakage.load_window: each contact's averaged load (load_window.hpp), which a
    // checkpoint keeps so that the engine rebuilt from it goes on exactly; soft: none
    virtual std::vector<WindowedLoad> contact_loads() const { return {}; }
    virtual void set_contact_loads(const std::vector<WindowedLoad>&) {}
    // whether the discs (read_discs) and shear_springs() are the engine's whole state between steps,
    // so that a new engine given them goes on bit for bit (soft); box2d's warm-start impulses, body
    // and contact order cannot be exported, so a run rebuilds it at every checkpoint step
    virtual bool state_exported() const { return false; }
    // soft: the energy balance of the last step; box2d: nullptr (rigid contacts hold no energy)
    virtual const EnergyBalance* energy() const { return nullptr; }
    // whether the last step summed its contact forces on solver.threads threads (soft, from
    // solver.threads_from candidate pairs); box2d: never (Box2D solves on one thread)
    virtual bool last_step_threaded() const { return false; }
    // soft multi-rate: the finest level of the last step's contacts (its sub-steps: 2^level); 0 otherwise
    virtual int last_step_levels() const { return 0; }
};

// the engines are made in third_party_adapters/box2d/engines.hpp (both use Box2D)

} // namespace crushbox
