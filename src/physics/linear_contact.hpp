#pragma once
#include <cmath>
// PFC2D's linear contact model (Itasca, PFC 2D manual, "Contact models: linear"), the law of the
// soft method, like a LAMMPS contact-law class: plain numbers in, forces out, no engine types.
//
//   normal:  Fn = kn * overlap - c * vn          c = 2 z sqrt(m_eff kn) (viscous_damping z; 0 = none)
//   shear:   Fs <- Fs - ks * vt * dt             incremental, kept in the contact's own frame, so
//                                                it turns with the contact plane
//            |Fs| <= mu * kn * overlap           Coulomb slip
//   kn, ks:  series of the two bodies' stiffnesses, k = k_a k_b / (k_a + k_b)
//   mu:      the smaller of the two frictions (PFC's rule)
//
// Signs: the normal points from body a to body b; vn and vt are b's velocity relative to a at
// the contact point, along the normal and along the tangent (normal.y, -normal.x). The forces are
// those on b (a gets the opposite): Fn > 0 pushes b away from a. The dashpot may pull (Fn < 0)
// for a moment at the end of an impact, as in LAMMPS's gran/hooke; such a contact counts as unloaded.
namespace crushbox {

struct LinearContactInput {
    double overlap = 0;       // m, > 0 when touching
    double vn = 0;            // m/s, b relative to a along the normal (< 0: approaching)
    double vt = 0;            // m/s, b relative to a along the tangent
    double kn = 0, ks = 0;    // N/m, the contact's (series) stiffnesses
    double mu = 0;            // friction of the contact
    double damping_c = 0;     // N s/m, normal dashpot (viscous_dashpot below)
    double dt = 0;            // s
    double shear_N = 0;       // N, the shear force carried from the previous step
    double half_compliance = -1;   // 1 / (2 ks) when the caller keeps it (no division per step); < 0: from ks
};

struct LinearContactForce {
    double normal_N = 0;      // N, on b along the normal (spring + dashpot)
    double shear_N = 0;       // N, on b along the tangent, the new spring value
    bool sliding = false;     // the Coulomb limit capped the shear force
    double energy_J = 0;      // J, elastic energy in the two springs
};

// two bodies' stiffnesses (N/m) in series
inline double series_stiffness(double ka, double kb) { return ka * kb / (ka + kb); }

// the dashpot coefficient (N s/m) of viscous ratio z for a contact of effective mass m_eff (kg)
double viscous_dashpot(double z, double m_eff, double kn);

// inline: the soft method calls it once per contact per step
inline LinearContactForce linear_contact(const LinearContactInput& in)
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
    const double half_compliance = in.half_compliance >= 0 ? in.half_compliance : in.ks > 0 ? 0.5 / in.ks : 0.0;
    out.energy_J = 0.5 * spring_N * in.overlap + shear * shear * half_compliance;
    return out;
}

// PFC's local damping of one degree of freedom: the unbalanced force F less alpha |F| in the
// direction of the velocity v (PFC 2D manual, "Local damping"); v = 0 damps nothing.
inline double locally_damped(double force, double velocity, double alpha)
{
    const double sign = velocity > 0 ? 1.0 : velocity < 0 ? -1.0 : 0.0;
    return force - alpha * (force < 0 ? -force : force) * sign;
}

} // namespace crushbox
