#pragma once
// The pictures of the output folder (docs/output-files.md), drawn with cairo: the snapshots of a
// frame (frames/*.png, like paper Figs. 2, 3, 9, 10, 11) and the charts of series.csv
// (charts/*.png, like Figs. 5, 7, 8, 12). Also what `crushbox render DIR` runs.
//
// Snapshots are 900 x 900 px, zoomed on the piles: a window around the pile axes from
// 1.5 pile widths above the local ground to 3 pile widths below the deepest tip, at least
// 6 pile widths wide (widened to the picture's shape, cut to the container); the whole container
// when there is no pile. Lines named "container" or "top wall" are walls, every other line of
// Frame::lines is a pile. Charts are 1000 x 650 px, depth (m) along x. Every PNG is written
// beside its place and renamed over it, so a picture is never seen half written.
// All functions throw std::runtime_error when a file cannot be read or written.
#include <string>

#include "model/frame.hpp"

namespace crushbox {

constexpr int snapshot_size_px = 900;
constexpr int chart_width_px = 1000, chart_height_px = 650;

// dir/frames/NNNN.png (discs coloured by crushing generation, legend), dir/frames/forces_NNNN.png
// (force chains, line width by normal force, "Max. contact force = ... N/m") and
// dir/frames/velocity_NNNN.png (velocity arrows); NNNN = index zero-padded to 4; makes dir/frames
void draw_snapshots(const Frame& frame, const std::string& dir, int index);

// from series.csv (docs/output-files.md columns): dir/charts/forces.png (tip, outer shaft, inner
// shaft when any is nonzero, total, N/m against depth; one colour per quantity, one line style
// per pile; the total drawn first and the tip last, so that a tip carrying all of it shows) and dir/charts/particles.png (number of particles against depth, one line per pile)
void draw_charts(const std::string& series_csv, const std::string& dir);

// redraws every picture of a run folder: draw_snapshots for each dir/frames/NNNN.vtp, and
// draw_charts when dir/series.csv exists; throws when there is neither
void render_run(const std::string& dir);

// what a PNG holds, for tests and checks: ok = false when it does not decode
struct PngInfo {
    int width = 0, height = 0;
    int distinct_colours = 0;   // counted up to 65536
    bool ok = false;
};
PngInfo inspect_png(const std::string& path);

// pixels of a PNG within `tolerance` (per channel, 0-255) of the colour 0xRRGGBB; -1 when it does not decode
int count_pixels_near(const std::string& path, unsigned rgb, int tolerance);

// where those pixels are: their count (-1: no PNG), mean position and the covariance of x and y (px;
// y downward): > 0 for a line from top left to bottom right
struct PixelStats {
    int count = -1;
    double mean_x = 0, mean_y = 0, covariance_xy = 0;
};
PixelStats pixels_near(const std::string& path, unsigned rgb, int tolerance);

// the title of a snapshot: "Force chains — pile “p1”, depth 0.040 m", or "... — preparation"
std::string snapshot_title(const Frame& frame, const std::string& what);

} // namespace crushbox
