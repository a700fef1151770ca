// The pictures of a real run (docs/output-files.md): frames at the frames_at depths and at the
// end, each PNG decodes, has its size and is not blank; `crushbox render DIR` redraws them.
#include <doctest/doctest.h>

#include "cairo/cairo_pictures.hpp"
#include "files/pvd_file.hpp"
#include "files/vtp_writer.hpp"
#include "run_binary.hpp"

using namespace scenario_test;
namespace fs = std::filesystem;

namespace {

void check_png(const std::string& path, int width, int height)
{
    CAPTURE(path);
    const crushbox::PngInfo png = crushbox::inspect_png(path);
    REQUIRE(png.ok);
    CHECK(png.width == width);
    CHECK(png.height == height);
    CHECK(png.distinct_colours >= 4);   // discs of two generations, lines, background, text
}

const char* frame_pictures[] = {"%04d.png", "forces_%04d.png", "velocity_%04d.png"};

void check_all(const std::string& out, int frames)
{
    for (int i = 0; i < frames; ++i) {
        char name[64];
        for (const char* pattern : frame_pictures) {
            std::snprintf(name, sizeof name, pattern, i);
            check_png(out + "/frames/" + name, crushbox::snapshot_size_px, crushbox::snapshot_size_px);
        }
        std::snprintf(name, sizeof name, "%04d.vtp", i);
        CHECK(fs::exists(out + "/frames/" + name));
    }
    check_png(out + "/charts/forces.png", crushbox::chart_width_px, crushbox::chart_height_px);
    check_png(out + "/charts/particles.png", crushbox::chart_width_px, crushbox::chart_height_px);
}

// tiny_drive.yaml run into a fresh folder `name` with `sets` (--set ...), which must succeed; the folder
std::string run_tiny(const std::string& name, const std::string& sets)
{
    const std::string out = fresh_dir(name);
    const Result r = run_crushbox("run " + source("tests/scenario/files/tiny_drive.yaml") + " --quiet --out " + out + " " + sets);
    INFO(r.output);
    REQUIRE(r.status == 0);
    return out;
}

} // namespace

TEST_CASE("pictures: a small run draws its frames and charts, and render redraws them")
{
    const std::string out = run_tiny("pictures", "--set output.images=true --set output.vtk=true --set output.frames_at=[0.01,0.02]");
    // two frames_at depths; the second is the final depth, so it is also the end (no repeat)
    check_all(out, 2);
    CHECK_FALSE(fs::exists(out + "/frames/0002.vtp"));

    // render: the pictures come back from the frames and series.csv alone
    for (const auto& entry : fs::directory_iterator(out + "/frames"))
        if (entry.path().extension() == ".png") fs::remove(entry.path());
    fs::remove_all(out + "/charts");
    const Result redraw = run_crushbox("render " + out + " --quiet");
    INFO(redraw.output);
    REQUIRE(redraw.status == 0);
    check_all(out, 2);

    CHECK(run_crushbox("render " + out + "/nothing_here").status == 2);

    // a damaged series.csv is bad input (exit 2), named with its line, not a crash (exit 1)
    const std::string series = read_text(out + "/series.csv");
    write_file(out + "/series.csv", series.substr(0, series.find('\n') + 1) + "1,2,x\n");
    const Result damaged = run_crushbox("render " + out);
    CHECK(damaged.status == 2);
    CHECK(damaged.output.find("crushbox: error: " + out + "/series.csv:2:1: 3 cells, the header has ") != std::string::npos);
    // a cell that is not a number, named at its column ("flat," and "0.01," before it: column 11)
    write_file(out + "/series.csv",
               "pile,depth_m,tip_N,outer_shaft_N,inner_shaft_N,total_N,particles\nflat,0.01,oops,1,1,2,5\n");
    const Result cell = run_crushbox("render " + out);
    CHECK(cell.status == 2);
    CHECK(cell.output.find("series.csv:2:11: tip_N is not a number ('oops')") != std::string::npos);
    write_file(out + "/series.csv", "step,pile\n");
    const Result renamed = run_crushbox("render " + out);
    CHECK(renamed.status == 2);
    CHECK(renamed.output.find("series.csv:1:1: no column 'depth_m' in the header") != std::string::npos);
}

