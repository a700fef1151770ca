#pragma once
// The two engines of src/physics/engine.hpp, both built on Box2D 2.4.1: box2d (Box2D's rigid contacts
// and solver, box2d_engine.cpp) and soft (crushbox's soft solver on Box2D's broad phase,
// src/physics/soft_engine.cpp on box2d_broad_phase.cpp). No Box2D header is seen from here.
#include <memory>

#include "physics/engine.hpp"

namespace crushbox {

std::unique_ptr<Engine> make_box2d_engine(const EngineSettings& settings);
std::unique_ptr<Engine> make_soft_engine(const EngineSettings& settings);
// the engine of settings.method
std::unique_ptr<Engine> make_engine(const EngineSettings& settings);

} // namespace crushbox
