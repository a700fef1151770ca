#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "model/sample_generation.hpp"

using namespace crushbox;

namespace {

constexpr double kPi = 3.14159265358979323846;

// The paper's sample (Lobo-Guerrero & Vallejo 2007, section 4): 6,500 discs of 3 mm in 0.40 x 0.80 m.
constexpr double kWidth = 0.40, kHeight = 0.80;  // m

double disc_area(const Particles& p)
{
    double a = 0;
    for (double r : p.radius) a += kPi * r * r;
    return a;
}

bool same_discs(const Particles& a, const Particles& b)
{
    return a.ids() == b.ids() && a.x == b.x && a.y == b.y && a.radius == b.radius && a.vx == b.vx && a.vy == b.vy && a.omega == b.omega &&
           a.generation == b.generation && a.next_id == b.next_id;
}

Particles two_discs(double x0, double y0, double r0, double x1, double y1, double r1)
{
    Particles p;
    p.add(Disc{-1, x0, y0, r0});
    p.add(Disc{-1, x1, y1, r1});
    return p;
}

} // namespace

TEST_CASE("generate_sample: the paper's 6,500 discs of 3 mm fit the 0.4 x 0.8 m box without overlap")
{
    const GenerateResult g = generate_sample(GenerateSpec{}, kWidth, kHeight, 1);
    const Particles& p = g.discs;
    REQUIRE(p.size() == 6500);
    CHECK(check_discs(p, kWidth, kHeight) == "");
    CHECK(p.next_id == 6500);
    for (std::size_t i = 0; i < p.size(); ++i) {
        CHECK(p.id_of(i) == static_cast<std::int64_t>(i));
        CHECK(p.radius[i] == 0.003);
        CHECK(p.generation[i] == 0);
        CHECK(p.vx[i] == 0);
        CHECK(p.vy[i] == 0);
        CHECK(p.omega[i] == 0);
        CHECK(p.y[i] + p.radius[i] <= g.region_top);
    }
    // 6500 pi (3 mm)^2 / (0.4 m x 0.8 m) = 0.5744, the paper's 57.5 %: the lattice fills the box
    CHECK(disc_area(p) / (kWidth * kHeight) == doctest::Approx(0.5744).epsilon(1e-3));
    CHECK(g.region_top <= kHeight);
    CHECK(g.region_top > 0.9 * kHeight);
    CHECK(g.packing_fraction_region == doctest::Approx(disc_area(p) / (kWidth * g.region_top)));
}

TEST_CASE("generate_sample: deterministic for a seed, different for another")
{
    const GenerateResult a = generate_sample(GenerateSpec{}, kWidth, kHeight, 42);
    const GenerateResult b = generate_sample(GenerateSpec{}, kWidth, kHeight, 42);
    const GenerateResult c = generate_sample(GenerateSpec{}, kWidth, kHeight, 43);
    CHECK(same_discs(a.discs, b.discs));
    CHECK(a.region_top == b.region_top);
    CHECK_FALSE(same_discs(a.discs, c.discs));
    CHECK(a.discs.x != c.discs.x);
    CHECK(a.discs.y != c.discs.y);
}

TEST_CASE("generate_sample: 26,000 discs of 1.5 mm (the paper's sample at half the size)")
{
    GenerateSpec spec;
    spec.count = 26000;
    spec.radius = 0.0015;
    const GenerateResult g = generate_sample(spec, kWidth, kHeight, 7);
    REQUIRE(g.discs.size() == 26000);
    CHECK(check_discs(g.discs, kWidth, kHeight) == "");
    CHECK(g.region_top <= kHeight);
}

TEST_CASE("generate_sample: radius_spread gives radii uniform in [r (1 - s), r (1 + s)]")
{
    GenerateSpec spec;
    spec.count = 5000;
    spec.radius_spread = 0.3;
    const GenerateResult g = generate_sample(spec, kWidth, kHeight, 3);
    const Particles& p = g.discs;
    REQUIRE(p.size() == 5000);
    CHECK(check_discs(p, kWidth, kHeight) == "");
    const auto [lo, hi] = std::minmax_element(p.radius.begin(), p.radius.end());
    CHECK(*lo >= 0.003 * 0.7);
    CHECK(*hi <= 0.003 * 1.3);
    // 5000 uniform draws: the extremes lie within 1 % of the range ends, the mean within 1 %
    CHECK(*lo < 0.003 * 0.706);
    CHECK(*hi > 0.003 * 1.294);
    double mean = 0;
    for (double r : p.radius) mean += r / p.size();
    CHECK(mean == doctest::Approx(0.003).epsilon(0.01));
}

TEST_CASE("generate_sample: more discs than the box holds go on above its top")
{
    GenerateSpec spec;
    spec.count = 12000;  // 105 % area fraction of the 0.4 x 0.8 box
    const GenerateResult g = generate_sample(spec, kWidth, kHeight, 1);
    REQUIRE(g.discs.size() == 12000);
    CHECK(check_discs(g.discs, kWidth, kHeight) == "");
    CHECK(g.region_top > kHeight);
    CHECK(*std::max_element(g.discs.y.begin(), g.discs.y.end()) > kHeight);
}

