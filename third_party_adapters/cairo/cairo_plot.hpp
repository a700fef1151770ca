#pragma once
// Drawing helpers shared by the snapshots and the charts (internal to third_party_adapters/):
// colours, text, dashes, number labels, atomic PNG output, and one line-plot routine (axes, ticks,
// grid, lines, legend beside the plot) that every chart of charts/ is drawn with.
#include <cairo.h>
#include <string>
#include <vector>

namespace crushbox::plot {

struct Rgb {
    double r = 0, g = 0, b = 0;   // 0..1
};
Rgb hex(unsigned rgb);   // 0xRRGGBB
void set_colour(cairo_t* cr, Rgb c, double alpha = 1.0);

enum class Dash { solid, dashed, dotted, dash_dot };
void set_dash(cairo_t* cr, Dash dash, double line_width);   // pattern scaled to the width
Dash dash_of(int k);                                         // k-th style, cycling

// text at (x, y) px; h_align 0 left, 0.5 centred, 1 right; v_align 0 top, 0.5 middle, 1 baseline-ish bottom
enum class Weight { normal, bold };
void draw_text(cairo_t* cr, const std::string& text, double x, double y, double size, double h_align = 0,
               double v_align = 1, Weight weight = Weight::normal, double angle = 0);
double text_width(cairo_t* cr, const std::string& text, double size, Weight weight = Weight::normal);

// a number for a label, 3 significant digits: plain for 0.001 <= |v| < 1000, else "1.21e4"
std::string format_sci(double v);

// ticks of a round step (1, 2 or 5 times a power of ten) covering [lo, hi], about `target` of them
std::vector<double> nice_ticks(double lo, double hi, int target);

// an RGB image surface and its context, released together
struct Canvas {
    cairo_surface_t* surface;
    cairo_t* cr;
    Canvas(int width, int height)
        : surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height)), cr(cairo_create(surface)) {}
    Canvas(const Canvas&) = delete;
    Canvas& operator=(const Canvas&) = delete;
    ~Canvas()
    {
        cairo_destroy(cr);
        cairo_surface_destroy(surface);
    }
};

// writes path + ".tmp", then renames it over path; throws std::runtime_error
void write_png(cairo_surface_t* surface, const std::string& path);

// ---- line plots ----

struct PlotLine {
    std::vector<double> x, y;
    Rgb colour;
    Dash dash = Dash::solid;
    double width = 1.6;   // px
};

// a shaded band between two curves of the same x (a spread about a line), drawn under the lines
struct PlotBand {
    std::vector<double> x, low, high;
    Rgb colour;
};

// one legend row; an empty label leaves a gap, a heading (is_heading) is text only
struct LegendEntry {
    std::string label;
    Rgb colour;
    Dash dash = Dash::solid;
    bool is_heading = false;
};

struct LinePlot {
    std::string title;
    std::string x_label;                   // with its unit, e.g. "Penetration depth (m)"
    std::string y_label, y_unit;           // "Resistance", "N" -> "Resistance (N)"; no unit -> no brackets
    std::vector<PlotLine> lines;
    std::vector<PlotBand> bands;           // their range counts in the axes as the lines' does
    std::vector<LegendEntry> legend;       // drawn right of the plot area, never over the data
    bool x_from_zero = true;               // the axis range includes 0
    bool y_from_zero = true;
    bool y_power_of_ten = false;           // values >= 1e4: ticks in units of 10^k, "(×10^k N)" in the label
    // x is a depth: drawn on the vertical axis, increasing downward, and y along the horizontal axis
    // (geotechnical plots of resistance against depth, as the paper's Figs. 7 and 8)
    bool depth_down = false;
};

// draws the whole plot onto a width x height px surface (white background)
void draw_line_plot(cairo_t* cr, const LinePlot& plot, double width, double height);

} // namespace crushbox::plot
