// draw_scatter_png (cairo_scatter.hpp): axes, grid, marks, the joining line, markers and labels,
// with the colours, text and PNG helpers of cairo_plot.hpp.
#include "cairo/cairo_scatter.hpp"
#include "model/constants.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cairo/cairo_plot.hpp"

namespace crushbox {

using namespace plot;

namespace {


// sizes, px
constexpr double title_size = 18, label_size = 15, tick_size = 13, point_label_size = 12, legend_size = 13;
constexpr double margin_left = 96, margin_right = 30, margin_top = 84, margin_bottom = 66;
constexpr double failed_strip = 34;      // height of the strip of failed points above the plot area
constexpr double tick_length = 5;
constexpr double marker_radius = 5;
constexpr double log_padding = 1.35;     // factor the data range is widened by on a log axis
constexpr double linear_padding = 0.06;  // fraction the data range is widened by on a linear axis

const Rgb grid_major = hex(0xdedede), grid_minor = hex(0xf0f0f0);
const Rgb failed_colour = hex(0xc0142c);
const Rgb mark_colour = hex(0x555555);

// one axis: its range and ticks, and the map from data to [0, 1]
struct Axis {
    bool log = false;
    double lo = 0, hi = 1;
    std::vector<double> major, minor;

    double unit(double v) const
    {
        if (log) {
            v = std::max(v, lo);
            return (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo));
        }
        return (v - lo) / (hi - lo);
    }
};

Axis make_axis(const std::vector<double>& values, bool log)
{
    Axis a;
    a.log = log;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (double v : values)
        if (std::isfinite(v) && (!log || v > 0)) lo = std::min(lo, v), hi = std::max(hi, v);
    if (log) {
        if (!(lo <= hi)) lo = 1, hi = 10;
        lo /= log_padding, hi *= log_padding;
        const int e0 = int(std::floor(std::log10(lo))), e1 = int(std::ceil(std::log10(hi)));
        if (hi / lo >= 1000) {
            // whole decades, minor lines at 2..9
            a.lo = std::pow(10.0, e0), a.hi = std::pow(10.0, e1);
            for (int e = e0; e <= e1; ++e) {
                a.major.push_back(std::pow(10.0, e));
                for (int m = 2; m <= 9 && e < e1; ++m) a.minor.push_back(m * std::pow(10.0, e));
            }
        } else {
            // a narrow range: ticks at 1, 2 and 5 of each decade, or at every digit within about one decade
            a.lo = lo, a.hi = hi;
            const std::vector<int> labelled = hi / lo <= 20 ? std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8, 9}
                                                            : std::vector<int>{1, 2, 5};
            for (int e = e0; e <= e1; ++e)
                for (int m : labelled) {
                    const double v = m * std::pow(10.0, e);
                    if (v >= lo && v <= hi) a.major.push_back(v);
                }
            for (int e = e0; e <= e1; ++e)
                for (int m = 1; m <= 9; ++m) {
                    const double v = m * std::pow(10.0, e);
                    if (v >= lo && v <= hi) a.minor.push_back(v);
                }
        }
        return a;
    }
    if (!(lo <= hi)) lo = 0, hi = 1;
    lo = std::min(lo, 0.0);
    const double pad = (hi - lo) * linear_padding;
    a.major = nice_ticks(lo, hi + (pad > 0 ? pad : 1), 6);
    a.lo = a.major.front(), a.hi = a.major.back();
    return a;
}

struct Box {
    double x0, y0, x1, y1;
    bool overlaps(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
    bool inside(const Box& o) const { return x0 >= o.x0 && x1 <= o.x1 && y0 >= o.y0 && y1 <= o.y1; }
};

void draw_cross(cairo_t* cr, double x, double y, double r)
{
    cairo_move_to(cr, x - r, y - r), cairo_line_to(cr, x + r, y + r);
    cairo_move_to(cr, x - r, y + r), cairo_line_to(cr, x + r, y - r);
    cairo_stroke(cr);
}

void draw_marker(cairo_t* cr, double x, double y, Rgb colour, MarkerShape shape = MarkerShape::circle)
{
    cairo_new_path(cr);   // text leaves a current point that an arc would join with a line
    const double r = marker_radius;
    switch (shape) {
    case MarkerShape::circle: cairo_arc(cr, x, y, r, 0, 2 * pi); break;
    case MarkerShape::square: cairo_rectangle(cr, x - 0.9 * r, y - 0.9 * r, 1.8 * r, 1.8 * r); break;
    case MarkerShape::triangle:
        cairo_move_to(cr, x, y - 1.2 * r), cairo_line_to(cr, x + 1.1 * r, y + 0.8 * r), cairo_line_to(cr, x - 1.1 * r, y + 0.8 * r);
        cairo_close_path(cr);
        break;
    case MarkerShape::diamond:
        cairo_move_to(cr, x, y - 1.25 * r), cairo_line_to(cr, x + 1.25 * r, y), cairo_line_to(cr, x, y + 1.25 * r),
            cairo_line_to(cr, x - 1.25 * r, y);
        cairo_close_path(cr);
        break;
    }
    set_colour(cr, colour);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 0.8);
    cairo_stroke(cr);
}

