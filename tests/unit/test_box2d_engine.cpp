// The Box2D engine adapter (third_party_adapters/box2d/box2d_engine.cpp) against closed-form
// mechanics: free fall, a disc and a column of discs resting on the floor, a settled bed,
// unit scaling, friction, removal and kinematic piles.
#include "box2d/engines.hpp"
#include "model/particles.hpp"
#include "model/pile_geometry.hpp"
#include "physics/engine.hpp"
#include "test_support.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <random>
#include <vector>

using crushbox::BodyKind;
using crushbox::BodyRef;
using crushbox::ContactForce;
using crushbox::Disc;
using crushbox::Engine;
using crushbox::EngineSettings;
using crushbox::Face;
using crushbox::Particles;
using crushbox::Wall;
using Vec = Eigen::Vector2d;

using test_support::disc_at;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kFloatEps = std::numeric_limits<float>::epsilon();   // Box2D stores float
constexpr double kRadius = 0.003;            // m, the paper's disc
constexpr double kFriction = 0.5;            // Coulomb coefficient of every body
constexpr double kWallThickness = 0.01;      // m
constexpr double kFloorHalfWidth = 0.1;      // m, floor from -0.1 to 0.1, top face at y = 0


// weight per thickness of a disc, N: m g with m = areal_density pi r^2
double weight(const EngineSettings& s, double radius)
{
    return s.areal_density * kPi * radius * radius * s.gravity.norm();
}

// a floor whose top face is y = 0, `half_width` either side of x = 0 (m)
void add_floor(Engine& engine, double half_width = kFloorHalfWidth, double friction = kFriction)
{
    engine.add_wall(Wall::bottom, Vec(-half_width, -kWallThickness), Vec(half_width, 0), friction, false);
}

bool same(const BodyRef& x, const BodyRef& y)
{
    return x.kind == y.kind && x.index == y.index && (x.kind != BodyKind::pile || x.face == y.face);
}

BodyRef disc_ref(std::int64_t id) { return BodyRef{BodyKind::disc, id, Face::tip}; }
BodyRef wall_ref(Wall w) { return BodyRef{BodyKind::wall, std::int64_t(w), Face::tip}; }

// the touching contact between x and y in either order; nullptr if none
const ContactForce* find_contact(const std::vector<ContactForce>& contacts, BodyRef x, BodyRef y)
{
    for (const ContactForce& c : contacts)
        if ((same(c.a, x) && same(c.b, y)) || (same(c.a, y) && same(c.b, x))) return &c;
    return nullptr;
}

// the force of a contact on body `on` (N), which must be one of its sides
Vec force_on(const ContactForce& c, BodyRef on)
{
    return same(c.b, on) ? c.force_on_b() : Vec(-c.force_on_b());
}

bool touches(const ContactForce& c, BodyRef x) { return same(c.a, x) || same(c.b, x); }

// sum of the forces that contacts with walls put on the walls, N
Vec force_on_walls(const std::vector<ContactForce>& contacts)
{
    Vec sum(0, 0);
    for (const ContactForce& c : contacts) {
        if (c.a.kind == BodyKind::wall) sum += force_on(c, c.a);
        if (c.b.kind == BodyKind::wall) sum += force_on(c, c.b);
    }
    return sum;
}

void run(Engine& engine, int steps)
{
    for (int i = 0; i < steps; ++i) engine.step();
}

Particles particles_of(const std::vector<Disc>& discs)
{
    Particles p;
    for (const Disc& d : discs) p.add(d);
    return p;
}

// a column of n equal discs standing on the floor at x = 0, disc k (id k) touching k - 1
std::vector<Disc> column(int n, double radius)
{
    std::vector<Disc> discs;
    for (int k = 0; k < n; ++k) discs.push_back(disc_at(k, 0, radius + 2 * radius * k, radius));
    return discs;
}

