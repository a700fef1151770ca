// The run's state across a checkpoint (src/run/run_state.cpp with src/run/checkpoint.cpp): every
// field that a run carries from one step to the next, given a value of its own, comes back the same
// after capture -> write -> read -> restore. A field the capture, the file or the restore forgot
// fails here, even where the resume tests cannot see it (a value the run overwrites in most steps,
// such as the largest contact force that compaction tests).
#include <doctest/doctest.h>

#include <fstream>

#include "box2d/engines.hpp"
#include "run/checkpoint.hpp"
#include "run/pile_drive.hpp"
#include "run/preparation.hpp"
#include "run/physics_parameters.hpp"
#include "run/run.hpp"
#include "run/run_context.hpp"
#include "run/run_state.hpp"
#include "test_support.hpp"

using namespace crushbox;
using test_support::disc_at;

namespace {

// a soft run's context with three discs, one shear spring, a driven pile and a value in every
// field; the three output files exist with sizes of their own
void fill(RunContext& ctx, const std::string& dir)
{
    ctx.out_dir = dir;
    std::ofstream(dir + "/series.csv") << std::string(101, 's');
    std::ofstream(dir + "/crush_events.csv") << std::string(23, 'c');
    std::ofstream(dir + "/preparation.csv") << std::string(57, 'p');
    for (int i = 0; i < 3; ++i) {
        Disc d = disc_at(10 + i, 0.1 + 0.0061 * i, 0.003, 0.003, 1e-3 / 3 * i, -2e-3 * i);
        d.omega = 0.7 * i - 0.1;
        d.generation = i;
        ctx.particles.add(d);
    }
    ctx.particles.next_id = 77;
    ctx.step = 12000;
    ctx.time_s = 12000 * 2.5e-6 + 1e-17;
    ctx.crushes = 4;
    ctx.fines_kg = 1.0 / 7;
    ctx.frames_written = 3;
    ctx.diagnostics.max_overlap_fraction = 0.0123;
    ctx.diagnostics.max_deep_overlaps = 17;
    ctx.diagnostics.window_walls_N = 11.5;
    ctx.diagnostics.window_load_N = 12.25;
    ctx.diagnostics.balance_error_sum = 0.3;
    ctx.diagnostics.balance_error_max = 0.125;
    ctx.diagnostics.balance_rows = 9;
    ctx.profile = StageProfile{1.5, 0.25, 0.125, 0.0625, 8765};
    PileResult done;
    done.name = "first";
    done.final_forces = PileForces{100.5, 20.25, 3.125};
    done.depth_m = 0.45;
    done.tip_elevation_m = 0.31;
    done.steps = 45000;
    done.particles_start = 6500;
    done.particles_end = 6700;
    done.crushed = 40;
    done.max_generation = 2;
    done.generation_counts = {6400, 250, 50};
    done.ground_heave_m = 0.004;
    ctx.results = {done};
    ctx.contacts.max_contact_N = 4321.5;
    ctx.contacts.wall_N[int(Wall::top)] = 87.25;
    for (const PileSpec& p : ctx.scenario.piles) ctx.outlines.push_back(make_outline(p));
    ctx.engine = make_engine(engine_settings(ctx.scenario, 2.5e-6));
    for (std::size_t i = 0; i < ctx.particles.size(); ++i) ctx.engine->add_disc(ctx.particles.get(i), disc_material(ctx.scenario));
    ctx.engine->set_shear_springs({ShearSpring{BodyRef{BodyKind::disc, 10, Face::tip}, BodyRef{BodyKind::disc, 11, Face::tip}, 0, -0.375}});
}

PreparationState preparation_state()
{
    PreparationState p;
    p.stage = PrepStage::done;
    p.next_row_s = 0.51;
    p.settle_end_s = 3.25;
    p.judge_from_s = 0.125;
    p.target_N = 8482.3;
    p.top_wall_face_m = 0.3625;
    p.frictionless = false;
    return p;
}

DriveState drive_state()
{
    DriveState d;
    d.pile = 1;
    d.surface = 0.3;
    d.side_before = 0.2995;
    d.tip_start = 0.302;
    d.tip_final = 0.31;
    d.tip = 0.305;
    d.next_row = 0.0021;
    d.next_frame = 1;
    d.row.sum = PileForces{5.5, 6.25, 7.125};
    d.row.steps = 13;
    d.recent = {{0.001, PileForces{1.5, 2.5, 3.5}}, {0.002, PileForces{4.5, 5.5, 6.5}}};
    d.crushes_before = 40;
    d.steps_before = 45000;
    d.particles_start = 6700;
    return d;
}

void check_same(const PileForces& a, const PileForces& b)
{
    CHECK(a.tip_N == b.tip_N);
    CHECK(a.outer_shaft_N == b.outer_shaft_N);
    CHECK(a.inner_shaft_N == b.inner_shaft_N);
}

} // namespace

