// The soft solver's multi-rate step (solver.multirate_levels; docs/multirate.md).
//
// A disc whose stable step is shorter than the step has a level L (SoftSolver::level_of): it needs
// time_step / 2^L. A contact is taken at the finer level of its two discs (a wall or pile: the
// disc's on the stiffest wall or pile, solver.multirate_by_contact). With `top` the finest level of
// the step's contacts and discs, the step is 2^top sub-steps of h = time_step / 2^top; a contact of
// level L is taken at every 2^(top - L)-th of them, at the positions then, and gives each of its
// discs the impulse force x time_step / 2^L at once. Between impulses a disc drifts at its
// velocity: its position at an instant is its position at its last impulse plus its velocity times
// the time since, worked out when one of its contacts is taken and at the end of the step. This is
// the asynchronous leapfrog of Lew, Marsden, Ortiz & West (2003, "Asynchronous variational
// integrators"): each contact is a leapfrog at its own step, momentum is conserved, and with one
// level it is the one-rate step.
//
// A candidate pair that is apart changes no bit, as in the one-rate step: the broad phase may or may
// not hold it (a resumed run's broad phase holds other such pairs than the run that was never
// stopped). So a disc's position at an instant does not depend on how often its contacts asked for
// it; `top` is never coarser than any disc's own level, and a finer `top` only adds sub-steps where
// nothing touches; and whether a step is multi-rate at all is decided by the discs' levels, not by
// the contacts' (SoftSolver::needs_sub_steps).
//
// Gravity and PFC's local damping act on a disc at its own level's instants, over its own step, where
// every one of its contacts is taken (a contact's level is never coarser than its discs'): local
// damping, alpha |F| against the velocity, is not linear in F, so it is taken on the disc's total
// force F as the one-rate step takes it, never contact by contact (that would add alpha |F| to every
// impulse that resists the motion and take it from every one that drives it).
//
// One thread, in key order at every instant, so the files do not depend on solver.threads. The
// step's summary is taken from each contact's last evaluation; with breakage.judge_sub_steps, a disc
// on a finer level that had at most max_coordination loaded contacts at one of its own sub-steps is
// summarised by the one of those with the largest P1, so that breakage judges it as often as it moves.
#include <algorithm>
#include <cmath>

#include "physics/linear_contact.hpp"
#include "physics/soft_solver.hpp"

