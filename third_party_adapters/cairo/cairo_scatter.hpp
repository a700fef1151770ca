#pragma once
// A scatter chart drawn with cairo into a PNG: one labelled marker per point, each point in a series
// with its own colour and marker shape, an optional vertical band per point (its spread), failed points
// as crosses in a strip above the plot area, and per series a line joining chosen points (its Pareto
// front). Linear or log axes.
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
    double y_lo = 0, y_hi = 0;   // the band drawn through the marker when y_lo < y_hi (same units as y)
    bool failed = false;   // no y: drawn as a cross in the strip above the plot area, at x
    std::size_t series = 0;   // index into ScatterChart::series (a chart without series draws one)
};

enum class MarkerShape { circle, square, triangle, diamond };

struct ScatterSeries {
    std::string name;                  // legend text
    unsigned colour = 0x1f77b4;        // 0xRRGGBB of its markers and its line
    MarkerShape shape = MarkerShape::circle;
    std::vector<std::size_t> line;     // indices into ScatterChart::points, joined in this order
};

struct ScatterChart {
    std::string title;
    std::string x_label, y_label;                          // with their units
    bool log_x = true, log_y = true;
    std::vector<ScatterPoint> points;
    std::vector<ScatterSeries> series;                     // empty: one unnamed series
    std::string line_label = "Pareto front";               // legend text after a series' name, for its line
    std::string failed_label = "failed";                   // legend text of the crosses
    std::vector<std::pair<double, std::string>> x_marks;   // dashed vertical lines at x, labelled
};

// Writes a width x height px PNG (a temporary file, then renamed over path); throws std::runtime_error.
void draw_scatter_png(const ScatterChart& chart, const std::string& path, int width = 1100, int height = 720);

} // namespace crushbox
