#pragma once
// The rigid-body engine as crushbox's model sees it: SI units, Eigen types, no Box2D types.
// third_party_adapters/box2d/box2d_engine.cpp implements it; a soft-contact engine could later.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "particles.hpp"
#include "pile_geometry.hpp"

namespace crushbox {

enum class BodyKind : std::uint8_t { disc, wall, pile };
enum class Wall : std::uint8_t { bottom, left, right, top };

// one side of a contact
struct BodyRef {
    BodyKind kind = BodyKind::disc;
    std::int64_t index = 0;   // disc: particle id; wall: Wall; pile: pile index
    Face face = Face::tip;    // pile only: the face fixture touched
};

// a loaded contact after a step, from the regular solve only (never the TOI sub-steps)
struct ContactForce {
    BodyRef a, b;
    double normal_N = 0;                  // N per thickness, >= 0 (impulse / dt)
    double tangent_N = 0;                 // N, signed along the tangent (normal.y, -normal.x)
    Eigen::Vector2d point{0, 0};          // m
    Eigen::Vector2d normal{0, 1};         // unit, from a to b
    Eigen::Vector2d force_on_b() const { return normal_N * normal + tangent_N * Eigen::Vector2d(normal.y(), -normal.x()); }
};

struct EngineSettings {
    double time_step = 1e-4;              // s
    int velocity_iterations = 8;
    int position_iterations = 3;
    bool continuous = false;
    double length_unit = 1e-3;            // m per engine length unit
    Eigen::Vector2d gravity{0, -9.81};    // m/s^2
    double areal_density = 2500;          // kg/m^2: density x thickness
};

class Engine {
public:
    virtual ~Engine() = default;

    // bodies; frictions are Coulomb coefficients (Box2D mixes two as sqrt(mu_a mu_b))
    virtual void add_disc(const Disc& disc, double friction) = 0;
    virtual void remove_disc(std::int64_t id) = 0;
    // an axis-aligned box wall from lo to hi (m); `moving` walls are kinematic (the top wall)
    virtual void add_wall(Wall wall, Eigen::Vector2d lo, Eigen::Vector2d hi, double friction, bool moving) = 0;
    virtual void remove_wall(Wall wall) = 0;
    // a kinematic pile: outline in the pile frame, origin placed at `position` (m)
    virtual void add_pile(int pile, const PileOutline& outline, Eigen::Vector2d position, double friction) = 0;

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
    // copies position, velocity and spin of every disc of `particles` (found by id) from the engine
    virtual void read_discs(Particles& particles) const = 0;
    virtual const EngineSettings& settings() const = 0;
};

std::unique_ptr<Engine> make_box2d_engine(const EngineSettings& settings);

} // namespace crushbox
