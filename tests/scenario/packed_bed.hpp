#pragma once
// A bed of equal discs on a hexagonal lattice whose neighbours overlap by `overlap` (every disc
// loaded from the first step), written as a bed file: the packed scenes of the soft scenario tests.
#include <cmath>
#include <filesystem>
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

} // namespace scenario_test
