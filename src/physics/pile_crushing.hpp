#pragma once
// A disc pressed whole into a pile beyond its strength is crushed to fines there (docs/breakage.md,
// "Pressed into a pile"). With the paper's contact law a small fragment between a 3 mm disc and a pile
// carries the disc's load on the same stiffness: 20 kN on the pile's 9.09e7 N/m series stiffness is
// 0.22 mm, more than a 0.17 mm fragment's diameter, so the fragment goes into the steel (an open pile's
// walls are 1 mm thick), where the health check would stop the run. The Brazilian rule does not break
// it when more than max_coordination contacts load it; a grain loaded past its strength against steel is
// powder all the same. Only a disc whose load would break it (sigma_t of its P1 above its strength) and
// that is not under breakage.min_crush_radius goes; any other disc inside a pile still stops the run
// (it tunnelled: docs/health.md).
#include <vector>

#include "physics/breakage_pass.hpp"
#include "physics/health.hpp"

namespace crushbox {

// Removes from `particles` and `engine` every disc that lies whole inside one of `piles` and whose load in
// `summary` exceeds its strength; one event each (no fragments, the whole disc's mass as fines,
// into_pile), in slot order.
std::vector<CrushEvent> crush_into_piles(Particles& particles, Engine& engine, const ContactSummary& summary,
                                         const std::vector<PlacedPile>& piles, const BreakageModel& model);

} // namespace crushbox
