#include "cairo/cairo_plot.hpp"
#include "model/constants.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <stdexcept>

namespace crushbox::plot {

namespace {

constexpr const char* font_family = "DejaVu Sans";
constexpr double cap_height = 0.72;   // of the font size, for vertical alignment

// sizes of a line plot, px
constexpr double title_size = 18, label_size = 15, tick_size = 13, legend_size = 14;
constexpr double margin_left = 96, margin_right = 24, margin_top = 56, margin_bottom = 66;
constexpr double tick_length = 5, legend_row = 24, legend_swatch = 34, legend_pad = 12;

const Rgb grid_colour = hex(0xe2e2e2);

std::string superscript(int k)
{
    static const char* digits[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
    std::string s = k < 0 ? "⁻" : "";
    for (char c : std::to_string(std::abs(k))) s += digits[c - '0'];
    return s;
}

// tick label with as many decimals as the step needs
std::string tick_label(double v, double step)
{
    if (std::abs(v) < step * 1e-6) v = 0;
    const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
    return buffer;
}

struct Range {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -std::numeric_limits<double>::infinity();
    void add(double v)
    {
        if (!std::isfinite(v)) return;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    // an empty or flat range becomes a usable one
    void settle()
    {
        if (lo > hi) lo = 0, hi = 1;
        if (hi - lo <= 1e-12 * std::max(std::abs(lo), std::abs(hi))) {
            const double pad = std::abs(hi) * 0.05;
            if (pad == 0) lo = 0, hi = 1;
            else lo -= pad, hi += pad;
        }
    }
};

} // namespace

Rgb hex(unsigned rgb)
{
    return {((rgb >> 16) & 0xff) / 255.0, ((rgb >> 8) & 0xff) / 255.0, (rgb & 0xff) / 255.0};
}

void set_colour(cairo_t* cr, Rgb c, double alpha) { cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha); }

void set_dash(cairo_t* cr, Dash dash, double line_width)
{
    const double w = std::max(line_width, 1.0);
    const double dashed[] = {6 * w, 3.5 * w};
    const double dotted[] = {1.2 * w, 2.6 * w};
    const double dash_dot[] = {6 * w, 2.5 * w, 1.2 * w, 2.5 * w};
    switch (dash) {
    case Dash::solid: cairo_set_dash(cr, nullptr, 0, 0); break;
    case Dash::dashed: cairo_set_dash(cr, dashed, 2, 0); break;
    case Dash::dotted: cairo_set_dash(cr, dotted, 2, 0); break;
    case Dash::dash_dot: cairo_set_dash(cr, dash_dot, 4, 0); break;
    }
}

Dash dash_of(int k)
{
    static const Dash styles[] = {Dash::solid, Dash::dashed, Dash::dotted, Dash::dash_dot};
    return styles[k % 4];
}

static void select_font(cairo_t* cr, double size, Weight weight)
{
    cairo_select_font_face(cr, font_family, CAIRO_FONT_SLANT_NORMAL,
                           weight == Weight::bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, size);
}

double text_width(cairo_t* cr, const std::string& text, double size, Weight weight)
{
    select_font(cr, size, weight);
    cairo_text_extents_t e;
    cairo_text_extents(cr, text.c_str(), &e);
    return e.x_advance;
}

void draw_text(cairo_t* cr, const std::string& text, double x, double y, double size, double h_align,
               double v_align, Weight weight, double angle)
{
    const double w = text_width(cr, text, size, weight);
    cairo_save(cr);
    cairo_translate(cr, x, y);
    cairo_rotate(cr, angle);
    cairo_move_to(cr, -h_align * w, (1 - v_align) * cap_height * size);
    cairo_show_text(cr, text.c_str());
    cairo_restore(cr);
}

std::string format_sci(double v)
{
    char buffer[40];
    const double a = std::abs(v);
    if (a == 0 || !std::isfinite(v)) {
        std::snprintf(buffer, sizeof buffer, "%g", v);
    } else if (a >= 0.001 && a < 1000) {
        std::snprintf(buffer, sizeof buffer, "%.3g", v);
    } else {
        int e = static_cast<int>(std::floor(std::log10(a)));
        double m = v / std::pow(10.0, e);
        if (std::abs(std::round(m * 100) / 100) >= 10) m /= 10, ++e;   // 9.999 rounds to 10.0
        std::snprintf(buffer, sizeof buffer, "%.2fe%d", m, e);
    }
    return buffer;
}

std::vector<double> nice_ticks(double lo, double hi, int target)
{
    if (!(hi > lo)) hi = lo + 1;
    const double raw = (hi - lo) / std::max(target, 1);
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    const double n = raw / magnitude;
    const double step = (n < 1.5 ? 1 : n < 3 ? 2 : n < 7 ? 5 : 10) * magnitude;
    const long first = static_cast<long>(std::floor(lo / step + 1e-9));
    const long last = static_cast<long>(std::ceil(hi / step - 1e-9));
    std::vector<double> ticks;
    for (long k = first; k <= last; ++k) ticks.push_back(k * step);
    return ticks;
}

void write_png(cairo_surface_t* surface, const std::string& path)
{
    const std::string tmp = path + ".tmp";
    const cairo_status_t status = cairo_surface_write_to_png(surface, tmp.c_str());
    if (status != CAIRO_STATUS_SUCCESS)
        throw std::runtime_error("cannot write " + path + ": " + cairo_status_to_string(status));
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) throw std::runtime_error("cannot rename " + tmp + " to " + path + ": " + ec.message());
}

void draw_line_plot(cairo_t* cr, const LinePlot& plot, double width, double height)
{
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);

