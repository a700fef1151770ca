#pragma once
// The state of one run that the stages (prepare -> drive piles -> record) pass along:
// the constant scenario, the changing particles and engine, and the open output files.
#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "files/csv_writer.hpp"
#include "model/particles.hpp"
#include "model/pile_geometry.hpp"
#include "model/scenario.hpp"
#include "physics/breakage_pass.hpp"
#include "physics/contact_summary.hpp"
#include "physics/engine.hpp"
#include "physics/health.hpp"
#include "run/progress.hpp"

namespace crushbox {

// wall time of each stage of a step, s
struct StageProfile {
    double solve_s = 0;      // engine step
    double gather_s = 0;     // read discs, summarize contacts, health
    double break_s = 0;      // breakage pass
    double rebuild_s = 0;    // engine rebuilt (box2d at checkpoint steps, any at a resume; run_state.hpp)
    long long threaded_steps = 0;   // steps whose contact forces were summed on several threads (soft)
};

// accuracy diagnostics over the drives, for summary.yaml and the speed/accuracy benchmark
struct RunDiagnostics {
    double max_overlap_fraction = 0;     // deepest disc-disc overlap / smaller radius seen
    long long max_deep_overlaps = 0;     // most deep disc-disc overlaps in one step (contact_summary.hpp)
    // the container's vertical balance, on forces averaged over each series row:
    // |walls' downward force - weight - piles' resistance| / (weight + piles' resistance)
    double window_walls_N = 0, window_load_N = 0;   // sums over the steps of the current row
    double balance_error_sum = 0, balance_error_max = 0;
    long long balance_rows = 0;
    double weight_N = 0;                              // N, of the discs, cached while none break
    std::size_t weight_particles = 0;
    long long weight_crushes = -1;
    void add_step(double walls_down_N, double weight_N, double piles_N);
    void close_row();
    double balance_error_mean() const { return balance_rows ? balance_error_sum / balance_rows : 0; }
};

// what a pile drive leaves for summary.yaml
struct PileResult {
    std::string name;
    bool held = false;                // a pile a final.bed holds: placed, never driven by this run
    bool carried = false;             // held, with the figures of its drive that the bed carries (summary.yaml lists it)
    double carried_speed_m_s = 0;     // carried: the speed its run drove it at (a driven pile's is its spec's)
    std::string carried_follows;      // carried: the pile it was driven to the tip of (a driven pile's: its to_tip_of)
    PileForces final_forces;          // N, mean over output.final_average
    double depth_m = 0;
    double tip_elevation_m = 0;
    long long steps = 0;
    std::size_t particles_start = 0, particles_end = 0;
    long long crushed = 0;
    int max_generation = 0;
    std::vector<long long> generation_counts;
    double ground_heave_m = 0;
    double mean_diameter_m = 0;       // of the discs at the drive's end (its inertial number)
};

struct RunContext {
    const Scenario& scenario;
    std::string out_dir;

    Particles particles;
    std::unique_ptr<Engine> engine;
    ContactSummary contacts;
    BreakageModel breakage;
    bool breakage_on = false;                 // off while preparing the sample
    bool quiet = false;                       // no warnings on stderr (--quiet)
    std::function<void(const std::string&, const std::string&)> warn_sink;   // RunOptions::warn
    HealthLimits health;
    std::vector<PileOutline> outlines;        // per pile, pile frame
    std::vector<PlacedPile> placed;           // piles in the world so far

    long long step = 0;
    long long first_step = 0;                 // the step this run began at (a run from a final.bed: its step)
    double time_s = 0;
    std::string stage = "setup";
    int active_pile = -1;                     // the pile being driven, -1 while preparing
    double active_depth_m = 0;
    long long crushes = 0;                    // over the run
    int frames_written = 0;                   // frames/NNNN so far
    long long frame_step = -1;                // the step of the last frame saved (-1: none in this process)
    double fines_kg = 0;
    long long escaped = 0;                    // discs removed over a side wall's top (physics/escapes.hpp)
    double escaped_kg = 0;
    CsvWriter crush_log;
    StageProfile profile;
    RunDiagnostics diagnostics;
    std::vector<PileResult> results;
    Progress progress;
    std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();

    explicit RunContext(const Scenario& s) : scenario(s) {}
    // a warning on the scenario key `key_path` (nothing when quiet)
    void warn(const std::string& key_path, const std::string& text) const;
    double wall_s() const
    {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    }
};

// One engine step and what follows it: read discs, summarize contacts, health, breakage.
void advance_step(RunContext& ctx);

// The largest current generation.
int max_generation(const Particles& particles);

} // namespace crushbox
