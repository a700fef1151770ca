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

// a disc-disc overlap deeper than this fraction of the smaller radius is deep: the smaller disc's
// centre is past the other's surface (series.csv deep_overlaps, docs/health.md)
constexpr double deep_overlap_fraction = 1.0;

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
    std::int64_t deep_overlaps = 0;           // loaded disc-disc contacts deeper than deep_overlap_fraction

    // The one rule of a step's extremes, on every path that sums contacts (the soft solver's serial
    // and threaded walks, add_to_summary_at): the largest normal force of a loaded contact, and the
    // deepest two-disc overlap, of equal ones the first met in the walk's order; the deep ones counted.
    void add_force(double normal_N) { max_contact_N = std::max(max_contact_N, normal_N); }
    void add_overlap(double fraction, std::int64_t a, std::int64_t b)
    {
        if (fraction > deep_overlap_fraction) ++deep_overlaps;
        note_deepest(fraction, a, b);
    }
    // the deepest alone (a threaded walk counts its deep overlaps by part)
    void note_deepest(double fraction, std::int64_t a, std::int64_t b)
    {
        if (!(fraction > max_overlap_fraction)) return;
        max_overlap_fraction = fraction;
        overlap_ids[0] = a;
        overlap_ids[1] = b;
    }
};

// add_overlap's rule where threads each walk a part of the contacts: a part's deepest, with its
// place in the whole walk's order (`at`), so that parts merged in any order keep the deepest and,
// of equal ones, the first in that order, as one walk with add_overlap would
struct DeepestOverlap {
    double fraction = 0;                      // where it started (nothing shallower counts)
    std::int64_t at = -1;                     // -1: none deeper than that yet
    void offer(double f, std::int64_t place)
    {
        if (f > fraction || (f == fraction && at >= 0 && place < at)) fraction = f, at = place;
    }
    void merge(const DeepestOverlap& o)
    {
        if (o.at >= 0 && (o.fraction > fraction || (o.fraction == fraction && (at < 0 || o.at < at)))) *this = o;
    }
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
// summary.load (< 0: removed since the step, its side is skipped). `load_N` (N) is the force the
// breakage rule reads on the discs' sides: the normal force unless given (box2d's load window).
template <class SlotOf>
inline void add_to_summary_at(ContactSummary& s, SlotOf slot_of, const BodyRef& a, const BodyRef& b, double normal_N,
                              double tangent_N, const Eigen::Vector2d& normal, double overlap_fraction,
                              double load_N = std::nan(""))
{
    if (std::isnan(load_N)) load_N = normal_N;
    s.add_force(normal_N);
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
        if (slot >= 0) add_contact(s.load[slot], load_N, normal);
        else both_present = false;
    }
    // the deepest overlap of two discs, relative to the smaller one
    if (a.kind == BodyKind::disc && b.kind == BodyKind::disc && both_present) s.add_overlap(overlap_fraction, a.index, b.index);
}

// the same for `particles` (load by particle slot); an unknown overlap (NaN) is taken from the positions
inline void add_to_summary(ContactSummary& s, const Particles& particles, const BodyRef& a, const BodyRef& b,
                           double normal_N, double tangent_N, const Eigen::Vector2d& normal,
                           double overlap_fraction = std::nan(""), double load_N = std::nan(""))
{
    auto slot_of = [&](std::int64_t id) { return particles.slot_of(id); };
    if (std::isnan(overlap_fraction) && a.kind == BodyKind::disc && b.kind == BodyKind::disc) {
        const std::int64_t i = slot_of(a.index), j = slot_of(b.index);
        if (i >= 0 && j >= 0) {
            const double ri = particles.radius[i], rj = particles.radius[j];
            const double dx = particles.x[i] - particles.x[j], dy = particles.y[i] - particles.y[j];
            overlap_fraction = (ri + rj - std::sqrt(dx * dx + dy * dy)) / std::min(ri, rj);
        }
    }
    add_to_summary_at(s, slot_of, a, b, normal_N, tangent_N, normal, overlap_fraction, load_N);
}

} // namespace crushbox
