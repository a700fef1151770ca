// src/physics/load_window.hpp: box2d's breakage load averaged over a window of contact times,
// against the closed forms of the exponential average F_avg(k) = a F_avg(k-1) + (1 - a) F(k), a = exp(-dt / T).
#include "physics/load_window.hpp"

#include <doctest/doctest.h>

#include <cmath>

using crushbox::BodyKind;
using crushbox::BodyRef;
using crushbox::Face;
using crushbox::LoadWindow;
using crushbox::load_window_seconds;

namespace {

constexpr double k_pi = 3.14159265358979323846;
const BodyRef disc_1{BodyKind::disc, 1, Face::tip};
const BodyRef disc_2{BodyKind::disc, 2, Face::tip};
const BodyRef pile_tip{BodyKind::pile, 0, Face::tip};

} // namespace

TEST_CASE("load window: a steady force F reaches F (1 - exp(-t / T)) after t, exactly at every step")
{
    const double dt = 1e-6, T = 8e-5, F = 500;   // s, s, N
    LoadWindow w;
    double avg = 0;
    for (int k = 1; k <= 400; ++k) {
        w.advance();
        avg = w.average(disc_1, disc_2, F, dt, T);
        if (k == 1) CHECK(avg == doctest::Approx(F * (1 - std::exp(-dt / T))).epsilon(1e-14));
    }
    // 400 steps of 1e-6 s: t = 5 T; sum of a geometric series = F (1 - a^n)
    CHECK(avg == doctest::Approx(F * (1 - std::exp(-400 * dt / T))).epsilon(1e-12));
}

TEST_CASE("load window: an impulse J in one step peaks at J / T as dt -> 0, where the one-step force J / dt grows without limit")
{
    const double J = 0.02, T = 8e-5;   // N s, s
    double previous_gap = 1;
    for (double dt : {8e-6, 4e-6, 2e-6, 1e-6, 5e-7}) {
        LoadWindow w;
        w.advance();
        const double peak = w.average(disc_1, pile_tip, J / dt, dt, T);   // one step's force J / dt
        // (1 - exp(-dt / T)) J / dt -> J / T, from below, the gap about dt / (2 T)
        const double gap = 1 - peak / (J / T);
        CAPTURE(dt);
        CHECK(gap > 0);
        CHECK(gap == doctest::Approx(dt / (2 * T)).epsilon(0.05));
        CHECK(gap < previous_gap);
        previous_gap = gap;
        // unloaded afterwards, it decays as exp(-t / T): after 10 steps
        for (int k = 0; k < 10; ++k) w.advance();
        const double later = w.average(disc_1, pile_tip, 0.0, dt, T);
        CHECK(later == doctest::Approx(peak * std::exp(-10 * dt / T)).epsilon(1e-12));
    }
}

TEST_CASE("load window: one entry per pair whatever the order, read once per step, recent only within its window")
{
    const double dt = 1e-5, T = 4e-5;   // the window is 4 steps
    LoadWindow w;
    w.advance();
    const double first = w.average(disc_1, disc_2, 100, dt, T);
    CHECK(w.average(disc_2, disc_1, 100, dt, T) == first);   // the same step, the other order: not averaged twice
    CHECK(w.size() == 1);
    CHECK(w.recent(disc_2, disc_1) == first);
    // not loaded for 3 steps: still recent, decayed; after 5 (beyond T = 4 steps), not recent
    for (int k = 0; k < 3; ++k) w.advance();
    CHECK(w.recent(disc_1, disc_2) == doctest::Approx(first * std::exp(-3 * dt / T)).epsilon(1e-12));
    for (int k = 0; k < 2; ++k) w.advance();
    CHECK(w.recent(disc_1, disc_2) == 0);
    CHECK(w.recent(disc_1, pile_tip) == 0);   // never loaded
    // forgotten once negligible
    w.prune(first * std::exp(-5 * dt / T) * 1.01);
    CHECK(w.size() == 0);
}

TEST_CASE("load window: records carry the averages to a new window, which goes on bit for bit")
{
    const double dt = 2e-6, T = 5e-5;
    LoadWindow a;
    for (int k = 0; k < 30; ++k) {
        a.advance();
        a.average(disc_1, disc_2, 10.0 + k, dt, T);
        if (k % 3 == 0) a.average(disc_2, pile_tip, 3.0 * k, dt, T);
    }
    LoadWindow b;
    b.set_records(a.records());
    CHECK(b.records().size() == 2);
    for (int k = 0; k < 5; ++k) {
        a.advance(), b.advance();
        CHECK(a.average(disc_1, disc_2, 7.0, dt, T) == b.average(disc_1, disc_2, 7.0, dt, T));
        CHECK(a.recent(disc_2, pile_tip) == b.recent(disc_2, pile_tip));
    }
}

TEST_CASE("load window: a window of one contact time is pi sqrt(m_eff / kn), a wall or pile being immovable")
{
    // two 3 mm discs of 2,500 kg/m^3, 1 m thick, each 1e8 N/m: kn = 5e7 N/m in series, m_eff = m / 2
    const double m = 2500 * k_pi * 0.003 * 0.003;   // kg
    CHECK(load_window_seconds(1.0, m, m, 5e7) == doctest::Approx(k_pi * std::sqrt(0.5 * m / 5e7)).epsilon(1e-14));
    CHECK(load_window_seconds(2.0, m, 0.0, 5e7) == doctest::Approx(2 * k_pi * std::sqrt(m / 5e7)).epsilon(1e-14));
}
