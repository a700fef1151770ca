// Preparation stages that end at rest (docs/preparation.md) through the real binary: settling at
// the default tolerances ends with the floor of a frictionless box carrying the weight; a stage
// that runs out of time says so on stderr and in summary.yaml.
#include <doctest/doctest.h>

#include <cmath>

#include "run_binary.hpp"

using namespace scenario_test;

namespace {

constexpr double pi = 3.14159265358979323846;

// the last preparation.csv row (the bed as settling leaves it) of a run of `file`
struct Settled {
    double floor_over_weight = 0, balance = 0, speed = 0, time = 0;
    std::string summary, output;
};

Settled settle(const std::string& name, const std::string& file, const std::string& extra, double radius)
{
    const std::string out = fresh_dir(name);
    const Result r = run_crushbox("run " + source("tests/scenario/files/" + file) + " --out " + out + " " + extra);
    INFO(r.output);
    REQUIRE(r.status == 0);
    const Table prep = read_csv(out + "/preparation.csv");
    REQUIRE(prep.size() > 2);
    const std::size_t last = prep.size() - 1;
    // the discs' weight: count x 2500 kg/m^3 x pi r^2 x 1 m x 9.81 m/s^2 (the scenario's defaults)
    const double weight = prep.num(last, "particles") * 2500 * pi * radius * radius * 9.81;
    return Settled{prep.num(last, "bottom_N") / weight, prep.num(last, "balance"), prep.num(last, "max_speed_m_s"),
                   prep.num(last, "time_s"), read_text(out + "/summary.yaml"), r.output};
}

} // namespace

TEST_CASE("preparation: settling at the default tolerances ends with the floor carrying the weight to 0.5 % (both methods)")
{
    // soft: 40 discs of 2 mm under local damping 0.7, which creep: on the speed rule alone (1 mm/s)
    // settling stopped at 0.36 s with the floor carrying 85.7 % of the weight
    const Settled soft = settle("rest_soft", "soft_settle.yaml", "--set preparation.settle.speed_tolerance=1e-3", 0.002);
    // box2d: 200 discs of 2 mm
    const Settled box2d = settle("rest_box2d", "rest_settle.yaml", "", 0.002);
    for (const Settled& s : {soft, box2d}) {
        CHECK(s.floor_over_weight == doctest::Approx(1).epsilon(0.005));
        CHECK(std::abs(s.balance - 1) <= 0.005);
        CHECK(s.speed < 1e-3);
        CHECK(s.time < 3.0);   // at rest before max_time
        CHECK(s.summary.find("unsettled_stages: []") != std::string::npos);
        CHECK(s.output.find("warning") == std::string::npos);
    }
}

TEST_CASE("preparation: settling cut short by max_time warns with the balance and the speed and is recorded unsettled")
{
    const Settled s = settle("rest_short", "soft_settle.yaml", "--set preparation.settle.max_time=0.2", 0.002);
    // located at the key that set the limit, here the --set that wrote it (docs/command-line.md)
    CHECK(s.output.find("crushbox: warning: --set preparation.settle.max_time=0.2: preparation.settle.max_time: settling "
                        "ended on it before the bed was at rest") != std::string::npos);
    // the figures docs/preparation.md quotes for this run
    CHECK(s.output.find("carries 74.6 % of the discs' weight") != std::string::npos);
    CHECK(s.output.find("the fastest disc moves at 0.0259 m/s") != std::string::npos);
    CHECK(s.summary.find("unsettled_stages: [settle]") != std::string::npos);
    CHECK(std::abs(s.balance - 1) > 0.005);   // the reason: the floor does not carry the weight yet
}
