#include "soft_solver.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "constants.hpp"
#include "linear_contact.hpp"

namespace crushbox {
namespace {

// the 2D cross product r x F: a torque
double cross(const Eigen::Vector2d& r, const Eigen::Vector2d& f) { return r.x() * f.y() - r.y() * f.x(); }

// what contact_force leaves per contact for the serial accumulation
enum Out { fx_on_b, fy_on_b, px, py, energy_out, work_out };

} // namespace

SoftSolver::SoftSolver(const EngineSettings& s) : settings_(s), gravity_(s.gravity) {}

void SoftSolver::add_disc(const Disc& d, const ContactMaterial& m, std::int32_t proxy)
{
    // gravity and breakage see the true mass; motion sees that of a disc at least min_inertial_radius
    const double inertial_r = std::max(d.radius, settings_.min_inertial_radius);
    const double inertial_mass = settings_.areal_density * disc_area(inertial_r);
    DiscState b;
    b.x = d.x;
    b.y = d.y;
    b.vx = d.vx;
    b.vy = d.vy;
    b.w = d.omega;
    b.r = d.radius;
    b.inertial_mass = inertial_mass;
    b.inertia = 0.5 * inertial_mass * inertial_r * inertial_r;   // a disc: I = m r^2 / 2
    b.inv_mass = 1 / b.inertial_mass;
    b.inv_inertia = 1 / b.inertia;
    b.mass = settings_.areal_density * disc_area(d.radius);
    b.kn = m.normal_stiffness;
    b.ks = m.shear_stiffness;
    b.mu = m.friction;
    b.id = d.id;
    b.proxy = proxy;
    discs_.push_back(b);
    fx_.push_back(0);
    fy_.push_back(0);
    torque_.push_back(0);
    if (std::size_t(d.id) >= slot_of_id_.size()) slot_of_id_.resize(d.id + 1, -1);
    assert(slot_of_id_[d.id] < 0);
    slot_of_id_[d.id] = std::int64_t(discs_.size() - 1);
    summary_current_ = false;
    reset_energy_ = true;
}

void SoftSolver::remove_disc(std::int64_t id)
{
    const std::int64_t slot = slot_of(id);
    assert(slot >= 0);
    const std::size_t last = discs_.size() - 1;
    slot_of_id_[id] = -1;
    if (std::size_t(slot) != last) slot_of_id_[discs_[last].id] = slot;
    auto move = [&](auto& v) { v[slot] = v[last]; v.pop_back(); };
    move(discs_); move(fx_); move(fy_); move(torque_);
    contacts_stale_ = true;
    summary_current_ = false;
    reset_energy_ = true;
}

void SoftSolver::set_wall(Wall wall, Eigen::Vector2d lo, Eigen::Vector2d hi, const ContactMaterial& m)
{
    Box& b = walls_[int(wall)];
    b.present = true;
    b.lo = lo;
    b.hi = hi;
    b.velocity.setZero();
    b.target_centre = 0.5 * (lo + hi);
    b.material = m;
    contacts_stale_ = true;   // a wall made again may have another material
    reset_energy_ = true;
}

void SoftSolver::remove_wall(Wall wall)
{
    walls_[int(wall)].present = false;
    summary_current_ = false;
    reset_energy_ = true;
}

void SoftSolver::add_pile(int pile, const PileOutline& outline, Eigen::Vector2d position, const ContactMaterial& m)
{
    Pile p;
    p.position = p.target = position;
    p.material = m;
    for (std::size_t k = 0; k < outline.loops.size(); ++k) {
        const auto& loop = outline.loops[k];
        const auto& faces = outline.faces[k];
        const std::size_t n = loop.size();
        for (std::size_t i = 0; i < n; ++i) {
            const bool start_tip = faces[i] == Face::tip || faces[(i + n - 1) % n] == Face::tip;
            p.edges.push_back(Edge{loop[i], loop[(i + 1) % n], faces[i], start_tip});
        }
    }
    if (std::size_t(pile) >= piles_.size()) piles_.resize(pile + 1);
    piles_[pile] = p;
    contacts_stale_ = true;
    summary_current_ = false;
}

void SoftSolver::move_wall_to(Wall wall, Eigen::Vector2d centre)
{
    Box& b = walls_[int(wall)];
    b.target_centre = centre;
    b.velocity = (centre - 0.5 * (b.lo + b.hi)) / settings_.time_step;
}

void SoftSolver::move_pile_to(int pile, Eigen::Vector2d position)
{
    Pile& p = piles_.at(pile);
    p.target = position;
    p.velocity = (position - p.position) / settings_.time_step;
}

std::array<Eigen::Vector2d, 2> SoftSolver::pile_edge(int pile, int edge) const
{
    const Pile& p = piles_.at(pile);
    return {p.position + p.edges[edge].p0, p.position + p.edges[edge].p1};
}

void SoftSolver::add_candidates(std::vector<SoftContact>& fresh)
{
    if (fresh.empty()) return;
    auto by_key = [](const SoftContact& l, const SoftContact& r) { return l.key < r.key; };
    std::sort(fresh.begin(), fresh.end(), by_key);
    fresh.erase(std::unique(fresh.begin(), fresh.end(), [](const SoftContact& l, const SoftContact& r) { return l.key == r.key; }),
                fresh.end());
    // keep only pairs not known yet (a moved proxy reports all its pairs again)
    std::size_t n_new = 0;
    for (SoftContact& f : fresh) {
        auto at = std::lower_bound(contacts_.begin(), contacts_.end(), f, by_key);
        if (at != contacts_.end() && at->key == f.key) continue;
        // a spring restored from a checkpoint finds its contact again
        auto p = std::lower_bound(pending_springs_.begin(), pending_springs_.end(), f, by_key);
        if (p != pending_springs_.end() && p->key == f.key) f.shear_N = p->shear_N;
        f.slot_a = std::int32_t(slot_of(f.key.a));
        f.slot_b = f.key.kind == BodyKind::disc ? std::int32_t(slot_of(f.key.b)) : -1;
        cache_law(f);
        fresh[n_new++] = f;
    }
    if (n_new == 0) return;
    // merge in place from the back: the sorted new pairs into the sorted contacts
    std::size_t i = contacts_.size(), j = n_new;
    contacts_.resize(contacts_.size() + n_new);
    for (std::size_t out = contacts_.size(); j > 0;) {
        if (i > 0 && fresh[j - 1].key < contacts_[i - 1].key) contacts_[--out] = contacts_[--i];
        else contacts_[--out] = fresh[--j];
    }
}

void SoftSolver::refresh_contacts()
{
    for (SoftContact& c : contacts_) {
        c.slot_a = std::int32_t(slot_of(c.key.a));
        c.slot_b = c.key.kind == BodyKind::disc ? std::int32_t(slot_of(c.key.b)) : -1;
        // a contact of a removed body is dropped at the next broad-phase update; until then it stays apart
        const bool present = c.slot_a >= 0 && (c.key.kind != BodyKind::disc || c.slot_b >= 0) &&
                             (c.key.kind != BodyKind::wall || walls_[c.key.b].present);
        if (present) cache_law(c);
    }
    contacts_stale_ = false;
}

// what a contact's law needs from its two bodies, fixed while they exist (kept in the contact)
void SoftSolver::cache_law(SoftContact& c) const
{
    const DiscState& A = discs_[c.slot_a];
    double kn_b = 0, ks_b = 0, mu_b = 0, inv_mass_b = 0;
    switch (c.key.kind) {
    case BodyKind::disc: {
        const DiscState& B = discs_[c.slot_b];
        kn_b = B.kn, ks_b = B.ks, mu_b = B.mu, inv_mass_b = B.inv_mass;
        break;
    }
    case BodyKind::wall: {
        const ContactMaterial& m = walls_[c.key.b].material;
        kn_b = m.normal_stiffness, ks_b = m.shear_stiffness, mu_b = m.friction;
        break;
    }
    case BodyKind::pile: {
        const ContactMaterial& m = piles_[c.key.b].material;
        kn_b = m.normal_stiffness, ks_b = m.shear_stiffness, mu_b = m.friction;
        break;
    }
    }
    c.kn = series_stiffness(A.kn, kn_b);
    c.ks = series_stiffness(A.ks, ks_b);
    c.mu = std::min(A.mu, mu_b);
    const double m_eff = 1 / (A.inv_mass + inv_mass_b);   // a wall or pile: infinite mass
    c.damping_c = settings_.viscous_damping > 0 ? viscous_dashpot(settings_.viscous_damping, m_eff, c.kn) : 0.0;
}

// the geometry and force of one candidate, at x(t) with v(t - dt/2); writes only to c and out
void SoftSolver::contact_force(SoftContact& c, std::array<double, 6>& out) const
{
    c.touching = false;
    const DiscState& A = discs_[c.slot_a];
    const double ra = A.r;

    // the normal n (a to b), the overlap, and b's velocity at the contact point
    Eigen::Vector2d n{0, 1}, vb{0, 0};
    double overlap = 0, wb = 0, rb_lever = 0;   // rb_lever: b's centre to the contact point, along -n (discs)
    switch (c.key.kind) {
    case BodyKind::disc: {
        const DiscState& B = discs_[c.slot_b];
        const double dx = B.x - A.x, dy = B.y - A.y, reach = ra + B.r;
        const double d2 = dx * dx + dy * dy;
        if (!(d2 < reach * reach) || d2 <= 0) { c.shear_N = 0; return; }   // apart: no square root
        const double dist = std::sqrt(d2);
        n = Eigen::Vector2d(dx, dy) / dist;
        overlap = reach - dist;
        vb = Eigen::Vector2d(B.vx, B.vy);
        wb = B.w;
        rb_lever = B.r - 0.5 * overlap;
        c.overlap_fraction = overlap / std::min(ra, B.r);
        break;
    }
    case BodyKind::wall: {
        const Box& w = walls_[c.key.b];
        const Eigen::Vector2d xa(A.x, A.y);
        const Eigen::Vector2d to_b = xa.cwiseMax(w.lo).cwiseMin(w.hi) - xa;   // to the wall's nearest point
        const double g2 = to_b.squaredNorm();
        if (!(g2 < ra * ra) || g2 <= 0) { c.shear_N = 0; return; }   // g2 = 0: centre inside the wall, the health check's case
        const double gap = std::sqrt(g2);
        n = to_b / gap;
        overlap = ra - gap;
        vb = w.velocity;
        break;
    }
    case BodyKind::pile: {
        const Pile& p = piles_[c.key.b];
        const Edge& e = p.edges[c.key.feature];
        const Eigen::Vector2d xa(A.x, A.y);
        const Eigen::Vector2d p0 = p.position + e.p0, seg = e.p1 - e.p0;
        const double t = (xa - p0).dot(seg) / seg.squaredNorm();
        // a vertex belongs to the edge that starts there, so a disc on a corner has one contact
        if (t >= 1) { c.shear_N = 0; return; }
        const Eigen::Vector2d to_b = p0 + std::max(t, 0.0) * seg - xa;
        const double g2 = to_b.squaredNorm();
        if (!(g2 < ra * ra) || g2 <= 0) { c.shear_N = 0; return; }
        const double gap = std::sqrt(g2);
        n = to_b / gap;
        overlap = ra - gap;
        c.face = t <= 0 && e.start_is_tip_corner ? Face::tip : e.face;
        vb = p.velocity;
        break;
    }
    }
    const Eigen::Vector2d t(n.y(), -n.x());
    const double ra_lever = ra - 0.5 * overlap;                  // a's centre to the point, midway through the overlap
    const Eigen::Vector2d point = Eigen::Vector2d(A.x, A.y) + ra_lever * n;

    // b's velocity relative to a's at the contact point (w x r for r = lever n: w lever (-n.y, n.x) = -w lever t)
    const Eigen::Vector2d v = vb + (wb * rb_lever) * t - Eigen::Vector2d(A.vx, A.vy) + (A.w * ra_lever) * t;

    LinearContactInput in;
    in.overlap = overlap;
    in.vn = v.dot(n);
    in.vt = v.dot(t);
    in.kn = c.kn;
    in.ks = c.ks;
    in.mu = frictionless_ ? 0.0 : c.mu;
    in.damping_c = c.damping_c;
    in.dt = settings_.time_step;
    in.shear_N = c.shear_N;
    const LinearContactForce f = linear_contact(in);

    c.touching = true;
    c.shear_N = f.shear_N;
    c.normal_N = f.normal_N;
    c.point = point;
    c.normal = n;
    const Eigen::Vector2d on_b = f.normal_N * n + f.shear_N * t;
    out[fx_on_b] = on_b.x();
    out[fy_on_b] = on_b.y();
    out[px] = point.x();
    out[py] = point.y();
    out[energy_out] = f.energy_J;
    // a moving wall or pile works on a through the contact: -on_b . v_b dt
    out[work_out] = c.key.kind != BodyKind::disc ? -on_b.dot(vb) * settings_.time_step : 0.0;
}

// one contact's force onto its discs (the serial half of a step: key order fixes the rounding)
inline void SoftSolver::apply(const SoftContact& c, const std::array<double, 6>& o, double& elastic, double& work)
{
    const Eigen::Vector2d f(o[fx_on_b], o[fy_on_b]), p(o[px], o[py]);
    const std::int32_t a = c.slot_a;
    fx_[a] -= f.x();
    fy_[a] -= f.y();
    torque_[a] -= cross(p - Eigen::Vector2d(discs_[a].x, discs_[a].y), f);
    if (c.slot_b >= 0) {
        const std::int32_t b = c.slot_b;
        fx_[b] += f.x();
        fy_[b] += f.y();
        torque_[b] += cross(p - Eigen::Vector2d(discs_[b].x, discs_[b].y), f);
    }
    elastic += o[energy_out];
    work += o[work_out];
    // the model's summary of the step, in the same key order as a walk over the contacts would take it
    if (c.normal_N > 0) {
        auto slot = [&](std::int64_t id) -> std::int64_t { return id == c.key.a ? c.slot_a : c.slot_b; };
        add_to_summary_at(summary_, slot, BodyRef{BodyKind::disc, c.key.a, Face::tip}, BodyRef{c.key.kind, c.key.b, c.face},
                          c.normal_N, c.shear_N, c.normal, c.key.kind == BodyKind::disc ? c.overlap_fraction : std::nan(""));
    }
}

// contact forces at x(t) summed onto the discs in key order. Several threads: each contact on its
// own, then one serial sum; one thread: both in one walk. The sums are the same either way.
void SoftSolver::contact_forces(bool parallel)
{
    std::fill(fx_.begin(), fx_.end(), 0.0);
    std::fill(fy_.begin(), fy_.end(), 0.0);
    std::fill(torque_.begin(), torque_.end(), 0.0);
    double elastic = 0, work = 0;
    begin_summary(discs_.size(), int(piles_.size()), summary_);
    const std::int64_t m = std::int64_t(contacts_.size());
    if (parallel) {
        scratch_.resize(contacts_.size());
#pragma omp parallel for schedule(static) num_threads(settings_.threads)
        for (std::int64_t k = 0; k < m; ++k) contact_force(contacts_[k], scratch_[k]);
        for (std::int64_t k = 0; k < m; ++k)
            if (contacts_[k].touching) apply(contacts_[k], scratch_[k], elastic, work);
    } else {
        std::array<double, 6> o;
        for (SoftContact& c : contacts_) {
            contact_force(c, o);
            if (c.touching) apply(c, o, elastic, work);
        }
    }
    energy_.elastic_J = elastic;
    energy_.work_J += work;
}

// leapfrog with PFC's local damping on each degree of freedom (independent per disc); the energy
// sums (kinetic now, gravity's work over the step) in slot order, however many threads
void SoftSolver::integrate(bool parallel)
{
    const double dt = settings_.time_step, alpha = settings_.damping;
    const Eigen::Vector2d g = gravity_;
    auto move = [&](DiscState& d, std::size_t i) {
        const double fx = fx_[i] + d.mass * g.x(), fy = fy_[i] + d.mass * g.y();
        d.vx += dt * locally_damped(fx, d.vx, alpha) * d.inv_mass;
        d.vy += dt * locally_damped(fy, d.vy, alpha) * d.inv_mass;
        d.w += dt * locally_damped(torque_[i], d.w, alpha) * d.inv_inertia;
        d.x += dt * d.vx;
        d.y += dt * d.vy;
    };
    double kinetic = 0, gravity_work = 0;
    auto add_energy = [&](const DiscState& d) {
        kinetic += 0.5 * d.inertial_mass * (d.vx * d.vx + d.vy * d.vy) + 0.5 * d.inertia * d.w * d.w;
        gravity_work += d.mass * (g.x() * d.vx + g.y() * d.vy) * dt;
    };
    const std::int64_t n = std::int64_t(discs_.size());
    if (parallel) {
#pragma omp parallel for schedule(static) num_threads(settings_.threads)
        for (std::int64_t i = 0; i < n; ++i) move(discs_[i], std::size_t(i));
        for (const DiscState& d : discs_) add_energy(d);
    } else {
        for (std::int64_t i = 0; i < n; ++i) {
            move(discs_[i], std::size_t(i));
            add_energy(discs_[i]);
        }
    }
    energy_.kinetic_J = kinetic;
    energy_.work_J += gravity_work;
}

void SoftSolver::step()
{
    if (contacts_stale_) refresh_contacts();
    // threads pay only on large scenes (solver.threads_from)
    const bool threaded = settings_.threads > 1 && contacts_.size() >= settings_.threads_from;
    contact_forces(threaded);
    integrate(threaded);
    if (reset_energy_) {
        double scale = 0;
        const double g = gravity_.norm();
        for (const DiscState& d : discs_) scale += d.mass * g * d.r;
        energy_.scale_J = scale;
        energy_.reference_J = energy_.kinetic_J + energy_.elastic_J;
        energy_.work_J = 0;
        energy_.reference_step = 0;
        reset_energy_ = false;
    }
    ++energy_.reference_step;
    summary_current_ = true;
    pending_springs_.clear();   // the first step after a restore has found every touching pair
    // kinematic bodies land on their targets and stop unless told to move again
    for (Box& b : walls_) {
        if (!b.present) continue;
        const Eigen::Vector2d shift = b.target_centre - 0.5 * (b.lo + b.hi);
        b.lo += shift;
        b.hi += shift;
        b.velocity.setZero();
    }
    for (Pile& p : piles_) {
        p.position = p.target;
        p.velocity.setZero();
    }
}

std::vector<ShearSpring> SoftSolver::shear_springs() const
{
    std::vector<ShearSpring> springs;
    for (const SoftContact& c : contacts_) {
        if (c.shear_N == 0) continue;
        ShearSpring s;
        s.a = BodyRef{BodyKind::disc, c.key.a, Face::tip};
        s.b = BodyRef{c.key.kind, c.key.b, c.face};
        s.feature = c.key.feature;
        s.shear_N = c.shear_N;
        springs.push_back(s);
    }
    return springs;
}

void SoftSolver::set_shear_springs(const std::vector<ShearSpring>& springs)
{
    // the springs join candidates the broad phase will find again; until then they wait here
    std::vector<SoftContact> fresh;
    for (const ShearSpring& s : springs) {
        SoftContact c;
        c.key = PairKey{s.a.index, s.b.kind, s.b.index, s.feature};
        c.shear_N = s.shear_N;
        fresh.push_back(c);
    }
    std::sort(fresh.begin(), fresh.end(), [](const SoftContact& l, const SoftContact& r) { return l.key < r.key; });
    pending_springs_ = std::move(fresh);
}

} // namespace crushbox
