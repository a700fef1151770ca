#pragma once
// The breakage pass between engine steps (docs/breakage.md): every disc that fails the
// Brazilian-test rule on the last step's contacts is replaced by its fragments; a fragment that would
// lie wholly inside a pile (its parent pressed that deep into the steel) goes to the fines instead.
#include <vector>

#include "model/particles.hpp"
#include "physics/breakage_geometry.hpp"
#include "physics/breakage_rule.hpp"
#include "physics/contact_summary.hpp"
#include "physics/engine.hpp"
#include "physics/health.hpp"

namespace crushbox {

struct CrushEvent {
    std::int64_t parent_id = -1;
    int generation = 0;            // of the fragments made
    double x = 0, y = 0;           // m, parent centre
    double radius = 0;             // m, parent
    int coordination = 0;
    double max_force_N = 0;        // P1
    double sigma_t_Pa = 0;
    double strength_Pa = 0;
    int fragments = 0;             // fragments created (8 unless some fall below min_fragment_radius
                                   // or would lie wholly inside a pile)
    double fines_kg = 0;           // mass dropped (the 1/6 and any fragment left out)
    bool into_pile = false;        // pressed whole into a pile and crushed to fines there (pile_crushing.hpp)
};

struct BreakageModel {
    StrengthModel strength;
    Orientation orientation = Orientation::split;
    double min_fragment_radius = 2e-4;   // m
    double min_crush_radius = 0;         // m: smaller discs do not break (a comminution limit); 0 = off
    double areal_density = 2500;         // kg/m^2: density x thickness
    ContactMaterial material;            // of the fragments (the parent's material)
};

// The event of `parent` crushed under `load`, its fragments and fines not yet filled in.
CrushEvent crush_event(const Disc& parent, const LoadState& load, const BreakageModel& model);

// Decides from `summary` (all discs judged on the same forces), then removes the parents from
// `particles` and `engine` and inserts their fragments, in slot order, less those wholly inside one of
// `piles`. Returns one event per break.
std::vector<CrushEvent> break_particles(Particles& particles, Engine& engine, const ContactSummary& summary,
                                        const std::vector<PlacedPile>& piles, const BreakageModel& model);

} // namespace crushbox
