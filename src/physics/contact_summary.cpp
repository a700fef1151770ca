#include "contact_summary.hpp"

#include <cmath>

namespace crushbox {

void summarize_contacts(const std::vector<ContactForce>& contacts, const Particles& particles, int pile_count,
                        ContactSummary& s)
{
    s.load.assign(particles.size(), LoadState{});
    s.wall_N.fill(0);
    s.container_down_N = 0;
    s.piles.assign(pile_count, PileForces{});
    s.max_contact_N = 0;
    s.max_overlap_fraction = 0;
    s.overlap_ids[0] = s.overlap_ids[1] = -1;

    for (const ContactForce& c : contacts) {
        s.max_contact_N = std::max(s.max_contact_N, c.normal_N);
        const Eigen::Vector2d on_b = c.force_on_b();
        // each side: a disc gets a loaded contact; a wall or pile gets the force the other side puts on it
        for (int side = 0; side < 2; ++side) {
            const BodyRef& self = side == 0 ? c.a : c.b;
            const Eigen::Vector2d force_on_self = side == 0 ? Eigen::Vector2d(-on_b) : on_b;
            switch (self.kind) {
            case BodyKind::disc: {
                // a disc removed by a breakage pass since the step has no slot
                const std::int64_t slot = particles.slot_of_id[self.index];
                if (slot >= 0) add_contact(s.load[slot], c.normal_N, c.normal);
                break;
            }
            case BodyKind::wall:
                s.wall_N[self.index] += c.normal_N;
                s.container_down_N -= force_on_self.y();
                break;
            case BodyKind::pile: {
                PileForces& p = s.piles[self.index];
                const double up = force_on_self.y();
                if (self.face == Face::tip) p.tip_N += up;
                else if (self.face == Face::outer_shaft) p.outer_shaft_N += up;
                else p.inner_shaft_N += up;
                break;
            }
            }
        }
        // overlap of two discs, relative to the smaller one
        if (c.a.kind == BodyKind::disc && c.b.kind == BodyKind::disc) {
            const std::int64_t i = particles.slot_of_id[c.a.index], j = particles.slot_of_id[c.b.index];
            if (i < 0 || j < 0) continue;
            const double ri = particles.radius[i], rj = particles.radius[j];
            const double dx = particles.x[i] - particles.x[j], dy = particles.y[i] - particles.y[j];
            const double gap = std::sqrt(dx * dx + dy * dy) - ri - rj;
            const double fraction = -gap / std::min(ri, rj);
            if (fraction > s.max_overlap_fraction) {
                s.max_overlap_fraction = fraction;
                s.overlap_ids[0] = c.a.index;
                s.overlap_ids[1] = c.b.index;
            }
        }
    }
}

} // namespace crushbox