// normal forces of a settled column (N): [0] floor-disc 0, [k] disc k-1 - disc k
std::vector<double> settled_column_loads(const EngineSettings& s, int n, double radius, int settle_steps)
{
    auto engine = crushbox::make_box2d_engine(s);
    add_floor(*engine, 100 * radius);
    for (const Disc& d : column(n, radius)) engine->add_disc(d, kFriction);
    run(*engine, settle_steps);
    std::vector<double> loads;
    for (int k = 0; k < n; ++k) {
        const BodyRef below = k == 0 ? wall_ref(Wall::bottom) : disc_ref(k - 1);
        const ContactForce* c = find_contact(engine->contacts(), below, disc_ref(k));
        REQUIRE(c);
        loads.push_back(c->normal_N);
    }
    return loads;
}

} // namespace

TEST_CASE("engine: free fall follows the semi-implicit Euler closed form, and x0 + v0 t + g t^2/2 to O(dt)")
{
    EngineSettings s;
    s.time_step = 1e-3;   // s: 100 steps; 1 mm per step at most, under Box2D's 2 units per step
    const int n = 100;
    const double h = s.time_step, t = n * h, g = s.gravity.y();   // s, s, m/s^2
    const double x0 = 0.01, y0 = 0.05, vx0 = 0.5, vy0 = 1.0;        // m, m/s
    auto engine = crushbox::make_box2d_engine(s);
    const Disc d = disc_at(0, x0, y0, kRadius, vx0, vy0);
    engine->add_disc(d, kFriction);
    run(*engine, n);
    Particles p = particles_of({d});
    engine->read_discs(p);

    // Box2D 2.4.1 (b2Island::Solve) integrates v_{k+1} = v_k + h g, then x_{k+1} = x_k + h v_{k+1},
    // so v_N = v0 + g N h and x_N = x0 + v0 N h + g h^2 sum_{k=1..N} k = x0 + v0 N h + g h^2 N(N+1)/2
    const double vy_discrete = vy0 + g * n * h;                                   // m/s
    const double y_discrete = y0 + vy0 * n * h + g * h * h * n * (n + 1) / 2.0;   // m
    const double x_discrete = x0 + vx0 * n * h;                                   // m
    // continuous: y(t) = y0 + v0 t + g t^2/2; y_N - y(t) = g h^2 N/2 = g h t/2 (first order in dt)
    const double y_continuous = y0 + vy0 * t + 0.5 * g * t * t;   // m
    const double euler_offset = 0.5 * g * h * t;                  // m, -0.49 mm here

    // float round-off bound (in engine units of 1 mm): each of the N position updates rounds to
    // half an ulp of |y| <= 102 mm (the top of the arc, y0 + v0^2 / 2g), and each velocity update to half an ulp of |v| <= 1.2e3 mm/s,
    // which then integrates over the remaining steps: N eps |y| / 2 + h N^2 eps |v| / 2
    // = 6.1e-4 + 7.2e-4 mm, about 1.3e-6 m; the O(dt) term (4.9e-4 m) is 370 times larger
    const double y_max = 0.102, v_max = 1.2;   // m, m/s: bounds on |y| and |v| along the path
    const double position_tol = kFloatEps * (n * y_max + h * n * n * v_max) / 2;   // m
    const double velocity_tol = kFloatEps * n * v_max;                             // m/s

    INFO("y - discrete closed form = " << p.y[0] - y_discrete << " m (tolerance " << position_tol << ")");
    INFO("y - continuous closed form = " << p.y[0] - y_continuous << " m (g h t / 2 = " << euler_offset << ")");
    CHECK(std::abs(p.y[0] - y_discrete) <= position_tol);
    CHECK(std::abs(p.x[0] - x_discrete) <= position_tol);
    CHECK(std::abs(p.vy[0] - vy_discrete) <= velocity_tol);
    CHECK(std::abs(p.vx[0] - vx0) <= velocity_tol);
    // against the continuous formula: off by exactly the first-order Euler term, and no more than it
    CHECK(std::abs(p.y[0] - y_continuous) <= std::abs(euler_offset) + position_tol);
    CHECK(std::abs(p.y[0] - y_continuous - euler_offset) <= position_tol);
    // the velocity of constant acceleration is exact in both: v = v0 + g t
    CHECK(std::abs(p.vy[0] - (vy0 + g * t)) <= velocity_tol);
}

