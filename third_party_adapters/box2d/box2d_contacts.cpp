#include "box2d/box2d_contacts.hpp"

#include <algorithm>

namespace crushbox::box2d_contacts {

namespace {

constexpr int kind_shift = 60;
constexpr int face_shift = 56;
constexpr std::uint64_t index_mask = (std::uint64_t(1) << tip_end_shift) - 1;

bool end_touches_tip(std::uintptr_t bits, int end) { return (std::uint64_t(bits) >> (tip_end_shift + end)) & 1; }

Eigen::Vector2d from_b2(const b2Vec2& v, double unit) { return Eigen::Vector2d(double(v.x) * unit, double(v.y) * unit); }

} // namespace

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

// a corner shared with a tip face is counted as tip, so that frictionless shaft faces carry no
// vertical force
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

bool read_contact(b2Contact* c, double unit, double time_step, ContactForce& f, double& overlap_fraction)
{
    if (!c->IsTouching()) return false;
    const b2Manifold* m = c->GetManifold();
    // a touching contact that carried no force counts for nothing downstream: skip it cheaply
    float impulse = 0;
    for (int i = 0; i < m->pointCount; ++i) impulse += m->points[i].normalImpulse;
    if (!(impulse > 0)) return false;
    const double impulse_to_force = unit / time_step;   // (kg unit / s) -> N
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
        f.point = from_b2(0.5f * ((ca + ra * n) + (cb - rb * n)), unit);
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
    f.point = from_b2(point, unit);
    f.normal = Eigen::Vector2d(wm.normal.x, wm.normal.y);   // unit already (b2WorldManifold)
    return true;
}


void merge_corner_contacts(std::vector<ContactForce>& list, double unit, std::vector<std::size_t>& pile_contacts)
{
    const double same_point = 1e-6 * unit;   // m: both contacts lie on the one vertex
    pile_contacts.clear();
    for (std::size_t i = 0; i < list.size(); ++i)
        if (list[i].a.kind == BodyKind::pile || list[i].b.kind == BodyKind::pile) pile_contacts.push_back(i);
    bool merged = false;
    for (std::size_t x = 0; x < pile_contacts.size(); ++x) {
        ContactForce& keep = list[pile_contacts[x]];
        for (std::size_t y = x + 1; y < pile_contacts.size(); ++y) {
            ContactForce& twin = list[pile_contacts[y]];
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


void contact_bodies(b2Contact* c, BodyRef& a, BodyRef& b)
{
    a = decode(c->GetFixtureA()->GetUserData().pointer);
    b = decode(c->GetFixtureB()->GetUserData().pointer);
    if (a.kind == BodyKind::pile) a.face = pile_face(c, c->GetFixtureA(), a.face);
    if (b.kind == BodyKind::pile) b.face = pile_face(c, c->GetFixtureB(), b.face);
}

Eigen::Vector2d contact_normal(b2Contact* c, const BodyRef& a, const BodyRef& b)
{
    b2Vec2 n;
    if (a.kind == BodyKind::disc && b.kind == BodyKind::disc) {
        const b2Vec2 d = c->GetFixtureB()->GetBody()->GetPosition() - c->GetFixtureA()->GetBody()->GetPosition();
        const float length = d.Length();
        n = length > b2_epsilon ? (1.0f / length) * d : b2Vec2(1, 0);
    } else {
        b2WorldManifold wm;
        c->GetWorldManifold(&wm);
        n = wm.normal;
    }
    return Eigen::Vector2d(n.x, n.y);
}

} // namespace crushbox::box2d_contacts
