#include "soft_solver.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "constants.hpp"
#include "linear_contact.hpp"

namespace crushbox {
namespace {

// 2D cross products: w x r for a spin w, and r x F for a torque
Eigen::Vector2d spin_cross(double w, const Eigen::Vector2d& r) { return Eigen::Vector2d(-w * r.y(), w * r.x()); }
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
    id_.push_back(d.id);
    x_.push_back(d.x);
    y_.push_back(d.y);
    vx_.push_back(d.vx);
    vy_.push_back(d.vy);
    w_.push_back(d.omega);
    r_.push_back(d.radius);
    mass_.push_back(settings_.areal_density * disc_area(d.radius));
    inv_mass_.push_back(1 / inertial_mass);
    inv_inertia_.push_back(1 / (0.5 * inertial_mass * inertial_r * inertial_r));   // a disc: I = m r^2 / 2
    kn_.push_back(m.normal_stiffness);
    ks_.push_back(m.shear_stiffness);
    mu_.push_back(m.friction);
    proxy_.push_back(proxy);
    fx_.push_back(0);
    fy_.push_back(0);
    torque_.push_back(0);
    if (std::size_t(d.id) >= slot_of_id_.size()) slot_of_id_.resize(d.id + 1, -1);
    assert(slot_of_id_[d.id] < 0);
    slot_of_id_[d.id] = std::int64_t(id_.size() - 1);
    reset_energy_ = true;
}

void SoftSolver::remove_disc(std::int64_t id)
{
    const std::int64_t slot = slot_of(id);
    assert(slot >= 0);
    const std::size_t last = id_.size() - 1;
    slot_of_id_[id] = -1;
    if (std::size_t(slot) != last) slot_of_id_[id_[last]] = slot;
    auto move = [&](auto& v) { v[slot] = v[last]; v.pop_back(); };
    move(id_); move(x_); move(y_); move(vx_); move(vy_); move(w_); move(r_); move(mass_); move(inv_mass_);
    move(inv_inertia_); move(kn_); move(ks_); move(mu_); move(proxy_); move(fx_); move(fy_); move(torque_);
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
    reset_energy_ = true;
}

void SoftSolver::remove_wall(Wall wall)
{
    walls_[int(wall)].present = false;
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
    // merge, the known contact (with its spring) winning over a fresh copy of it
    std::vector<SoftContact> merged;
    merged.reserve(contacts_.size() + fresh.size());
    std::size_t i = 0, j = 0;
    while (i < contacts_.size() || j < fresh.size()) {
        if (j == fresh.size() || (i < contacts_.size() && contacts_[i].key < fresh[j].key)) merged.push_back(contacts_[i++]);
        else if (i == contacts_.size() || fresh[j].key < contacts_[i].key) {
            merged.push_back(fresh[j++]);
            // a spring restored from a checkpoint finds its contact again
            auto p = std::lower_bound(pending_springs_.begin(), pending_springs_.end(), merged.back(), by_key);
            if (p != pending_springs_.end() && p->key == merged.back().key) merged.back().shear_N = p->shear_N;
        }
        else merged.push_back(contacts_[i++]), ++j;
    }
    contacts_.swap(merged);
}

// the geometry and force of one candidate, at x(t) with v(t - dt/2); writes only to c and out
void SoftSolver::contact_force(SoftContact& c, std::array<double, 6>& out) const
{
    out = {0, 0, 0, 0, 0, 0};
    c.touching = false;
    const std::int64_t a = slot_of_id_[c.key.a];
    const Eigen::Vector2d xa(x_[a], y_[a]);
    const double ra = r_[a];

    // the other body: its closest point to a's centre, stiffness, friction, velocity
    Eigen::Vector2d closest{0, 0}, vb{0, 0};
    double kn_b = 0, ks_b = 0, mu_b = 0, wb = 0, inv_mass_b = 0;
    Eigen::Vector2d xb{0, 0};
    double rb = 0;
    switch (c.key.kind) {
    case BodyKind::disc: {
        const std::int64_t b = slot_of_id_[c.key.b];
        xb = Eigen::Vector2d(x_[b], y_[b]);
        rb = r_[b];
        const Eigen::Vector2d d = xb - xa;
        const double dist = d.norm();
        if (dist >= ra + rb || dist <= 0) { c.shear_N = 0; return; }
        closest = xa + d * ((dist - rb) / dist);   // b's surface point nearest a's centre
        vb = Eigen::Vector2d(vx_[b], vy_[b]);
        wb = w_[b];
        kn_b = kn_[b], ks_b = ks_[b], mu_b = mu_[b], inv_mass_b = inv_mass_[b];
        break;
    }
    case BodyKind::wall: {
        const Box& w = walls_[c.key.b];
        closest = xa.cwiseMax(w.lo).cwiseMin(w.hi);
        if (closest == xa) { c.shear_N = 0; return; }   // centre inside the wall: the health check's case
        vb = w.velocity;
        kn_b = w.material.normal_stiffness, ks_b = w.material.shear_stiffness, mu_b = w.material.friction;
        break;
    }
    case BodyKind::pile: {
        const Pile& p = piles_[c.key.b];
        const Edge& e = p.edges[c.key.feature];
        const Eigen::Vector2d p0 = p.position + e.p0, seg = e.p1 - e.p0;
        const double t = (xa - p0).dot(seg) / seg.squaredNorm();
        // a vertex belongs to the edge that starts there, so a disc on a corner has one contact
        if (t >= 1) { c.shear_N = 0; return; }
        closest = p0 + std::max(t, 0.0) * seg;
        c.face = t <= 0 && e.start_is_tip_corner ? Face::tip : e.face;
        vb = p.velocity;
        kn_b = p.material.normal_stiffness, ks_b = p.material.shear_stiffness, mu_b = p.material.friction;
        break;
    }
    }
    const Eigen::Vector2d to_b = closest - xa;
    const double gap_centre = to_b.norm();                   // a's centre to b's surface
    const double overlap = ra - gap_centre;
    if (!(overlap > 0)) { c.shear_N = 0; return; }
    const Eigen::Vector2d n = to_b / gap_centre;
    const Eigen::Vector2d t(n.y(), -n.x());
    const Eigen::Vector2d point = xa + (ra - 0.5 * overlap) * n;   // midway through the overlap

    // b's velocity relative to a's at the contact point
    const Eigen::Vector2d va = Eigen::Vector2d(vx_[a], vy_[a]) + spin_cross(w_[a], point - xa);
    const Eigen::Vector2d vb_point = vb + (c.key.kind == BodyKind::disc ? spin_cross(wb, point - xb) : Eigen::Vector2d(0, 0));
    const Eigen::Vector2d v = vb_point - va;

    LinearContactInput in;
    in.overlap = overlap;
    in.vn = v.dot(n);
    in.vt = v.dot(t);
    in.kn = series_stiffness(kn_[a], kn_b);
    in.ks = series_stiffness(ks_[a], ks_b);
    in.mu = frictionless_ ? 0.0 : std::min(mu_[a], mu_b);
    const double m_eff = 1 / (inv_mass_[a] + inv_mass_b);    // a wall or pile: infinite mass
    in.damping_c = viscous_dashpot(settings_.viscous_damping, m_eff, in.kn);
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
    if (c.key.kind != BodyKind::disc) out[work_out] = -on_b.dot(vb) * settings_.time_step;
}

// contact forces summed onto the discs in key order (one thread: the order fixes the rounding)
void SoftSolver::accumulate(std::vector<std::array<double, 6>>& per)
{
    std::fill(fx_.begin(), fx_.end(), 0.0);
    std::fill(fy_.begin(), fy_.end(), 0.0);
    std::fill(torque_.begin(), torque_.end(), 0.0);
    double elastic = 0, work = 0;
    for (std::size_t k = 0; k < contacts_.size(); ++k) {
        const SoftContact& c = contacts_[k];
        if (!c.touching) continue;
        const std::array<double, 6>& o = per[k];
        const Eigen::Vector2d f(o[fx_on_b], o[fy_on_b]), p(o[px], o[py]);
        const std::int64_t a = slot_of_id_[c.key.a];
        fx_[a] -= f.x();
        fy_[a] -= f.y();
        torque_[a] -= cross(p - Eigen::Vector2d(x_[a], y_[a]), f);
        if (c.key.kind == BodyKind::disc) {
            const std::int64_t b = slot_of_id_[c.key.b];
            fx_[b] += f.x();
            fy_[b] += f.y();
            torque_[b] += cross(p - Eigen::Vector2d(x_[b], y_[b]), f);
        }
        elastic += o[energy_out];
        work += o[work_out];
    }
    energy_.elastic_J = elastic;
    energy_.work_J += work;
}

// leapfrog with PFC's local damping on each degree of freedom (independent per disc)
void SoftSolver::integrate()
{
    const double dt = settings_.time_step, alpha = settings_.damping;
    const std::int64_t n = std::int64_t(id_.size());
#pragma omp parallel for schedule(static) num_threads(settings_.threads > 0 ? settings_.threads : 1) if (n > 2000)
    for (std::int64_t i = 0; i < n; ++i) {
        const double fx = fx_[i] + mass_[i] * gravity_.x(), fy = fy_[i] + mass_[i] * gravity_.y();
        vx_[i] += dt * locally_damped(fx, vx_[i], alpha) * inv_mass_[i];
        vy_[i] += dt * locally_damped(fy, vy_[i], alpha) * inv_mass_[i];
        w_[i] += dt * locally_damped(torque_[i], w_[i], alpha) * inv_inertia_[i];
        x_[i] += dt * vx_[i];
        y_[i] += dt * vy_[i];
    }
    // energy: kinetic now, gravity's work over the step (serial: a fixed order of the sums)
    double kinetic = 0, gravity_work = 0;
    for (std::int64_t i = 0; i < n; ++i) {
        const double m = 1 / inv_mass_[i], I = 1 / inv_inertia_[i];
        kinetic += 0.5 * m * (vx_[i] * vx_[i] + vy_[i] * vy_[i]) + 0.5 * I * w_[i] * w_[i];
        gravity_work += mass_[i] * (gravity_.x() * vx_[i] + gravity_.y() * vy_[i]) * dt;
    }
    energy_.kinetic_J = kinetic;
    energy_.work_J += gravity_work;
}

void SoftSolver::step()
{
    // forces at x(t): each contact on its own (any thread), then summed in key order
    scratch_.resize(contacts_.size());
    const std::int64_t m = std::int64_t(contacts_.size());
#pragma omp parallel for schedule(static) num_threads(settings_.threads > 0 ? settings_.threads : 1) if (m > 4000)
    for (std::int64_t k = 0; k < m; ++k) contact_force(contacts_[k], scratch_[k]);
    if (reset_energy_) energy_.work_J = 0;
    accumulate(scratch_);
    integrate();
    if (reset_energy_) {
        double scale = 0;
        const double g = gravity_.norm();
        for (std::size_t i = 0; i < id_.size(); ++i) scale += mass_[i] * g * r_[i];
        energy_.scale_J = scale;
        energy_.reference_J = energy_.kinetic_J + energy_.elastic_J;
        energy_.work_J = 0;
        energy_.reference_step = 0;
        reset_energy_ = false;
    }
    ++energy_.reference_step;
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
