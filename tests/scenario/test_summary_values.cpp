// summary.yaml for value (docs/output-files.md), recomputed by hand from the files the same run wrote:
// the means over final_average from series.csv, crushed and fines from crush_events.csv, the
// generations from particles_final.csv, ground_heave_m from the bed and particles_final.csv (their soil).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "run_binary.hpp"

using namespace scenario_test;
namespace fs = std::filesystem;

namespace {

// a number of summary.yaml (the first `key: value` line with that key)
double figure(const std::string& summary, const std::string& key)
{
    const std::string pile = " " + key + ": ";
    return number_after(summary, summary.find(pile) != std::string::npos ? pile : "\n" + key + ": ");
}

struct Disc {
    double x, y, r;
};

// the discs of a bed file (lines after `columns`: id x y radius ...)
std::vector<Disc> bed_discs(const std::string& path)
{
    std::stringstream in(read_text(path));
    std::vector<Disc> discs;
    bool body = false;
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("end", 0) == 0) break;
        if (body) {
            std::stringstream f(line);
            long long id;
            Disc d;
            f >> id >> d.x >> d.y >> d.r;
            discs.push_back(d);
        }
        if (line.rfind("columns", 0) == 0) body = true;
    }
    return discs;
}

// the heave's surface, by hand: bands 1 to 3 pile widths either side of the axis (clipped to the
// container), each cut into columns two largest radii wide; a band's surface is the mean of its
// columns' highest disc tops; the side surface is the mean of the bands
double side_surface(const std::vector<Disc>& discs, double axis, double width, double container)
{
    double largest = 0;
    for (const Disc& d : discs) largest = std::max(largest, d.r);
    const double column = 2 * largest;
    const double bands[2][2] = {{std::max(0.0, axis - 3 * width), axis - width}, {axis + width, std::min(container, axis + 3 * width)}};
    double sum = 0;
    int used = 0;
    for (const auto& band : bands) {
        if (band[1] - band[0] < column) continue;
        const int n = int(std::floor((band[1] - band[0]) / column));
        std::vector<double> top(n, 0.0);
        for (const Disc& d : discs) {
            const int k = int(std::floor((d.x - band[0]) / column));
            if (k >= 0 && k < n) top[k] = std::max(top[k], d.y + d.r);
        }
        double s = 0;
        for (double t : top) s += t;
        sum += s / n;
        ++used;
    }
    return used ? sum / used : 0;
}

// the soil, by hand: the discs touching another (centres within 1.1 x the two radii) or the floor
// (a bottom within 0.1 r of it); a grain in the air is no part of the surface (docs/outputs.md)
std::vector<Disc> soil_only(const std::vector<Disc>& discs)
{
    std::vector<Disc> soil;
    for (std::size_t a = 0; a < discs.size(); ++a) {
        bool touches = discs[a].y - discs[a].r <= 0.1 * discs[a].r;
        for (std::size_t b = 0; b < discs.size() && !touches; ++b)
            touches = b != a && std::hypot(discs[a].x - discs[b].x, discs[a].y - discs[b].y) <= 1.1 * (discs[a].r + discs[b].r);
        if (touches) soil.push_back(discs[a]);
    }
    return soil;
}

} // namespace

