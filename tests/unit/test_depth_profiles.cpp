// A group's curves against depth across its runs (sweep/depth_profiles.hpp): series rows matched by
// depth, pile by pile, mean and standard error by hand.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>

#include "sweep/depth_profiles.hpp"
#include "test_support.hpp"

using namespace crushbox;
using test_support::TempDir;

namespace {

// a series.csv with the columns the profiles read (and others around them)
std::string series(const TempDir& dir, const std::string& name, const std::string& rows)
{
    const std::string path = dir.file(name);
    std::ofstream(path) << "pile,step,time_s,depth_m,tip_elevation_m,tip_N,outer_shaft_N,inner_shaft_N,total_N,particles,crushed\n" << rows;
    return path;
}

} // namespace

TEST_CASE("depth profiles: rows matched by depth, each pile's apart, mean and standard error over the runs")
{
    TempDir dir;
    // run a reaches 3 mm, run b 2 mm; b's second pile is not the profile's
    const std::vector<PileRows> run_a = pile_rows(series(dir, "a.csv",
                                                         "p,1,0.1,0.001,0.5,10,1,0,11,100,0\n"
                                                         "p,2,0.2,0.002,0.5,20,2,0,22,110,1\n"
                                                         "p,3,0.3,0.003,0.5,30,3,0,33,120,2\n"));
    const std::vector<PileRows> run_b = pile_rows(series(dir, "b.csv",
                                                         "p,1,0.1,0.0009999999999994458,0.5,14,1,0,15,104,0\n"
                                                         "p,2,0.2,0.002,0.5,26,2,0,28,116,1\n"
                                                         "q,9,0.9,0.003,0.4,999,9,0,999,999,9\n"));
    REQUIRE(run_a.size() == 1);
    REQUIRE(run_b.size() == 2);
    CHECK(run_b[1].pile == "q");   // b's second pile, its own rows
    CHECK(run_b[1].rows.size() == 1);
    CHECK(run_b[1].rows.begin()->second[0] == 999);
    const auto& a = run_a[0].rows;
    const auto& b = run_b[0].rows;
    CHECK(a.size() == 3);
    CHECK(b.size() == 2);
    const DepthProfile p = depth_profile("flat", {a, b});
    CHECK(p.group == "flat");
    REQUIRE(p.depth_m.size() == 3);
    CHECK(p.depth_m[0] == doctest::Approx(0.001));   // b's 0.0009999999999994458 is the same depth
    // total_N at 1 mm: 11 and 15: mean 13, std sqrt(8) = 2.828, stderr 2
    const Statistics& at1 = p.at.at("total_N")[0];
    CHECK(at1.count == 2);
    CHECK(at1.mean == doctest::Approx(13));
    CHECK(at1.standard_error == doctest::Approx(2));
    // tip at 2 mm: 20 and 26 -> 23 +- 3; particles 110 and 116 -> 113 +- 3
    CHECK(p.at.at("tip_N")[1].mean == doctest::Approx(23));
    CHECK(p.at.at("tip_N")[1].standard_error == doctest::Approx(3));
    CHECK(p.at.at("particles")[1].mean == doctest::Approx(113));
    // at 3 mm only run a: its value, no standard error (b's second pile does not count)
    CHECK(p.at.at("total_N")[2].count == 1);
    CHECK(p.at.at("total_N")[2].mean == 33);
    CHECK(std::isnan(p.at.at("total_N")[2].standard_error));

    const std::string csv = depth_profiles_csv({p});
    CHECK(csv.rfind("group,depth_m,column,count,mean,stderr\n", 0) == 0);
    CHECK(csv.find("flat,0.001,total_N,2,13,2\n") != std::string::npos);
    CHECK(csv.find("flat,0.003,total_N,1,33,\n") != std::string::npos);
}

TEST_CASE("depth profiles: a group without a finished run has every column and no depth")
{
    const DepthProfile p = depth_profile("open", {});
    CHECK(p.depth_m.empty());
    for (const std::string& c : profile_columns) CHECK(p.at.at(c).empty());
    CHECK(depth_profiles_csv({p}) == "group,depth_m,column,count,mean,stderr\n");
}

TEST_CASE("depth profiles: a run's rows averaged over bins of depth, each at its bin's centre")
{
    // rows every 1 mm from -2 mm to 12 mm, tip_N = depth in mm, particles 100: bins of 5 mm are
    // [-5, 0) with -2 and -1 (mean -1.5), [0, 5) with 0..4 (mean 2), [5, 10) 5..9 (7), [10, 15)
    // with the 10, 11, 12 the run reached (11)
    std::map<long long, std::vector<double>> rows;
    for (int mm = -2; mm <= 12; ++mm) rows[mm * 1000] = {double(mm), 0.0, 2.0 * mm, 100.0};
    const auto binned = binned_rows(rows, 0.005);
    REQUIRE(binned.size() == 4);
    const std::vector<std::pair<long long, double>> expected = {{-2500, -1.5}, {2500, 2.0}, {7500, 7.0}, {12500, 11.0}};
    for (const auto& [centre, tip] : expected) {
        REQUIRE(binned.count(centre) == 1);
        CHECK(binned.at(centre)[0] == doctest::Approx(tip));
        CHECK(binned.at(centre)[2] == doctest::Approx(2 * tip));
        CHECK(binned.at(centre)[3] == 100.0);
    }
    // a stick-slip saw of 0 and 10 kN/m row by row averages to 5 in every bin of an even number of rows
    std::map<long long, std::vector<double>> saw;
    for (int mm = 0; mm < 20; ++mm) saw[mm * 1000] = {mm % 2 ? 1e4 : 0.0, 0.0, 0.0, 0.0};
    for (const auto& [centre, values] : binned_rows(saw, 0.01)) CHECK(values[0] == doctest::Approx(5e3));
}

TEST_CASE("depth profiles: the charts' bin is 1 cm, finer for a drive under 45 cm")
{
    CHECK(chart_bin_m(0.45) == doctest::Approx(0.01));    // the paper's 45 cm: 45 bins of 1 cm
    CHECK(chart_bin_m(0.90) == doctest::Approx(0.01));    // deeper: still 1 cm
    CHECK(chart_bin_m(0.009) == doctest::Approx(2e-4));   // a 9 mm drive: 45 bins of 0.2 mm
    CHECK(chart_bin_m(0.0) == doctest::Approx(0.01));     // no row below the ground
    // a bin finer than the rows' 1e-6 m keys holds one row each: the rows as they are
    std::map<long long, std::vector<double>> rows = {{1, {1.0}}, {2, {2.0}}};
    const auto binned = binned_rows(rows, 1e-9);
    REQUIRE(binned.size() == 2);
    CHECK(binned.begin()->second[0] == 1.0);
}