TEST_CASE("engine: a disc resting on the floor carries m g")
{
    EngineSettings s;
    auto engine = crushbox::make_box2d_engine(s);
    add_floor(*engine);
    engine->add_disc(disc_at(0, 0, kRadius, kRadius), kFriction);
    run(*engine, 1000);   // 0.1 s

    const ContactForce* c = find_contact(engine->contacts(), wall_ref(Wall::bottom), disc_ref(0));
    REQUIRE(c);
    // statics: N = m g, m = areal_density pi r^2 (per thickness); the floor is pushed straight down
    const double mg = weight(s, kRadius);   // N
    const Vec on_floor = force_on(*c, wall_ref(Wall::bottom));
    INFO("floor normal force / m g - 1 = " << c->normal_N / mg - 1);
    CHECK(c->normal_N == doctest::Approx(mg).epsilon(0.005));
    CHECK(on_floor.y() == doctest::Approx(-mg).epsilon(0.005));
    CHECK(std::abs(on_floor.x()) <= 1e-6 * mg);
    CHECK(engine->contacts().size() == 1);
}

TEST_CASE("engine: each contact of a column of 10 discs carries the weight of the discs above it")
{
    EngineSettings s;
    const int n = 10;
    // statics of a column: contact k (k = 0 the floor) carries (n - k) m g
    const std::vector<double> loads = settled_column_loads(s, n, kRadius, 5000);   // 0.5 s
    const double mg = weight(s, kRadius);
    for (int k = 0; k < n; ++k) {
        INFO("contact " << k << ": load / ((n - k) m g) - 1 = " << loads[k] / ((n - k) * mg) - 1);
        CHECK(loads[k] == doctest::Approx((n - k) * mg).epsilon(0.01));
    }
}

TEST_CASE("engine: the walls of a settled bed of 500 discs carry its weight")
{
    EngineSettings s;
    const int columns = 20, rows = 25;
    const double pitch = 0.007;                      // m, lattice spacing; discs of 2.7-3.3 mm radius
    const double half_width = 0.5 * columns * pitch; // m, inner half width of the container
    const double wall_height = 0.3;                  // m
    auto engine = crushbox::make_box2d_engine(s);
    add_floor(*engine, half_width + kWallThickness);
    engine->add_wall(Wall::left, Vec(-half_width - kWallThickness, 0), Vec(-half_width, wall_height), kFriction, false);
    engine->add_wall(Wall::right, Vec(half_width, 0), Vec(half_width + kWallThickness, wall_height), kFriction, false);

    // a jittered lattice, reproducible (mt19937 is specified exactly; its raw output is used)
    std::mt19937 random(12345);
    auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * (random() / 4294967296.0); };
    std::vector<Disc> discs;
    double total_weight = 0;   // N
    for (int row = 0; row < rows; ++row) {
        for (int col = 0; col < columns; ++col) {
            const double r = uniform(0.0027, 0.0033);
            const double x = -half_width + (col + 0.5) * pitch + uniform(-0.0003, 0.0003);
            const double y = (row + 0.5) * pitch + uniform(0.0, 0.0003);
            discs.push_back(disc_at(std::int64_t(discs.size()), x, y, r));
            total_weight += weight(s, r);
        }
    }
    for (const Disc& d : discs) engine->add_disc(d, kFriction);

    // settle: 0.3 s of fall and rest, then steps until the fastest disc is slow
    const double slow = 1e-3;   // m/s
    Particles p = particles_of(discs);
    double fastest = 0;         // m/s
    run(*engine, 3000);
    for (int chunk = 0; chunk < 20; ++chunk) {
        run(*engine, 100);
        engine->read_discs(p);
        fastest = 0;
        for (std::size_t i = 0; i < p.size(); ++i) fastest = std::max(fastest, std::hypot(p.vx[i], p.vy[i]));
        if (fastest < slow) break;
    }
    INFO("fastest disc " << fastest << " m/s");
    CHECK(fastest < slow);

    // statics of the whole bed: the container's vertical reaction balances the weight
    const Vec on_walls = force_on_walls(engine->contacts());
    INFO("container vertical force / weight - 1 = " << -on_walls.y() / total_weight - 1);
    INFO("container horizontal force / weight = " << on_walls.x() / total_weight);
    CHECK(-on_walls.y() == doctest::Approx(total_weight).epsilon(0.02));
    CHECK(std::abs(on_walls.x()) <= 0.02 * total_weight);
}

