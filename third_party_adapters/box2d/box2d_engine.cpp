// The Box2D 2.4.1 adapter: crushbox's Engine on a b2World.
//
// Units: Box2D is tuned for 0.1-10 length units, so lengths are divided by solver.length_unit
// (1 unit = 1 mm by default). Time is not scaled; mass is kept in kg by giving fixtures the
// density areal_density * length_unit^2 (kg per unit^2). Hence a Box2D force (kg unit / s^2)
// is length_unit N, and an impulse (kg unit / s) is length_unit N s. Everything leaving this
// file is SI. docs/how-it-works.md gives the measured facts behind these choices.
#include <box2d/box2d.h>

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <map>
#include <stdexcept>

#include "box2d/box2d_contacts.hpp"
#include "box2d/engines.hpp"
#include "model/constants.hpp"
#include "model/slot_map.hpp"
#include "physics/contact_summary.hpp"
#include "physics/engine.hpp"

namespace crushbox {
namespace {

using namespace box2d_contacts;

class Box2dEngine final : public Engine {
public:
    explicit Box2dEngine(const EngineSettings& s)
        : settings_(s), unit_(s.length_unit), world_(b2Vec2(float(s.gravity.x() / unit_), float(s.gravity.y() / unit_)))
    {
        world_.SetAllowSleeping(false);   // a sleeping contact keeps stale impulses: coordination needs fresh ones
        world_.SetContinuousPhysics(s.continuous);
        world_.SetWarmStarting(true);
    }

    void add_disc(const Disc& d, const ContactMaterial& material) override
    {
        b2BodyDef def;
        def.type = b2_dynamicBody;
        def.position = to_b2(Eigen::Vector2d(d.x, d.y));
        def.linearVelocity = to_b2(Eigen::Vector2d(d.vx, d.vy));
        def.angularVelocity = float(d.omega);
        b2Body* body = world_.CreateBody(&def);
        b2CircleShape circle;
        circle.m_radius = float(d.radius / unit_);
        add_fixture(body, circle, BodyRef{BodyKind::disc, d.id, Face::tip}, material.friction, disc_density());
        slots_.add(d.id);
        disc_body_.push_back(body);
        disc_kn_.push_back(material.normal_stiffness);
    }

    void remove_disc(std::int64_t id) override
    {
        assert(slots_.contains(id));
        b2Body* body = disc_body_[std::size_t(slots_.slot_of(id))];
        forget_fixtures(body);
        world_.DestroyBody(body);
        const std::size_t hole = slots_.remove(id);
        SlotMap::fill_hole(disc_body_, hole);
        SlotMap::fill_hole(disc_kn_, hole);
    }

    void add_wall(Wall wall, Eigen::Vector2d lo, Eigen::Vector2d hi, const ContactMaterial& material, bool moving) override
    {
        // the body sits at the box's centre, so its position is the wall's centre
        b2BodyDef def;
        def.type = moving ? b2_kinematicBody : b2_staticBody;
        def.position = to_b2(0.5 * (lo + hi));
        b2Body* body = world_.CreateBody(&def);
        b2PolygonShape box;
        const Eigen::Vector2d half = 0.5 * (hi - lo) / unit_;
        box.SetAsBox(float(half.x()), float(half.y()));
        add_fixture(body, box, BodyRef{BodyKind::wall, std::int64_t(wall), Face::tip}, material.friction, 0);
        walls_[int(wall)] = body;
        wall_kn_[int(wall)] = material.normal_stiffness;
    }

    void remove_wall(Wall wall) override
    {
        b2Body*& body = walls_[int(wall)];
        if (!body) return;
        forget_fixtures(body);
        world_.DestroyBody(body);
        body = nullptr;
    }

