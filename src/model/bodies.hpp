#pragma once
// The bodies a contact joins (discs, the container's walls, piles), the soft method's shear spring
// of a contact and box2d's averaged load of one: what the engines, the bed files and the
// checkpoints all name.
#include <cstdint>

#include "model/pile_geometry.hpp"

namespace crushbox {

enum class BodyKind : std::uint8_t { disc, wall, pile };
enum class Wall : std::uint8_t { bottom, left, right, top };

// one side of a contact
struct BodyRef {
    BodyKind kind = BodyKind::disc;
    std::int64_t index = 0;   // disc: particle id; wall: Wall; pile: pile index
    Face face = Face::tip;    // pile only: the face fixture touched
};

// a soft contact's shear spring, carried between steps (checkpoints keep it: docs/beds-and-resume.md)
struct ShearSpring {
    BodyRef a, b;                         // a is a disc; b a disc of higher id, a wall or a pile
    int feature = 0;                      // pile: the edge (over all its loops); else 0
    double shear_N = 0;                   // N, signed along the tangent (normal.y, -normal.x) of a to b
};

// a box2d contact's averaged breakage load (breakage.load_window: physics/load_window.hpp), as a
// checkpoint and a final.bed keep it (docs/beds-and-resume.md)
struct WindowedLoad {
    BodyRef a, b;                 // a is a disc; b a disc of higher id, a wall or a pile (with its face)
    double average_N = 0;         // N, F_avg when it was last loaded
    double decay = 0;             // a = exp(-dt / T) of that step
    double window_steps = 0;      // T / dt of that step
    long long age = 0;            // steps since then
};

} // namespace crushbox
