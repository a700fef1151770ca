#include "physics/contact_summary.hpp"

namespace crushbox {

void begin_summary(std::size_t disc_count, int pile_count, ContactSummary& s)
{
    s.load.assign(disc_count, LoadState{});
    s.wall_N.fill(0);
    s.container_down_N = 0;
    s.piles.assign(pile_count, PileForces{});
    s.max_contact_N = 0;
    s.max_overlap_fraction = 0;
    s.overlap_ids[0] = s.overlap_ids[1] = -1;
    s.deep_overlaps = 0;
}

void summarize_contacts(const std::vector<ContactForce>& contacts, const Particles& particles, int pile_count,
                        ContactSummary& s)
{
    begin_summary(particles.size(), pile_count, s);
    for (const ContactForce& c : contacts) add_to_summary(s, particles, c.a, c.b, c.normal_N, c.tangent_N, c.normal);
}

void Engine::summarize(const Particles& particles, int pile_count, ContactSummary& summary) const
{
    summarize_contacts(contacts(), particles, pile_count, summary);
}

} // namespace crushbox