    void add_pile(int pile, const PileOutline& outline, Eigen::Vector2d position, const ContactMaterial& material) override
    {
        // one edge fixture per face, tagged, so a contact tells tip from shaft
        b2BodyDef def;
        def.type = b2_kinematicBody;
        def.position = to_b2(position);
        b2Body* body = world_.CreateBody(&def);
        for (std::size_t k = 0; k < outline.loops.size(); ++k) {
            const auto& loop = outline.loops[k];
            const auto& faces = outline.faces[k];
            const std::size_t n = loop.size();
            for (std::size_t i = 0; i < n; ++i) {
                b2EdgeShape edge;
                const Eigen::Vector2d a = loop[i] / unit_, b = loop[(i + 1) % n] / unit_;
                edge.SetTwoSided(b2Vec2(float(a.x()), float(a.y())), b2Vec2(float(b.x()), float(b.y())));
                // which ends of this edge are corners of a tip face
                const bool start_tip = faces[i] == Face::tip || faces[(i + n - 1) % n] == Face::tip;
                const bool end_tip = faces[i] == Face::tip || faces[(i + 1) % n] == Face::tip;
                const std::uint64_t ends = (std::uint64_t(start_tip) << tip_end_shift) | (std::uint64_t(end_tip) << (tip_end_shift + 1));
                add_fixture(body, edge, BodyRef{BodyKind::pile, pile, faces[i]}, material.friction, 0, ends);
            }
        }
        if (std::size_t(pile) >= piles_.size()) piles_.resize(pile + 1, nullptr), pile_kn_.resize(pile + 1, 0);
        piles_[pile] = body;
        pile_kn_[pile] = material.normal_stiffness;
    }

    void move_wall_to(Wall wall, Eigen::Vector2d position) override { move_to(walls_[int(wall)], position); }
    void move_pile_to(int pile, Eigen::Vector2d position) override { move_to(piles_.at(pile), position); }
    Eigen::Vector2d wall_position(Wall wall) const override { return from_b2(walls_[int(wall)]->GetPosition()); }
    Eigen::Vector2d pile_position(int pile) const override { return from_b2(piles_.at(pile)->GetPosition()); }

    void set_frictionless(bool frictionless) override
    {
        frictionless_ = frictionless;
        for (auto& [fixture, mu] : nominal_friction_) fixture->SetFriction(frictionless ? 0.0f : mu);
        for (b2Contact* c = world_.GetContactList(); c; c = c->GetNext()) c->ResetFriction();
    }

    void step() override
    {
        world_.Step(float(settings_.time_step), settings_.velocity_iterations, settings_.position_iterations);
        contacts_current_ = false;
        if (settings_.load_window > 0) {
            window_.advance();
            // contacts that ended: forgotten once their average is far below any crushing force
            if (++steps_ % prune_every == 0) window_.prune(negligible_load_N);
        }
        // kinematic bodies stop unless told to move again
        for (b2Body* b : piles_)
            if (b) b->SetLinearVelocity(b2Vec2(0, 0));
        for (b2Body* b : walls_)
            if (b && b->GetType() == b2_kinematicBody) b->SetLinearVelocity(b2Vec2(0, 0));
    }

    // built on demand (pictures, frames, tests): a step's summary reads Box2D's contacts in one walk
    const std::vector<ContactForce>& contacts() const override
    {
        if (!contacts_current_) {
            contacts_.clear();
            contacts_.reserve(std::size_t(world_.GetContactCount()));
            ContactForce f;
            double fraction = 0;
            for (b2Contact* c = contact_list(); c; c = c->GetNext())
                if (read_contact(c, unit_, settings_.time_step, f, fraction)) contacts_.push_back(f);
            merge_corner_contacts(contacts_, unit_, pile_contacts_);
            contacts_current_ = true;
        }
        return contacts_;
    }

