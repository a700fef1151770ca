#pragma once
// Initial placement of the discs of `sample.generate` (docs/scenario-keys.md), and a validity check
// for any disc set (generated, explicit or read from a bed).
#include <cstdint>
#include <string>

#include "model/particles.hpp"
#include "model/scenario.hpp"

namespace crushbox {

struct GenerateSpec {
    int count = 6500;            ///< number of discs
    double radius = 0.003;       ///< m, mean radius
    double radius_spread = 0.0;  ///< radii uniform in [radius (1 - spread), radius (1 + spread)], 0 <= spread < 1
    bool random = false;         ///< random sequential placement instead of the jittered lattice
};

// the spec of a scenario's sample.generate keys
inline GenerateSpec generate_spec(const GenerateSettings& g)
{
    return GenerateSpec{g.count, g.radius, g.radius_spread, g.pattern == SamplePattern::random};
}

struct GenerateResult {
    Particles discs;                       ///< ids 0..count-1, at rest, generation 0
    double region_top = 0;                 ///< m, top of the lattice they were placed in; above the
                                           ///< container height when they do not fit (they fall in when settled)
    double packing_fraction_region = 0;    ///< disc area / (width * region_top)
};

// Non-overlapping placement in a container of width x height, bottom-left corner at (0, 0),
// deterministic from seed (same seed, same discs, on any standard library).
// The paper's 6,500 discs of 3 mm cover 57.5 % of 0.4 x 0.8 m, above random-sequential-placement
// jamming (~54.7 %), so plain random placement cannot work. Instead: a hexagonal lattice filled
// from the floor up, its spacing the largest that still fits `count` sites below `height`
// (between 2.1 and 3 largest radii), each disc displaced uniformly within its free room so that
// none overlap and none touch the walls or the floor. When even the closest spacing does not fit,
// the lattice goes on above the container top and region_top says so.
// With `random`, discs are instead placed one by one at uniformly random free spots (random
// sequential addition) in a column from the floor as tall as a packing fraction of
// kRandomFraction needs (0.45, below RSA jamming at ~0.547), taller than the container when
// they do not fit below it: no lattice order, at the cost of a looser start.
// Throws std::invalid_argument on a spec no lattice can hold (count < 0, radius <= 0,
// spread outside [0, 1), a container narrower than one disc).
GenerateResult generate_sample(const GenerateSpec& spec, double width, double height, std::uint64_t seed);

// The most discs of `spec` (its count aside) that fit below `height`: exact for the lattice (the
// closest spacing, rows from the floor up), for `random` the count whose mean disc area fills
// kRandomFraction of width x height.
int largest_fitting_count(const GenerateSpec& spec, double width, double height);

// "" when the discs are valid, else what is wrong with the first bad disc found, or with the
// deepest overlap ("discs 12 and 40 overlap by 1.2e-4 m (3 overlapping pairs)"); discs are named by id.
// Valid: finite values, radius > 0, every disc within [0, width] x [0, +inf) (centre +- radius;
// the box is open-topped, so height is no bound), no two discs overlapping. Cell grid, O(n).
// Meant for initial placements: settled discs overlap slightly at every contact.
std::string check_discs(const Particles& discs, double width, double height);

} // namespace crushbox
