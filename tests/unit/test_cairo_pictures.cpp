#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "cairo/cairo_pictures.hpp"
#include "files/vtp_writer.hpp"
#include "test_support.hpp"

using namespace crushbox;
namespace fs = std::filesystem;

using test_support::TempDir;
using test_support::slurp;

namespace {


// ~200 discs around a flat pile 3 cm wide pushed 5 cm into a bed whose surface is at 0.20 m:
// original discs (3 mm) on a square grid, a few crushed ones under the tip replaced by
// first-generation fragments (1.5 mm), contacts between grid neighbours, velocities away from the tip
Frame synthetic_frame()
{
    Frame f;
    f.index = 3;
    f.pile = "flat";
    f.depth_m = 0.05;
    f.time_s = 1.5;
    f.pile_axes = {0.2};
    const double tip = 0.15, half_width = 0.015, r = 0.003;
    f.lines.push_back({"container", {{0, 0.8}, {0, 0}, {0.4, 0}, {0.4, 0.8}}});
    f.lines.push_back(
        {"flat", {{0.2 - half_width, tip}, {0.2 + half_width, tip}, {0.2 + half_width, 0.75}, {0.2 - half_width, 0.75}, {0.2 - half_width, tip}}});

    std::int64_t id = 0;
    for (double y = 0.11 + r; y < 0.2; y += 2 * r) {
        for (double x = 0.15 + r; x < 0.25; x += 2 * r) {
            if (std::abs(x - 0.2) < half_width + r && y > tip - r) continue;   // inside the pile
            const double dx = x - 0.2, dy = y - tip, d = std::hypot(dx, dy) + 1e-9;
            const bool crushed = d < 0.02;
            const double speed = 0.02 * std::exp(-d / 0.03);
            if (crushed) {
                for (double s : {-1.0, 1.0})
                    f.discs.push_back({id++, x + s * r / 2, y, r / 2, 1, speed * dx / d, speed * dy / d, 2e3});
            } else {
                f.discs.push_back({id++, x, y, r, 0, speed * dx / d, speed * dy / d, 5e3 * std::exp(-d / 0.02)});
            }
        }
    }
    for (std::size_t i = 0; i + 1 < f.discs.size(); ++i) {
        const FrameDisc &a = f.discs[i], &b = f.discs[i + 1];
        if (std::hypot(a.x - b.x, a.y - b.y) > 2.5 * r) continue;
        const double d = std::hypot(a.x - 0.2, a.y - tip);
        f.contacts.push_back({{a.x, a.y}, {b.x, b.y}, 1.2e4 * std::exp(-d / 0.02)});
    }
    return f;
}

// two piles of series.csv (docs/output-files.md columns), the open one with inner shaft forces
void write_series(const std::string& path)
{
    std::ofstream out(path);
    out << "pile,step,time_s,depth_m,tip_elevation_m,tip_N,outer_shaft_N,inner_shaft_N,total_N,particles,crushed,"
           "max_generation,wall_s\n";
    for (int p = 0; p < 2; ++p) {
        for (int k = 0; k <= 60; ++k) {
            const double depth = 0.005 * k;
            const double tip = 4e4 * depth / 0.3 * (1 + 0.1 * std::sin(k)), outer = 2e4 * depth, inner = p * 1e4 * depth;
            out << (p == 0 ? "flat" : "open") << "," << 100 * k << "," << 0.01 * k << "," << depth << ","
                << 0.2 - depth << "," << tip << "," << outer << "," << inner << "," << tip + outer + inner << ","
                << 6500 + (20 + 10 * p) * k << "," << (10 + 5 * p) * k / 8 << ",2,0.1\n";
        }
    }
    out << "open,6100,0.61,0.3";   // a last row cut short by a running run: left out, not an error
}

void check_picture(const std::string& path, int width, int height)
{
    INFO(path);
    REQUIRE(fs::exists(path));
    const PngInfo png = inspect_png(path);
    CHECK(png.ok);
    CHECK(png.width == width);
    CHECK(png.height == height);
    CHECK(png.distinct_colours >= 4);   // not blank
}

} // namespace

TEST_CASE("pictures: the three snapshots of a frame exist, decode, have the set size and are not blank")
{
    TempDir dir;
    const Frame f = synthetic_frame();
    REQUIRE(f.discs.size() > 150);
    REQUIRE(f.discs.size() < 300);
    draw_snapshots(f, dir.path.string(), 7);
    for (const char* name : {"frames/0007.png", "frames/forces_0007.png", "frames/velocity_0007.png"})
        check_picture(dir.file(name), snapshot_size_px, snapshot_size_px);
    CHECK_FALSE(fs::exists(dir.file("frames/0007.png.tmp")));
}

TEST_CASE("pictures: a frame without piles (preparation) shows the whole container")
{
    TempDir dir;
    Frame f = synthetic_frame();
    f.lines.resize(1);   // the container only
    f.pile.clear();
    f.contacts.clear();  // and no forces: still a picture
    draw_snapshots(f, dir.path.string(), 0);
    check_picture(dir.file("frames/0000.png"), snapshot_size_px, snapshot_size_px);
    check_picture(dir.file("frames/forces_0000.png"), snapshot_size_px, snapshot_size_px);
}

