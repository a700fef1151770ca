#pragma once
// Which part of the world a snapshot shows (cairo_pictures.hpp, the header comment: a window around
// the pile axes, or the whole container), and the mapping from metres to the picture's pixels.
#include "model/frame.hpp"

namespace crushbox {

// the lines of a frame that are walls ("container", "top wall"); every other line is a pile
inline bool is_wall(const FramePolyline& l) { return l.name == "container" || l.name == "top wall"; }

struct Window {
    double x0, y0, x1, y1;   // m
};

// world (m) to picture (px), y up to y down
struct Mapping {
    double scale = 1, ox = 0, oy = 0;   // px/m; px of the window's top-left corner
    Window w{0, 0, 1, 1};
    double px(double x) const { return ox + (x - w.x0) * scale; }
    double py(double y) const { return oy + (w.y1 - y) * scale; }
};

// the window of the header comment, shaped like the view area (aspect = width / height)
Window choose_window(const Frame& f, double aspect);

// the window fitted, centred, into the rectangle (left, top, width, height) of the picture, px
Mapping fit(const Window& w, double left, double top, double width, double height);

// whether a disc at (x, y) of radius r (m) reaches into the window
inline bool visible(const Mapping& m, double x, double y, double r)
{
    return x + r >= m.w.x0 && x - r <= m.w.x1 && y + r >= m.w.y0 && y - r <= m.w.y1;
}

} // namespace crushbox
