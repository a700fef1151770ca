#include "cairo/cairo_pictures.hpp"
#include "model/constants.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "cairo/cairo_plot.hpp"
#include "cairo/cairo_snapshot_window.hpp"

namespace crushbox {

namespace fs = std::filesystem;
using namespace plot;

namespace {

// layout of a snapshot, px: title band on top, legend band at the bottom, the view between
constexpr double band_top = 62, band_bottom = 58, side_margin = 12;

// crushing generations, light (original) to dark; the last colour serves every deeper generation
const Rgb generation_colours[] = {hex(0xeee3c4), hex(0xf7c266), hex(0xe8832a), hex(0xc2421b),
                                  hex(0x8a1c1c), hex(0x4f1038), hex(0x1c1c1c)};
constexpr int n_generation_colours = sizeof generation_colours / sizeof generation_colours[0];
const Rgb pile_colour = hex(0x4a4a4a), faint_disc = hex(0xe6e6e6), arrow_colour = hex(0x1d3c8f);

Rgb generation_colour(int g) { return generation_colours[std::clamp(g, 0, n_generation_colours - 1)]; }

// one snapshot in the making: white picture, view clipped to the window
struct Snapshot {
    Canvas canvas{snapshot_size_px, snapshot_size_px};
    cairo_t* cr = canvas.cr;
    Mapping m;
    explicit Snapshot(const Frame& f)
    {
        const double w = snapshot_size_px - 2 * side_margin, h = snapshot_size_px - band_top - band_bottom;
        m = fit(choose_window(f, w / h), side_margin, band_top, w, h);
        cairo_set_source_rgb(cr, 1, 1, 1);
        cairo_paint(cr);
    }
    void clip_to_view()
    {
        cairo_save(cr);
        cairo_rectangle(cr, m.px(m.w.x0), m.py(m.w.y1), (m.w.x1 - m.w.x0) * m.scale, (m.w.y1 - m.w.y0) * m.scale);
        cairo_clip(cr);
    }
    // ends the clip and frames the view, so that a cut through the bed reads as a cut
    void end_view()
    {
        cairo_restore(cr);
        set_colour(cr, hex(0x8c8c8c));
        cairo_set_line_width(cr, 1);
        cairo_rectangle(cr, std::round(m.px(m.w.x0)) + 0.5, std::round(m.py(m.w.y1)) + 0.5,
                        std::round((m.w.x1 - m.w.x0) * m.scale) - 1, std::round((m.w.y1 - m.w.y0) * m.scale) - 1);
        cairo_stroke(cr);
    }
};

// discs filled by `colour_of`, outlined when big enough to see the outline
template <class ColourOf>
void draw_discs(Snapshot& s, const Frame& f, ColourOf colour_of, bool outline)
{
    cairo_t* cr = s.cr;
    for (const FrameDisc& d : f.discs) {
        if (!visible(s.m, d.x, d.y, d.radius)) continue;
        const double r = d.radius * s.m.scale;
        cairo_new_path(cr);
        cairo_arc(cr, s.m.px(d.x), s.m.py(d.y), std::max(r, 0.6), 0, 2 * pi);
        const Rgb c = colour_of(d);
        set_colour(cr, c);
        if (outline && r > 2.5) {
            cairo_fill_preserve(cr);
            set_colour(cr, {c.r * 0.55, c.g * 0.55, c.b * 0.55}, 0.8);
            cairo_set_line_width(cr, 0.6);
            cairo_stroke(cr);
        } else {
            cairo_fill(cr);
        }
    }
}

void draw_faint_discs(Snapshot& s, const Frame& f)
{
    draw_discs(s, f, [](const FrameDisc&) { return faint_disc; }, false);
}

// piles filled dark grey, walls black
void draw_structures(Snapshot& s, const Frame& f)
{
    cairo_t* cr = s.cr;
    for (const FramePolyline& l : f.lines) {
        if (l.points.size() < 2) continue;
        cairo_new_path(cr);
        for (const Eigen::Vector2d& p : l.points) cairo_line_to(cr, s.m.px(p.x()), s.m.py(p.y()));
        if (is_wall(l)) {
            cairo_set_source_rgb(cr, 0, 0, 0);
            cairo_set_line_width(cr, 3);
            cairo_stroke(cr);
        } else {
            cairo_close_path(cr);
            set_colour(cr, pile_colour);
            cairo_fill_preserve(cr);
            cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
            cairo_set_line_width(cr, 1);
            cairo_stroke(cr);
        }
    }
}

// title and subtitle on the left of the top band, scale bar on its right
void draw_header(Snapshot& s, const Frame& f, const std::string& what)
{
    cairo_t* cr = s.cr;
    cairo_set_source_rgb(cr, 0, 0, 0);
    draw_text(cr, snapshot_title(f, what), side_margin, 26, 19, 0, 1, Weight::bold);
    char sub[128];
    std::snprintf(sub, sizeof sub, "frame %d, t = %.4g s, %zu particles", f.index, f.time_s, f.discs.size());
    set_colour(cr, hex(0x555555));
    draw_text(cr, sub, side_margin, 48, 13, 0, 1);

    // scale bar: the round length (cm) nearest below 150 px
    const double target_m = 150 / s.m.scale;
    double bar_cm = 0.1;
    for (double c : {0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0})
        if (c / 100 <= target_m) bar_cm = c;
    const double bar_px = bar_cm / 100 * s.m.scale;
    const double x1 = snapshot_size_px - side_margin - 4, x0 = x1 - bar_px, y = 42;
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 3);
    cairo_move_to(cr, x0, y), cairo_line_to(cr, x1, y);
    cairo_stroke(cr);
    cairo_set_line_width(cr, 1.5);
    cairo_move_to(cr, x0, y - 6), cairo_line_to(cr, x0, y + 6);
    cairo_move_to(cr, x1, y - 6), cairo_line_to(cr, x1, y + 6);
    cairo_stroke(cr);
    char label[32];
    std::snprintf(label, sizeof label, "%g cm", bar_cm);
    draw_text(cr, label, (x0 + x1) / 2, y - 10, 14, 0.5, 1);
}

// an arrow from (x, y) to (x + dx, y + dy), px; head proportional, at most 6 px
void arrow_path(cairo_t* cr, double x, double y, double dx, double dy)
{
    const double len = std::hypot(dx, dy);
    const double head = std::min(0.35 * len, 6.0), ux = dx / len, uy = dy / len;
    const double tx = x + dx, ty = y + dy, bx = tx - head * ux, by = ty - head * uy;
    cairo_move_to(cr, x, y), cairo_line_to(cr, bx, by);
    cairo_move_to(cr, tx, ty);
    cairo_line_to(cr, bx - 0.45 * head * uy, by + 0.45 * head * ux);
    cairo_line_to(cr, bx + 0.45 * head * uy, by - 0.45 * head * ux);
    cairo_close_path(cr);
}

double largest_visible_radius(const Snapshot& s, const Frame& f)
{
    double r = 0;
    for (const FrameDisc& d : f.discs)
        if (visible(s.m, d.x, d.y, d.radius)) r = std::max(r, d.radius);
    return r;
}

constexpr double legend_y = snapshot_size_px - band_bottom / 2;   // middle of the bottom band

void generations_picture(const Frame& f, const std::string& path)
{
    Snapshot s(f);
    s.clip_to_view();
    draw_discs(s, f, [](const FrameDisc& d) { return generation_colour(d.generation); }, true);
    draw_structures(s, f);
    s.end_view();
    draw_header(s, f, "Crushing generations");

    // legend: one swatch per generation present, with its count
    std::vector<long> counts;
    for (const FrameDisc& d : f.discs) {
        const std::size_t g = static_cast<std::size_t>(std::max(d.generation, 0));
        if (counts.size() <= g) counts.resize(g + 1, 0);
        ++counts[g];
    }
    cairo_t* cr = s.cr;
    double x = side_margin;
    cairo_set_source_rgb(cr, 0, 0, 0);
    draw_text(cr, "Generation:", x, legend_y, 14, 0, 0.5, Weight::bold);
    x += text_width(cr, "Generation:", 14, Weight::bold) + 14;
    for (std::size_t g = 0; g < counts.size(); ++g) {
        cairo_rectangle(cr, x, legend_y - 8, 16, 16);
        set_colour(cr, generation_colour(static_cast<int>(g)));
        cairo_fill_preserve(cr);
        cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
        cairo_set_line_width(cr, 1);
        cairo_stroke(cr);
        const std::string label = (g == 0 ? "original" : std::to_string(g)) + " (" + std::to_string(counts[g]) + ")";
        cairo_set_source_rgb(cr, 0, 0, 0);
        draw_text(cr, label, x + 22, legend_y, 13, 0, 0.5);
        x += 22 + text_width(cr, label, 13) + 16;
    }
    write_png(s.canvas.surface, path);
}

void forces_picture(const Frame& f, const std::string& path)
{
    Snapshot s(f);
    cairo_t* cr = s.cr;
    double max_force = 0;
    for (const FrameContact& c : f.contacts) max_force = std::max(max_force, c.normal_N);

    // weakest first, so that the strong chains lie on top
    std::vector<const FrameContact*> loaded;
    for (const FrameContact& c : f.contacts)
        if (c.normal_N > 0) loaded.push_back(&c);
    std::sort(loaded.begin(), loaded.end(), [](auto* a, auto* b) { return a->normal_N < b->normal_N; });
    const double max_width = std::clamp(1.6 * largest_visible_radius(s, f) * s.m.scale, 2.0, 12.0);

    s.clip_to_view();
    draw_faint_discs(s, f);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    for (const FrameContact* c : loaded) {
        cairo_move_to(cr, s.m.px(c->a.x()), s.m.py(c->a.y()));
        cairo_line_to(cr, s.m.px(c->b.x()), s.m.py(c->b.y()));
        cairo_set_line_width(cr, std::max(max_width * c->normal_N / max_force, 0.3));
        cairo_stroke(cr);
    }
    draw_structures(s, f);
    s.end_view();
    draw_header(s, f, "Force chains");

    cairo_set_source_rgb(cr, 0, 0, 0);
    const std::string text = max_force > 0 ? "Max. contact force = " + format_sci(max_force) + " N/m"
                                           : "No loaded contacts";
    draw_text(cr, text, side_margin, legend_y, 15, 0, 0.5, Weight::bold);
    set_colour(cr, hex(0x555555));
    draw_text(cr, "line width proportional to the normal force; " + std::to_string(loaded.size()) + " contacts",
              snapshot_size_px - side_margin, legend_y, 13, 1, 0.5);
    write_png(s.canvas.surface, path);
}

void velocity_picture(const Frame& f, const std::string& path)
{
    Snapshot s(f);
    cairo_t* cr = s.cr;

    // reference speed: the 99th percentile of the discs in view (one fast disc does not shrink the rest)
    std::vector<double> speeds;
    for (const FrameDisc& d : f.discs)
        if (visible(s.m, d.x, d.y, d.radius)) speeds.push_back(std::hypot(d.vx, d.vy));
    std::sort(speeds.begin(), speeds.end());
    const double v_ref = speeds.empty() ? 0 : speeds[speeds.size() * 99 / 100];
    const double full_px = std::clamp(4.0 * largest_visible_radius(s, f) * s.m.scale, 12.0, 40.0);

    s.clip_to_view();
    draw_faint_discs(s, f);
    if (v_ref > 0) {
        for (const FrameDisc& d : f.discs) {
            if (!visible(s.m, d.x, d.y, d.radius)) continue;
            const double v = std::hypot(d.vx, d.vy), len = full_px * std::min(v / v_ref, 1.5);
            if (len < 1.5) continue;
            arrow_path(cr, s.m.px(d.x), s.m.py(d.y), len * d.vx / v, -len * d.vy / v);
        }
        set_colour(cr, arrow_colour);
        cairo_set_line_width(cr, 1.1);
        cairo_fill_preserve(cr);
        cairo_stroke(cr);
    }
    draw_structures(s, f);
    s.end_view();
    draw_header(s, f, "Velocity vectors");

    if (v_ref > 0) {
        arrow_path(cr, side_margin, legend_y, full_px, 0);
        set_colour(cr, arrow_colour);
        cairo_set_line_width(cr, 1.1);
        cairo_fill_preserve(cr);
        cairo_stroke(cr);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    const std::string text = v_ref > 0 ? "= " + format_sci(v_ref) + " m/s" : "all discs in view at rest";
    draw_text(cr, text, side_margin + (v_ref > 0 ? full_px + 8 : 0), legend_y, 15, 0, 0.5, Weight::bold);
    const double v_max = speeds.empty() ? 0 : speeds.back();
    set_colour(cr, hex(0x555555));
    draw_text(cr, "largest speed in view " + format_sci(v_max) + " m/s", snapshot_size_px - side_margin, legend_y,
              13, 1, 0.5);
    write_png(s.canvas.surface, path);
}

std::string padded(int index)
{
    char buffer[16];
    std::snprintf(buffer, sizeof buffer, "%04d", index);
    return buffer;
}

} // namespace

std::string snapshot_title(const Frame& f, const std::string& what)
{
    if (f.pile.empty()) return what + " \u2014 preparation";
    char depth[64];
    std::snprintf(depth, sizeof depth, "depth %.3f m", f.depth_m);
    // the name in quotes: a pile named "pile" reads pile “pile”, not pile pile
    return what + " \u2014 pile \u201c" + f.pile + "\u201d, " + depth;
}

void draw_snapshots(const Frame& frame, const std::string& dir, int index)
{
    const fs::path frames = fs::path(dir) / "frames";
    std::error_code ec;
    fs::create_directories(frames, ec);
    if (ec) throw std::runtime_error("cannot create " + frames.string() + ": " + ec.message());
    const std::string n = padded(index);
    generations_picture(frame, (frames / (n + ".png")).string());
    forces_picture(frame, (frames / ("forces_" + n + ".png")).string());
    velocity_picture(frame, (frames / ("velocity_" + n + ".png")).string());
}

} // namespace crushbox