// the chart's series, or one unnamed series when it names none
std::vector<ScatterSeries> series_of(const ScatterChart& chart)
{
    if (!chart.series.empty()) return chart.series;
    ScatterSeries one;
    one.name = "run";
    one.colour = 0x1f77b4;
    return {one};
}

// the legend row under the title: per series its marker, name and front line, then the failed cross
void draw_legend(cairo_t* cr, const ScatterChart& chart, double x, double y)
{
    for (const ScatterSeries& s : series_of(chart)) {
        const Rgb colour = hex(s.colour);
        if (!s.line.empty()) {
            set_colour(cr, colour);
            cairo_set_line_width(cr, 2);
            cairo_move_to(cr, x, y), cairo_line_to(cr, x + 30, y);
            cairo_stroke(cr);
        }
        draw_marker(cr, x + 15, y, colour, s.shape);
        const std::string text = s.line.empty() ? s.name : s.name + ", " + chart.line_label;
        cairo_set_source_rgb(cr, 0, 0, 0);
        draw_text(cr, text, x + 38, y, legend_size, 0, 0.5);
        x += 38 + text_width(cr, text, legend_size) + 22;
    }
    set_colour(cr, failed_colour);
    cairo_set_line_width(cr, 2);
    draw_cross(cr, x + 6, y, 5);
    cairo_set_source_rgb(cr, 0, 0, 0);
    draw_text(cr, chart.failed_label, x + 16, y, legend_size, 0, 0.5);
}

} // namespace

