#pragma once
// What the soft engine (soft_engine.hpp) asks of a broad phase: boxes for the solver's bodies that
// follow them, and the solver's candidate pairs kept to those whose boxes overlap. The solver reads
// nothing of it, so the forces do not depend on which broad phase finds the pairs (every touching
// pair must be found; pairs apart cost a squared distance and add nothing). crushbox's is Box2D
// 2.4.1's b2BroadPhase (third_party_adapters/box2d/box2d_broad_phase.cpp).
#include <cstddef>
#include <cstdint>

#include "model/bodies.hpp"

namespace crushbox {

class SoftSolver;

// made for one solver, whose bodies it follows (make_soft_engine's factory)
class BroadPhase {
public:
    virtual ~BroadPhase() = default;
    // after the solver gained disc `id` (its box is made at the next update)
    virtual void disc_added(std::int64_t id) = 0;
    // after the solver removed a disc: `hole` is the slot SoftSolver::remove_disc returned, into which
    // the last disc moved; data kept by slot moves the same way
    virtual void disc_removed(std::size_t hole) = 0;
    // after the solver's wall was set (made or made again) or removed, or its pile added
    virtual void wall_set(Wall wall) = 0;
    virtual void wall_removed(Wall wall) = 0;
    virtual void pile_added(int pile) = 0;
    // before a step: the boxes follow their bodies, new pairs join the solver's candidates, and
    // pairs whose boxes parted may leave them
    virtual void update() = 0;
};

} // namespace crushbox
