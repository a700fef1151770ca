#pragma once
// The run-state section of a bed file of format 3 or 4 (`final.bed`; bed_file.hpp): the `state STEP
// TIME_S` line, then the piles a run left in the ground, one line each, and (version 4) the figures
// of those it drove and box2d's averaged breakage loads.
#include <string>
#include <vector>

#include "files/bed_file.hpp"
#include "files/bed_format.hpp"

namespace crushbox::bed_format {

// `state ...`, `piles P`, the columns line and the pile lines, `figures F` and `loads L` with their
// lines (version 4), each line ended by "\n"
std::string format_state(const Bed& bed);

// reads that section into `bed` (`figures`: version 4's figures and loads too); `t` is the state line
void read_state(BedReader& r, const std::vector<Token>& t, Bed& bed, bool figures);

} // namespace crushbox::bed_format