TEST_CASE("frames: one frame per frames_at depth passed, and the end when it is not one of them")
{
    const std::string out = run_tiny("frames_end", "--set output.vtk=true --set output.frames_at=[0.01]");
    // 0.01 m on the way down (the first step at or past it: the pile moves 1e-5 m a step), then the
    // end at 0.02 m; each frame says its depth (FieldData depth_m)
    REQUIRE(fs::exists(out + "/frames/0000.vtp"));
    REQUIRE(fs::exists(out + "/frames/0001.vtp"));
    CHECK_FALSE(fs::exists(out + "/frames/0002.vtp"));
    const double first = crushbox::read_vtp(out + "/frames/0000.vtp").depth_m;
    const double end = crushbox::read_vtp(out + "/frames/0001.vtp").depth_m;
    CHECK(first >= 0.01 - 1e-12);
    CHECK(first < 0.01 + 1e-5);
    CHECK(end == doctest::Approx(0.02).epsilon(1e-3));
    const Table series = read_csv(out + "/series.csv");
    CHECK(end == series.num(series.size() - 1, "depth_m"));

    // frames/frames.pvd lists both frames in order, each at the simulated time its .vtp says (FieldData
    // TimeValue), named from frames/; the run's frames.pvd the same, named from the run's folder
    const std::vector<crushbox::PvdEntry> pvd = crushbox::read_pvd(out + "/frames/frames.pvd");
    REQUIRE(pvd.size() == 2);
    const std::vector<crushbox::PvdEntry> top = crushbox::read_pvd(out + "/frames.pvd");
    REQUIRE(top.size() == 2);
    CHECK(read_text(out + "/frames/frames.pvd").find("file=\"0001.vtp\"") != std::string::npos);
    CHECK(read_text(out + "/frames.pvd").find("file=\"frames/0001.vtp\"") != std::string::npos);
    for (int i = 0; i < 2; ++i) {
        CHECK(pvd[i].index == i);
        CHECK(top[i].index == i);
        CHECK(top[i].time_s == pvd[i].time_s);
        char name[32];
        std::snprintf(name, sizeof name, "/frames/%04d.vtp", i);
        CHECK(pvd[i].time_s == crushbox::read_vtp(out + name).time_s);
    }
    CHECK(pvd[1].time_s > pvd[0].time_s);
    CHECK(read_text(out + "/frames/frames.pvd").find("<VTKFile type=\"Collection\"") != std::string::npos);
}

TEST_CASE("frames: output.frames_every adds a frame every so much advance, each in frames/frames.pvd, none twice")
{
    // tiny_drive's pile advances 2.2 cm (1e-5 m a step) from 2 mm above the ground to 2 cm deep: a frame
    // every 0.5 cm of advance is 4 (depths 0.3, 0.8, 1.3, 1.8 cm), the frames_at depth 1 cm one more,
    // and the end (2 cm) the last
    const std::string out = run_tiny("frames_every", "--set output.vtk=true --set output.frames_at=[0.01] --set output.frames_every=0.005");
    const std::vector<crushbox::PvdEntry> pvd = crushbox::read_pvd(out + "/frames/frames.pvd");
    REQUIRE(pvd.size() == 6);
    CHECK_FALSE(fs::exists(out + "/frames/0006.vtp"));
    std::vector<double> depth;
    for (std::size_t i = 0; i < pvd.size(); ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "/frames/%04d.vtp", int(i));
        const crushbox::Frame f = crushbox::read_vtp(out + name);
        CHECK(pvd[i].time_s == f.time_s);
        if (i) CHECK(pvd[i].time_s > pvd[i - 1].time_s);
        depth.push_back(f.depth_m);
    }
    CHECK(depth[2] == doctest::Approx(0.01).epsilon(1e-3));   // frames_at
    CHECK(depth[5] == doctest::Approx(0.02).epsilon(1e-3));   // the end
    for (double step : {depth[1] - depth[0], depth[3] - depth[1], depth[4] - depth[3]})
        CHECK(step == doctest::Approx(0.005).epsilon(1e-3));
}
