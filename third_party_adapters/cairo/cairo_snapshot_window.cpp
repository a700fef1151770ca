#include "cairo/cairo_snapshot_window.hpp"

#include <algorithm>
#include <map>
#include <string>
#include <vector>

namespace crushbox {
namespace {

// the window around the piles, in pile widths (header comment)
constexpr double above_ground_widths = 1.5, below_tip_widths = 3.0, min_window_widths = 6.0;
constexpr double container_pad = 0.01;   // of the container width, so the walls show

} // namespace

// the window of the header comment, shaped like the view area (aspect = width / height)
Window choose_window(const Frame& f, double aspect)
{
    const double pad = container_pad * f.container_width;
    std::map<std::string, Window> piles;
    for (const FramePolyline& l : f.lines) {
        if (is_wall(l) || l.points.empty()) continue;
        Window& b = piles.try_emplace(l.name, Window{1e300, 1e300, -1e300, -1e300}).first->second;
        for (const Eigen::Vector2d& p : l.points)
            b = {std::min(b.x0, p.x()), std::min(b.y0, p.y()), std::max(b.x1, p.x()), std::max(b.y1, p.y())};
    }
    if (piles.empty()) return {-pad, -pad, f.container_width + pad, f.container_height + pad};

    double pile_width = 0, left = 1e300, right = -1e300, deepest = 1e300, highest_tip = -1e300;
    for (const auto& [name, b] : piles) {
        pile_width = std::max(pile_width, b.x1 - b.x0);
        left = std::min(left, b.x0), right = std::max(right, b.x1);
        deepest = std::min(deepest, b.y0), highest_tip = std::max(highest_tip, b.y0);
    }
    const double margin = (min_window_widths - 1) / 2 * pile_width;
    Window w{left - margin, 0, right + margin, 0};

    // local ground: the top of the discs near the piles (a rare flying disc ignored)
    std::vector<double> tops;
    for (const FrameDisc& d : f.discs)
        if (d.x >= w.x0 && d.x <= w.x1) tops.push_back(d.y + d.radius);
    double ground = f.container_height;
    if (!tops.empty()) {
        std::sort(tops.begin(), tops.end());
        ground = tops[tops.size() - 1 - tops.size() / 500];
    }
    w.y1 = std::max(ground, highest_tip) + above_ground_widths * pile_width;
    w.y0 = deepest - below_tip_widths * pile_width;

    // to the shape of the view: wider around the piles, or deeper below them
    if ((w.x1 - w.x0) / (w.y1 - w.y0) < aspect) {
        const double half = (w.y1 - w.y0) * aspect / 2, mid = (w.x0 + w.x1) / 2;
        w.x0 = mid - half, w.x1 = mid + half;
    } else {
        w.y0 = w.y1 - (w.x1 - w.x0) / aspect;
    }
    // inside the container
    const double lo = -pad, hi = f.container_width + pad;
    if (w.x1 - w.x0 >= hi - lo) w.x0 = lo, w.x1 = hi;
    else if (w.x0 < lo) w.x1 += lo - w.x0, w.x0 = lo;
    else if (w.x1 > hi) w.x0 -= w.x1 - hi, w.x1 = hi;
    w.y0 = std::max(w.y0, -pad);
    return w;
}

Mapping fit(const Window& w, double left, double top, double width, double height)
{
    Mapping m;
    m.w = w;
    m.scale = std::min(width / (w.x1 - w.x0), height / (w.y1 - w.y0));
    m.ox = left + (width - (w.x1 - w.x0) * m.scale) / 2;
    m.oy = top + (height - (w.y1 - w.y0) * m.scale) / 2;
    return m;
}

} // namespace crushbox
