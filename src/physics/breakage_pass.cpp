#include "physics/breakage_pass.hpp"

#include <cmath>

#include "model/constants.hpp"

namespace crushbox {

CrushEvent crush_event(const Disc& parent, const LoadState& load, const BreakageModel& model)
{
    CrushEvent e;
    e.parent_id = parent.id;
    e.generation = parent.generation + 1;
    e.x = parent.x;
    e.y = parent.y;
    e.radius = parent.radius;
    e.coordination = load.coordination;
    e.max_force_N = load.p1;
    e.sigma_t_Pa = tensile_stress(load.p1, parent.radius, model.strength.thickness);
    e.strength_Pa = strength(parent.radius, model.strength);
    return e;
}

std::vector<CrushEvent> break_particles(Particles& particles, Engine& engine, const ContactSummary& summary,
                                        const std::vector<PlacedPile>& piles, const BreakageModel& model)
{
    // decide first, on one set of forces
    std::vector<std::size_t> failing;
    double last_radius = -1, last_strength = 0;   // discs come in few sizes: one pow per size change
    for (std::size_t i = 0; i < particles.size(); ++i) {
        const double r = particles.radius[i];
        if (r < model.min_crush_radius) continue;
        auto strength_of = [&] {
            if (r != last_radius) last_radius = r, last_strength = strength(r, model.strength);
            return last_strength;
        };
        if (breaks(summary.load[i], r, model.strength, strength_of)) failing.push_back(i);
    }
    if (failing.empty()) return {};

    std::vector<Disc> parents;
    std::vector<LoadState> loads;
    for (std::size_t i : failing) {
        parents.push_back(particles.get(i));
        loads.push_back(summary.load[i]);
    }

    // remove the parents (by id: removal moves slots)
    for (const Disc& p : parents) {
        engine.remove_disc(p.id);
        particles.remove(p.id);
    }

    // insert the fragments, in the parents' order
    std::vector<CrushEvent> events;
    for (std::size_t k = 0; k < parents.size(); ++k) {
        const Disc& p = parents[k];
        const LoadState& load = loads[k];
        const Eigen::Vector2d centre(p.x, p.y);
        const FragmentSet set =
            brazilian_fragments(centre, p.radius, load.p1_unit(), model.orientation, model.min_fragment_radius);
        CrushEvent e = crush_event(p, load, model);
        e.fines_kg = set.fines_area * model.areal_density;
        for (const Fragment& f : set.kept) {
            // a parent pressed deep into a pile would leave this fragment wholly in the steel, where
            // nothing pushes it out along a face (docs/breakage.md, "Pressed into a pile"): powder
            bool in_pile = false;
            for (const PlacedPile& pile : piles) in_pile = in_pile || inside_pile(pile, f.centre, f.radius);
            if (in_pile) {
                e.fines_kg += disc_area(f.radius) * model.areal_density;
                continue;
            }
            ++e.fragments;
            const Eigen::Vector2d v = fragment_velocity(Eigen::Vector2d(p.vx, p.vy), p.omega, f.centre - centre);
            Disc d{-1, f.centre.x(), f.centre.y(), f.radius, v.x(), v.y(), p.omega, p.generation + 1};
            d.id = particles.get(particles.add(d)).id;
            engine.add_disc(d, model.material);
        }
        events.push_back(e);
    }
    return events;
}

} // namespace crushbox
