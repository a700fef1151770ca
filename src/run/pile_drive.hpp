#pragma once
// Driving one pile (docs/scenario-keys.md `piles`, paper sections 4-6): it starts start_gap above the
// local ground surface (the soil's; over a grain in flight, higher by whole rows) and moves down at its `speed` (advance_per_step each step, where given) until
// `depth` below that surface or until its tip reaches the tip of the pile named by `to_tip_of`. It
// then stays where it stopped.
#include <deque>
#include <functional>

#include "run/run_context.hpp"

namespace crushbox {

// forces summed over steps, for the series rows and the final average; with the pile's move and
// the time over those steps (a row's speed)
struct ForceSum {
    PileForces sum;
    long long steps = 0;
    double moved_m = 0, time_s = 0;
    void add(const PileForces& f);
    PileForces mean() const;
};

// everything a drive carries from step to step (and what a checkpoint saves)
struct DriveState {
    int pile = -1;
    double surface = 0;         // m, local ground surface at the axis when the pile started
    double side_before = 0;     // m, mean surface beside the pile when it started (for the heave)
    double tip_start = 0;       // m, tip elevation at the start
    double tip_final = 0;       // m, where it stops
    double tip = 0;             // m, now
    double next_row = 0;        // m of advance at which the next series row is written
    int next_frame = 0;         // index into output.frames_at of the next frame depth
    double next_frame_advance = 0;   // m of advance at which the next output.frames_every frame is saved
    ForceSum row;               // since the last row
    std::deque<std::pair<double, PileForces>> recent;   // (advance m, forces) within final_average
    long long crushes_before = 0, steps_before = 0;
    std::size_t particles_start = 0;
    double advance() const { return tip_start - tip; }
    double depth() const { return surface - tip; }
};

// The outline of a pile spec in its own frame (origin at the tip centre).
PileOutline make_outline(const PileSpec& pile);

// Puts pile k into the engine with its tip at `tip` (m).
void place_pile(RunContext& ctx, int k, double tip);

// Measures the ground, places pile k start_gap above it (above a grain in flight there, by whole
// rows): the state of a drive about to begin.
DriveState start_drive(RunContext& ctx, int k);

// Drives until the pile stops, writing series.csv rows and frames; `run_hook` runs after every
// step (the run's checkpoints, stage_loop.hpp). Appends the pile's PileResult to ctx.results.
void continue_drive(RunContext& ctx, DriveState& drive, CsvWriter& series_csv, const std::function<void()>& run_hook);

// What the summary reports of a drive, from its state now (at its end, or where a run stopped).
PileResult pile_result(const RunContext& ctx, const DriveState& drive);

} // namespace crushbox
