#pragma once
// The soft engine (solver.method soft): crushbox's Engine (engine.hpp) on the soft solver
// (soft_solver.hpp), whose candidate pairs come from a broad phase (broad_phase.hpp). The program's
// broad phase is Box2D's: third_party_adapters/box2d/engines.hpp makes the engine with it.
#include <functional>
#include <memory>

#include "physics/broad_phase.hpp"
#include "physics/engine.hpp"

namespace crushbox {

// makes the broad phase of the engine's solver (called once, by the engine)
using BroadPhaseFactory = std::function<std::unique_ptr<BroadPhase>(SoftSolver& solver)>;

std::unique_ptr<Engine> make_soft_engine_on(const EngineSettings& settings, const BroadPhaseFactory& broad_phase);

} // namespace crushbox
