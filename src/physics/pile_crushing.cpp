#include "physics/pile_crushing.hpp"

#include "model/constants.hpp"

namespace crushbox {

std::vector<CrushEvent> crush_into_piles(Particles& particles, Engine& engine, const ContactSummary& summary,
                                         const std::vector<PlacedPile>& piles, const BreakageModel& model)
{
    std::vector<CrushEvent> events;
    if (piles.empty()) return events;
    for (std::size_t i = 0; i < particles.size(); ++i) {
        const double r = particles.radius[i];
        if (r < model.min_crush_radius) continue;
        const Eigen::Vector2d centre(particles.x[i], particles.y[i]);
        bool inside = false;
        for (const PlacedPile& pile : piles) inside = inside || inside_pile(pile, centre, r);
        if (!inside) continue;
        const LoadState& load = summary.load[i];
        const double sigma_t = tensile_stress(load.p1, r, model.strength.thickness), sigma_max = strength(r, model.strength);
        if (!(sigma_t > sigma_max)) continue;
        CrushEvent e = crush_event(particles.get(i), load, model);
        e.fragments = 0;
        e.fines_kg = disc_area(r) * model.areal_density;
        e.into_pile = true;
        events.push_back(e);
    }
    // removal moves slots: by id, after the walk
    for (const CrushEvent& e : events) {
        engine.remove_disc(e.parent_id);
        particles.remove(e.parent_id);
    }
    return events;
}

} // namespace crushbox