    void summarize(const Particles& particles, int pile_count, ContactSummary& summary) const override
    {
        begin_summary(particles.size(), pile_count, summary);
        others_.clear();
        ContactForce f;
        double fraction = 0;
        const bool window = settings_.load_window > 0;
        for (b2Contact* c = contact_list(); c; c = c->GetNext()) {
            if (!read_contact(c, unit_, settings_.time_step, f, fraction)) {
                if (window && c->IsTouching()) add_recent(c, particles, summary);
                continue;
            }
            // two discs go straight in; walls and piles after their corner contacts are merged
            if (f.a.kind == BodyKind::disc && f.b.kind == BodyKind::disc)
                add_to_summary(summary, particles, f.a, f.b, f.normal_N, f.tangent_N, f.normal, fraction, load_of(f, particles));
            else
                others_.push_back(f);
        }
        merge_corner_contacts(others_, unit_, pile_contacts_);
        for (const ContactForce& o : others_)
            add_to_summary(summary, particles, o.a, o.b, o.normal_N, o.tangent_N, o.normal, std::nan(""), load_of(o, particles));
    }

    std::vector<WindowedLoad> contact_loads() const override { return window_.records(); }
    void set_contact_loads(const std::vector<WindowedLoad>& loads) override { window_.set_records(loads); }

    void read_discs(Particles& p) const override
    {
        const bool in_slot_order = slots_ == p.slots;   // the run's order (the same calls): no look-up
        for (std::size_t i = 0; i < p.size(); ++i) {
            const b2Body* body = disc_body_[in_slot_order ? i : std::size_t(slots_.slot_of(p.id_of(i)))];
            const b2Vec2 x = body->GetPosition(), v = body->GetLinearVelocity();
            p.x[i] = double(x.x) * unit_;
            p.y[i] = double(x.y) * unit_;
            p.vx[i] = double(v.x) * unit_;
            p.vy[i] = double(v.y) * unit_;
            p.omega[i] = body->GetAngularVelocity();
        }
    }

    const EngineSettings& settings() const override { return settings_; }
    void set_time_step(double seconds) override { settings_.time_step = seconds; }
    // box2d has no local damping: the coefficient is only kept, so a stage sets it once, not every step
    void set_local_damping(double alpha) override { settings_.damping = alpha; }

private:
    // Box2D 2.4.1 has no const access to a fixture's user data: the read-outs walk the list as non-const
    b2Contact* contact_list() const { return const_cast<b2World&>(world_).GetContactList(); }

    double disc_density() const { return settings_.areal_density * unit_ * unit_; }   // kg per unit^2

    b2Vec2 to_b2(const Eigen::Vector2d& v) const { return b2Vec2(float(v.x() / unit_), float(v.y() / unit_)); }
    Eigen::Vector2d from_b2(const b2Vec2& v) const { return Eigen::Vector2d(double(v.x) * unit_, double(v.y) * unit_); }

    void add_fixture(b2Body* body, const b2Shape& shape, BodyRef ref, double friction, double density,
                     std::uint64_t extra_bits = 0)
    {
        b2FixtureDef def;
        def.shape = &shape;
        def.density = float(density);
        def.friction = frictionless_ ? 0.0f : float(friction);
        def.restitution = 0;
        def.userData.pointer = encode(ref) | extra_bits;
        nominal_friction_[body->CreateFixture(&def)] = float(friction);
    }

    void forget_fixtures(b2Body* body)
    {
        for (b2Fixture* f = body->GetFixtureList(); f; f = f->GetNext()) nominal_friction_.erase(f);
    }

    // the velocity that lands a kinematic body on `position` after one step; a move longer than
    // Box2D lets a body go in one step (b2_maxTranslation, 2 units) would be cut short by the
    // solver, so such a body is teleported there now instead (no contact velocity for that step)
    void move_to(b2Body* body, Eigen::Vector2d position)
    {
        const Eigen::Vector2d now = from_b2(body->GetPosition());
        if ((position - now).norm() / unit_ > b2_maxTranslation) {
            body->SetLinearVelocity(b2Vec2(0, 0));
            body->SetTransform(to_b2(position), body->GetAngle());
            return;
        }
        const Eigen::Vector2d v = (position - now) / settings_.time_step;
        body->SetLinearVelocity(b2Vec2(float(v.x() / unit_), float(v.y() / unit_)));
    }

