#pragma once
// Driving one pile (SPEC section 2 `piles`, paper sections 4-6): it starts start_gap above the
// local ground surface and moves advance_per_step each step until `depth` below that surface or
// until its tip reaches the tip of the pile named by `to_tip_of`. It then stays where it stopped.
#include "run_context.hpp"

namespace crushbox {

// The outline of a pile spec in its own frame (origin at the tip centre).
PileOutline make_outline(const PileSpec& pile);

// Drives pile `k`, writing series.csv rows; appends its PileResult to ctx.results.
void drive_pile(RunContext& ctx, int k, CsvWriter& series_csv);

} // namespace crushbox
