#pragma once
// The run-state section of a bed file of format 3 (`final.bed`; bed_file.hpp): the `state STEP
// TIME_S` line, then the piles a run left in the ground, one line each.
#include <string>
#include <vector>

#include "files/bed_file.hpp"
#include "files/bed_format.hpp"

namespace crushbox::bed_format {

// `state ...`, `piles P`, the columns line and the pile lines, each line ended by "\n"
std::string format_state(const Bed& bed);

// reads that section into `bed`; `t` holds the state line (and the last line read, at the end)
void read_state(BedReader& r, std::vector<Token>& t, Bed& bed);

} // namespace crushbox::bed_format
