// The Brazilian test through the real binary (paper section 3, SPEC section 4): one disc on the
// floor, no gravity, squeezed by a flat pile moving 1e-6 m per step.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "run_binary.hpp"

using namespace scenario_test;

namespace {

constexpr double pi = 3.14159265358979323846;
// P = pi L sigma_1mm (1 mm): the crushing force of every disc size with the defaults (SPEC section 4)
constexpr double crushing_force_N = pi * 1.0 * 3.0e6 * 1.0e-3;   // 9424.78 N
constexpr double areal_density = 2500 * 1.0;                                          // kg/m^2

std::vector<double> sorted_radii(const Table& t)
{
    std::vector<double> r;
    for (std::size_t i = 0; i < t.size(); ++i) r.push_back(t.num(i, "radius_m"));
    std::sort(r.begin(), r.end());
    return r;
}

void check_squeeze(const std::string& name, double radius, const std::vector<double>& expected_radii)
{
    const std::string out = fresh_dir(name);
    const Result r = run_crushbox("run " + source("tests/scenario/files/" + name + ".yaml") + " --quiet --out " + out);
    INFO(r.output);
    REQUIRE(r.status == 0);

    // the first break: generation 1, at the crushing force or at most 5 % above, never below
    const Table events = read_csv(out + "/crush_events.csv");
    REQUIRE(events.size() >= 1);
    CHECK(events.num(0, "generation") == 1);
    CHECK(events.num(0, "radius_m") == doctest::Approx(radius));
    CHECK(events.num(0, "coordination") == 2);   // the pile and the floor
    const double force = events.num(0, "max_force_N");
    CHECK(force >= crushing_force_N);
    CHECK(force <= 1.05 * crushing_force_N);
    CHECK(events.num(0, "sigma_t_Pa") > events.num(0, "strength_Pa"));

    // the fragments: the Apollonian radii, and the rest of the area as fines
    const Table final_discs = read_csv(out + "/particles_final.csv");
    const std::vector<double> radii = sorted_radii(final_discs);
    REQUIRE(radii.size() == expected_radii.size());
    double kept_area = 0;
    for (std::size_t i = 0; i < radii.size(); ++i) {
        CHECK(radii[i] == doctest::Approx(expected_radii[i]).epsilon(1e-12));
        kept_area += pi * radii[i] * radii[i];
    }
    for (std::size_t i = 0; i < final_discs.size(); ++i) CHECK(final_discs.num(i, "generation") == 1);
    const double parent_area = pi * radius * radius;
    CHECK(events.num(0, "fines_kg") == doctest::Approx((parent_area - kept_area) * areal_density).epsilon(1e-9));
}

} // namespace

TEST_CASE("brazilian: a 3 mm disc breaks at 9425 N into 2 x R/2, 2 x R/3, 4 x R/6")
{
    const double R = 0.003;
    check_squeeze("brazilian_3mm", R, {R / 6, R / 6, R / 6, R / 6, R / 3, R / 3, R / 2, R / 2});
}

TEST_CASE("brazilian: a 1 mm disc breaks at the same force, and its R/6 fragments fall under min_fragment_radius")
{
    // R/6 = 0.167 mm < min_fragment_radius 0.2 mm (SPEC section 2 default): four fragments only
    const double R = 0.001;
    check_squeeze("brazilian_1mm", R, {R / 3, R / 3, R / 2, R / 2});
}