TEST_CASE("engine: the unit of length is invisible: a column in mm and in m gives forces that scale as m g")
{
    // scene A: 3 mm discs, 1 unit = 1 mm, g = 9.81 m/s^2; scene B: every length x 1000 (3 m discs,
    // 1 unit = 1 m) and g x 1000, same dt and areal density. In engine units both are the same world
    // (radius 3 units, g 9810 units/s^2) with masses x 1e6, so B is A dynamically similar
    // (g dt^2 / r unchanged) and every force scales as m g: by 1e6 x 1e3 = 1e9
    EngineSettings a, b;
    a.length_unit = 1e-3;
    b.length_unit = 1;
    b.gravity = 1000 * a.gravity;
    const double scale = 1000;
    const int n = 10;
    const std::vector<double> loads_a = settled_column_loads(a, n, kRadius, 2000);
    const std::vector<double> loads_b = settled_column_loads(b, n, scale * kRadius, 2000);
    const double mg_ratio = weight(b, scale * kRadius) / weight(a, kRadius);   // 1e9
    CHECK(mg_ratio == doctest::Approx(1e9).epsilon(1e-12));
    double worst = 0;
    for (int k = 0; k < n; ++k) worst = std::max(worst, std::abs(loads_b[k] / loads_a[k] / mg_ratio - 1));
    INFO("worst |force ratio / m g ratio - 1| = " << worst);
    CHECK(worst <= 1e-4);
}

TEST_CASE("engine: a removed disc's contacts are gone after the next step")
{
    EngineSettings s;
    auto engine = crushbox::make_box2d_engine(s);
    add_floor(*engine);
    // discs 0 and 1 side by side on the floor, disc 2 on top of disc 0
    engine->add_disc(disc_at(0, 0, kRadius, kRadius), kFriction);
    engine->add_disc(disc_at(1, 0.02, kRadius, kRadius), kFriction);
    engine->add_disc(disc_at(2, 0, 3 * kRadius, kRadius), kFriction);
    run(*engine, 100);
    REQUIRE(find_contact(engine->contacts(), wall_ref(Wall::bottom), disc_ref(0)));
    REQUIRE(find_contact(engine->contacts(), disc_ref(0), disc_ref(2)));

    engine->remove_disc(0);
    engine->step();
    for (const ContactForce& c : engine->contacts()) CHECK_FALSE(touches(c, disc_ref(0)));
    CHECK(find_contact(engine->contacts(), wall_ref(Wall::bottom), disc_ref(1)));
    CHECK_FALSE(find_contact(engine->contacts(), disc_ref(2), disc_ref(1)));

    // disc 2 falls freely into the hole: v = g t after the first step (no contact left)
    Particles p = particles_of({disc_at(2, 0, 3 * kRadius, kRadius)});
    run(*engine, 9);
    engine->read_discs(p);
    const double t = 10 * s.time_step;   // s
    CHECK(p.vy[0] == doctest::Approx(s.gravity.y() * t).epsilon(1e-4));
}

