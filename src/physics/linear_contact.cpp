#include "linear_contact.hpp"

#include <cmath>

namespace crushbox {

double viscous_dashpot(double z, double m_eff, double kn)
{
    // critical damping of a mass m_eff on a spring kn is 2 sqrt(m_eff kn)
    return z > 0 ? 2 * z * std::sqrt(m_eff * kn) : 0.0;
}

LinearContactForce linear_contact(const LinearContactInput& in)
{
    LinearContactForce out;
    if (!(in.overlap > 0)) return out;   // apart: no force, the shear spring is released
    const double spring_N = in.kn * in.overlap;
    out.normal_N = spring_N - in.damping_c * in.vn;
    // the shear spring stretches by the tangential displacement of this step, then slips at mu Fn
    double shear = in.shear_N - in.ks * in.vt * in.dt;
    const double limit = in.mu * spring_N;
    if (std::abs(shear) > limit) {
        shear = shear > 0 ? limit : -limit;
        out.sliding = true;
    }
    out.shear_N = shear;
    out.energy_J = 0.5 * spring_N * in.overlap + (in.ks > 0 ? 0.5 * shear * shear / in.ks : 0.0);
    return out;
}

} // namespace crushbox
