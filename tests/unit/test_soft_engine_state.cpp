// The soft engine's state across threads and rebuilds (src/physics/soft_engine.cpp
// on src/physics/soft_solver.*): on a packed bed that crushes, where the order of a disc's sum
// shows in its last bits, two threads change no bit, and an engine rebuilt from a step's discs and
// shear springs goes on as the one that kept going.
#include <doctest/doctest.h>

#include <cmath>
#include <memory>

#include "box2d/engines.hpp"
#include "physics/breakage_geometry.hpp"
#include "physics/contact_summary.hpp"
#include "soft_engine_support.hpp"
#include "test_support.hpp"

using namespace crushbox;
using namespace crushbox::soft_test;
using test_support::disc_at;

namespace {

// A packed bed: rows x cols paper discs on a hexagonal lattice whose neighbours overlap by
// `overlap` (m), between a floor and two side walls, each disc with a small velocity of its own.
// Inside the bed every disc has six loaded contacts from the first step on.
struct PackedBed {
    std::vector<Disc> discs;
    std::int64_t next_id = 0;
};

PackedBed packed_bed(int cols, int rows, double overlap)
{
    PackedBed bed;
    const double pitch = 2 * kRadius - overlap, rise = pitch * std::sqrt(3.0) / 2;
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < cols; ++i) {
            const std::int64_t k = bed.next_id++;
            bed.discs.push_back(disc_at(k, kRadius + i * pitch + (j % 2) * 0.5 * pitch, kRadius - overlap / 2 + j * rise, kRadius,
                                        1e-3 * double(k * 7919 % 13 - 6), 1e-3 * double(k * 104729 % 11 - 5)));
            bed.discs.back().omega = 0.1 * double(k % 5 - 2);
        }
    return bed;
}

void add_box(Engine& e, double width)
{
    e.add_wall(Wall::bottom, Vec(-0.02, -0.02), Vec(width + 0.02, 0), wall_material(), false);
    e.add_wall(Wall::left, Vec(-0.02, 0), Vec(0, 0.5), wall_material(), false);
    e.add_wall(Wall::right, Vec(width, 0), Vec(width + 0.02, 0.5), wall_material(), false);
}

// every disc's position, velocity and spin, and every shear spring, equal to the bit
bool same_state(const Engine& a, const Engine& b, const std::vector<Disc>& discs)
{
    const Particles p = read(a, discs), q = read(b, discs);
    for (std::size_t i = 0; i < p.size(); ++i)
        if (p.x[i] != q.x[i] || p.y[i] != q.y[i] || p.vx[i] != q.vx[i] || p.vy[i] != q.vy[i] || p.omega[i] != q.omega[i]) return false;
    const std::vector<ShearSpring> s = a.shear_springs(), t = b.shear_springs();
    if (s.size() != t.size()) return false;
    for (std::size_t i = 0; i < s.size(); ++i)
        if (s[i].a.index != t[i].a.index || s[i].b.kind != t[i].b.kind || s[i].b.index != t[i].b.index ||
            s[i].feature != t[i].feature || s[i].shear_N != t[i].shear_N)
            return false;
    return true;
}

// discs with at least three loaded contacts after the engine's last step
int discs_with_three_contacts(const Engine& e, const std::vector<Disc>& discs)
{
    ContactSummary summary;
    e.summarize(read(e, discs), 0, summary);
    int n = 0;
    for (const LoadState& l : summary.load) n += l.coordination >= 3;
    return n;
}

// the breakage pass's part in the engine: every `every`-th disc replaced by its eight Apollonian
// fragments (breakage_geometry.hpp, all kept), as it moves; `discs` follows
void crush_every(Engine& e, std::vector<Disc>& discs, std::int64_t& next_id, std::size_t every)
{
    const Particles p = read(e, discs);
    std::vector<Disc> kept;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (i % every != every / 2) {
            kept.push_back(p.get(i));
            continue;
        }
        e.remove_disc(p.id_of(i));
        const Vec centre(p.x[i], p.y[i]);
        for (const Fragment& f : brazilian_fragments(centre, p.radius[i], Vec(0, 1), Orientation::split, 0).kept) {
            const Vec v = fragment_velocity(Vec(p.vx[i], p.vy[i]), p.omega[i], f.centre - centre);
            Disc d = disc_at(next_id++, f.centre.x(), f.centre.y(), f.radius, v.x(), v.y());
            d.omega = p.omega[i];
            e.add_disc(d, disc_material());
            kept.push_back(d);
        }
    }
    discs = kept;
}

} // namespace