    // legend width decides the plot area
    double legend_w = 0;
    for (const LegendEntry& e : plot.legend)
        legend_w = std::max(legend_w, text_width(cr, e.label, legend_size, e.is_heading ? Weight::bold : Weight::normal) +
                                          (e.is_heading ? 0 : legend_swatch + 8));
    if (legend_w > 0) legend_w += 2 * legend_pad + 16;
    const double left = margin_left, right = width - margin_right - legend_w;
    const double top = margin_top, bottom = height - margin_bottom;

    // data ranges, widened to round ticks; x and y are the data's, h and v the axes' (depth_down
    // puts the data's x on the vertical axis, downward)
    const bool down = plot.depth_down;
    Range xr, yr;
    for (const PlotLine& l : plot.lines) {
        for (double v : l.x) xr.add(v);
        for (double v : l.y) yr.add(v);
    }
    for (const PlotBand& b : plot.bands) {
        for (double v : b.low) yr.add(v);
        for (double v : b.high) yr.add(v);
    }
    if (plot.x_from_zero) xr.add(0);
    if (plot.y_from_zero) yr.add(0);
    xr.settle();
    yr.settle();
    const std::vector<double> data_xt = nice_ticks(xr.lo, xr.hi, down ? 6 : 8);
    const std::vector<double> data_yt = nice_ticks(yr.lo, yr.hi, down ? 8 : 6);
    const double x0 = data_xt.front(), x1 = data_xt.back(), y0 = data_yt.front(), y1 = data_yt.back();
    // a data point (x, y) at pixel (ph, pv)
    auto ph = [&](double x, double y) {
        return down ? left + (y - y0) / (y1 - y0) * (right - left) : left + (x - x0) / (x1 - x0) * (right - left);
    };
    auto pv = [&](double x, double y) {
        return down ? top + (x - x0) / (x1 - x0) * (bottom - top) : bottom - (y - y0) / (y1 - y0) * (bottom - top);
    };
    const std::vector<double>& xt = down ? data_yt : data_xt;   // horizontal axis ticks
    const std::vector<double>& yt = down ? data_xt : data_yt;   // vertical axis ticks
    auto px = [&](double t) { return down ? ph(0, t) : ph(t, 0); };
    auto py = [&](double t) { return down ? pv(t, 0) : pv(0, t); };

    // the data's y in units of 10^k when asked and the values are large
    int power = 0;
    const double y_abs = std::max(std::abs(y0), std::abs(y1));
    if (plot.y_power_of_ten && y_abs >= 1e4) power = static_cast<int>(std::floor(std::log10(y_abs)));
    const double y_scale = std::pow(10.0, power);
    const double h_scale = down ? y_scale : 1, v_scale = down ? 1 : y_scale;

    // grid, ticks and their labels
    cairo_set_line_width(cr, 1);
    set_colour(cr, grid_colour);
    for (double t : xt) cairo_move_to(cr, std::round(px(t)) + 0.5, top), cairo_line_to(cr, std::round(px(t)) + 0.5, bottom);
    for (double t : yt) cairo_move_to(cr, left, std::round(py(t)) + 0.5), cairo_line_to(cr, right, std::round(py(t)) + 0.5);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    const double x_step = xt.size() > 1 ? xt[1] - xt[0] : 1, y_step = yt.size() > 1 ? yt[1] - yt[0] : 1;
    for (double t : xt) cairo_move_to(cr, px(t), bottom), cairo_line_to(cr, px(t), bottom + tick_length);
    for (double t : yt) cairo_move_to(cr, left - tick_length, py(t)), cairo_line_to(cr, left, py(t));
    cairo_stroke(cr);
    for (double t : xt) draw_text(cr, tick_label(t / h_scale, x_step / h_scale), px(t), bottom + tick_length + 4, tick_size, 0.5, 0);
    for (double t : yt)
        draw_text(cr, tick_label(t / v_scale, y_step / v_scale), left - tick_length - 4, py(t), tick_size, 1, 0.5);

