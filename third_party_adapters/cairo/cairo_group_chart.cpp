#include "cairo/cairo_group_chart.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cairo/cairo_plot.hpp"
#include "model/constants.hpp"

namespace crushbox {

namespace {

// sizes, px
constexpr double margin_left = 110, margin_right = 30, margin_top = 60, margin_bottom = 100;
constexpr double title_size = 18, label_size = 15, tick_size = 13, cap_half_width = 10, point_radius = 5;
constexpr double error_bars = 2;   // standard errors each side

} // namespace

void draw_group_chart(const GroupChart& chart, const std::string& path)
{
    using namespace plot;
    Canvas canvas(group_chart_width_px, group_chart_height_px);
    cairo_t* cr = canvas.cr;
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    const double left = margin_left, right = group_chart_width_px - margin_right;
    const double top = margin_top, bottom = group_chart_height_px - margin_bottom;

    // the value range: every bar, widened to round ticks
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const GroupPoint& g : chart.groups) {
        if (g.count == 0 || !std::isfinite(g.mean)) continue;
        const double half = std::isfinite(g.standard_error) ? error_bars * g.standard_error : 0;
        lo = std::min(lo, g.mean - half);
        hi = std::max(hi, g.mean + half);
    }
    if (!(lo <= hi)) lo = 0, hi = 1;
    if (hi - lo < 1e-12 * std::max(std::abs(lo), std::abs(hi)) || hi == lo) {
        const double pad = lo == 0 ? 1 : 0.05 * std::abs(lo);
        lo -= pad, hi += pad;
    }
    const std::vector<double> ticks = nice_ticks(lo - 0.05 * (hi - lo), hi + 0.05 * (hi - lo), 6);
    const double y0 = ticks.front(), y1 = ticks.back();
    auto py = [&](double y) { return bottom - (y - y0) / (y1 - y0) * (bottom - top); };
    const double slot = (right - left) / std::max<std::size_t>(chart.groups.size(), 1);
    auto px = [&](std::size_t i) { return left + (i + 0.5) * slot; };

    // grid and value ticks
    cairo_set_line_width(cr, 1);
    set_colour(cr, hex(0xe2e2e2));
    for (double t : ticks) cairo_move_to(cr, left, std::round(py(t)) + 0.5), cairo_line_to(cr, right, std::round(py(t)) + 0.5);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    for (double t : ticks) draw_text(cr, format_sci(t), left - 8, py(t), tick_size, 1, 0.5);

    // each group: its bar, caps, point, and under the axis its label and count
    const Rgb colour = hex(0x1f77b4);
    for (std::size_t i = 0; i < chart.groups.size(); ++i) {
        const GroupPoint& g = chart.groups[i];
        cairo_set_source_rgb(cr, 0, 0, 0);
        draw_text(cr, g.label, px(i), bottom + 10, tick_size, 0.5, 0);
        draw_text(cr, "n = " + std::to_string(g.count), px(i), bottom + 30, tick_size, 0.5, 0);
        if (g.count == 0 || !std::isfinite(g.mean)) continue;
        set_colour(cr, colour);
        cairo_set_line_width(cr, 2);
        if (std::isfinite(g.standard_error)) {
            const double a = py(g.mean - error_bars * g.standard_error), b = py(g.mean + error_bars * g.standard_error);
            cairo_move_to(cr, px(i), a), cairo_line_to(cr, px(i), b);
            cairo_move_to(cr, px(i) - cap_half_width, a), cairo_line_to(cr, px(i) + cap_half_width, a);
            cairo_move_to(cr, px(i) - cap_half_width, b), cairo_line_to(cr, px(i) + cap_half_width, b);
            cairo_stroke(cr);
        }
        cairo_arc(cr, px(i), py(g.mean), point_radius, 0, 2 * pi);
        cairo_fill(cr);
    }

    // frame, labels, title
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 1.2);
    cairo_rectangle(cr, left, top, right - left, bottom - top);
    cairo_stroke(cr);
    draw_text(cr, chart.x_label, (left + right) / 2, group_chart_height_px - 16, label_size, 0.5, 1);
    draw_text(cr, chart.y_label, 24, (top + bottom) / 2, label_size, 0.5, 0, Weight::normal, -pi / 2);
    draw_text(cr, chart.title, (left + right) / 2, top - 20, title_size, 0.5, 1, Weight::bold);
    cairo_surface_flush(canvas.surface);
    write_png(canvas.surface, path);
}

} // namespace crushbox