TEST_CASE("summary: final forces, crushes, generations, fines and heave agree with the run's own files")
{
    // a bed (tiny_bed.yaml), then a drive into it: 2 mm of gap and 20 mm of depth at 0.01 mm a step
    // = 2,200 steps; rows every 1 mm = 100 steps; final_average 3 mm = the last 3 rows' 300 steps
    const std::string dir = fresh_dir("summary_values");
    fs::create_directories(dir);
    const Result bed = run_crushbox("run " + source("tests/scenario/files/tiny_bed.yaml") + " --quiet --out " + dir +
                                    "/bed_run --set preparation.save_bed=" + dir + "/v.bed");
    REQUIRE(bed.status == 0);
    write_file(dir + "/drive.yaml", "name: values\nsolver: {method: box2d, time_step: 5.0e-5}\nbreakage: {strength_at_1mm: 6.0e5}\n"
                                    "container: {width: 0.08, height: 0.12}\nsample: {bed: v.bed}\n"
                                    "piles:\n  - {name: p, shape: flat, width: 0.016, x: 0.04, depth: 0.02, "
                                    "advance_per_step: 1.0e-5}\n"
                                    "output: {series_every: 0.001, final_average: 0.003, images: false, vtk: false}\n");
    const std::string out = dir + "/out";
    const Result r = run_crushbox("run " + dir + "/drive.yaml --quiet --out " + out);
    INFO(r.output);
    REQUIRE(r.status == 0);
    const std::string summary = read_text(out + "/summary.yaml");
    const Table series = read_csv(out + "/series.csv");
    const Table events = read_csv(out + "/crush_events.csv");
    const Table final_discs = read_csv(out + "/particles_final.csv");

    // 22 rows of 100 steps; the final forces are the mean of the last 3 rows (equal weights)
    REQUIRE(series.size() == 22);
    CHECK(figure(summary, "steps") == 2200);
    CHECK(figure(summary, "depth_m") == doctest::Approx(0.02).epsilon(1e-9));
    for (const std::string face : {"tip_N", "outer_shaft_N", "inner_shaft_N", "total_N"}) {
        CAPTURE(face);
        double mean = 0;
        for (std::size_t i = series.size() - 3; i < series.size(); ++i) mean += series.num(i, face) / 3;
        CHECK(figure(summary, "final_" + face) == doctest::Approx(mean).epsilon(1e-12));
    }
    // each row's total is the sum of its faces
    for (std::size_t i = 0; i < series.size(); ++i)
        CHECK(series.num(i, "total_N") ==
              doctest::Approx(series.num(i, "tip_N") + series.num(i, "outer_shaft_N") + series.num(i, "inner_shaft_N")));

    // crushed: the pile's rows of crush_events.csv (some, at this strength); fines: their sum
    REQUIRE(events.size() > 0);
    double fines = 0;
    for (std::size_t i = 0; i < events.size(); ++i) fines += events.num(i, "fines_kg");
    CHECK(figure(summary, "crushed") == events.size());
    CHECK(series.num(series.size() - 1, "crushed") == events.size());
    CHECK(figure(summary, "fines_kg") == doctest::Approx(fines).epsilon(1e-12));

    // generations: counted in particles_final.csv
    std::vector<long long> counts;
    for (std::size_t i = 0; i < final_discs.size(); ++i) {
        const std::size_t g = std::size_t(final_discs.num(i, "generation"));
        if (counts.size() <= g) counts.resize(g + 1, 0);
        ++counts[g];
    }
    std::string listed;
    for (long long c : counts) listed += (listed.empty() ? "" : ", ") + std::to_string(c);
    CHECK(summary.find("generation_counts: [" + listed + "]") != std::string::npos);
    CHECK(figure(summary, "max_generation") == counts.size() - 1);
    CHECK(figure(summary, "particles_end") == final_discs.size());
    CHECK(figure(summary, "particles_start") == bed_discs(dir + "/v.bed").size());

    // kinetic energy: the last row's is that of the end state in particles_final.csv, by hand: 1/2 m v^2
    // + 1/2 I w^2 with m = density x thickness x pi r^2 (2500 kg/m^3 x 1 m, the defaults) and I = m r^2 / 2
    double kinetic = 0;
    for (std::size_t i = 0; i < final_discs.size(); ++i) {
        const double rad = final_discs.num(i, "radius_m"), m = 2500.0 * M_PI * rad * rad;
        const double vx = final_discs.num(i, "vx_m_s"), vy = final_discs.num(i, "vy_m_s"), w = final_discs.num(i, "omega_rad_s");
        kinetic += 0.5 * m * (vx * vx + vy * vy) + 0.25 * m * rad * rad * w * w;
    }
    REQUIRE(kinetic > 0);
    CHECK(series.num(series.size() - 1, "kinetic_J") == doctest::Approx(kinetic).epsilon(1e-9));
    // tools/drive_motion.py, which docs/limitations.md's figures of a bed's motion come from, finds the
    // same energy in particles_final.csv (it prints 3 significant digits)
    const Result motion = run_command("python3 " + source("tools/drive_motion.py") + " " + out);
    INFO(motion.output);
    REQUIRE(motion.status == 0);
    const std::size_t at = motion.output.find("kinetic energy ");
    REQUIRE(at != std::string::npos);
    CHECK(std::atof(motion.output.c_str() + at + 15) == doctest::Approx(kinetic).epsilon(5e-3));

    // heave: the side surface at the end (particles_final.csv) less the one at the start (the bed)
    std::vector<Disc> end_discs;
    for (std::size_t i = 0; i < final_discs.size(); ++i)
        end_discs.push_back(Disc{final_discs.num(i, "x_m"), final_discs.num(i, "y_m"), final_discs.num(i, "radius_m")});
    const double heave = side_surface(soil_only(end_discs), 0.04, 0.016, 0.08) -
                         side_surface(soil_only(bed_discs(dir + "/v.bed")), 0.04, 0.016, 0.08);
    CHECK(figure(summary, "ground_heave_m") == doctest::Approx(heave).epsilon(1e-9));
}

