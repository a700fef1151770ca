// The Box2D 2.4.1 adapter: crushbox's Engine on a b2World.
//
// Units: Box2D is tuned for 0.1-10 length units, so lengths are divided by solver.length_unit
// (1 unit = 1 mm by default). Time is not scaled; mass is kept in kg by giving fixtures the
// density areal_density * length_unit^2 (kg per unit^2). Hence a Box2D force (kg unit / s^2)
// is length_unit N, and an impulse (kg unit / s) is length_unit N s. Everything leaving this
// file is SI. The README (How it works) gives the measured facts behind these choices.
#include <box2d/box2d.h>

#include <algorithm>
#include <array>
#include <cassert>
#include <map>
#include <stdexcept>

#include "box2d/engines.hpp"
#include "model/slot_map.hpp"
#include "physics/contact_summary.hpp"
#include "physics/engine.hpp"

namespace crushbox {
namespace {

// what a fixture's user data encodes: kind, face and index in one integer
constexpr int kind_shift = 60;
constexpr int face_shift = 56;
constexpr int tip_end_shift = 54;   // pile edges: bit 54 (55) set when vertex 1 (2) is shared with a tip face
constexpr std::uint64_t index_mask = (std::uint64_t(1) << tip_end_shift) - 1;

std::uintptr_t encode(BodyRef ref)
{
    return (std::uint64_t(ref.kind) << kind_shift) | (std::uint64_t(ref.face) << face_shift) |
           (std::uint64_t(ref.index) & index_mask);
}

BodyRef decode(std::uintptr_t bits)
{
    const std::uint64_t b = bits;
    return BodyRef{BodyKind((b >> kind_shift) & 0xF), std::int64_t(b & index_mask), Face((b >> face_shift) & 0xF)};
}

bool end_touches_tip(std::uintptr_t bits, int end) { return (std::uint64_t(bits) >> (tip_end_shift + end)) & 1; }

// A disc touching the end of a pile edge (a corner) pushes on the corner, not on the face: a corner
// shared with a tip face is counted as tip, so that frictionless shaft faces carry no vertical force.
Face pile_face(b2Contact* c, b2Fixture* pile_fixture, Face face)
{
    const b2Manifold* m = c->GetManifold();
    if (m->type != b2Manifold::e_circles || pile_fixture->GetType() != b2Shape::e_edge) return face;
    const auto* edge = static_cast<const b2EdgeShape*>(pile_fixture->GetShape());
    const std::uintptr_t bits = pile_fixture->GetUserData().pointer;
    // the manifold point of the edge side is the touched vertex (pile is fixture A or B)
    const b2Vec2 vertex = c->GetFixtureA() == pile_fixture ? m->localPoint : m->points[0].localPoint;
    const int end = b2DistanceSquared(vertex, edge->m_vertex1) <= b2DistanceSquared(vertex, edge->m_vertex2) ? 0 : 1;
    return end_touches_tip(bits, end) ? Face::tip : face;
}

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
    }

    void remove_disc(std::int64_t id) override
    {
        assert(slots_.contains(id));
        b2Body* body = disc_body_[std::size_t(slots_.slot_of(id))];
        forget_fixtures(body);
        world_.DestroyBody(body);
        SlotMap::fill_hole(disc_body_, slots_.remove(id));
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
        if (std::size_t(pile) >= piles_.size()) piles_.resize(pile + 1, nullptr);
        piles_[pile] = body;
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
                if (read_contact(c, f, fraction)) contacts_.push_back(f);
            merge_corner_contacts(contacts_);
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
        for (b2Contact* c = contact_list(); c; c = c->GetNext()) {
            if (!read_contact(c, f, fraction)) continue;
            // two discs go straight in; walls and piles after their corner contacts are merged
            if (f.a.kind == BodyKind::disc && f.b.kind == BodyKind::disc)
                add_to_summary(summary, particles, f.a, f.b, f.normal_N, f.tangent_N, f.normal, fraction);
            else
                others_.push_back(f);
        }
        merge_corner_contacts(others_);
        for (const ContactForce& o : others_) add_to_summary(summary, particles, o.a, o.b, o.normal_N, o.tangent_N, o.normal);
    }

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

