#pragma once
// Exact resume (docs/beds-and-resume.md): the state a run carries from one step to the next, captured as a
// Checkpoint at every checkpoint step (a multiple of output.checkpoint_steps, never chosen by wall
// time), written or not.
//
// The soft engine's state is what the capture holds (discs and shear springs, Engine::state_exported),
// so a resumed run's new engine goes on as the old one would. Box2D keeps state that cannot be
// exported (body and contact order, the broad-phase tree, the warm-start impulses), so with box2d
// both an uninterrupted run and a resumed one throw their engine away at every checkpoint step and
// build a new one from the Checkpoint. Either way a run resumed from any written checkpoint repeats
// the uninterrupted run bit for bit.
#include <cstdint>
#include <memory>

#include "run/checkpoint.hpp"
#include "run/run_context.hpp"

namespace crushbox {

// The steps between checkpoint steps are output.checkpoint_steps (0: none). box2d's trajectory
// depends on them (each rebuild starts Box2D's solver cold); soft's does not.

// The run's state now: ctx plus the preparation's and the drive's (sizes of the output files included).
// Throws WriteError when the output folder has gone.
Checkpoint capture_run_state(const RunContext& ctx, const PreparationState& preparation, const DriveState& drive,
                             std::uint64_t scenario_fingerprint);

// A new engine from the checkpoint: container, the top wall while compacting, friction off if it
// was, the discs in slot order, the piles placed so far, the engine's springs.
void rebuild_engine(RunContext& ctx, const Checkpoint& checkpoint);

// Everything of ctx from a checkpoint read back (a resumed run), the engine rebuilt.
void restore_run_state(RunContext& ctx, const Checkpoint& checkpoint);

// The run's hook after each step (stage_loop.hpp): a stop signal ends the run by writing the last
// checkpoint and throwing Stopped; at each checkpoint step (output.checkpoint_steps) the state is
// captured, written once output.checkpoint_every of wall time has passed, and a box2d engine rebuilt
// from it. `last`: the checkpoint a resumed run started from, or none.
class CheckpointHook {
public:
    CheckpointHook(RunContext& ctx, const PreparationState& preparation, const DriveState& drive,
                   std::uint64_t scenario_fingerprint, std::unique_ptr<Checkpoint> last);
    void operator()();
    // the state at the last checkpoint step, or nullptr before the first
    const Checkpoint* last() const { return last_.get(); }

private:
    RunContext& ctx_;
    const PreparationState& preparation_;
    const DriveState& drive_;
    std::uint64_t scenario_fingerprint_;
    std::unique_ptr<Checkpoint> last_;
    double last_written_s_;
};

} // namespace crushbox
