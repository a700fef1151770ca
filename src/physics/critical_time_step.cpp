#include "physics/critical_time_step.hpp"

#include <algorithm>
#include <cmath>

#include "physics/linear_contact.hpp"

namespace crushbox {

double stiffest_contact(const Stiffness& disc, const std::vector<Stiffness>& others)
{
    double k = std::max(series_stiffness(disc.normal, disc.normal), 2 * series_stiffness(disc.shear, disc.shear));
    for (const Stiffness& o : others)
        k = std::max({k, series_stiffness(disc.normal, o.normal), 2 * series_stiffness(disc.shear, o.shear)});
    return k;
}

double critical_time_step(double lightest_mass_kg, double stiffest_N_per_m)
{
    return std::sqrt(lightest_mass_kg / stiffest_N_per_m);
}

} // namespace crushbox
