#pragma once
// A bed of equal discs on a hexagonal lattice whose neighbours overlap by `overlap` (every disc
// loaded from the first step), written as a bed file: the packed scenes of the soft scenario tests.
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>

#include "files/bed_file.hpp"

namespace scenario_test {

// `columns` x `rows` discs of radius r (m) in a container width x height (m), written to `path`
inline void write_packed_bed(const std::string& path, double r, int columns, int rows, double width, double height,
                             double overlap = 1e-6)
{
    const double pitch = 2 * r - overlap, rise = pitch * std::sqrt(3.0) / 2;   // m
    crushbox::Bed bed;
    bed.width = width;
    bed.height = height;
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < columns; ++i)
            bed.discs.add(crushbox::Disc{-1, r + i * pitch + (j % 2) * 0.5 * pitch, r - overlap / 2 + j * rise, r, 0, 0, 0, 0});
    std::filesystem::create_directories(std::filesystem::path(path).parent_path());
    crushbox::write_bed(path, bed);
}

// a scenario driving a 2 cm flat pile `depth` (m) into such a bed (packed.bed beside it) at 0.2 m/s,
// every disc breakable (max_coordination 6) at 628 N for 2 mm (strength_at_1mm 2e5 Pa); `solver` and
// `breakage` are the rest of those maps' flow text, `more` more top-level lines
inline std::string packed_scenario(const std::string& name, const std::string& solver, const std::string& breakage,
                                   double width, double height, double depth, const std::string& more = "")
{
    auto num = [](double v) {
        std::ostringstream s;
        s << v;
        return s.str();
    };
    return "name: " + name + "\nsolver: {method: soft, time_step: auto" + solver + "}\n" +
           "breakage: {strength_at_1mm: 2.0e5, max_coordination: 6" + breakage + "}\n" +
           "container: {width: " + num(width) + ", height: " + num(height) + "}\n" + "sample: {bed: packed.bed}\n" + more +
           "piles:\n  - {name: p, shape: flat, width: 0.02, x: " + num(width / 2) + ", start_gap: 0.0002, depth: " + num(depth) +
           ", speed: 0.2}\n" + "output: {series_every: 0.0002, final_average: 0.001, images: false, vtk: false}\n";
}

} // namespace scenario_test
