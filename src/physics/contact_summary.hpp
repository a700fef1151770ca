#pragma once
// What the model needs from one step's contacts: per-disc loads for the breakage rule,
// the forces on walls and piles, the largest force and the deepest overlap.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "physics/breakage_rule.hpp"
#include "physics/engine.hpp"

namespace crushbox {

// vertical resistance on a pile (N, upward positive), split by face
struct PileForces {
    double tip_N = 0;
    double outer_shaft_N = 0;
    double inner_shaft_N = 0;
    double total_N() const { return tip_N + outer_shaft_N + inner_shaft_N; }
};

// what one step's contacts put on the walls and piles, and its extremes: copied as a unit (an
// engine's own summary into the model's; kept through the re-summary after a breakage pass, whose
// removed parents pushed on walls and piles during the step)
struct StepForces {
    std::array<double, 4> wall_N{};           // N, normal force on each Wall (>= 0)
    double container_down_N = 0;              // N, downward force of the discs on all walls (normal and friction)
    std::vector<PileForces> piles;            // per pile
    double max_contact_N = 0;                 // N, the largest normal force of any contact
    double max_overlap_fraction = 0;          // deepest disc-disc overlap / smaller radius
    std::int64_t overlap_ids[2] = {-1, -1};   // the pair with that overlap
};

// a step's forces and the per-disc loads the breakage rule reads (re-summarized after a breakage pass)
struct ContactSummary : StepForces {
    std::vector<LoadState> load;              // per particle slot: coordination, P1 and its direction
};

// the summary of a list of contacts (what Engine::summarize does unless an engine walks its own)
void summarize_contacts(const std::vector<ContactForce>& contacts, const Particles& particles, int pile_count,
                        ContactSummary& summary);

// the two halves of summarize_contacts, for an engine that walks its own contact records
void begin_summary(std::size_t disc_count, int pile_count, ContactSummary& summary);

// what a loaded contact puts on a wall or pile: `force_on_body` (N) is the force on that body
inline void add_body_force(ContactSummary& s, const BodyRef& body, double normal_N, const Eigen::Vector2d& force_on_body)
{
    if (body.kind == BodyKind::wall) {
        s.wall_N[body.index] += normal_N;
        s.container_down_N -= force_on_body.y();
    } else if (body.kind == BodyKind::pile) {
        PileForces& p = s.piles[body.index];
        const double up = force_on_body.y();
        if (body.face == Face::tip) p.tip_N += up;
        else if (body.face == Face::outer_shaft) p.outer_shaft_N += up;
        else p.inner_shaft_N += up;
    }
}

// one loaded contact: normal force (N), signed tangential force along (normal.y, -normal.x) (N), unit
// normal a to b; two discs' overlap / the smaller radius. `slot_of(id)` gives a disc's slot in
// summary.load (< 0: removed since the step, its side is skipped).
template <class SlotOf>
inline void add_to_summary_at(ContactSummary& s, SlotOf slot_of, const BodyRef& a, const BodyRef& b, double normal_N,
                              double tangent_N, const Eigen::Vector2d& normal, double overlap_fraction)
{
    s.max_contact_N = std::max(s.max_contact_N, normal_N);
    const Eigen::Vector2d on_b = contact_force_on_b(normal_N, tangent_N, normal);
    // each side: a disc gets a loaded contact; a wall or pile gets the force the other side puts on it
    bool both_present = true;
    for (int side = 0; side < 2; ++side) {
        const BodyRef& self = side == 0 ? a : b;
        if (self.kind != BodyKind::disc) {
            add_body_force(s, self, normal_N, side == 0 ? Eigen::Vector2d(-on_b) : on_b);
            continue;
        }
        const std::int64_t slot = slot_of(self.index);
        if (slot >= 0) add_contact(s.load[slot], normal_N, normal);
        else both_present = false;
    }
    // the deepest overlap of two discs, relative to the smaller one
    if (a.kind == BodyKind::disc && b.kind == BodyKind::disc && both_present && overlap_fraction > s.max_overlap_fraction) {
        s.max_overlap_fraction = overlap_fraction;
        s.overlap_ids[0] = a.index;
        s.overlap_ids[1] = b.index;
    }
}

// the same for `particles` (load by particle slot); an unknown overlap (NaN) is taken from the positions
inline void add_to_summary(ContactSummary& s, const Particles& particles, const BodyRef& a, const BodyRef& b,
                           double normal_N, double tangent_N, const Eigen::Vector2d& normal,
                           double overlap_fraction = std::nan(""))
{
    auto slot_of = [&](std::int64_t id) { return particles.slot_of_id[id]; };
    if (std::isnan(overlap_fraction) && a.kind == BodyKind::disc && b.kind == BodyKind::disc) {
        const std::int64_t i = slot_of(a.index), j = slot_of(b.index);
        if (i >= 0 && j >= 0) {
            const double ri = particles.radius[i], rj = particles.radius[j];
            const double dx = particles.x[i] - particles.x[j], dy = particles.y[i] - particles.y[j];
            overlap_fraction = (ri + rj - std::sqrt(dx * dx + dy * dy)) / std::min(ri, rj);
        }
    }
    add_to_summary_at(s, slot_of, a, b, normal_N, tangent_N, normal, overlap_fraction);
}

} // namespace crushbox
