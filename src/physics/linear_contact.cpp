#include "physics/linear_contact.hpp"

#include <cmath>

namespace crushbox {

double viscous_dashpot(double z, double m_eff, double kn)
{
    // critical damping of a mass m_eff on a spring kn is 2 sqrt(m_eff kn)
    return z > 0 ? 2 * z * std::sqrt(m_eff * kn) : 0.0;
}

} // namespace crushbox