TEST_CASE("engine: frictionless, a disc slides on the floor at constant speed, and with friction it slows by mu g")
{
    EngineSettings s;
    const double v0 = 0.5;                 // m/s
    const int steps = 200;                 // 0.02 s, short of the slip time v0 / (3 mu g) = 0.034 s
    const double t = steps * s.time_step;  // s
    const double mu = kFriction, g = s.gravity.norm();
    auto engine = crushbox::make_box2d_engine(s);
    add_floor(*engine, 1.0);
    const Disc d = disc_at(0, 0, kRadius, kRadius, v0, 0);
    engine->add_disc(d, mu);
    Particles p = particles_of({d});

    SUBCASE("frictionless, then friction back")
    {
        engine->set_frictionless(true);
        run(*engine, steps);
        engine->read_discs(p);
        INFO("frictionless: v / v0 - 1 = " << p.vx[0] / v0 - 1);
        CHECK(p.vx[0] == doctest::Approx(v0).epsilon(1e-5));
        CHECK(std::abs(p.omega[0]) <= 1e-3);

        // friction restored: mu (Box2D's sqrt(mu mu)) acts again
        engine->set_frictionless(false);
        run(*engine, steps);
        engine->read_discs(p);
        INFO("friction restored: v / (v0 - mu g t) - 1 = " << p.vx[0] / (v0 - mu * g * t) - 1);
        CHECK(p.vx[0] == doctest::Approx(v0 - mu * g * t).epsilon(0.02));
    }
    SUBCASE("with friction")
    {
        run(*engine, steps);
        engine->read_discs(p);
        // sliding: m dv/dt = -mu m g, so v = v0 - mu g t; I dw/dt = -mu m g r with I = m r^2/2,
        // so w = -2 mu g t / r (clockwise), until v = -w r at t = v0 / (3 mu g)
        INFO("friction: v / (v0 - mu g t) - 1 = " << p.vx[0] / (v0 - mu * g * t) - 1);
        INFO("friction: w / (-2 mu g t / r) - 1 = " << p.omega[0] / (-2 * mu * g * t / kRadius) - 1);
        CHECK(p.vx[0] == doctest::Approx(v0 - mu * g * t).epsilon(0.02));
        CHECK(p.omega[0] == doctest::Approx(-2 * mu * g * t / kRadius).epsilon(0.02));

        // then it rolls without slipping at v0 - mu g t_slip = 2 v0 / 3
        run(*engine, 300);
        engine->read_discs(p);
        INFO("rolling: v / (2 v0 / 3) - 1 = " << p.vx[0] / (2 * v0 / 3) - 1);
        CHECK(p.vx[0] == doctest::Approx(2 * v0 / 3).epsilon(0.02));
    }
}

TEST_CASE("engine: move_pile_to lands a pile on the target")
{
    EngineSettings s;
    auto engine = crushbox::make_box2d_engine(s);
    const Vec start(0.01, 0.2);   // m
    engine->add_pile(0, crushbox::flat_pile(0.03, 0.5), start, kFriction);
    CHECK((engine->pile_position(0) - start).norm() <= kFloatEps * start.norm());

    // float positions in mm: landing within a few ulps of the coordinates (0.2 m -> 1.5e-8 m)
    auto lands = [&](Vec target) {
        engine->move_pile_to(0, target);
        engine->step();
        const Vec at = engine->pile_position(0);
        INFO("target (" << target.x() << ", " << target.y() << ") m, off by " << (at - target).norm() << " m");
        CHECK(std::abs(at.x() - target.x()) <= 4 * kFloatEps * std::abs(target.x()) + 1e-12);
        CHECK(std::abs(at.y() - target.y()) <= 4 * kFloatEps * std::abs(target.y()) + 1e-12);
    };
    SUBCASE("small steps, as a driven pile moves") {
        for (int i = 1; i <= 20; ++i) lands(start - Vec(0, 2e-5 * i));
    }
    SUBCASE("a move longer than Box2D's 2 units per step") {
        lands(start + Vec(0.05, -0.1));
    }
    SUBCASE("it stays put when not told to move") {
        lands(start + Vec(0, -1e-4));
        const Vec at = engine->pile_position(0);
        run(*engine, 10);
        CHECK(engine->pile_position(0) == at);
    }
}

