// Tests of the Brazilian-test breakage rule (docs/breakage.md, paper section 3 and Fig. 1b) against closed forms.
#include "physics/breakage_rule.hpp"

#include <doctest/doctest.h>

#include <cmath>

using crushbox::add_contact;
using crushbox::breaks;
using crushbox::crushing_force;
using crushbox::LoadState;
using crushbox::strength;
using crushbox::StrengthModel;
using crushbox::tensile_stress;

namespace {

constexpr double k_pi = 3.14159265358979323846; // pi, to double precision
constexpr double k_tol = 1e-12;                  // relative tolerance
constexpr double k_just = 1e-9;                  // relative step across the crushing force
constexpr double k_default_crushing_N = k_pi * 1.0 * 3.0e6 * 1.0e-3; // N, docs/breakage.md: pi L 3e6 Pa 1e-3 m

// a load state with `count` contacts of `force` N along +y
LoadState loaded(int count, double force)
{
    LoadState s;
    for (int i = 0; i < count; ++i) add_contact(s, force, Eigen::Vector2d(0.0, 1.0));
    return s;
}

} // namespace

TEST_CASE("breakage_rule: tensile stress is 2 P1 / (pi D L)")
{
    // paper Fig. 1b: 2 * 1000 N / (pi * 2e-3 m * 1 m) = 318309.886 Pa
    CHECK(tensile_stress(1000.0, 1e-3, 1.0) == doctest::Approx(318309.8861837907).epsilon(k_tol));
    // half the thickness doubles the stress
    CHECK(tensile_stress(1000.0, 1e-3, 0.5) == doctest::Approx(2 * 318309.8861837907).epsilon(k_tol));
}

TEST_CASE("breakage_rule: default crushing force is 9424.78 N for every size")
{
    // docs/breakage.md: with size_exponent -1, P = pi L strength_at_1mm 1 mm
    const StrengthModel model;
    CHECK(k_default_crushing_N == doctest::Approx(9424.777960769379).epsilon(k_tol));
    CHECK(crushing_force(1e-3, model) == doctest::Approx(k_default_crushing_N).epsilon(k_tol));
    CHECK(crushing_force(3e-3, model) == doctest::Approx(k_default_crushing_N).epsilon(k_tol));
    CHECK(crushing_force(1.667e-4, model) == doctest::Approx(k_default_crushing_N).epsilon(k_tol));

    // at the crushing force sigma_t equals sigma_max
    for (double r : {1e-3, 3e-3})
        CHECK(tensile_stress(crushing_force(r, model), r, model.thickness) ==
              doctest::Approx(strength(r, model)).epsilon(k_tol));
}

TEST_CASE("breakage_rule: strength scales with size_exponent")
{
    // sigma_max(r) = strength_at_1mm (r / 1 mm)^size_exponent (docs/scenario-keys.md)
    StrengthModel model;
    CHECK(strength(1e-3, model) == doctest::Approx(3.0e6).epsilon(k_tol));
    CHECK(strength(3e-3, model) == doctest::Approx(1.0e6).epsilon(k_tol));   // 3e6 / 3

    model.size_exponent = -0.5;
    CHECK(strength(4e-3, model) == doctest::Approx(1.5e6).epsilon(k_tol));   // 3e6 * 4^-0.5
    CHECK(strength(2.5e-4, model) == doctest::Approx(6.0e6).epsilon(k_tol)); // 3e6 * 0.25^-0.5
    // crushing force 1.5e6 Pa * pi * 4e-3 m * 1 m = 18849.556 N
    CHECK(crushing_force(4e-3, model) == doctest::Approx(1.5e6 * k_pi * 4e-3).epsilon(k_tol));

    model.size_exponent = 0.0;
    CHECK(strength(7.5e-4, model) == doctest::Approx(3.0e6).epsilon(k_tol)); // size-independent
}

TEST_CASE("breakage_rule: breaks just above the crushing force, not just below")
{
    // paper section 3: c <= 3 and sigma_t > sigma_max(r)
    const StrengthModel model;
    for (double r : {1e-3, 3e-3, 7.5e-4})
        for (int c = 1; c <= model.max_coordination; ++c) {
            CAPTURE(r);
            CAPTURE(c);
            const double P = crushing_force(r, model); // N
            CHECK(breaks(loaded(c, P * (1 + k_just)), r, model));
            CHECK_FALSE(breaks(loaded(c, P * (1 - k_just)), r, model));
        }

    // no load, no breakage
    CHECK_FALSE(breaks(LoadState{}, 1e-3, model));
}

TEST_CASE("breakage_rule: a disc with more than max_coordination loaded contacts never breaks")
{
    // paper section 3: coordination 4 is confined, even at 10x the crushing force
    const StrengthModel model;
    const double r = 3e-3;                                    // m
    const double P = 10.0 * crushing_force(r, model);         // N
    CHECK_FALSE(breaks(loaded(4, P), r, model));
    CHECK_FALSE(breaks(loaded(7, P), r, model));

    // a higher max_coordination lets it break
    StrengthModel loose;
    loose.max_coordination = 4;
    CHECK(breaks(loaded(4, P), r, loose));
}

TEST_CASE("breakage_rule: forces <= 0 do not count toward coordination")
{
    LoadState s;
    add_contact(s, 0.0, {1.0, 0.0});
    add_contact(s, -50.0, {0.0, 1.0});
    add_contact(s, std::nan(""), {0.0, 1.0});
    CHECK(s.coordination == 0);
    CHECK(s.p1 == 0.0);

    // three loaded plus two unloaded contacts: c = 3, so it can still break
    const StrengthModel model;
    const double r = 1e-3; // m
    const double P = 2.0 * crushing_force(r, model); // N
    add_contact(s, P, {1.0, 0.0});
    add_contact(s, 10.0, {0.0, 1.0});
    add_contact(s, 20.0, {0.0, -1.0});
    add_contact(s, 0.0, {1.0, 1.0});
    add_contact(s, -1.0, {1.0, 1.0});
    CHECK(s.coordination == 3);
    CHECK(breaks(s, r, model));
}

TEST_CASE("breakage_rule: P1 and its direction follow the largest force")
{
    LoadState s;
    add_contact(s, 100.0, {1.0, 0.0});
    CHECK(s.p1 == 100.0);
    CHECK((s.p1_unit() - Eigen::Vector2d(1.0, 0.0)).norm() < k_tol);

    // a larger force takes over, its normal normalised: (3, 4) / 5
    add_contact(s, 250.0, {3.0, 4.0});
    CHECK(s.p1 == 250.0);
    CHECK((s.p1_unit() - Eigen::Vector2d(0.6, 0.8)).norm() < k_tol);

    // a smaller one only adds to coordination
    add_contact(s, 50.0, {0.0, -1.0});
    CHECK(s.coordination == 3);
    CHECK(s.p1 == 250.0);
    CHECK((s.p1_unit() - Eigen::Vector2d(0.6, 0.8)).norm() < k_tol);
}
