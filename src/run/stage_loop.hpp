#pragma once
// The one step loop of a run. Every stage (settle, compact, unload, drive) is the same loop with
// the stage's own hooks, as in LAMMPS's Verlet::run (setup, then per step: fixes' initial
// integrate, force, fixes' end of step, output):
//
//   while the stage wants another step (more):
//       move the stage's body (the top wall, the pile)             before_step
//       one step: engine, read-out, health, breakage                advance_step (step.cpp)
//       the stage's records: rows, frames, progress                 after_step
//       stop here if the stage is over (finished)
//       the run's hook: a stop signal, the checkpoint step           run_hook
//
// so the run's hook (checkpoint capture, engine rebuild) runs after every step but a preparation
// stage's last one, and after every step of a drive (its `finished` is always false).
#include <functional>

#include "run/run_context.hpp"

namespace crushbox {

enum class StageKind { settle, compact, unload, drive };

// the name a stage has in preparation.csv, the progress line and the checkpoint
const char* stage_name(StageKind kind);

class Stage {
public:
    virtual ~Stage() = default;
    virtual StageKind kind() const = 0;
    virtual bool more() const = 0;          // before a step: whether the stage takes another
    virtual void before_step() {}
    virtual void after_step() = 0;
    virtual bool finished() const = 0;      // after a step and its records: the stage is over
};

// Runs `stage` to its end; `run_hook` after each step the stage goes on from.
void run_stage(RunContext& ctx, Stage& stage, const std::function<void()>& run_hook);

} // namespace crushbox
