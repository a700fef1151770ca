#include "physics/breakage_pass.hpp"

#include <cmath>

namespace crushbox {

std::vector<CrushEvent> break_particles(Particles& particles, Engine& engine, const ContactSummary& summary,
                                        const BreakageModel& model)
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
        for (const Fragment& f : set.kept) {
            const Eigen::Vector2d v = fragment_velocity(Eigen::Vector2d(p.vx, p.vy), p.omega, f.centre - centre);
            Disc d{-1, f.centre.x(), f.centre.y(), f.radius, v.x(), v.y(), p.omega, p.generation + 1};
            d.id = particles.get(particles.add(d)).id;
            engine.add_disc(d, model.material);
        }
        CrushEvent e;
        e.parent_id = p.id;
        e.generation = p.generation + 1;
        e.x = p.x;
        e.y = p.y;
        e.radius = p.radius;
        e.coordination = load.coordination;
        e.max_force_N = load.p1;
        e.sigma_t_Pa = tensile_stress(load.p1, p.radius, model.strength.thickness);
        e.strength_Pa = strength(p.radius, model.strength);
        e.fragments = int(set.kept.size());
        e.fines_kg = set.fines_area * model.areal_density;
        events.push_back(e);
    }
    return events;
}

} // namespace crushbox
