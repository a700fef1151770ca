#pragma once
// What the soft engine's unit tests share: the paper's disc and wall, the engine settings, and
// reading the discs back by id (test_soft_engine.cpp, test_soft_engine_state.cpp).
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "model/particles.hpp"
#include "physics/engine.hpp"

namespace crushbox::soft_test {

using Vec = Eigen::Vector2d;

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kRadius = 0.003;                          // m, a paper disc
inline constexpr double kMass = 2500 * kPi * kRadius * kRadius;   // kg per m of thickness: 0.0707
inline constexpr double kDiscK = 1e8;                             // N/m, the paper's disc stiffness
inline constexpr double kWallK = 1e9;                             // N/m, the paper's wall stiffness
inline constexpr double kDiscDisc = kDiscK / 2;                   // series: 5e7 N/m
inline constexpr double kDiscWall = kDiscK * kWallK / (kDiscK + kWallK);   // series: 9.09e7 N/m

inline EngineSettings soft(double dt, double damping, double gravity = -9.81)
{
    EngineSettings s;
    s.method = Method::soft;
    s.time_step = dt;
    s.damping = damping;
    s.gravity = Vec(0, gravity);
    return s;
}

// the same with `threads`, used from `threads_from` candidate pairs on
inline EngineSettings soft_threaded(double dt, double damping, int threads, std::size_t threads_from)
{
    EngineSettings s = soft(dt, damping);
    s.threads = threads;
    s.threads_from = threads_from;
    return s;
}

inline ContactMaterial disc_material(double mu = 0.7) { return ContactMaterial(mu, kDiscK, kDiscK); }
inline ContactMaterial wall_material(double mu = 0.7) { return ContactMaterial(mu, kWallK, kWallK); }

inline void add_floor(Engine& e, double mu = 0.7) { e.add_wall(Wall::bottom, Vec(-0.5, -0.02), Vec(0.5, 0), wall_material(mu), false); }

inline Particles read(const Engine& e, const std::vector<Disc>& discs)
{
    Particles p;
    for (const Disc& d : discs) p.add(d);
    e.read_discs(p);
    return p;
}

// two runs' discs the same, bit for bit: places, velocities and spins
inline void check_same_discs(const Particles& a, const Particles& b)
{
    REQUIRE(a.size() == b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        CAPTURE(i);
        CHECK(a.x[i] == b.x[i]);
        CHECK(a.y[i] == b.y[i]);
        CHECK(a.vx[i] == b.vx[i]);
        CHECK(a.vy[i] == b.vy[i]);
        CHECK(a.omega[i] == b.omega[i]);
    }
}

// 0.2 x sqrt(m / k) for a paper disc on a paper wall, shear included (critical_time_step.hpp)
inline const double kSafeStep = 0.2 * std::sqrt(kMass / (2 * kDiscWall));

} // namespace crushbox::soft_test
