#pragma once
// Checkpoints for `crushbox run --resume` (SPEC sections 3 and 5): the state of a pile drive,
// written to DIR/state/checkpoint.txt atomically (temporary file, then rename).
//
// Format `crushbox-checkpoint 2`, text, one record per line, numbers in their shortest exact form:
//   crushbox-checkpoint 2
//   scenario <fingerprint of the resolved scenario>     resuming another scenario is refused
//   run <step> <time_s> <crushes> <fines_kg> <wall_s> <frames written>
//   files <bytes of series.csv> <bytes of crush_events.csv>   cut back to these on resume
//   diagnostics <max overlap> <balance window walls, load> <balance sum, max, rows> <solve_s gather_s break_s>
//   results <n>, then n lines: name tip outer inner depth tip_elevation steps particles_start
//       particles_end crushed max_generation heave count_0 ... count_max_generation
//   drive <pile> <surface> <side_before> <tip_start> <tip_final> <tip> <next_row> <next_frame> <row tip outer inner steps>
//       <crushes_before> <steps_before> <particles_start>
//   recent <n>, then n lines: advance tip outer inner
//   discs <n> <next_id>, then n lines: id x y radius generation vx vy omega
//   end
// What it does not hold: Box2D's contact cache (warm-start impulses), so a resumed run is close
// to an uninterrupted one, not identical (README, limitations).
#include <cstdint>
#include <string>
#include <vector>

#include "particles.hpp"
#include "pile_drive.hpp"

namespace crushbox {

struct Checkpoint {
    std::uint64_t scenario_fingerprint = 0;
    long long step = 0;
    double time_s = 0;
    long long crushes = 0;
    double fines_kg = 0;
    double wall_s = 0;                       // wall time of the run so far
    int frames_written = 0;                  // frames/NNNN so far
    RunDiagnostics diagnostics;              // for summary.yaml
    StageProfile profile;
    std::uintmax_t series_bytes = 0, crush_bytes = 0;
    std::vector<PileResult> results;         // piles already driven
    DriveState drive;                        // the pile being driven
    Particles particles;
};

std::uint64_t fingerprint(const std::string& text);   // FNV-1a, 64 bit

std::string checkpoint_path(const std::string& out_dir);
void write_checkpoint(const std::string& out_dir, const Checkpoint& checkpoint);
// Throws InputError when the file is missing parts or is not a checkpoint.
Checkpoint read_checkpoint(const std::string& out_dir);

} // namespace crushbox