TEST_CASE("ground: a pile over a grain in flight starts above it by whole rows, its depth from the soil")
{
    // a row of 15 discs of 2 mm on the floor (the soil, top at 4 mm) and one 0.5 mm grain at rest in the
    // air over the pile's footprint, top at 30.5 mm, thrown sideways at 0.2 m/s so that it lands 15 mm
    // aside, out of the pile's way (docs/outputs.md, the local ground surface). box2d
    // from a bed: no preparation, the drive starts at step 0. The pile starts start_gap (2 mm) above the
    // grain's top, raised by whole rows (1 mm): above_soil = 26.5 mm, so 27 rows, the tip at
    // 4 + 2 + 27 = 33 mm, and it is driven 2 mm into the soil: 31 mm of advance, 31 rows. The grain
    // falls (0.07 s to the soil) faster than the pile (0.2 m/s) ever closes on it.
    const std::string dir = fresh_dir("ground_in_flight");
    fs::create_directories(dir);
    std::string bed = "crushbox-bed 1\ncontainer 0.06 0.08\nnext_id 16\ndiscs 16\ncolumns id x_m y_m radius_m generation vx_m_s vy_m_s omega_rad_s\n";
    for (int k = 0; k < 15; ++k) bed += std::to_string(k) + " " + std::to_string(0.002 + 0.004 * k) + " 0.002 0.002 0 0 0 0\n";
    bed += "15 0.03 0.030 0.0005 0 0.2 0 0\nend 16\n";
    write_file(dir + "/air.bed", bed);
    write_file(dir + "/drive.yaml", "name: in_flight\nsolver: {method: box2d, time_step: 5.0e-5}\nbreakage: {enabled: false}\n"
                                    "container: {width: 0.06, height: 0.08}\nsample: {bed: air.bed}\n"
                                    "piles:\n  - {name: p, shape: flat, width: 0.008, x: 0.03, depth: 0.002, start_gap: 0.002, "
                                    "advance_per_step: 1.0e-5}\n"
                                    "output: {series_every: 0.001, final_average: 0.001, images: false, vtk: false}\n");
    const Result r = run_crushbox("run " + dir + "/drive.yaml --quiet --out " + dir + "/out");
    INFO(r.output);
    REQUIRE(r.status == 0);
    const Table series = read_csv(dir + "/out/series.csv");
    REQUIRE(series.size() == 31);
    // every row on the grid of a run without the grain (-start_gap + whole rows), the first 27 rows higher
    CHECK(series.num(0, "depth_m") == doctest::Approx(-0.028).epsilon(1e-9));
    CHECK(series.num(0, "tip_elevation_m") == doctest::Approx(0.032).epsilon(1e-9));
    for (std::size_t k = 0; k < series.size(); ++k)
        CHECK(series.num(k, "depth_m") == doctest::Approx(-0.028 + 0.001 * double(k)).epsilon(1e-9));
    CHECK(series.num(series.size() - 1, "tip_elevation_m") == doctest::Approx(0.004 - 0.002).epsilon(1e-9));
    CHECK(figure(read_text(dir + "/out/summary.yaml"), "depth_m") == doctest::Approx(0.002).epsilon(1e-9));
}
