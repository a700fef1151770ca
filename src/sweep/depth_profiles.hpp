#pragma once
// A sweep's or study's curves against depth, across beds (docs/sweeps.md, depth_profiles.csv): for
// each group and pile, at each depth of series.csv, the mean and standard error over the group's
// finished runs of the pile's tip, outer shaft and total resistance and of the particle count (the
// paper's Figs. 5, 7, 8 and 12, with their bed-to-bed uncertainty).
//
// A run's series rows fall at the same depths whatever the bed (every output.series_every of
// advance from start_gap above the ground), so rows are matched by their depth (to 1e-6 m); a depth
// counts the runs that reached it.
#include <map>
#include <string>
#include <vector>

#include "sweep/statistics.hpp"

namespace crushbox {

// the series.csv columns profiled, in this order
inline const std::vector<std::string> profile_columns = {"tip_N", "outer_shaft_N", "total_N", "particles"};

struct DepthProfile {
    std::string group;                                  // the group's label ("flat", "all runs", "all runs / second")
    std::vector<double> depth_m;                        // increasing
    std::map<std::string, std::vector<Statistics>> at;  // column -> statistics at each depth
};

// one pile's rows of a run: depth -> column values (profile_columns order)
struct PileRows {
    std::string pile;
    std::map<long long, std::vector<double>> rows;
};

// One run's rows, pile by pile in the order series.csv has them (each pile's rows follow the one
// before's). Throws std::runtime_error when series.csv cannot be read or lacks a column.
std::vector<PileRows> pile_rows(const std::string& series_csv);

// The profile of a group (or of one of its piles) over its runs' rows (pile_rows of each).
DepthProfile depth_profile(const std::string& group, const std::vector<std::map<long long, std::vector<double>>>& runs);

// rows' keys: depth in m times this (rows of different runs at the same depth to 1e-6 m)
constexpr double depth_keys_per_m = 1e6;

// One run's rows averaged over bins of bin_m of depth, each bin [k bin_m, (k + 1) bin_m) at its
// centre: the charts draw these, so that each bed's stick-slip from row to row (a few kN/m in a
// millimetre, docs/limitations.md) does not hide the trend and its band is the spread across beds.
// A bin holds the rows the run reached in it; bins are at least 1e-6 m.
std::map<long long, std::vector<double>> binned_rows(const std::map<long long, std::vector<double>>& rows, double bin_m);

// The charts' bin for curves whose deepest row is at max_depth_m: 1 cm (10 rows of the paper
// scenarios' 1 mm output.series_every), or max_depth_m / 45 where that is finer, so that a short
// drive's chart keeps 45 points or more (with rows further apart, a bin holds one row or none).
double chart_bin_m(double max_depth_m);

// depth_profiles.csv: group,depth_m,column,count,mean,stderr (stderr empty below 2 runs)
std::string depth_profiles_csv(const std::vector<DepthProfile>& profiles);

} // namespace crushbox
