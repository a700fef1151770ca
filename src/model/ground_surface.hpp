#pragma once
// The local ground surface: where a pile starts, how far it has penetrated, how much the ground heaved.
#include "model/particles.hpp"

namespace crushbox {

// m: the highest disc top (y + r) among discs whose extent reaches into [x_lo, x_hi]; 0 if none.
double ground_surface(const Particles& particles, double x_lo, double x_hi);

// m: the mean over columns of width `column` in [x_lo, x_hi] of each column's highest disc top.
double mean_surface(const Particles& particles, double x_lo, double x_hi, double column);

} // namespace crushbox
