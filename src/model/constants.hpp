#pragma once
// Numbers every part of crushbox shares.

namespace crushbox {

constexpr double pi = 3.14159265358979323846;

// m^2 of a disc of radius r (m)
constexpr double disc_area(double r) { return pi * r * r; }

} // namespace crushbox