TEST_CASE("engine: a flat pile pushing a disc onto the floor reports its force on the tip face")
{
    EngineSettings s;
    const double width = 0.02, length = 0.1;   // m
    auto engine = crushbox::make_box2d_engine(s);
    add_floor(*engine);
    const Disc d = disc_at(0, 0, kRadius, kRadius);
    engine->add_disc(d, kFriction);
    // the tip face (y = 0 in the pile frame) on the top of the disc. Squeezing a rigid disc
    // between a kinematic pile and the static floor has no unique force (Box2D's grows by about
    // velocity_iterations m v_pile / dt each step), so the check is the disc's momentum balance
    engine->add_pile(0, crushbox::flat_pile(width, length), Vec(0, 2 * kRadius), kFriction);
    run(*engine, 100);

    const BodyRef tip{BodyKind::pile, 0, Face::tip}, shaft{BodyKind::pile, 0, Face::outer_shaft};
    const BodyRef floor = wall_ref(Wall::bottom), disc = disc_ref(0);
    Particles p = particles_of({d});
    const double mg = weight(s, kRadius), h = s.time_step;   // N, s
    const double push = 1e-6;                                 // m per step
    for (int i = 1; i <= 5; ++i) {
        engine->read_discs(p);
        const double vy_before = p.vy[0];   // m/s
        engine->move_pile_to(0, Vec(0, 2 * kRadius - push * i));
        engine->step();
        engine->read_discs(p);

        const ContactForce* on_tip = find_contact(engine->contacts(), tip, disc);
        const ContactForce* on_floor = find_contact(engine->contacts(), floor, disc);
        REQUIRE(on_tip);
        REQUIRE(on_floor);
        CHECK_FALSE(find_contact(engine->contacts(), shaft, disc));
        // the pile is pushed back up, the disc down, and the disc carries more than its weight
        const Vec pile_force = force_on(*on_tip, tip), disc_force = force_on(*on_floor, disc);
        CHECK(on_tip->normal_N > mg);
        CHECK(pile_force.y() == doctest::Approx(on_tip->normal_N).epsilon(1e-6));
        // impulse-momentum of the disc over the step: (F_floor - F_tip - m g) h = m (v' - v)
        const double m = mg / s.gravity.norm();
        const double residual = disc_force.y() - pile_force.y() - mg - m * (p.vy[0] - vy_before) / h;   // N
        INFO("step " << i << ": tip " << on_tip->normal_N << " N = " << on_tip->normal_N / mg
                     << " m g; momentum residual / tip force = " << residual / on_tip->normal_N);
        CHECK(std::abs(residual) <= 1e-4 * on_tip->normal_N);
    }
}

TEST_CASE("engine: a disc on a pile corner has one contact, not one per edge meeting there")
{
    // the flat pile's bottom-left corner touches the disc along the 45 degree line through it:
    // both edges meeting at the vertex collide with the disc; the adapter reports one contact
    EngineSettings s;
    s.gravity = Eigen::Vector2d(0, 0);
    auto engine = crushbox::make_box2d_engine(s);
    const double r = 0.003, width = 0.01;
    const Eigen::Vector2d corner(0.05 - width / 2, 0.05);
    const Eigen::Vector2d centre = corner + (r - 1e-5) * Eigen::Vector2d(-1, -1).normalized();
    engine->add_disc(Disc{0, centre.x(), centre.y(), r, 0, 0, 0, 0}, 0.7);
    engine->add_pile(0, crushbox::flat_pile(width, 0.1), Eigen::Vector2d(0.05, 0.05), 0.7);
    engine->move_pile_to(0, Eigen::Vector2d(0.05, 0.05 - 1e-5));
    engine->step();
    int pile_contacts = 0;
    for (const ContactForce& c : engine->contacts())
        if (c.a.kind == BodyKind::pile || c.b.kind == BodyKind::pile) {
            ++pile_contacts;
            CHECK((c.a.kind == BodyKind::pile ? c.a.face : c.b.face) == Face::tip);   // a tip corner counts as tip
            CHECK(c.normal_N > 0);
        }
    CHECK(pile_contacts == 1);
}
