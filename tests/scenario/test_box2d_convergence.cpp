// box2d's breakage load window (docs/breakage.md, "The box2d load window"): with breakage.load_window
// the crush count of a small drive stays put as the time step halves; with the one-step load
// (load_window 0) it keeps growing, since a rigid contact's one-step force impulse / dt does.
#include <doctest/doctest.h>

#include <cmath>
#include <sstream>

#include "run_binary.hpp"

using namespace scenario_test;

namespace {

// 200 discs of 2 mm settled and compacted with box2d (about 2 s), saved as a bed
const char* bed_scenario = R"(name: convergence_bed
solver: {method: box2d, time_step: 5.0e-5}
breakage: {strength_at_1mm: 6.0e5}
container: {width: 0.08, height: 0.14}
sample:
  generate: {count: 200, radius: 0.002}
preparation:
  settle: {max_time: 0.3}
  compact: {force_fraction: 0.3}
  save_bed: bed.bed
piles: []
output: {images: false, vtk: false}
)";

// a flat 1.6 cm pile driven 1.5 cm into it at 0.5 m/s; grains crush at 1.88 kN (pi x 6e5 Pa x 1 mm
// x 1 m) into fragments of 1 mm and up (min_fragment_radius 1e-3: only the R/2 pair), whose contact
// time (pi sqrt(m_eff / kn) = 2.8e-5 s) is 14 steps of 2e-6 s
std::string drive_scenario(double time_step, double load_window)
{
    std::ostringstream s;
    s << "name: convergence_drive\n"
      << "solver: {method: box2d, time_step: " << time_step << "}\n"
      << "breakage: {strength_at_1mm: 6.0e5, min_fragment_radius: 1.0e-3, load_window: " << load_window << "}\n"
      << "container: {width: 0.08, height: 0.14}\n"
      << "sample: {bed: bed.bed}\n"
      << "piles:\n  - {name: p, shape: flat, width: 0.016, x: 0.04, depth: 0.015, speed: 0.5}\n"
      << "output: {series_every: 0.002, final_average: 0.005, images: false, vtk: false}\n";
    return s.str();
}

// summary.yaml's crushed for one drive
double crushes(const std::string& dir, double time_step, double load_window)
{
    const std::string name = "dt" + std::to_string(std::lround(time_step * 1e9)) + "ns_window" + std::to_string(int(load_window));
    const std::string scenario = write_file(dir + "/" + name + ".yaml", drive_scenario(time_step, load_window));
    const Result run = run_crushbox("run " + scenario + " --quiet --out " + dir + "/" + name);
    INFO(run.output);
    REQUIRE(run.status == 0);
    return number_after(read_text(dir + "/" + name + "/summary.yaml"), "crushed: ");
}

} // namespace

TEST_CASE("box2d: with the load window the crush count at dt and dt / 2 agrees within 15 %, with the one-step load it grows")
{
    const std::string dir = fresh_dir("box2d_convergence");
    const Result bed = run_crushbox("run " + write_file(dir + "/bed.yaml", bed_scenario) + " --quiet --out " + dir + "/bed");
    INFO(bed.output);
    REQUIRE(bed.status == 0);
    const double dt = 2e-6;   // s
    const double windowed = crushes(dir, dt, 1), windowed_half = crushes(dir, dt / 2, 1);
    const double one_step = crushes(dir, dt, 0), one_step_half = crushes(dir, dt / 2, 0);
    CAPTURE(windowed);
    CAPTURE(windowed_half);
    CAPTURE(one_step);
    CAPTURE(one_step_half);
    // measured with this build: 55 and 53 with the window; 79 and 108 without (at dt / 4: 64 and 160).
    // The tolerance is this small scene's scatter from dt to dt; docs/speed-accuracy.md measures
    // the convergence on 3 beds of 900 discs
    REQUIRE(windowed >= 20);   // enough crushes for a ratio to mean something
    CHECK(std::abs(windowed_half - windowed) / windowed < 0.15);
    CHECK(one_step_half > 1.25 * one_step);
}
