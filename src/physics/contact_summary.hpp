#pragma once
// What the model needs from one step's contacts: per-disc loads for the breakage rule,
// the forces on walls and piles, the largest force and the deepest overlap.
#include <array>
#include <vector>

#include "breakage_rule.hpp"
#include "engine.hpp"

namespace crushbox {

// vertical resistance on a pile (N, upward positive), split by face
struct PileForces {
    double tip_N = 0;
    double outer_shaft_N = 0;
    double inner_shaft_N = 0;
    double total_N() const { return tip_N + outer_shaft_N + inner_shaft_N; }
};

struct ContactSummary {
    std::vector<LoadState> load;              // per particle slot: coordination, P1 and its direction
    std::array<double, 4> wall_N{};           // N, normal force on each Wall (>= 0)
    double container_down_N = 0;              // N, downward force of the discs on all walls (normal and friction)
    std::vector<PileForces> piles;            // per pile
    double max_contact_N = 0;                 // N, the largest normal force of any contact
    double max_overlap_fraction = 0;          // deepest disc-disc overlap / smaller radius
    std::int64_t overlap_ids[2] = {-1, -1};   // the pair with that overlap
};

void summarize_contacts(const std::vector<ContactForce>& contacts, const Particles& particles, int pile_count,
                        ContactSummary& summary);

} // namespace crushbox
