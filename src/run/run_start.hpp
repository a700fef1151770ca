#pragma once
// What a run starts from, read and checked before its output folder is touched (a run that fails
// on bad input writes nothing there): the scenario's discs (generated, listed or a bed file), or
// the checkpoint of the run to resume. Then the folder: made, an earlier run's files cleared and
// run.yaml written, or the CSV files cut back to the checkpoint.
#include <cstdint>
#include <string>
#include <vector>

#include "files/bed_file.hpp"
#include "input/source_map.hpp"
#include "run/checkpoint.hpp"
#include "run/run.hpp"
#include "run/time_step_choice.hpp"

namespace crushbox {

struct RunStart {
    bool resuming = false;
    Checkpoint resumed;                     // resuming: the checkpoint read back
    bool from_bed = false;                  // the sample is a prepared bed (no preparation)
    Particles particles;                    // not resuming: the discs to start from
    std::vector<ShearSpring> bed_springs;   // a soft bed's frictional stress
    std::vector<WindowedLoad> bed_loads;    // a box2d final.bed's averaged breakage loads
    // a bed that is a run's end state (final.bed): its step and time, and the piles it holds, which
    // the run keeps in place ahead of its own (also read when resuming)
    bool from_state = false;
    long long state_step = 0;
    double state_time_s = 0;
    std::vector<HeldPile> held;
    std::string bed_bytes;   // the sample's bed file by its bytes ("bytes N", as a checkpoint knows it); "" for none
};

// run.yaml's line naming the bytes of the bed the run started from ("# sample.bed bytes N"): a sweep
// tells by it a drive begun from another final.bed than the one there now (sweep/run_settings.hpp)
inline constexpr const char* run_yaml_bed_prefix = "# sample.bed ";

// The scenario a run drives: `scenario` with the piles a final.bed holds ahead of its own piles,
// so that pile k of the run is pile k of the engine, the checkpoint and the run that made the bed.
Scenario with_held_piles(const Scenario& scenario, const std::vector<HeldPile>& held);

// Throws InputError: another scenario's checkpoint, a finished run to --resume, a bad bed file, an
// unwritable save_bed.
RunStart read_run_start(const Scenario& scenario, const RunOptions& options, std::uint64_t scenario_fingerprint);

// The notices (nothing to resume, a finished run replaced), the folder, and its files as the run
// goes on from `start`. Throws InputError when the folder cannot be written.
void open_run_folder(const RunOptions& options, const RunStart& start, const TimeStepChoice& time_step);

// What `crushbox check` finds on the discs a run would start from (a run refuses it too, before its
// folder is touched): a fixed soft time step above the critical step of the lightest disc.
std::vector<Problem> check_start(const Scenario& scenario, const SourceMap& where);

// A path of the scenario (sample.bed, preparation.save_bed) from the current folder.
std::string scenario_relative(const Scenario& scenario, const std::string& path);

// The scenario as a checkpoint names it (its fingerprint, RunOptions::identity_yaml): the places of
// its files left out, the bed known by its bytes instead of its path (where the bed and the output are
// written count for nothing), so that a run folder moved with its bed to another folder or machine
// resumes there, and one whose bed has changed does not.
Scenario checkpoint_identity(const Scenario& scenario);

// Where a resumed run goes on from, for the user: "step N, pile P at depth D m" or the stage.
std::string resume_point(const Scenario& scenario, const Checkpoint& checkpoint);

} // namespace crushbox
