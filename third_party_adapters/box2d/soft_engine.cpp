// The soft engine (solver.method soft): PFC's linear contacts, Box2D's broad phase. Under way.
#include <stdexcept>

#include "engine.hpp"

namespace crushbox {

std::unique_ptr<Engine> make_soft_engine(const EngineSettings&)
{
    throw std::logic_error("solver.method soft is not implemented yet");
}

} // namespace crushbox
