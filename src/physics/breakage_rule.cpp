// The Brazilian-test breakage criterion (docs/breakage.md, paper section 3 and Fig. 1b).
#include "physics/breakage_rule.hpp"
#include "model/constants.hpp"

#include <cassert>
#include <cmath>

namespace crushbox {

namespace {

constexpr double k_reference_radius = 1.0e-3; // m, the radius at which strength_at_1mm holds

} // namespace

double tensile_stress(double P1, double radius, double thickness)
{
    // paper Fig. 1b: sigma_t = 2 P1 / (pi D L)
    const double diameter = 2.0 * radius; // m
    return 2.0 * P1 / (pi * diameter * thickness);
}

double strength(double radius, const StrengthModel& model)
{
    // docs/scenario-keys.md: sigma_max(r) = strength_at_1mm (r / 1 mm)^size_exponent
    return model.strength_at_1mm * std::pow(radius / k_reference_radius, model.size_exponent);
}

double crushing_force(double radius, const StrengthModel& model)
{
    // solve 2 P / (pi 2r L) = sigma_max(r) for P
    return strength(radius, model) * pi * radius * model.thickness;
}

bool breaks(const LoadState& state, double radius, const StrengthModel& model)
{
    return breaks(state, radius, model, [&] { return strength(radius, model); });
}

} // namespace crushbox