TEST_CASE("generate_sample: few discs, a narrow box, no discs")
{
    GenerateSpec spec;
    spec.count = 10;
    const GenerateResult few = generate_sample(spec, kWidth, kHeight, 1);
    CHECK(few.discs.size() == 10);
    CHECK(check_discs(few.discs, kWidth, kHeight) == "");

    // one disc per row: a single column
    spec.count = 50;
    const GenerateResult column = generate_sample(spec, 0.0065, kHeight, 1);
    CHECK(column.discs.size() == 50);
    CHECK(check_discs(column.discs, 0.0065, kHeight) == "");

    spec.count = 0;
    CHECK(generate_sample(spec, kWidth, kHeight, 1).discs.size() == 0);
}

TEST_CASE("generate_sample: a spec no lattice can hold is refused")
{
    GenerateSpec spec;
    spec.radius = 0;
    CHECK_THROWS_AS(generate_sample(spec, kWidth, kHeight, 1), std::invalid_argument);
    spec = GenerateSpec{};
    spec.radius_spread = 1.0;
    CHECK_THROWS_AS(generate_sample(spec, kWidth, kHeight, 1), std::invalid_argument);
    spec = GenerateSpec{};
    spec.count = -1;
    CHECK_THROWS_AS(generate_sample(spec, kWidth, kHeight, 1), std::invalid_argument);
    CHECK_THROWS_AS(generate_sample(GenerateSpec{}, 0.005, kHeight, 1), std::invalid_argument);
}

TEST_CASE("check_discs: overlaps, discs outside the walls, bad values")
{
    // tangent discs do not overlap; 0.1 mm closer they do
    CHECK(check_discs(two_discs(0.01, 0.01, 0.003, 0.016, 0.01, 0.003), kWidth, kHeight) == "");
    const std::string overlap = check_discs(two_discs(0.01, 0.01, 0.003, 0.0159, 0.01, 0.003), kWidth, kHeight);
    CHECK(overlap.find("discs 0 and 1 overlap by 0.0001 m") != std::string::npos);
    CHECK(overlap.find("1 overlapping pair") != std::string::npos);

    // the deepest of several overlaps is named, in a large set (through the cell grid): two pairs
    // moved above the box, 1 mm apart (overlap 5 mm) and 5 mm apart (overlap 1 mm)
    GenerateResult g = generate_sample(GenerateSpec{}, kWidth, kHeight, 1);
    auto place = [&](std::size_t i, double x, double y) { g.discs.x[i] = x; g.discs.y[i] = y; };
    place(100, 0.1, 1.0);
    place(101, 0.1, 1.001);
    place(5000, 0.3, 1.0);
    place(5001, 0.3, 1.005);
    const std::string deep = check_discs(g.discs, kWidth, kHeight);
    CHECK(deep.find("discs 100 and 101 overlap by 0.005 m") != std::string::npos);
    CHECK(deep.find("2 overlapping pairs") != std::string::npos);

    CHECK(check_discs(two_discs(0.002, 0.01, 0.003, 0.2, 0.01, 0.003), kWidth, kHeight).find("disc 0 at x = 0.002 m") != std::string::npos);
    CHECK(check_discs(two_discs(0.1, 0.01, 0.003, 0.399, 0.01, 0.003), kWidth, kHeight).find("disc 1 at x = 0.399 m") != std::string::npos);
    CHECK(check_discs(two_discs(0.1, 0.002, 0.003, 0.2, 0.01, 0.003), kWidth, kHeight).find("below the floor") != std::string::npos);
    CHECK(check_discs(two_discs(0.1, 0.01, 0.003, 0.2, std::nan(""), 0.003), kWidth, kHeight).find("disc 1 has a non-finite") != std::string::npos);
    CHECK(check_discs(two_discs(0.1, 0.01, 0.0, 0.2, 0.01, 0.003), kWidth, kHeight).find("disc 0 has radius 0 m") != std::string::npos);
    // the box is open-topped: a disc far above it is fine
    CHECK(check_discs(two_discs(0.1, 0.01, 0.003, 0.2, 1.0e6, 0.003), kWidth, kHeight) == "");
}

TEST_CASE("largest_fitting_count: the closest lattice's rows below the height, or the random column's fraction")
{
    // 2 mm discs in 0.12 x 0.20 m: spacing 2.1 x 2 mm = 4.2 mm, floor(0.12 / 0.0042) = 28 sites in an even
    // row and floor(0.1179 / 0.0042) = 28 in an odd one; rows sqrt(3)/2 x 4.2 = 3.637 mm apart, the first
    // room ending 4.2 mm up: floor((0.2 - 0.0042) / 0.003637) + 1 = 54 rows = 27 pairs x 56 = 1512
    GenerateSpec spec;
    spec.radius = 0.002;
    CHECK(largest_fitting_count(spec, 0.12, 0.20) == 1512);
    // and it is the edge: 1512 fit below 0.2 m, 1513 do not
    spec.count = 1512;
    CHECK(generate_sample(spec, 0.12, 0.20, 1).region_top <= 0.20);
    spec.count = 1513;
    CHECK(generate_sample(spec, 0.12, 0.20, 1).region_top > 0.20);
    // random: 0.45 x 0.12 x 0.20 / (pi 0.002^2) = 0.0108 / 1.2566e-5 = 859.4 discs of the mean area (spread 0)
    spec.random = true;
    CHECK(largest_fitting_count(spec, 0.12, 0.20) == 859);
    // spread 0.5: mean r^2 = r^2 (1 + 0.25 / 3), 859.4 / 1.08333 = 793.3
    spec.radius_spread = 0.5;
    CHECK(largest_fitting_count(spec, 0.12, 0.20) == 793);
}
