#pragma once
// What a run reports of its piles: summary.yaml (docs/output-files.md), and the figures of each
// pile's drive that its final.bed carries on to a run from it (docs/beds-and-resume.md).
#include <optional>
#include <string>
#include <vector>

#include "files/bed_file.hpp"
#include "run/preparation.hpp"
#include "run/run_context.hpp"

namespace crushbox {

// summary.yaml: `results` the piles driven, after those of a final.bed that carries their figures
// (and, for a stopped run, the one it stopped in); `stopped`: why, or ""
void write_summary(const RunContext& ctx, const PreparationState& prep, const std::vector<PileResult>& results,
                   const std::string& stopped = "");

// a final.bed's pile (of `held`, the bed's) as this run's result: placed at its tip, not driven; the
// figures of its drive where the bed carries them (version 4)
PileResult held_result(const std::vector<HeldPile>& held, std::size_t k);

// what final.bed keeps of the run's pile k: its figures, as summary.yaml gives them; a held pile's as
// its bed carried them (none where it carried none)
std::optional<DrivenFigures> figures_of(const RunContext& ctx, std::size_t k);

} // namespace crushbox
