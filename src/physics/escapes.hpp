#pragma once
// Discs thrown out of the container over the top of a side wall (docs/health.md, "Discs thrown out"):
// a crush near the surface can throw a light fragment up and over a side wall at a few m/s. Outside
// the box nothing holds it, so crushbox removes it, as PFC and LAMMPS delete a ball or atom that
// leaves the domain, and counts it (summary.yaml `escaped_discs`, `escaped_kg`).
#include <cstdint>
#include <vector>

#include "model/particles.hpp"
#include "physics/engine.hpp"

namespace crushbox {

struct Escape {
    Disc disc;            // as it was when removed
    double mass_kg = 0;   // for the discs' thickness (areal density x area)
};

// whether a disc centred at (x, y) has gone over the top of a side wall: past the wall's inner face
// (x < 0 or x > width) and above its top (y > height)
inline bool over_a_side_wall(double x, double y, double width, double height)
{
    return (x < 0 || x > width) && y > height;
}

// Removes from the particles and the engine every disc over the top of a side wall, in slot order,
// and returns them.
std::vector<Escape> remove_escaped(Particles& particles, Engine& engine, double width, double height,
                                   double areal_density);

} // namespace crushbox
