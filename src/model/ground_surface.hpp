#pragma once
// The local ground surface: where a pile starts, how far it has penetrated, how much the ground heaved.
#include <vector>

#include "model/particles.hpp"

namespace crushbox {

// The discs of the soil, by slot: those that touch another disc (centres within (1 + touch_gap) of
// the sum of the radii) or the floor (a bottom within touch_gap of a radius from y = 0). A grain
// thrown into the air by a crush touches nothing and is not ground (docs/limitations.md).
constexpr double touch_gap = 0.1;
std::vector<char> soil_discs(const Particles& particles);

// m: the highest disc top (y + r) among discs whose extent reaches into [x_lo, x_hi]; 0 if none.
// With `soil`, only the discs it marks count.
double ground_surface(const Particles& particles, double x_lo, double x_hi, const std::vector<char>* soil = nullptr);

// m: the mean over columns of width `column` in [x_lo, x_hi] of each column's highest disc top
// (of those `soil` marks, when given).
double mean_surface(const Particles& particles, double x_lo, double x_hi, double column,
                    const std::vector<char>* soil = nullptr);

} // namespace crushbox
