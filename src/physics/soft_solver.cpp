#include "physics/soft_solver.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "model/constants.hpp"
#include "physics/linear_contact.hpp"
#include "physics/soft_contact.hpp"

namespace crushbox {

SoftSolver::SoftSolver(const EngineSettings& s) : settings_(s), gravity_(s.gravity) {}

void SoftSolver::add_disc(const Disc& d, const ContactMaterial& m)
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
    slots_.add(d.id);
    discs_.push_back(b);
    sums_.push_back(DiscSum{});
    levels_.push_back(std::uint8_t(level_of(b, disc_stiffness())));
    body_levels_.push_back(std::uint8_t(level_of(b, settings_.stiffest_contact)));
    summary_current_ = false;
    reset_energy_ = true;
}

std::size_t SoftSolver::remove_disc(std::int64_t id)
{
    const std::size_t hole = slots_.remove(id);
    SlotMap::fill_hole(discs_, hole);
    SlotMap::fill_hole(sums_, hole);
    SlotMap::fill_hole(levels_, hole);
    SlotMap::fill_hole(body_levels_, hole);
    contacts_stale_ = true;
    summary_current_ = false;
    reset_energy_ = true;
    return hole;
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

// the least L at which time_step / 2^L is within the disc's stable step, safety x sqrt(m / k) with its
// inertial mass on a contact of stiffness k (on the stiffest contact, the rule of time_step: auto,
// time_step_choice.hpp), at most multirate_levels
int SoftSolver::level_of(const DiscState& d, double k) const
{
    if (settings_.multirate_levels <= 0 || !(k > 0)) return 0;
    const double stable = settings_.safety * std::sqrt(d.inertial_mass / k);
    int level = 0;
    while (level < settings_.multirate_levels && std::ldexp(settings_.time_step, -level) > stable) ++level;
    return level;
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
    incidence_stale_ = true;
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
    incidence_stale_ = true;
}

// leapfrog with PFC's local damping on each degree of freedom (independent per disc); the energy
// sums (kinetic now, gravity's work over the step) in slot order, however many threads
void SoftSolver::integrate(bool parallel)
{
    const double dt = settings_.time_step, alpha = settings_.damping;
    const Eigen::Vector2d g = gravity_;
    auto move = [&](DiscState& d, std::size_t i) {
        const DiscSum& f = sums_[i];
        const double fx = f.fx + d.mass * g.x(), fy = f.fy + d.mass * g.y();
        d.vx += dt * locally_damped(fx, d.vx, alpha) * d.inv_mass;
        d.vy += dt * locally_damped(fy, d.vy, alpha) * d.inv_mass;
        d.w += dt * locally_damped(f.torque, d.w, alpha) * d.inv_inertia;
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
    begin_summary(discs_.size(), int(piles_.size()), summary_);
    // multi-rate only where a contact needs a finer step (soft_multirate.cpp), on one thread
    if (settings_.multirate_levels > 0) {
        last_step_levels_ = assign_contact_levels();
        if (needs_sub_steps()) {
            last_step_threaded_ = false;
            step_multirate(last_step_levels_);
            finish_step();
            return;
        }
    }
    // threads pay only on large scenes (solver.threads_from)
    const bool threaded = this->threaded();
    last_step_threaded_ = threaded;
    if (threaded) contact_forces_threaded();
    else {
        std::fill(sums_.begin(), sums_.end(), DiscSum{});
        contact_forces_serial();
    }
    double elastic = 0;   // slot order
    for (const DiscSum& f : sums_) elastic += f.elastic_J;
    energy_.elastic_J = elastic;
    integrate(threaded);
    finish_step();
}

// the energy reference, the summary's validity, and the walls and piles on their targets
void SoftSolver::finish_step()
{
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
    // the contacts' springs and, until the first step has found their contacts again, the restored
    // ones (set_shear_springs) of pairs not known yet, in key order: an engine just rebuilt from
    // springs gives them back
    auto by_key = [](const SoftContact& l, const SoftContact& r) { return l.key < r.key; };
    std::vector<const SoftContact*> with_spring;
    for (const SoftContact& c : contacts_)
        if (c.shear_N != 0) with_spring.push_back(&c);
    const std::size_t known = with_spring.size();
    for (const SoftContact& p : pending_springs_) {
        const auto at = std::lower_bound(contacts_.begin(), contacts_.end(), p, by_key);
        if (p.shear_N != 0 && (at == contacts_.end() || !(at->key == p.key))) with_spring.push_back(&p);
    }
    if (with_spring.size() > known)
        std::inplace_merge(with_spring.begin(), with_spring.begin() + std::ptrdiff_t(known), with_spring.end(),
                           [](const SoftContact* l, const SoftContact* r) { return l->key < r->key; });
    std::vector<ShearSpring> springs;
    springs.reserve(with_spring.size());
    for (const SoftContact* c : with_spring) {
        ShearSpring s;
        s.a = BodyRef{BodyKind::disc, c->key.a, Face::tip};
        s.b = BodyRef{c->key.kind, c->key.b, c->face};
        s.feature = c->key.feature;
        s.shear_N = c->shear_N;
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
        c.face = s.b.face;
        c.shear_N = s.shear_N;
        fresh.push_back(c);
    }
    std::sort(fresh.begin(), fresh.end(), [](const SoftContact& l, const SoftContact& r) { return l.key < r.key; });
    pending_springs_ = std::move(fresh);
}

} // namespace crushbox