namespace crushbox {

bool SoftSolver::needs_sub_steps() const
{
    for (std::size_t i = 0; i < levels_.size(); ++i)
        if (levels_[i] > 0 || body_levels_[i] > 0) return true;
    return false;
}

int SoftSolver::assign_contact_levels()
{
    // never coarser than any disc's own level, whether or not it has a contact now
    int top = 0;
    for (std::uint8_t level : levels_) top = std::max(top, int(level));
    for (SoftContact& c : contacts_) {
        int level = c.slot_b >= 0 ? std::max(levels_[std::size_t(c.slot_a)], levels_[std::size_t(c.slot_b)])
                                  : body_levels_[std::size_t(c.slot_a)];
        c.level = std::uint8_t(level);
        top = std::max(top, level);
    }
    return top;
}

void SoftSolver::step_multirate(int top)
{
    const double dt = settings_.time_step, alpha = settings_.damping;
    const int sub_steps = 1 << top;
    const double h = std::ldexp(dt, -top);
    const Eigen::Vector2d g = gravity_;
    const std::size_t n = discs_.size();

    by_level_.resize(std::size_t(top) + 1);
    for (auto& contacts : by_level_) contacts.clear();
    for (std::uint32_t k = 0; k < std::uint32_t(contacts_.size()); ++k) by_level_[contacts_[k].level].push_back(k);
    loads_.resize(contacts_.size());
    packed_begin_.assign(std::size_t(top) + 2, 0);
    packed_contacts_.clear();
    for (int level = 1; level <= top; ++level) {
        packed_begin_[std::size_t(level)] = packed_contacts_.size();
        for (std::uint32_t k : by_level_[std::size_t(level)]) packed_contacts_.push_back(contacts_[k]);
    }
    packed_begin_[std::size_t(top) + 1] = packed_contacts_.size();
    // every contact is taken at the first sub-step, which writes its load (only `touching` when apart)
    packed_loads_.resize(packed_contacts_.size());
    // the discs of each level above 0 (`top` is never coarser than a disc's level)
    fine_discs_.resize(std::size_t(top) + 1);
    for (auto& discs : fine_discs_) discs.clear();
    for (std::uint32_t i = 0; i < std::uint32_t(n); ++i)
        if (levels_[i] > 0) fine_discs_[std::min<int>(levels_[i], top)].push_back(i);
    sub_step_.assign(n, 0);
    kicked_.assign(n, 0);
    kicks_.clear();
    std::fill(sums_.begin(), sums_.end(), DiscSum{});
    forces_.assign(n, DiscSum{});
    const int judged = settings_.judge_sub_steps;   // max_coordination, or -1
    if (judged >= 0) {
        instant_load_.assign(n, LoadState{});
        critical_load_.assign(n, LoadState{});
        critical_found_.assign(n, 0);
    }

    double work = 0, gravity_work = 0;
    // a disc's position at sub-step s: where it was at its last kick (sub_step_, anchor_) plus its
    // velocity since, taken from the anchor every time, so that the position at an instant does not
    // depend on how many contacts, touching or apart, asked for it in between
    anchor_.resize(n);
    for (std::size_t i = 0; i < n; ++i) anchor_[i] = {discs_[i].x, discs_[i].y};
    auto drift = [&](std::size_t i, int s) {
        const int behind = s - sub_step_[i];
        if (behind == 0) return;
        DiscState& d = discs_[i];
        const double t = behind * h;
        d.x = anchor_[i][0] + t * d.vx;
        d.y = anchor_[i][1] + t * d.vy;
    };
    // before its velocity changes (a kick, and the end of the step): the disc at sub-step s becomes its anchor
    auto settle = [&](std::size_t i, int s) {
        const int behind = s - sub_step_[i];
        if (behind == 0) return;
        drift(i, s);
        const DiscState& d = discs_[i];
        gravity_work += d.mass * (g.x() * d.vx + g.y() * d.vy) * (behind * h);
        anchor_[i] = {d.x, d.y};
        sub_step_[i] = s;
    };
    auto to_kick = [&](std::size_t i) {
        if (kicked_[i]) return;
        kicked_[i] = 1;
        kicks_.push_back(std::uint32_t(i));
    };

    for (int s = 0; s < sub_steps; ++s) {
        // the contacts due now: every level at the first sub-step, then those whose period divides s
        const int coarsest = s == 0 ? 0 : top - __builtin_ctz(unsigned(s));
        const double tau = s * h;
        for (int level = coarsest; level <= top; ++level) {
            const double step = std::ldexp(dt, -level);
            // level 0 in place (taken once a step), the finer levels from their packed copies
            const std::size_t first = level == 0 ? 0 : packed_begin_[std::size_t(level)];
            const std::size_t count = level == 0 ? by_level_[0].size() : packed_begin_[std::size_t(level) + 1] - first;
            for (std::size_t e = 0; e < count; ++e) {
                SoftContact& c = level == 0 ? contacts_[by_level_[0][e]] : packed_contacts_[first + e];
                ContactLoad& o = level == 0 ? loads_[by_level_[0][e]] : packed_loads_[first + e];
                const std::size_t a = std::size_t(c.slot_a);
                drift(a, s);
                if (c.slot_b >= 0) drift(std::size_t(c.slot_b), s);
                o.touching = contact_force_at(c, o, step, tau);
                if (!o.touching) continue;
                DiscSum& ja = sums_[a];
                DiscSum& fa = forces_[a];
                ja.fx -= step * o.fx;
                ja.fy -= step * o.fy;
                ja.torque += step * o.torque_a;
                fa.fx -= o.fx;
                fa.fy -= o.fy;
                fa.torque += o.torque_a;
                if (judged >= 0) add_contact(instant_load_[a], c.normal_N, c.normal);
                to_kick(a);
                if (c.slot_b < 0) {
                    work += o.work_J;
                    continue;
                }
                const std::size_t b = std::size_t(c.slot_b);
                DiscSum& jb = sums_[b];
                DiscSum& fb = forces_[b];
                jb.fx += step * o.fx;
                jb.fy += step * o.fy;
                jb.torque += step * o.torque_b;
                fb.fx += o.fx;
                fb.fy += o.fy;
                fb.torque += o.torque_b;
                if (judged >= 0) add_contact(instant_load_[b], c.normal_N, c.normal);
                to_kick(b);
            }
        }
        // the discs whose own step begins now (all at the first sub-step)
        if (s == 0)
            for (std::size_t i = 0; i < n; ++i) to_kick(i);
        else
            for (int level = coarsest; level <= top; ++level)
                for (std::uint32_t i : fine_discs_[std::size_t(level)]) to_kick(i);
        for (std::uint32_t i : kicks_) {
            settle(i, s);
            DiscState& d = discs_[i];
            DiscSum& j = sums_[i];
            // at the start of its own step, a disc has every contact's force: gravity and PFC's local
            // damping act on the total over its own step; between, its finer contacts' impulses alone
            const int own = std::min<int>(levels_[i], top);
            if ((s & ((1 << (top - own)) - 1)) == 0) {
                const double step = std::ldexp(dt, -own);
                const DiscSum& f = forces_[i];
                const double fx = f.fx + d.mass * g.x(), fy = f.fy + d.mass * g.y();
                j.fx += step * (d.mass * g.x() + (locally_damped(fx, d.vx, alpha) - fx));
                j.fy += step * (d.mass * g.y() + (locally_damped(fy, d.vy, alpha) - fy));
                j.torque += step * (locally_damped(f.torque, d.w, alpha) - f.torque);
                // every contact of the disc was taken now: its load, if breakage could judge it, and the
                // largest such P1 of the step is what the breakage pass will see
                if (judged >= 0 && own > 0) {
                    const LoadState& now = instant_load_[i];
                    if (now.coordination <= judged && now.p1 > critical_load_[i].p1) {
                        critical_load_[i] = now;
                        critical_found_[i] = 1;
                    }
                }
            }
            if (judged >= 0) instant_load_[i] = LoadState{};
            d.vx += j.fx * d.inv_mass;
            d.vy += j.fy * d.inv_mass;
            d.w += j.torque * d.inv_inertia;
            j = DiscSum{};
            forces_[i] = DiscSum{};
            kicked_[i] = 0;
        }
        kicks_.clear();
    }

    for (int level = 1; level <= top; ++level) {
        std::size_t p = packed_begin_[std::size_t(level)];
        for (std::uint32_t k : by_level_[std::size_t(level)]) {
            contacts_[k].take_evaluation(packed_contacts_[p]);
            const ContactLoad& o = packed_loads_[p++];
            // an apart contact's load is read for `touching` alone
            if (o.touching) loads_[k] = o;
            else loads_[k].touching = false;
        }
    }

    // every disc to the end of the step; the energies, and the summary from each contact's last evaluation
    double kinetic = 0;
    for (std::size_t i = 0; i < n; ++i) {
        settle(i, sub_steps);
        const DiscState& d = discs_[i];
        kinetic += 0.5 * d.inertial_mass * (d.vx * d.vx + d.vy * d.vy) + 0.5 * d.inertia * d.w * d.w;
    }
    double elastic = 0;
    for (std::size_t k = 0; k < contacts_.size(); ++k) {
        if (!loads_[k].touching) continue;
        summarize_contact(contacts_[k], loads_[k]);
        elastic += loads_[k].energy_J;
    }
    // a finer disc that could break at one of its sub-steps is judged on the most critical of them
    if (judged >= 0)
        for (std::size_t i = 0; i < n; ++i)
            if (critical_found_[i]) summary_.load[i] = critical_load_[i];
    energy_.kinetic_J = kinetic;
    energy_.elastic_J = elastic;
    energy_.work_J += work + gravity_work;
}

} // namespace crushbox