TEST_CASE("charts: forces and particles against depth from series.csv")
{
    TempDir dir;
    write_series(dir.file("series.csv"));
    draw_charts(dir.file("series.csv"), dir.path.string());
    check_picture(dir.file("charts/forces.png"), chart_width_px, chart_height_px);
    check_picture(dir.file("charts/particles.png"), chart_width_px, chart_height_px);
}

TEST_CASE("charts: a series.csv with only its header still gives (empty) charts, and a bad row is refused")
{
    TempDir dir;
    {
        std::ofstream(dir.file("series.csv")) << "pile,step,time_s,depth_m,tip_elevation_m,tip_N,outer_shaft_N,"
                                                  "inner_shaft_N,total_N,particles,crushed,max_generation,wall_s\n";
    }
    draw_charts(dir.file("series.csv"), dir.path.string());
    check_picture(dir.file("charts/forces.png"), chart_width_px, chart_height_px);
    {
        std::ofstream(dir.file("bad.csv")) << "pile,depth_m,tip_N\nflat,0.1,x\n";
    }
    CHECK_THROWS_WITH_AS(draw_charts(dir.file("bad.csv"), dir.path.string()), doctest::Contains("bad.csv"),
                         std::runtime_error);
}

TEST_CASE("pictures: render_run redraws every frame and the charts of a run folder")
{
    TempDir dir;
    fs::create_directories(dir.path / "frames");
    Frame f = synthetic_frame();
    write_vtp(dir.file("frames/0000.vtp"), f);
    f.index = 1;
    write_vtp(dir.file("frames/0001.vtp"), f);
    write_series(dir.file("series.csv"));
    render_run(dir.path.string());
    for (const char* name : {"frames/0000.png", "frames/forces_0001.png", "frames/velocity_0001.png"})
        check_picture(dir.file(name), snapshot_size_px, snapshot_size_px);
    for (const char* name : {"charts/forces.png", "charts/particles.png"})
        check_picture(dir.file(name), chart_width_px, chart_height_px);
}

TEST_CASE("pictures: render_run refuses a folder with nothing to draw, and inspect_png a file that is no PNG")
{
    TempDir dir;
    CHECK_THROWS_WITH_AS(render_run(dir.path.string()), doctest::Contains("nothing to draw"), std::runtime_error);
    CHECK_THROWS_AS(render_run(dir.file("no such run")), std::runtime_error);
    {
        std::ofstream(dir.file("not.png")) << "not a picture";
    }
    CHECK_FALSE(inspect_png(dir.file("not.png")).ok);
}

// a closed pile's series.csv: 61 rows to 0.3 m, shafts 0, tip = total = 1e4 N/m per m of depth, and
// 100 particles plus `particles_per_row` more each row
static void write_closed_pile_series(const std::string& path, int particles_per_row)
{
    std::ofstream out(path);
    out << "pile,step,time_s,depth_m,tip_elevation_m,tip_N,outer_shaft_N,inner_shaft_N,total_N,particles,crushed,"
           "max_generation,wall_s\n";
    for (int k = 0; k <= 60; ++k) {
        const double depth = 0.005 * k, tip = 1e4 * depth;
        out << "p," << k << "," << k << "," << depth << ",0," << tip << ",0,0," << tip << "," << 100 + particles_per_row * k << ",0,0,0\n";
    }
}

TEST_CASE("charts: a tip that carries the whole resistance is drawn over the total, not hidden under it")
{
    // a closed pile: shafts 0, tip = total at every depth, so the two lines coincide
    TempDir dir;
    write_closed_pile_series(dir.file("series.csv"), 0);
    draw_charts(dir.file("series.csv"), dir.path.string());
    // the tip's colour (0xc0392b, cairo_charts.cpp) on more pixels than its legend swatch alone would
    // give: measured 1032 with the tip drawn last, 68 with the total drawn over it
    const int tip_pixels = count_pixels_near(dir.file("charts/forces.png"), 0xc0392b, 40);
    CHECK(tip_pixels > 300);
}

TEST_CASE("charts: depth runs downward on the vertical axis, resistance along the horizontal one")
{
    // a resistance that grows with depth is a line from the top left (shallow, small) to the bottom
    // right (deep, large) when depth is drawn downward: x and y of its pixels rise together (y is
    // downward in an image); with depth along x it would run from bottom left to top right
    TempDir dir;
    write_closed_pile_series(dir.file("series.csv"), 10);
    draw_charts(dir.file("series.csv"), dir.path.string());
    const PixelStats tip = pixels_near(dir.file("charts/forces.png"), 0xc0392b, 40);   // the tip's colour (cairo_charts.cpp)
    REQUIRE(tip.count > 300);
    CHECK(tip.covariance_xy > 0);
    // the particle count, rising with depth, also runs from top left to bottom right (pile colour 0x1f4e9c)
    const PixelStats count = pixels_near(dir.file("charts/particles.png"), 0x1f4e9c, 40);
    REQUIRE(count.count > 300);
    CHECK(count.covariance_xy > 0);
}

TEST_CASE("pictures: a snapshot's title quotes the pile's name (no 'pile pile')")
{
    Frame f;
    f.pile = "pile";
    f.depth_m = 0.04;
    CHECK(snapshot_title(f, "Force chains") == "Force chains \u2014 pile \u201cpile\u201d, depth 0.040 m");
    f.pile.clear();
    CHECK(snapshot_title(f, "Generations") == "Generations \u2014 preparation");
}
