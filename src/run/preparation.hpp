#pragma once
// Sample preparation (docs/scenario-keys.md `preparation`, paper section 4): settle under gravity,
// compact with the top wall (friction off) until contact forces near crushing, unload, remove it.
#include <functional>
#include <string>

#include "model/scenario_choices.hpp"
#include "run/run_context.hpp"

namespace crushbox {

// everything the preparation carries from step to step (and what a checkpoint saves)
struct PreparationState {
    PrepStage stage = PrepStage::start;
    double next_row_s = 0;           // s, time of the next preparation.csv row
    double settle_end_s = 0;         // s, settle.max_time after settling began
    double judge_from_s = 0;         // s, speeds are judged from this time (the highest disc could land)
    double target_N = 0;             // N, compaction's target contact force
    double top_wall_face_m = 0;      // m, the top wall's bottom face (compact, unload)
    bool frictionless = false;       // friction is off (compaction)
    // what the loops test after a step (ContactSummary of the last step)
    double max_contact_N = 0;        // N
    double top_wall_N = 0;           // N
    // at rest (docs/preparation.md): the container's downward force summed over the current block of
    // balance_block_s, and the last whole block's mean over the discs' weight (< 0 before the first)
    double block_down_N = 0;         // N, summed over the block's steps
    long long block_steps = 0;
    double block_end_s = 0;          // s
    double balance = -1;
    double balance_before = -1;      // the block before it
    double rest_from_s = -1;         // s, unload: when the top wall let go (< 0: still carrying)
    bool settle_unsettled = false;   // the stage ended on its time limit, not at rest
    bool unload_unsettled = false;
};

// the length of the blocks the force balance is averaged over (s of simulated time)
constexpr double balance_block_s = 2e-3;

// Whether a run from a bed settles it first: with the soft method (unless settle.max_time is 0),
// under preparation.damping until at rest, without compaction. A bed made by box2d holds the rigid
// solver's overlaps, which soft contacts would release as springs into a drive without local
// damping, launching surface discs at 1-2.5 m/s (docs/preparation.md); a soft bed is at rest at once.
bool relaxes_bed(const Scenario& scenario);

// Runs settle and compact on ctx.particles (already in the engine) from `state` on, writing
// preparation.csv rows; `after_step` runs after every step that the stage goes on from.
void prepare_sample(RunContext& ctx, CsvWriter& preparation_csv, PreparationState& state,
                    const std::function<void()>& after_step);

// The top wall with its bottom face at `face_m` (compaction).
void add_top_wall(RunContext& ctx, double face_m);

// The container: floor and two side walls, boxes outside [0, width] x [0, height].
void add_container(Engine& engine, const ContainerSpec& container);

// Kinetic energy (J per thickness) and the fastest disc's speed (m/s).
double kinetic_energy(const Particles& particles, double areal_density);
double max_speed(const Particles& particles);

} // namespace crushbox
