// Warnings (docs/command-line.md): keys the chosen method or shape ignores, scenes that are legal but
// probably not meant; on stderr, from check and run alike, never an exit status of their own.
#include <doctest/doctest.h>

#include "run_binary.hpp"

using namespace scenario_test;

namespace {

const std::string quick = "check " + source("scenarios/quick.yaml");

bool has(const Result& r, const std::string& text) { return r.output.find(text) != std::string::npos; }

} // namespace

TEST_CASE("warnings: shear stiffness and damping under box2d change nothing, and say so")
{
    // quick.yaml is a soft scene (the default method): box2d with Box2D's step of 5e-5 s. The normal
    // stiffnesses are read by both (box2d: the contact time of breakage.load_window)
    const Result r = run_crushbox(quick + " --set solver.method=box2d --set solver.time_step=5e-5"
                                          " --set material.shear_stiffness=1e5 --set container.shear_stiffness=1e5"
                                          " --set piles.0.shear_stiffness=1e5 --set solver.damping=0.5"
                                          " --set material.normal_stiffness=1e5");
    CHECK(r.status == 0);
    CAPTURE(r.output);
    for (const char* key : {"material.shear_stiffness", "container.shear_stiffness", "piles.0.shear_stiffness", "solver.damping"})
        CHECK(has(r, std::string(": ") + key + ": solver.method is box2d, which ignores this key (only method soft reads it)"));
    CHECK_FALSE(has(r, "material.normal_stiffness: solver.method"));
    CHECK(has(r, "crushbox: warning: --set solver.damping=0.5: solver.damping:"));
    // the resolved scenario still comes out on stdout
    CHECK(has(r, "velocity_iterations: 8"));
}

TEST_CASE("warnings: Box2D's iterations and continuous collision under soft change nothing, and say so")
{
    const Result r = run_crushbox(quick + " --set solver.velocity_iterations=20"
                                          " --set solver.continuous=true --set solver.damping=0.5");
    CHECK(r.status == 0);
    CAPTURE(r.output);
    CHECK(has(r, "--set solver.velocity_iterations=20: solver.velocity_iterations: solver.method is soft, which ignores"
                 " this key (only method box2d reads it)"));
    CHECK(has(r, "solver.continuous: solver.method is soft"));
    CHECK_FALSE(has(r, "solver.damping: solver.method"));   // soft reads it
}

TEST_CASE("warnings: solver.length_unit under soft changes nothing, not even which pile speeds are allowed")
{
    // 250 m/s at 1e-5 s is 2.5 mm a step: beyond Box2D's 2 length units of 1 mm, a limit of box2d's
    // world only (tests/bad/37_box2d_pile_move.yaml); a soft scenario is the same with either length_unit
    const std::string fast = quick + " --set solver.time_step=1e-5 --set piles.0.speed=250";
    const Result plain = run_crushbox(fast);
    const Result unit = run_crushbox(fast + " --set solver.length_unit=0.01");
    CAPTURE(plain.output);
    CHECK(plain.status == 0);
    CHECK(unit.status == 0);
    CHECK(has(unit, "solver.length_unit: solver.method is soft, which ignores this key"));
    CHECK_FALSE(has(plain, "Box2D's largest move per step"));
}

TEST_CASE("warnings: the resolved scenario (every key at its default) reads back without one")
{
    const std::string dir = fresh_dir("warn_resolved");
    const Result first = run_crushbox(quick);   // quick.yaml itself gives no warning: this is the YAML alone
    REQUIRE(first.status == 0);
    REQUIRE_FALSE(has(first, "warning"));
    const Result second = run_crushbox("check " + write_file(dir + "/resolved.yaml", first.output));
    CHECK(second.status == 0);
    CHECK_FALSE(has(second, "warning"));
}

TEST_CASE("warnings: a pile shorter than its drive, frames_at beyond the final depth, and --quiet silences them")
{
    const std::string dir = fresh_dir("warn_scene");
    const std::string file = write_file(dir + "/short.yaml",
                                        "container: {width: 0.12, height: 0.20}\n"
                                        "sample: {generate: {count: 600, radius: 0.002}}\n"
                                        "piles:\n"
                                        "  - {name: p, x: 0.06, width: 0.02, length: 0.03, depth: 0.04}\n"
                                        "output: {frames_at: [0.02, 0.05]}\n");
    const Result r = run_crushbox("check " + file);
    CHECK(r.status == 0);
    CAPTURE(r.output);
    // 0.04 m deep from 0.002 m above the ground: at least 0.042 m of pile
    CHECK(has(r, "short.yaml:4:45: piles.0.length: 0.03 m long, shorter than the pile is driven (0.04 m deep from 0.002 m"));
    CHECK(has(r, "a pile at least 0.042 m long"));
    CHECK(has(r, "short.yaml:5:21: output.frames_at.1: 0.05 m is deeper than any pile is driven (0.04 m)"));
    CHECK_FALSE(has(r, "frames_at.0"));

    // a polygon's length is its outline's height: 2 cm tall, driven 4 cm
    const Result polygon = run_crushbox("check " + file + " --set piles.0.length=0.6 --set piles.0.shape=polygon"
                                        " --set piles.0.width=0.03 --set piles.0.vertices=[[-0.01,0],[0.01,0],[0.01,0.02],[-0.01,0.02]]");
    CHECK(polygon.status == 0);
    CAPTURE(polygon.output);
    CHECK(has(polygon, "piles.0.vertices: the outline is 0.02 m tall, shorter than the pile is driven"));

    const Result quiet = run_crushbox("check " + file + " --quiet");
    CHECK(quiet.status == 0);
    CHECK_FALSE(has(quiet, "warning"));
}
