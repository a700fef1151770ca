// The soft solver's contact walk: each candidate's geometry and law at x(t), and the sums onto the
// discs, the walls and piles, the energy and the model's contact summary.
//
// One thread walks the contacts in key order and adds each to its two bodies as it goes. Several
// threads compute every contact on its own, then each disc sums its contacts in the same key order
// (incident_ lists them), and one thread adds the contacts with walls and piles: every sum sees the
// same terms in the same order either way, so the files do not depend on solver.threads.
#include <algorithm>
#include <cmath>
#include <omp.h>

#include "physics/contact_geometry.hpp"
#include "physics/linear_contact.hpp"
#include "physics/soft_solver.hpp"

namespace crushbox {

// what a contact's law needs from its two bodies, fixed while they exist (kept in the contact)
void SoftSolver::cache_law(SoftContact& c) const
{
    const DiscState& A = discs_[c.slot_a];
    double kn_b = 0, ks_b = 0, mu_b = 0, inv_mass_b = 0;
    c.inv_min_radius = 0;
    switch (c.key.kind) {
    case BodyKind::disc: {
        const DiscState& B = discs_[c.slot_b];
        kn_b = B.kn, ks_b = B.ks, mu_b = B.mu, inv_mass_b = B.inv_mass;
        c.inv_min_radius = 1 / std::min(A.r, B.r);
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
    c.half_compliance = c.ks > 0 ? 0.5 / c.ks : 0.0;
    const double m_eff = 1 / (A.inv_mass + inv_mass_b);   // a wall or pile: infinite mass
    c.damping_c = settings_.viscous_damping > 0 ? viscous_dashpot(settings_.viscous_damping, m_eff, c.kn) : 0.0;
}

// the geometry and force of one candidate, at x(t) with v(t - dt/2); writes only to c and out.
// False when apart (the shear spring is released). `tau` (s) into a multi-rate step the walls and
// piles have moved on by their velocity; `dt` is the contact's step (the shear spring's increment).
[[gnu::always_inline]] inline bool SoftSolver::contact_force(SoftContact& c, ContactLoad& out, double dt, double tau) const
{
    c.touching = false;
    const DiscState& A = discs_[c.slot_a];
    const double ra = A.r;

    // the normal n (a to b), the overlap (contact_geometry.hpp), and b's velocity at the contact point
    ContactGeometry g;
    double vbx = 0, vby = 0, wb = 0, rb_lever = 0;   // rb_lever: b's centre to the point (discs)
    switch (c.key.kind) {
    case BodyKind::disc: {
        const DiscState& B = discs_[c.slot_b];
        if (!disc_disc_contact(A.x, A.y, ra, B.x, B.y, B.r, g)) { c.shear_N = 0; return false; }
        vbx = B.vx, vby = B.vy, wb = B.w;
        rb_lever = B.r - 0.5 * g.overlap;
        c.overlap_fraction = g.overlap * c.inv_min_radius;
        break;
    }
    case BodyKind::wall: {
        const Box& w = walls_[c.key.b];
        Eigen::Vector2d lo = w.lo, hi = w.hi;
        if (tau != 0) {
            lo += tau * w.velocity;
            hi += tau * w.velocity;
        }
        if (!disc_box_contact(A.x, A.y, ra, lo.x(), lo.y(), hi.x(), hi.y(), g)) { c.shear_N = 0; return false; }
        vbx = w.velocity.x(), vby = w.velocity.y();
        break;
    }
    case BodyKind::pile: {
        const Pile& p = piles_[c.key.b];
        const Edge& e = p.edges[c.key.feature];
        Eigen::Vector2d p0 = p.position + e.p0;
        if (tau != 0) p0 = (p.position + tau * p.velocity) + e.p0;
        const Eigen::Vector2d seg = e.p1 - e.p0;
        double t = 0;
        if (!disc_edge_contact(A.x, A.y, ra, p0.x(), p0.y(), seg.x(), seg.y(), g, t)) { c.shear_N = 0; return false; }
        c.face = t <= 0 && e.start_is_tip_corner ? Face::tip : e.face;
        vbx = p.velocity.x(), vby = p.velocity.y();
        break;
    }
    }
    const double nx = g.nx, ny = g.ny, overlap = g.overlap;
    const double tx = ny, ty = -nx;                 // the tangent
    const double ra_lever = ra - 0.5 * overlap;     // a's centre to the point, midway through the overlap

    // b's velocity relative to a's at the contact point (w x r for r = lever n: w lever (-n.y, n.x) = -w lever t)
    const double spin = wb * rb_lever + A.w * ra_lever;
    const double vx = vbx + spin * tx - A.vx, vy = vby + spin * ty - A.vy;

    LinearContactInput in;
    in.overlap = overlap;
    in.vn = vx * nx + vy * ny;
    in.vt = vx * tx + vy * ty;
    in.kn = c.kn;
    in.ks = c.ks;
    in.half_compliance = c.half_compliance;
    in.mu = frictionless_ ? 0.0 : c.mu;
    in.damping_c = c.damping_c;
    in.dt = dt;
    in.shear_N = c.shear_N;
    const LinearContactForce f = linear_contact(in);

    c.touching = true;
    c.shear_N = f.shear_N;
    c.normal_N = f.normal_N;
    c.lever_a = ra_lever;
    c.normal = Eigen::Vector2d(nx, ny);
    const Eigen::Vector2d on_b = contact_force_on_b(f.normal_N, f.shear_N, c.normal);
    out.fx = on_b.x();
    out.fy = on_b.y();
    // r x F with r = -lever n from each centre... : the normal part has no moment, the tangential one
    // turns a by ra_lever Fs and b by rb_lever Fs (n x t = -1)
    out.torque_a = ra_lever * f.shear_N;
    out.torque_b = rb_lever * f.shear_N;
    out.energy_J = f.energy_J;
    // a moving wall or pile works on a through the contact: -on_b . v_b dt
    out.work_J = c.key.kind != BodyKind::disc ? -(out.fx * vbx + out.fy * vby) * dt : 0.0;
    return true;
}

// a wall's or pile's side of a touching contact: its force in the summary, its work on the disc
inline void SoftSolver::add_body_side(const SoftContact& c, const ContactLoad& o, double& work)
{
    work += o.work_J;
    if (c.normal_N > 0) add_body_force(summary_, BodyRef{c.key.kind, c.key.b, c.face}, c.normal_N, Eigen::Vector2d(o.fx, o.fy));
}

// a loaded contact's part of the model's summary: the one rule of apply() and of the multi-rate
// step's summarize_contact (soft_multirate.cpp, from each contact's last evaluation)
namespace {
inline void add_loaded_contact(ContactSummary& summary, const SoftContact& c, const ContactLoad& o)
{
    if (!(c.normal_N > 0)) return;
    summary.add_force(c.normal_N);
    add_contact(summary.load[c.slot_a], c.normal_N, c.normal);
    if (c.slot_b < 0) {
        add_body_force(summary, BodyRef{c.key.kind, c.key.b, c.face}, c.normal_N, Eigen::Vector2d(o.fx, o.fy));
        return;
    }
    add_contact(summary.load[c.slot_b], c.normal_N, c.normal);
    summary.add_overlap(c.overlap_fraction, c.key.a, c.key.b);
}
} // namespace

// one touching contact onto its bodies and into the model's summary (key order fixes the rounding)
inline void SoftSolver::apply(const SoftContact& c, const ContactLoad& o, double& work)
{
    DiscSum& sa = sums_[c.slot_a];
    sa.fx -= o.fx;
    sa.fy -= o.fy;
    sa.torque += o.torque_a;
    sa.elastic_J += o.energy_J;
    if (c.slot_b < 0) {
        work += o.work_J;
    } else {
        DiscSum& sb = sums_[c.slot_b];
        sb.fx += o.fx;
        sb.fy += o.fy;
        sb.torque += o.torque_b;
    }
    add_loaded_contact(summary_, c, o);
}

// the multi-rate step's contact (soft_multirate.cpp), out of line
bool SoftSolver::contact_force_at(SoftContact& c, ContactLoad& out, double dt, double tau) const
{
    return contact_force(c, out, dt, tau);
}

void SoftSolver::summarize_contact(const SoftContact& c, const ContactLoad& o) { add_loaded_contact(summary_, c, o); }

void SoftSolver::contact_forces_serial()
{
    double work = 0;
    ContactLoad o;
    for (SoftContact& c : contacts_)
        if (contact_force(c, o, settings_.time_step, 0.0)) apply(c, o, work);
    energy_.work_J += work;
}

// each disc's contacts in key order (the contact index and whether the disc is b), and the
// contacts with walls and piles
void SoftSolver::build_incidence()
{
    const std::size_t n = discs_.size();
    incident_begin_.assign(n + 1, 0);
    for (const SoftContact& c : contacts_) {
        ++incident_begin_[std::size_t(c.slot_a) + 1];
        if (c.slot_b >= 0) ++incident_begin_[std::size_t(c.slot_b) + 1];
    }
    for (std::size_t i = 0; i < n; ++i) incident_begin_[i + 1] += incident_begin_[i];
    incident_.resize(incident_begin_[n]);
    std::vector<std::uint32_t> next(incident_begin_.begin(), incident_begin_.end() - 1);
    body_contacts_.clear();
    for (std::uint32_t k = 0; k < std::uint32_t(contacts_.size()); ++k) {
        const SoftContact& c = contacts_[k];
        incident_[next[std::size_t(c.slot_a)]++] = 2 * k;
        if (c.slot_b >= 0) incident_[next[std::size_t(c.slot_b)]++] = 2 * k + 1;
        else body_contacts_.push_back(k);
    }
    incidence_stale_ = false;
}

void SoftSolver::contact_forces_threaded()
{
    if (incidence_stale_) build_incidence();
    loads_.resize(contacts_.size());
    const std::int64_t m = std::int64_t(contacts_.size()), n = std::int64_t(discs_.size());
    // the largest force and the deepest two-disc overlap, by part (StepForces' rule, DeepestOverlap)
    DeepestOverlap deepest{summary_.max_overlap_fraction, -1};
    double max_N = summary_.max_contact_N;
    std::int64_t deep = 0;
#pragma omp parallel num_threads(settings_.threads)
    {
#pragma omp for schedule(static)
        for (std::int64_t k = 0; k < m; ++k) {
            SoftContact& c = contacts_[k];
            ContactLoad& o = loads_[k];
            o.touching = contact_force(c, o, settings_.time_step, 0.0);
            o.two_discs = c.slot_b >= 0;
            o.normal_N = c.normal_N;
            o.nx = c.normal.x();
            o.ny = c.normal.y();
            o.overlap_fraction = c.overlap_fraction;
        }
        DeepestOverlap my_deepest = deepest;
        double my_max_N = max_N;
        std::int64_t my_deep = 0;
#pragma omp for schedule(static)
        for (std::int64_t i = 0; i < n; ++i) {
            double fx = 0, fy = 0, torque = 0, elastic = 0;
            LoadState& load = summary_.load[i];
            for (std::uint32_t e = incident_begin_[i]; e < incident_begin_[i + 1]; ++e) {
                const std::uint32_t k = incident_[e] >> 1;
                const ContactLoad& o = loads_[k];
                if (!o.touching) continue;
                if (incident_[e] & 1) {
                    fx += o.fx;
                    fy += o.fy;
                    torque += o.torque_b;
                } else {
                    fx -= o.fx;
                    fy -= o.fy;
                    torque += o.torque_a;
                    elastic += o.energy_J;
                    if (o.normal_N > 0) {
                        my_max_N = std::max(my_max_N, o.normal_N);
                        if (o.two_discs) {
                            my_deepest.offer(o.overlap_fraction, k);
                            if (o.overlap_fraction > deep_overlap_fraction) ++my_deep;
                        }
                    }
                }
                if (o.normal_N > 0) add_contact(load, o.normal_N, Eigen::Vector2d(o.nx, o.ny));
            }
            sums_[i] = DiscSum{fx, fy, torque, elastic};
        }
#pragma omp critical
        {
            max_N = std::max(max_N, my_max_N);
            deepest.merge(my_deepest);
            deep += my_deep;
        }
    }
    summary_.add_force(max_N);
    summary_.deep_overlaps += deep;
    if (deepest.at >= 0) summary_.note_deepest(deepest.fraction, contacts_[deepest.at].key.a, contacts_[deepest.at].key.b);
    double work = 0;
    for (std::uint32_t k : body_contacts_)
        if (contacts_[k].touching) add_body_side(contacts_[k], loads_[k], work);
    energy_.work_J += work;
}

} // namespace crushbox
