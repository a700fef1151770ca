#pragma once
// The chart of one figure over the groups of a sweep (charts/<figure>.png of docs/sweeps.md): a point
// at each group's mean and a bar of +- 2 standard errors, groups side by side in groups.csv order.
#include <string>
#include <vector>

namespace crushbox {

constexpr int group_chart_width_px = 1000, group_chart_height_px = 650;

struct GroupPoint {
    std::string label;            // the group's values, e.g. "flat"
    double mean = 0;
    double standard_error = 0;    // NaN (one run) draws the point without a bar
    int count = 0;                // runs in the group; 0 draws nothing but the label
};

struct GroupChart {
    std::string title;            // e.g. "final_total_N: mean ± 2 standard errors"
    std::string y_label;          // the figure's name
    std::string x_label;          // the group keys
    std::vector<GroupPoint> groups;
};

// writes path (atomically); throws std::runtime_error when it cannot
void draw_group_chart(const GroupChart& chart, const std::string& path);

} // namespace crushbox
