#pragma once
// When a disc breaks: the Brazilian-test criterion of docs/breakage.md (paper section 3, Fig. 1b).
#include <Eigen/Core>

namespace crushbox {

// docs/scenario-keys.md "breakage" keys (and material.thickness).
struct StrengthModel {
    int max_coordination = 3;         // only discs with at most this many loaded contacts can break
    double strength_at_1mm = 3.0e6;   // Pa, sigma_max of a disc of radius 1 mm
    double size_exponent = -1.0;      // sigma_max(r) = strength_at_1mm (r / 1 mm)^size_exponent
    double thickness = 1.0;           // m, L in the Brazilian formula (material.thickness)
};

// Pa, sigma_t = 2 P1 / (pi D L) with D = 2r (paper Fig. 1b); P1 in N, radius and thickness in m.
double tensile_stress(double P1, double radius, double thickness);

// Pa, sigma_max(r) = strength_at_1mm (r / 1 mm)^size_exponent; radius in m.
double strength(double radius, const StrengthModel&);

// N, the P1 at which sigma_t == sigma_max(r); radius in m.
double crushing_force(double radius, const StrengthModel&);

// The per-disc contact summary the rule needs, gathered over the last step.
struct LoadState {
    int coordination = 0;                  // contacts (discs, walls, piles) that carried normal force > 0
    double p1 = 0;                         // N, the largest of those normal forces
    Eigen::Vector2d p1_direction{0, 1};    // that contact's normal as given (normalised only when asked: p1_unit)
    Eigen::Vector2d p1_unit() const { return p1_direction.normalized(); }
};

// Accumulates one contact of the disc: normal force in N (forces <= 0 are ignored) and its
// normal (any nonzero vector; p1_unit() normalises it). On equal forces the first contact keeps P1.
// Inline and without a square root: called twice per contact per step.
inline void add_contact(LoadState& state, double normal_force_N, const Eigen::Vector2d& normal)
{
    // unloaded contacts (and NaN) do not count toward coordination
    if (!(normal_force_N > 0.0)) return;
    ++state.coordination;
    // the largest force so far becomes P1, with its direction
    if (normal_force_N > state.p1) {
        state.p1 = normal_force_N;
        state.p1_direction = normal;
    }
}

// c <= max_coordination && sigma_t > sigma_max(r) (strictly greater); radius in m.
bool breaks(const LoadState&, double radius, const StrengthModel&);
// the same with sigma_max(r) from `strength_Pa()`, asked only when the coordination allows a break
// (the breakage pass remembers it per radius)
template <class Strength> bool breaks(const LoadState& state, double radius, const StrengthModel& model, Strength strength_Pa)
{
    // paper section 3: only discs with c <= max_coordination, when sigma_t > sigma_max(r)
    if (state.coordination > model.max_coordination || !(state.p1 > 0.0)) return false;
    return tensile_stress(state.p1, radius, model.thickness) > strength_Pa();
}

} // namespace crushbox
