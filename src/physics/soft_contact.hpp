#pragma once
// One candidate contact of the soft method (soft_solver.hpp): which bodies, the law's constants of
// the pair, the shear spring carried between steps, and what the last step found.
#include <Eigen/Core>
#include <cstdint>

#include "physics/engine.hpp"

namespace crushbox {

// the two bodies a contact joins, in an order that does not depend on how it was found
struct PairKey {
    std::int64_t a = 0;                 // disc id
    BodyKind kind = BodyKind::disc;     // of b
    std::int64_t b = 0;                 // disc id (> a), Wall, or pile index
    std::int32_t feature = 0;           // pile: edge index over all its loops; else 0
    bool operator<(const PairKey& o) const
    {
        if (a != o.a) return a < o.a;
        if (kind != o.kind) return kind < o.kind;
        if (b != o.b) return b < o.b;
        return feature < o.feature;
    }
    bool operator==(const PairKey& o) const { return a == o.a && kind == o.kind && b == o.b && feature == o.feature; }
};

// a candidate contact: kept while the broad phase says the two may touch
struct SoftContact {
    PairKey key;
    std::int32_t slot_a = -1, slot_b = -1;     // the discs' slots (b: -1 unless a disc), kept current by the solver
    double shear_N = 0;                        // N, the shear spring (0 while apart)
    // the law's constants of the two bodies (SoftSolver::cache_law): series stiffnesses, friction,
    // dashpot, and two reciprocals that keep divisions out of the step
    double kn = 0, ks = 0, mu = 0, damping_c = 0;
    double half_compliance = 0;                // 1 / (2 ks), 0 without a shear spring: the spring's energy
    double inv_min_radius = 0;                 // two discs: 1 / the smaller radius
    std::uint8_t level = 0;                    // multi-rate: taken every time_step / 2^level (SoftSolver)
    // the last step
    bool touching = false;
    Face face = Face::tip;                     // pile: the face (a corner of a tip face counts as tip)
    double normal_N = 0;                       // N, on b along normal
    double overlap_fraction = 0;               // two discs: overlap / the smaller radius
    double lever_a = 0;                        // m, a's centre to the contact point along normal (midway through the overlap)
    Eigen::Vector2d normal{0, 1};              // unit, a to b

    // the fields an evaluation writes (SoftSolver::contact_force), from a copy that was evaluated
    void take_evaluation(const SoftContact& c)
    {
        shear_N = c.shear_N;
        touching = c.touching;
        face = c.face;
        normal_N = c.normal_N;
        overlap_fraction = c.overlap_fraction;
        lever_a = c.lever_a;
        normal = c.normal;
    }
};

// what one touching contact adds to its bodies, kept per contact when threads sum by disc (with
// the contact's own numbers the sums need, so they read this array alone)
struct ContactLoad {
    double fx = 0, fy = 0;                     // N, on b (a gets the opposite)
    double torque_a = 0, torque_b = 0;         // N m, on a and on b (a disc)
    double energy_J = 0;                       // J, in the contact's springs
    double work_J = 0;                         // J, a moving wall or pile did on a this step
    double normal_N = 0;                       // N (SoftContact::normal_N)
    double nx = 0, ny = 1;                     // SoftContact::normal
    double overlap_fraction = 0;               // two discs (SoftContact::overlap_fraction)
    bool touching = false;
    bool two_discs = false;
};

} // namespace crushbox