void draw_scatter_png(const ScatterChart& chart, const std::string& path, int width, int height)
{
    Canvas canvas(width, height);
    cairo_t* cr = canvas.cr;
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);

    const bool any_failed =
        std::any_of(chart.points.begin(), chart.points.end(), [](const ScatterPoint& p) { return p.failed; });
    const double left = margin_left, right = width - margin_right;
    const double strip_top = margin_top, top = margin_top + (any_failed ? failed_strip : 0);
    const double bottom = height - margin_bottom;

    // axes over the data (and the marks)
    std::vector<double> xs, ys;
    for (const ScatterPoint& p : chart.points) {
        xs.push_back(p.x);
        if (p.failed) continue;
        ys.push_back(p.y);
        if (p.y_lo < p.y_hi) ys.push_back(p.y_lo), ys.push_back(p.y_hi);
    }
    for (const auto& [x, text] : chart.x_marks) xs.push_back(x);
    const Axis ax = make_axis(xs, chart.log_x), ay = make_axis(ys, chart.log_y);
    auto px = [&](double x) { return left + ax.unit(x) * (right - left); };
    auto py = [&](double y) { return bottom - ay.unit(y) * (bottom - top); };

    // grid: minor, then major lines, ticks and their labels
    cairo_set_line_width(cr, 1);
    set_colour(cr, grid_minor);
    for (double t : ax.minor) cairo_move_to(cr, std::round(px(t)) + 0.5, top), cairo_line_to(cr, std::round(px(t)) + 0.5, bottom);
    for (double t : ay.minor) cairo_move_to(cr, left, std::round(py(t)) + 0.5), cairo_line_to(cr, right, std::round(py(t)) + 0.5);
    cairo_stroke(cr);
    set_colour(cr, grid_major);
    for (double t : ax.major) cairo_move_to(cr, std::round(px(t)) + 0.5, top), cairo_line_to(cr, std::round(px(t)) + 0.5, bottom);
    for (double t : ay.major) cairo_move_to(cr, left, std::round(py(t)) + 0.5), cairo_line_to(cr, right, std::round(py(t)) + 0.5);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    for (double t : ax.major) cairo_move_to(cr, px(t), bottom), cairo_line_to(cr, px(t), bottom + tick_length);
    for (double t : ay.major) cairo_move_to(cr, left - tick_length, py(t)), cairo_line_to(cr, left, py(t));
    cairo_stroke(cr);
    for (double t : ax.major) draw_text(cr, format_sci(t), px(t), bottom + tick_length + 4, tick_size, 0.5, 0);
    for (double t : ay.major) draw_text(cr, format_sci(t), left - tick_length - 4, py(t), tick_size, 1, 0.5);

    // titles
    draw_text(cr, chart.title, (left + right) / 2, 30, title_size, 0.5, 1, Weight::bold);
    draw_legend(cr, chart, left, 56);
    draw_text(cr, chart.x_label, (left + right) / 2, height - 14, label_size, 0.5, 1);
    draw_text(cr, chart.y_label, 22, (top + bottom) / 2, label_size, 0.5, 0, Weight::normal, -pi / 2);

    // the strip of failed points
    if (any_failed) {
        set_colour(cr, hex(0xfbeaec));
        cairo_rectangle(cr, left, strip_top, right - left, failed_strip - 4);
        cairo_fill(cr);
        set_colour(cr, failed_colour);
        draw_text(cr, "failed", left - tick_length - 4, strip_top + (failed_strip - 4) / 2, tick_size, 1, 0.5);
    }

    // dashed marks, labelled at their top
    std::vector<Box> placed;   // label boxes drawn so far
    for (const auto& [x, text] : chart.x_marks) {
        set_colour(cr, mark_colour);
        cairo_set_line_width(cr, 1.2);
        set_dash(cr, Dash::dashed, 1.2);
        cairo_move_to(cr, px(x), top), cairo_line_to(cr, px(x), bottom);
        cairo_stroke(cr);
        set_dash(cr, Dash::solid, 1);
        draw_text(cr, text, px(x) - 4, top + 6, point_label_size, 1, 0);
        const double w = text_width(cr, text, point_label_size);
        placed.push_back(Box{px(x) - 4 - w, top + 4, px(x) - 4, top + 8 + point_label_size});
    }

    // each series' joining line, then the bands
    const std::vector<ScatterSeries> series = series_of(chart);
    cairo_save(cr);
    cairo_rectangle(cr, left, top, right - left, bottom - top);
    cairo_clip(cr);
    for (const ScatterSeries& s : series) {
        if (s.line.size() < 2) continue;
        set_colour(cr, hex(s.colour));
        cairo_set_line_width(cr, 2);
        cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
        for (std::size_t k = 0; k < s.line.size(); ++k) {
            const ScatterPoint& p = chart.points.at(s.line[k]);
            (k == 0 ? cairo_move_to : cairo_line_to)(cr, px(p.x), py(p.y));
        }
        cairo_stroke(cr);
    }
    for (const ScatterPoint& p : chart.points) {
        if (p.failed || !(p.y_lo < p.y_hi)) continue;
        set_colour(cr, hex(series.at(std::min(p.series, series.size() - 1)).colour), 0.7);
        cairo_set_line_width(cr, 1.5);
        const double x = px(p.x), y0 = py(p.y_lo), y1 = py(p.y_hi);
        cairo_move_to(cr, x, y0), cairo_line_to(cr, x, y1);
        cairo_move_to(cr, x - 4, y0), cairo_line_to(cr, x + 4, y0);
        cairo_move_to(cr, x - 4, y1), cairo_line_to(cr, x + 4, y1);
        cairo_stroke(cr);
    }
    cairo_restore(cr);

    // markers, then labels placed where they overlap no other label and no marker
    std::vector<std::pair<double, double>> at;   // px of each point's marker
    for (std::size_t i = 0; i < chart.points.size(); ++i) {
        const ScatterPoint& p = chart.points[i];
        const double x = px(p.x), y = p.failed ? strip_top + (failed_strip - 4) / 2 : py(p.y);
        at.emplace_back(x, y);
        if (p.failed) {
            set_colour(cr, failed_colour);
            cairo_set_line_width(cr, 2);
            draw_cross(cr, x, y, marker_radius);
        } else {
            const ScatterSeries& s = series.at(std::min(p.series, series.size() - 1));
            draw_marker(cr, x, y, hex(s.colour), s.shape);
        }
    }
    for (const auto& [x, y] : at) placed.push_back(Box{x - marker_radius, y - marker_radius, x + marker_radius, y + marker_radius});
    const Box area{left, strip_top, right, bottom};
    for (std::size_t i = 0; i < chart.points.size(); ++i) {
        const std::string& text = chart.points[i].label;
        const double w = text_width(cr, text, point_label_size), h = point_label_size;
        const auto [x, y] = at[i];
        const double gap = marker_radius + 3;
        // right, left, above, below, and the four diagonals
        const double candidates[][2] = {{x + gap, y - h / 2}, {x - gap - w, y - h / 2}, {x - w / 2, y - gap - h},
                                        {x - w / 2, y + gap},  {x + gap, y - gap - h},  {x + gap, y + gap},
                                        {x - gap - w, y - gap - h}, {x - gap - w, y + gap}};
        Box chosen{candidates[0][0], candidates[0][1], candidates[0][0] + w, candidates[0][1] + h};
        for (const auto& c : candidates) {
            const Box b{c[0], c[1], c[0] + w, c[1] + h};
            if (!b.inside(area)) continue;
            if (std::none_of(placed.begin(), placed.end(), [&](const Box& o) { return b.overlaps(o); })) {
                chosen = b;
                break;
            }
        }
        placed.push_back(chosen);
        cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
        draw_text(cr, text, chosen.x0, chosen.y0, point_label_size, 0, 0);
    }

    // frame of the plot area
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 1.2);
    cairo_rectangle(cr, left, top, right - left, bottom - top);
    cairo_stroke(cr);

    write_png(canvas.surface, path);
}

} // namespace crushbox
