#pragma once
// A curve against depth for each group of a sweep or study, with a band of +- 2 standard errors
// across its beds (charts/depth_<column>.png of docs/sweeps.md): depth downward, the value along the
// horizontal axis, one colour per group.
#include <string>
#include <vector>

namespace crushbox {

struct DepthBandLine {
    std::string label;                 // the group, e.g. "flat"
    std::vector<double> depth_m;
    std::vector<double> mean, low, high;   // low = high = mean where fewer than 2 runs reach a depth
};

struct DepthChart {
    std::string title;
    std::string value_label, value_unit;   // e.g. "Total resistance", "N/m"
    std::vector<DepthBandLine> lines;
};

// writes path (atomically); throws std::runtime_error when it cannot
void draw_depth_chart(const DepthChart& chart, const std::string& path);

} // namespace crushbox