TEST_CASE("soft: threads do not change a single bit on a packed bed that crushes (the threaded path taken every step)")
{
    // 1,200 discs (40 x 30, neighbours 1 um into each other), 300 steps, 12 discs crushed into
    // fragments at step 100 and 12 more at step 200; threads from 1 candidate pair (every step)
    const PackedBed bed = packed_bed(40, 30, 1e-6);
    const double width = 41 * 2 * kRadius;
    struct Run {
        std::unique_ptr<Engine> engine;
        std::vector<Disc> discs;
        int threaded_steps = 0;
    };
    auto run = [&](int threads) {
        Run r{make_soft_engine(soft_threaded(kSafeStep, 0.7, threads, 1)), bed.discs, 0};
        add_box(*r.engine, width);
        for (const Disc& d : r.discs) r.engine->add_disc(d, disc_material());
        std::int64_t next_id = bed.next_id;
        for (int i = 1; i <= 300; ++i) {
            r.engine->step();
            r.threaded_steps += r.engine->last_step_threaded();
            if (i == 100) crush_every(*r.engine, r.discs, next_id, 100);
            if (i == 200) crush_every(*r.engine, r.discs, next_id, 107);
        }
        return r;
    };
    const Run one = run(1), two = run(2);
    CHECK(one.threaded_steps == 0);
    CHECK(two.threaded_steps == 300);   // the two-thread run did take the threaded path
    REQUIRE(one.discs.size() == two.discs.size());
    CHECK(one.discs.size() == 1200 + 24 * 7);
    // a scene where the order of a disc's sum shows: most discs with three or more loaded contacts
    CHECK(discs_with_three_contacts(*one.engine, one.discs) > 900);
    CHECK(same_state(*one.engine, *two.engine, one.discs));
}

TEST_CASE("soft: an engine rebuilt from a step's discs and springs takes the next 300 steps bit for bit as the one that kept going")
{
    // what a run does at every checkpoint step (run_state.cpp): the packed bed of the test above,
    // 200 steps, crushed at step 100; then a fresh engine from the discs (slot order reversed) and
    // the springs, and both go on for 300 steps with another crush at step 350
    const PackedBed bed = packed_bed(40, 30, 1e-6);
    const double width = 41 * 2 * kRadius;
    auto kept = make_soft_engine(soft(kSafeStep, 0.7));
    add_box(*kept, width);
    std::vector<Disc> discs = bed.discs;
    for (const Disc& d : discs) kept->add_disc(d, disc_material());
    std::int64_t next_id = bed.next_id;
    for (int i = 1; i <= 200; ++i) {
        kept->step();
        if (i == 100) crush_every(*kept, discs, next_id, 100);
    }
    const std::vector<ShearSpring> springs = kept->shear_springs();
    CHECK(springs.size() > 2000);   // the frictional state that a rebuild must carry

    auto rebuilt = make_soft_engine(soft(kSafeStep, 0.7));
    add_box(*rebuilt, width);
    const Particles now = read(*kept, discs);
    for (std::size_t i = now.size(); i-- > 0;) rebuilt->add_disc(now.get(i), disc_material());
    rebuilt->set_shear_springs(springs);
    CHECK(same_state(*kept, *rebuilt, discs));
    std::vector<Disc> discs_b = discs;
    std::int64_t next_b = next_id;
    bool same = true;
    for (int i = 201; i <= 500; ++i) {
        kept->step();
        rebuilt->step();
        if (i == 350) {
            crush_every(*kept, discs, next_id, 100);
            crush_every(*rebuilt, discs_b, next_b, 100);
        }
        same = same && same_state(*kept, *rebuilt, discs);
    }
    CHECK(same);

    // and without the springs it is another run: the test can see a dropped field
    auto forgetful = make_soft_engine(soft(kSafeStep, 0.7));
    add_box(*forgetful, width);
    const Particles later = read(*kept, discs);
    for (std::size_t i = 0; i < later.size(); ++i) forgetful->add_disc(later.get(i), disc_material());
    kept->step();
    forgetful->step();
    CHECK_FALSE(same_state(*kept, *forgetful, discs));
}