    // axis labels and title
    std::string y_label = plot.y_label;
    if (power != 0) y_label += " (×10" + superscript(power) + (plot.y_unit.empty() ? ")" : " " + plot.y_unit + ")");
    else if (!plot.y_unit.empty()) y_label += " (" + plot.y_unit + ")";
    draw_text(cr, down ? y_label : plot.x_label, (left + right) / 2, height - 14, label_size, 0.5, 1);
    draw_text(cr, down ? plot.x_label : y_label, 22, (top + bottom) / 2, label_size, 0.5, 0, Weight::normal, -pi / 2);
    // over the plot area, or from the left edge where it is wider than that allows
    const double title_x = std::max((left + right) / 2, 10 + text_width(cr, plot.title, title_size, Weight::bold) / 2);
    draw_text(cr, plot.title, title_x, top - 18, title_size, 0.5, 1, Weight::bold);

    // the lines, clipped to the plot area
    cairo_save(cr);
    cairo_rectangle(cr, left, top, right - left, bottom - top);
    cairo_clip(cr);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    for (const PlotBand& b : plot.bands) {
        const std::size_t n = std::min({b.x.size(), b.low.size(), b.high.size()});
        if (n == 0) continue;
        for (std::size_t i = 0; i < n; ++i) (i == 0 ? cairo_move_to : cairo_line_to)(cr, ph(b.x[i], b.low[i]), pv(b.x[i], b.low[i]));
        for (std::size_t i = n; i-- > 0;) cairo_line_to(cr, ph(b.x[i], b.high[i]), pv(b.x[i], b.high[i]));
        cairo_close_path(cr);
        set_colour(cr, b.colour, 0.22);
        cairo_fill(cr);
    }
    for (const PlotLine& l : plot.lines) {
        const std::size_t n = std::min(l.x.size(), l.y.size());
        if (n == 0) continue;
        for (std::size_t i = 0; i < n; ++i) (i == 0 ? cairo_move_to : cairo_line_to)(cr, ph(l.x[i], l.y[i]), pv(l.x[i], l.y[i]));
        set_colour(cr, l.colour);
        cairo_set_line_width(cr, l.width);
        set_dash(cr, l.dash, l.width);
        cairo_stroke(cr);
    }
    cairo_restore(cr);

    // frame of the plot area
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 1.2);
    cairo_rectangle(cr, left, top, right - left, bottom - top);
    cairo_stroke(cr);

    // legend, right of the plot area
    if (plot.legend.empty()) return;
    const double lx = right + 16, ly = top;
    const double lh = plot.legend.size() * legend_row + 2 * legend_pad - 6;
    cairo_set_line_width(cr, 1);
    set_colour(cr, hex(0x999999));
    cairo_rectangle(cr, lx + 0.5, ly + 0.5, legend_w - 16, lh);
    cairo_stroke(cr);
    for (std::size_t i = 0; i < plot.legend.size(); ++i) {
        const LegendEntry& e = plot.legend[i];
        const double y = ly + legend_pad + (i + 0.5) * legend_row - 3;
        cairo_set_source_rgb(cr, 0, 0, 0);
        if (e.is_heading) {
            draw_text(cr, e.label, lx + legend_pad, y, legend_size, 0, 0.5, Weight::bold);
            continue;
        }
        if (e.label.empty()) continue;
        set_colour(cr, e.colour);
        cairo_set_line_width(cr, 2.2);
        set_dash(cr, e.dash, 2.2);
        cairo_move_to(cr, lx + legend_pad, y), cairo_line_to(cr, lx + legend_pad + legend_swatch, y);
        cairo_stroke(cr);
        set_dash(cr, Dash::solid, 1);
        cairo_set_source_rgb(cr, 0, 0, 0);
        draw_text(cr, e.label, lx + legend_pad + legend_swatch + 8, y, legend_size, 0, 0.5);
    }
}

} // namespace crushbox::plot