    // the load the breakage rule reads from a contact: its normal force, or with breakage.load_window
    // that force averaged over the window of the contact's two bodies (load_window.hpp)
    double load_of(const ContactForce& f, const Particles& particles) const
    {
        if (!(settings_.load_window > 0)) return f.normal_N;
        for (const BodyRef* r : {&f.a, &f.b})
            if (r->kind == BodyKind::disc && (particles.slot_of(r->index) < 0 || !slots_.contains(r->index)))
                return f.normal_N;   // removed since the step
        // the window of the two bodies, taken when their contact is new
        auto window = [&] {
            double mass[2] = {0, 0}, kn[2] = {0, 0};
            for (int side = 0; side < 2; ++side) {
                const BodyRef& r = side == 0 ? f.a : f.b;
                if (r.kind == BodyKind::disc) {
                    const double radius = particles.radius[std::size_t(particles.slot_of(r.index))];
                    mass[side] = settings_.areal_density * pi * radius * radius;
                    kn[side] = disc_kn_[std::size_t(slots_.slot_of(r.index))];
                } else {
                    kn[side] = r.kind == BodyKind::wall ? wall_kn_[std::size_t(r.index)] : pile_kn_[std::size_t(r.index)];
                }
            }
            // the disc first: a wall or pile has no mass of its own here
            if (mass[0] <= 0) std::swap(mass[0], mass[1]);
            return load_window_seconds(settings_.load_window, mass[0], mass[1], kn[0] * kn[1] / (kn[0] + kn[1]));
        };
        return window_.average(f.a, f.b, f.normal_N, settings_.time_step, window);
    }

    // with breakage.load_window, a touching contact that carried no force this step but did within its
    // window is one of the disc's loaded contacts, at its decayed average: Box2D's iterations load a
    // resting contact in some steps and not in others, and the coordination must not flicker with them
    void add_recent(b2Contact* c, const Particles& particles, ContactSummary& summary) const
    {
        BodyRef a, b;
        contact_bodies(c, a, b);
        const double load = window_.recent(a, b);
        if (!(load > 0)) return;
        add_to_summary(summary, particles, a, b, 0.0, 0.0, contact_normal(c, a, b), 0.0, load);
    }

    EngineSettings settings_;
    double unit_;                                   // m per Box2D length unit
    b2World world_;
    SlotMap slots_;                                 // disc id <-> slot of disc_body_
    std::vector<b2Body*> disc_body_;                // by slot
    std::array<b2Body*, 4> walls_{};                // indexed by Wall
    std::vector<b2Body*> piles_;                    // indexed by pile
    std::map<b2Fixture*, float> nominal_friction_;  // only looked up, never iterated to decide an order
    bool frictionless_ = false;
    mutable std::vector<ContactForce> contacts_;    // contacts(), built on demand
    mutable bool contacts_current_ = false;
    mutable std::vector<ContactForce> others_;      // scratch of summarize: contacts with walls and piles
    mutable std::vector<std::size_t> pile_contacts_;   // scratch of merge_corner_contacts (box2d_contacts.hpp)
    std::vector<double> disc_kn_;                   // N/m, by slot: material.normal_stiffness (the load window's)
    std::array<double, 4> wall_kn_{};               // N/m, indexed by Wall
    std::vector<double> pile_kn_;                   // N/m, indexed by pile
    mutable LoadWindow window_;                     // breakage.load_window: each contact's averaged load
    long long steps_ = 0;                           // steps of this engine (the window's pruning)
    static constexpr long long prune_every = 256;   // steps
    static constexpr double negligible_load_N = 1e-6;   // N, an average the window forgets
};

} // namespace

std::unique_ptr<Engine> make_box2d_engine(const EngineSettings& settings)
{
    return std::make_unique<Box2dEngine>(settings);
}

std::unique_ptr<Engine> make_engine(const EngineSettings& settings)
{
    return settings.method == Method::soft ? make_soft_engine(settings) : make_box2d_engine(settings);
}

} // namespace crushbox