TEST_CASE("run state: every field a run carries comes back after capture, checkpoint file and restore")
{
    Scenario s;
    s.solver.method = Method::soft;
    s.piles = {PileSpec{}, PileSpec{}};
    s.piles[0].name = "first";
    s.piles[1].name = "second";
    s.piles[1].x = 0.29;
    test_support::TempDir dir;
    RunContext ctx(s);
    fill(ctx, dir.path.string());
    const PreparationState prep = preparation_state();
    const DriveState drive = drive_state();

    const Checkpoint captured = capture_run_state(ctx, prep, drive, 4242);
    write_checkpoint(dir.path.string(), captured);
    const Checkpoint c = read_checkpoint(dir.path.string());
    RunContext back(s);
    back.out_dir = ctx.out_dir;
    back.outlines = ctx.outlines;
    restore_run_state(back, c);

    CHECK(c.scenario_fingerprint == 4242);
    CHECK(c.series_bytes == 101);
    CHECK(c.crush_bytes == 23);
    CHECK(c.preparation_bytes == 57);
    CHECK(back.step == ctx.step);
    CHECK(back.time_s == ctx.time_s);
    CHECK(back.crushes == ctx.crushes);
    CHECK(back.fines_kg == ctx.fines_kg);
    CHECK(back.frames_written == ctx.frames_written);
    CHECK(back.wall_s() >= c.wall_s);   // the clock goes on from the run's wall time
    const RunDiagnostics &g = back.diagnostics, &h = ctx.diagnostics;
    CHECK(g.max_overlap_fraction == h.max_overlap_fraction);
    CHECK(g.max_deep_overlaps == h.max_deep_overlaps);
    CHECK(g.window_walls_N == h.window_walls_N);
    CHECK(g.window_load_N == h.window_load_N);
    CHECK(g.balance_error_sum == h.balance_error_sum);
    CHECK(g.balance_error_max == h.balance_error_max);
    CHECK(g.balance_rows == h.balance_rows);
    CHECK(back.profile.solve_s == ctx.profile.solve_s);
    CHECK(back.profile.gather_s == ctx.profile.gather_s);
    CHECK(back.profile.break_s == ctx.profile.break_s);
    CHECK(back.profile.rebuild_s >= ctx.profile.rebuild_s);   // plus the restore's own rebuild
    CHECK(back.profile.threaded_steps == ctx.profile.threaded_steps);
    CHECK(back.contacts.max_contact_N == ctx.contacts.max_contact_N);
    CHECK(back.contacts.wall_N[int(Wall::top)] == ctx.contacts.wall_N[int(Wall::top)]);

    REQUIRE(back.results.size() == 1);
    const PileResult &r = back.results[0], &q = ctx.results[0];
    CHECK(r.name == q.name);
    check_same(r.final_forces, q.final_forces);
    CHECK(r.depth_m == q.depth_m);
    CHECK(r.tip_elevation_m == q.tip_elevation_m);
    CHECK(r.steps == q.steps);
    CHECK(r.particles_start == q.particles_start);
    CHECK(r.particles_end == q.particles_end);
    CHECK(r.crushed == q.crushed);
    CHECK(r.max_generation == q.max_generation);
    CHECK(r.generation_counts == q.generation_counts);
    CHECK(r.ground_heave_m == q.ground_heave_m);

    const PreparationState& p = c.preparation;
    CHECK(p.stage == prep.stage);
    CHECK(p.next_row_s == prep.next_row_s);
    CHECK(p.settle_end_s == prep.settle_end_s);
    CHECK(p.judge_from_s == prep.judge_from_s);
    CHECK(p.target_N == prep.target_N);
    CHECK(p.top_wall_face_m == prep.top_wall_face_m);
    CHECK(p.frictionless == prep.frictionless);

    const DriveState& d = c.drive;
    CHECK(d.pile == drive.pile);
    CHECK(d.surface == drive.surface);
    CHECK(d.side_before == drive.side_before);
    CHECK(d.tip_start == drive.tip_start);
    CHECK(d.tip_final == drive.tip_final);
    CHECK(d.tip == drive.tip);
    CHECK(d.next_row == drive.next_row);
    CHECK(d.next_frame == drive.next_frame);
    check_same(d.row.sum, drive.row.sum);
    CHECK(d.row.steps == drive.row.steps);
    REQUIRE(d.recent.size() == drive.recent.size());
    for (std::size_t i = 0; i < d.recent.size(); ++i) {
        CHECK(d.recent[i].first == drive.recent[i].first);
        check_same(d.recent[i].second, drive.recent[i].second);
    }
    CHECK(d.crushes_before == drive.crushes_before);
    CHECK(d.steps_before == drive.steps_before);
    CHECK(d.particles_start == drive.particles_start);

    // the discs in slot order, every number the same, and the rebuilt engine holds them, with the
    // first pile where it stopped and the second where it is, and the spring
    REQUIRE(back.particles.size() == 3);
    CHECK(back.particles.next_id == 77);
    for (std::size_t i = 0; i < 3; ++i) {
        CAPTURE(i);
        const Disc a = back.particles.get(i), b = ctx.particles.get(i);
        CHECK(a.id == b.id);
        CHECK(a.x == b.x);
        CHECK(a.y == b.y);
        CHECK(a.radius == b.radius);
        CHECK(a.vx == b.vx);
        CHECK(a.vy == b.vy);
        CHECK(a.omega == b.omega);
        CHECK(a.generation == b.generation);
    }
    Particles in_engine = back.particles;
    back.engine->read_discs(in_engine);
    CHECK(in_engine.omega == ctx.particles.omega);
    CHECK(in_engine.vx == ctx.particles.vx);
    REQUIRE(back.placed.size() == 2);
    const std::vector<ShearSpring> springs = back.engine->shear_springs();
    REQUIRE(springs.size() == 1);
    CHECK(springs[0].a.index == 10);
    CHECK(springs[0].b.index == 11);
    CHECK(springs[0].shear_N == -0.375);
}
