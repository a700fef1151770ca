#pragma once
// Checkpoints for `crushbox run --resume` (docs/output-files.md, docs/beds-and-resume.md): the state of a pile drive,
// written to DIR/state/checkpoint.txt atomically (temporary file, then rename).
//
// Format `crushbox-checkpoint 11` (checkpoint_format_version), text, one record per line, numbers in their shortest exact form
// (doubles as format_number writes them: they read back to the same bits):
//   crushbox-checkpoint 11
//   scenario <fingerprint of checkpoint_identity>      resuming another scenario is refused
//   run <step> <time_s> <crushes> <fines_kg> <wall_s> <frames written> <escaped discs> <escaped_kg>
//   files <bytes of series.csv> <bytes of crush_events.csv> <bytes of preparation.csv>   cut back to these
//   diagnostics <max overlap> <most deep overlaps in a step> <balance window walls, load> <balance sum, max, rows> <solve_s gather_s break_s rebuild_s threaded_steps>
//   preparation <stage> <next_row_s> <settle_end_s> <judge_from_s> <target_N> <top_wall_face_m>
//       <frictionless 0|1> <max_contact_N> <top_wall_N> <block_down_N> <block_steps> <block_end_s>
//       <balance> <balance_before> <rest_from_s> <settle_unsettled 0|1> <unload_unsettled 0|1>   stage: settle compact unload done
//   results <n>, then n lines: name tip outer inner depth tip_elevation steps particles_start
//       particles_end crushed max_generation heave mean_diameter count_0 ... count_max_generation
//   drive <pile> <surface> <side_before> <tip_start> <tip_final> <tip> <next_row> <next_frame> <next_frame_advance> <row tip outer inner steps moved_m time_s>
//       <crushes_before> <steps_before> <particles_start>          pile -1: no drive begun
//   recent <n>, then n lines: advance tip outer inner
//   springs <n>, then n lines: kind_a index_a face_a kind_b index_b face_b feature shear_N   (soft engine)
//   loads <n>, then n lines: kind_a index_a face_a kind_b index_b face_b average_N decay window_steps age   (box2d, breakage.load_window)
//   discs <n> <next_id>, then n lines: id x y radius generation vx vy omega   (in slot order)
//   end
// Exact resume (docs/beds-and-resume.md): this is the whole state of a soft run, and a box2d run
// rebuilds its engine from it at every checkpoint step (run_state.hpp), written or not, so a
// resumed run repeats the uninterrupted one.
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "model/particles.hpp"
#include "physics/engine.hpp"
#include "run/pile_drive.hpp"
#include "run/preparation.hpp"

namespace crushbox {

struct Checkpoint {
    std::uint64_t scenario_fingerprint = 0;
    long long step = 0;
    double time_s = 0;
    long long crushes = 0;
    double fines_kg = 0;
    long long escaped = 0;
    double escaped_kg = 0;
    double wall_s = 0;                       // wall time of the run so far
    int frames_written = 0;                  // frames/NNNN so far
    RunDiagnostics diagnostics;              // for summary.yaml
    StageProfile profile;
    std::uintmax_t series_bytes = 0, crush_bytes = 0, preparation_bytes = 0;
    PreparationState preparation;            // stage "done" once the piles are driven
    std::vector<PileResult> results;         // piles already driven
    DriveState drive;                        // the pile being driven
    std::vector<ShearSpring> springs;        // the engine's state beyond the discs (soft)
    std::vector<WindowedLoad> loads;          // box2d's averaged breakage loads (breakage.load_window)
    Particles particles;                     // in slot order
};

std::uint64_t fingerprint(const std::string& text);   // FNV-1a, 64 bit

// The format this build writes and resumes; a checkpoint of another version (another build's) is
// refused by --resume, and a sweep sets its run aside and runs it afresh (sweep/stale_runs.hpp).
// 10: series.csv has kinetic_J (a resumed run appends its rows under the header it began with)
// 11: the scenario's fingerprint is of checkpoint_identity (run_start.hpp), the bed by its bytes
constexpr int checkpoint_format_version = 11;

std::string checkpoint_path(const std::string& out_dir);
// The version on the first line of DIR's checkpoint; 0 when there is none or it is not a checkpoint's.
int checkpoint_file_version(const std::string& out_dir);
// The wall time of DIR's checkpoint's `run` line (its third), without reading the rest (a box2d
// drive's checkpoint is megabytes); < 0 when there is none or it is not a checkpoint of this format.
double checkpoint_file_wall_s(const std::string& out_dir);
void write_checkpoint(const std::string& out_dir, const Checkpoint& checkpoint);
// Throws InputError when the file is missing parts or is not a checkpoint.
Checkpoint read_checkpoint(const std::string& out_dir);
// The same from text (`path` names it in errors).
Checkpoint parse_checkpoint(std::istream& in, const std::string& path);

} // namespace crushbox
