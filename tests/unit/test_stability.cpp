// exploration version
#include "contact_summary.hpp"
#include "engine.hpp"
#include "health.hpp"
#include "particles.hpp"
#include "pile_geometry.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using crushbox::Disc;
using crushbox::Engine;
using crushbox::EngineSettings;
using crushbox::Particles;
using crushbox::Wall;
using Vec = Eigen::Vector2d;

namespace {

constexpr double kPi = 3.14159265358979323846;

Disc disc_at(std::int64_t id, double x, double y, double radius, double vx = 0, double vy = 0)
{
    Disc d;
    d.id = id;
    d.x = x;
    d.y = y;
    d.radius = radius;
    d.vx = vx;
    d.vy = vy;
    return d;
}

struct Scene {
    std::unique_ptr<Engine> engine;
    Particles particles;
    crushbox::ContactSummary summary;
    int piles = 0;
    void add(const Disc& d, double friction)
    {
        engine->add_disc(d, friction);
        particles.add(d);
    }
    void step()
    {
        engine->step();
        engine->read_discs(particles);
        crushbox::summarize_contacts(engine->contacts(), particles, piles, summary);
    }
};

} // namespace

TEST_CASE("explore a")
{
    for (int cont = 0; cont < 2; ++cont)
        for (double x0 : {0.1791, 0.17785}) {
            EngineSettings s;
            s.gravity = Vec(0, 0);
            s.continuous = cont;
            Scene sc{crushbox::make_box2d_engine(s)};
            sc.piles = 1;
            const crushbox::PileOutline outline = crushbox::open_pile(0.03, 0.001, 0.1);
            const Vec at(0.2, 0.1);
            sc.engine->add_pile(0, outline, at, 0.7);
            const double v = (x0 == 0.1791 ? 0.0018 : 0.0019) / s.time_step;
            sc.add(disc_at(0, x0, 0.15, 3e-4, v, 0), 0.7);
            std::vector<crushbox::PlacedPile> placed{{"pile", &outline, at, crushbox::bounds(outline)}};
            crushbox::HealthLimits lim;
            for (int k = 1; k <= 8; ++k) {
                sc.step();
                std::string msg = "ok";
                try {
                    crushbox::check_health(k, sc.particles, sc.summary, placed, lim);
                } catch (const crushbox::HealthError& e) {
                    msg = e.what();
                }
                MESSAGE("cont " << cont << " x0 " << x0 << " step " << k << " x " << sc.particles.x[0] << " vx "
                                << sc.particles.vx[0] << " contacts " << sc.engine->contacts().size() << " " << msg);
            }
        }
}

TEST_CASE("explore b")
{
    const double R = 0.003;
    for (double rs : {R, R / 6, R / 36}) {
        EngineSettings s;
        Scene sc{crushbox::make_box2d_engine(s)};
        const double xc = 0.2;
        sc.engine->add_wall(Wall::bottom, Vec(0.1, -0.01), Vec(0.3, 0), 0.7, false);
        sc.engine->add_wall(Wall::left, Vec(xc - 2 * rs - 0.01, 0), Vec(xc - 2 * rs, 0.05), 0.7, false);
        sc.engine->add_wall(Wall::right, Vec(xc + 2 * rs, 0), Vec(xc + 2 * rs + 0.01, 0.05), 0.7, false);
        sc.add(disc_at(0, xc - rs, rs, rs), 0.7);
        sc.add(disc_at(1, xc + rs, rs, rs), 0.7);
        sc.add(disc_at(2, xc, rs + std::sqrt((R + rs) * (R + rs) - rs * rs), R), 0.7);
        double worst = 0;
        int worst_at = 0;
        for (int k = 1; k <= 2000; ++k) {
            sc.step();
            if (sc.summary.max_overlap_fraction > worst) worst = sc.summary.max_overlap_fraction, worst_at = k;
            if (k % 250 == 0)
                MESSAGE("rs " << rs << " step " << k << " overlap " << sc.summary.max_overlap_fraction << " heavy y "
                              << sc.particles.y[2]);
        }
        MESSAGE("rs " << rs << " worst " << worst << " at " << worst_at);
    }
}
