#include "physics/escapes.hpp"

#include "model/constants.hpp"

namespace crushbox {

std::vector<Escape> remove_escaped(Particles& particles, Engine& engine, double width, double height,
                                   double areal_density)
{
    std::vector<Escape> gone;
    for (std::size_t i = 0; i < particles.size(); ++i)
        if (over_a_side_wall(particles.x[i], particles.y[i], width, height))
            gone.push_back(Escape{particles.get(i), areal_density * disc_area(particles.radius[i])});
    // removal moves slots: by id, after the walk
    for (const Escape& e : gone) {
        engine.remove_disc(e.disc.id);
        particles.remove(e.disc.id);
    }
    return gone;
}

} // namespace crushbox
