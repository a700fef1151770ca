// A disc thrown over the top of a side wall is removed and counted (docs/health.md, "Discs thrown
// out"; src/physics/escapes.cpp), with either method: the run goes on to its end.
#include <doctest/doctest.h>

#include <cmath>

#include "run_binary.hpp"

using namespace scenario_test;
namespace fs = std::filesystem;

namespace {

// disc 0 (3 mm) at rest on the floor; disc 1 (1 mm) at (0.195, 0.095) m moving at (1, 3) m/s: in free
// flight x = 0.195 + t, y = 0.095 + 3 t - 4.905 t^2, so it is past the right wall (x > 0.2) at t = 5 ms,
// at y = 0.1099 m, above the wall's 0.1 m top
const char* bed_text =
    "crushbox-bed 1\n"
    "container 0.2 0.1\n"
    "next_id 2\n"
    "discs 2\n"
    "columns id x_m y_m radius_m generation vx_m_s vy_m_s omega_rad_s\n"
    "0 0.1 0.003 0.003 0 0 0 0\n"
    "1 0.195 0.095 0.001 1 1 3 0\n"
    "end 2\n";

} // namespace

TEST_CASE("escapes: a fragment thrown over a side wall is removed and counted, and the run ends normally")
{
    for (const std::string method : {"soft", "box2d"}) {
        CAPTURE(method);
        const std::string dir = fresh_dir("thrown_out_" + method);
        fs::create_directories(dir);
        write_file(dir + "/thrown_out.bed", bed_text);
        const std::string scenario = write_file(dir + "/thrown_out.yaml", read_text(source("tests/scenario/files/thrown_out.yaml")));
        const Result r = run_crushbox("run " + scenario + " --out " + dir + "/run --set solver.method=" + method);
        INFO(r.output);
        REQUIRE(r.status == 0);
        // located at the key whose wall the disc went over (docs/command-line.md's warning format):
        // container.height, written on line 7 of the scenario
        CHECK(r.output.find("crushbox: warning: " + scenario + ":7:") != std::string::npos);
        CHECK(r.output.find(": container.height: step ") != std::string::npos);
        CHECK(r.output.find(": disc 1 (radius 0.001 m, generation 1) went over the top of a side wall") != std::string::npos);
        const std::string summary = read_text(dir + "/run/summary.yaml");
        CHECK(number_after(summary, "escaped_discs: ") == 1);
        // 2500 kg/m^3 x pi (1 mm)^2 x 1 m
        CHECK(number_after(summary, "escaped_kg: ") == doctest::Approx(2500 * M_PI * 1e-6).epsilon(1e-12));
        CHECK(number_after(summary, "particles_end: ") == 1);
        CHECK(summary.find("stopped") == std::string::npos);
        // --quiet: no warning, the same count
        const Result quiet = run_crushbox("run " + scenario + " --quiet --out " + dir + "/quiet --set solver.method=" + method);
        CHECK(quiet.status == 0);
        CHECK(quiet.output.find("went over the top") == std::string::npos);
        CHECK(number_after(read_text(dir + "/quiet/summary.yaml"), "escaped_discs: ") == 1);
    }
}
