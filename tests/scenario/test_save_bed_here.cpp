// A scenario in the current folder that saves its bed beside itself (`save_bed: x.bed`, run as
// `crushbox run bed.yaml` from that folder): the bed's folder is the current one, and it is written.
#include <doctest/doctest.h>

#include <filesystem>

#include "run_binary.hpp"

using namespace scenario_test;
namespace fs = std::filesystem;

TEST_CASE("save_bed: a bare file name beside a scenario run from its own folder is written there")
{
    const std::string dir = fresh_dir("save_bed_here");
    fs::create_directories(dir);
    write_file(dir + "/bed.yaml", "name: here\ncontainer: {width: 0.03, height: 0.06}\n"
                                  "sample: {generate: {count: 20, radius: 0.002}}\n"
                                  "preparation: {settle: {max_time: 0.05}, compact: {enabled: false}, save_bed: x.bed}\n"
                                  "piles: []\noutput: {images: false, vtk: false}\n");
    const Result checked = run_crushbox("check bed.yaml --quiet", "cd " + dir + " &&");
    INFO(checked.output);
    CHECK(checked.status == 0);
    const Result r = run_crushbox("run bed.yaml --quiet --out out", "cd " + dir + " &&");
    INFO(r.output);
    REQUIRE(r.status == 0);
    CHECK(fs::exists(dir + "/x.bed"));
    CHECK(read_text(dir + "/x.bed").rfind("crushbox-bed ", 0) == 0);
}