    // one contact with the regular solve's impulses (never the TOI reports): false when it carried no
    // force; two discs: also their overlap / the smaller radius
    bool read_contact(b2Contact* c, ContactForce& f, double& overlap_fraction) const
    {
        if (!c->IsTouching()) return false;
        const b2Manifold* m = c->GetManifold();
        // a touching contact that carried no force counts for nothing downstream: skip it cheaply
        float impulse = 0;
        for (int i = 0; i < m->pointCount; ++i) impulse += m->points[i].normalImpulse;
        if (!(impulse > 0)) return false;
        const double impulse_to_force = unit_ / settings_.time_step;   // (kg unit / s) -> N
        f = ContactForce{};
        f.a = decode(c->GetFixtureA()->GetUserData().pointer);
        f.b = decode(c->GetFixtureB()->GetUserData().pointer);
        if (f.a.kind == BodyKind::disc && f.b.kind == BodyKind::disc) {
            // two discs (most contacts): the normal joins the centres, the point lies between the
            // surfaces; cheaper than GetWorldManifold, and the same for circles
            const b2Vec2 ca = c->GetFixtureA()->GetBody()->GetPosition();
            const b2Vec2 cb = c->GetFixtureB()->GetBody()->GetPosition();
            const b2Vec2 d = cb - ca;
            const float length = d.Length();
            const b2Vec2 n = length > b2_epsilon ? (1.0f / length) * d : b2Vec2(1, 0);
            const float ra = c->GetFixtureA()->GetShape()->m_radius, rb = c->GetFixtureB()->GetShape()->m_radius;
            f.normal_N = impulse * impulse_to_force;
            f.tangent_N = m->points[0].tangentImpulse * impulse_to_force;
            f.normal = Eigen::Vector2d(n.x, n.y);
            f.point = from_b2(0.5f * ((ca + ra * n) + (cb - rb * n)));
            overlap_fraction = (double(ra) + double(rb) - double(length)) / double(std::min(ra, rb));
            return true;
        }
        b2WorldManifold wm;
        c->GetWorldManifold(&wm);
        if (f.a.kind == BodyKind::pile) f.a.face = pile_face(c, c->GetFixtureA(), f.a.face);
        if (f.b.kind == BodyKind::pile) f.b.face = pile_face(c, c->GetFixtureB(), f.b.face);
        b2Vec2 point(0, 0);
        for (int i = 0; i < m->pointCount; ++i) {
            f.normal_N += m->points[i].normalImpulse * impulse_to_force;
            f.tangent_N += m->points[i].tangentImpulse * impulse_to_force;
            point += (1.0f / m->pointCount) * wm.points[i];
        }
        f.point = from_b2(point);
        f.normal = Eigen::Vector2d(wm.normal.x, wm.normal.y);   // unit already (b2WorldManifold)
        return true;
    }

    // Two-sided edges do not know their neighbours: a disc on a pile corner touches the vertex of
    // both edges that meet there and Box2D solves two contacts at one point. The disc has one
    // contact there (coordination and P1 of the breakage rule): merge them, forces added.
    void merge_corner_contacts(std::vector<ContactForce>& list) const
    {
        const double same_point = 1e-6 * unit_;   // m: both contacts lie on the one vertex
        pile_contacts_.clear();
        for (std::size_t i = 0; i < list.size(); ++i)
            if (list[i].a.kind == BodyKind::pile || list[i].b.kind == BodyKind::pile) pile_contacts_.push_back(i);
        bool merged = false;
        for (std::size_t x = 0; x < pile_contacts_.size(); ++x) {
            ContactForce& keep = list[pile_contacts_[x]];
            for (std::size_t y = x + 1; y < pile_contacts_.size(); ++y) {
                ContactForce& twin = list[pile_contacts_[y]];
                if (twin.a.kind != keep.a.kind || twin.a.index != keep.a.index || twin.b.kind != keep.b.kind ||
                    twin.b.index != keep.b.index || (twin.point - keep.point).norm() > same_point)
                    continue;
                keep.normal_N += twin.normal_N;
                keep.tangent_N += twin.tangent_N;
                if (twin.a.face == Face::tip || twin.b.face == Face::tip) keep.a.face = keep.b.face = Face::tip;
                twin.a.kind = twin.b.kind = BodyKind::wall;   // marked: dropped below
                twin.a.index = twin.b.index = -1;
                merged = true;
            }
        }
        if (merged)
            list.erase(std::remove_if(list.begin(), list.end(),
                                           [](const ContactForce& c) { return c.a.index == -1 && c.b.index == -1; }),
                            list.end());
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
    mutable std::vector<std::size_t> pile_contacts_;   // scratch of merge_corner_contacts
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
