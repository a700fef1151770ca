#pragma once
// A scatter chart drawn with cairo into a PNG: one labelled marker per point, failed points as crosses
// in a strip above the plot area, and a line joining chosen points (a Pareto front). Linear or log axes.
// Used by bench/speed_accuracy.cpp; the cairo types stay in the .cpp.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace crushbox {

struct ScatterPoint {
    std::string label;
    double x = 0;          // data units; > 0 on a log axis
    double y = 0;          // data units; on a log axis a value <= 0 sits on the bottom edge; unused when failed
    bool failed = false;   // no y: drawn as a cross in the strip above the plot area, at x
};

struct ScatterChart {
    std::string title;
    std::string x_label, y_label;                          // with their units
    bool log_x = true, log_y = true;
    std::vector<ScatterPoint> points;
    std::vector<std::size_t> line;                         // indices into points, joined in this order
    std::string line_label = "Pareto front";               // legend text of that line
    std::string failed_label = "failed";                   // legend text of the crosses
    std::vector<std::pair<double, std::string>> x_marks;   // dashed vertical lines at x, labelled
};

// Writes a width x height px PNG (a temporary file, then renamed over path); throws std::runtime_error.
void draw_scatter_png(const ScatterChart& chart, const std::string& path, int width = 1100, int height = 720);

} // namespace crushbox
