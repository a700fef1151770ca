#include "input/sample_fit_check.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "files/bed_file.hpp"
#include "input/scenario_check.hpp"
#include "model/ground_surface.hpp"
#include "model/number_format.hpp"
#include "model/sample_generation.hpp"
#include "model/text_join.hpp"

namespace crushbox {
namespace {

// lengths in messages, to the millimetre: up for a height that holds the discs, down for a depth that fits
std::string millimetres_up(double v) { return format_number(std::ceil(v * 1000 - 1e-9) / 1000); }
std::string millimetres_down(double v) { return format_number(std::floor(v * 1000 + 1e-9) / 1000); }

} // namespace

std::string bed_width_problem(double bed_width, const Scenario& s)
{
    if (std::abs(bed_width - s.container.width) <= 1e-9 * s.container.width) return "";
    return "the bed's container is " + format_number(bed_width) + " m wide, the scenario's " +
           format_number(s.container.width) + " m (they must match: container.width " + format_number(bed_width) + ")";
}

// piles named after a pile the bed holds (a run's final.bed), and to_tip_of naming a pile that is
// neither earlier in the scenario nor held (scenario_check leaves that to here on a bed)
static std::vector<Problem> check_held_piles(const Scenario& s, const Bed& bed, const SourceMap& where)
{
    std::vector<Problem> problems;
    std::set<std::string> held, earlier;
    for (const HeldPile& h : bed.piles) held.insert(h.spec.name);
    const std::string held_list = join_text(bed.piles, ", ", [](const HeldPile& h) { return h.spec.name; });
    for (std::size_t i = 0; i < s.piles.size(); ++i) {
        const PileSpec& p = s.piles[i];
        const std::string at = "piles." + std::to_string(i) + ".";
        if (held.count(p.name))
            problems.push_back(where.at(at + "name", "'" + p.name + "' is the name of a pile the bed holds (names must be unique)"));
        if (!p.to_tip_of.empty() && !earlier.count(p.to_tip_of) && !held.count(p.to_tip_of))
            problems.push_back(where.at(at + "to_tip_of", "'" + p.to_tip_of + "' names no earlier pile (the name of a pile listed before this one" +
                                                              (held_list.empty() ? std::string(")") : ", or of one the bed holds: " + held_list + ")")));
        earlier.insert(p.name);
    }
    return problems;
}

std::vector<Problem> check_sample_fit(const Scenario& s, const SourceMap& where)
{
    std::vector<Problem> problems;
    const double width = s.container.width, height = s.container.height;

    // the discs before preparation, and how high the ground can be under a pile: the lattice or
    // column top for a generated sample, the discs' tops otherwise (settling only lowers them);
    // a bed is the prepared sample itself, so its ground is known (for the first pile, before any heave)
    Particles discs;
    double ceiling = 0;   // m; < 0: look at the discs under each pile
    bool exact = false;
    if (s.sample.source == SampleSource::generate) {
        const GenerateSpec spec = generate_spec(s.sample.generate);
        GenerateResult g;
        try {
            g = generate_sample(spec, width, height, std::uint64_t(s.seed));
        } catch (const std::invalid_argument& e) {
            problems.push_back(where.at("sample.generate", std::string(e.what()) + " (fewer or smaller discs, or a wider container)"));
            return problems;
        }
        if (g.region_top > height + 1e-12) {
            problems.push_back(where.at(
                "sample.generate.count",
                std::to_string(spec.count) + " discs do not fit in the container: placed without overlap they stand " +
                    millimetres_up(g.region_top) + " m tall, container.height is " + format_number(height) + " m (at most " +
                    std::to_string(largest_fitting_count(spec, width, height)) + (spec.random ? ", about," : "") +
                    " discs fit, or a container.height of " + millimetres_up(g.region_top) + " m holds these)"));
            return problems;
        }
        ceiling = g.region_top;
    } else if (s.sample.source == SampleSource::discs) {
        for (const auto& [x, y, r] : s.sample.discs) ceiling = std::max(ceiling, y + r);
    } else {
        const std::string path = (std::filesystem::path(s.folder) / s.sample.bed).lexically_normal().string();
        try {
            const Bed bed = read_bed(path);
            if (const std::string why = bed_width_problem(bed.width, s); !why.empty()) {
                problems.push_back(where.at("sample.bed", why));
                return problems;
            }
            discs = bed.discs;
            if (const std::vector<Problem> held = check_held_piles(s, bed, where); !held.empty()) return held;
        } catch (const std::exception&) {
            return problems;   // the run reports an unreadable bed, with its line
        }
        exact = true;
    }

    // a pile whose tip would end below the floor (the first pile on a bed: exactly)
    for (std::size_t i = 0; i < s.piles.size(); ++i) {
        const PileSpec& p = s.piles[i];
        if (!p.to_tip_of.empty() || (exact && i > 0)) continue;
        const double half = pile_half_width(p);
        // every disc's top, grains in flight too: the run's ground (the soil's, once a soft bed has
        // settled) is at most this, so only a pile that must fail is refused
        const double ground = exact ? ground_surface(discs, p.x - half, p.x + half) : ceiling;
        if (p.depth < ground) continue;
        problems.push_back(where.at("piles." + std::to_string(i) + ".depth",
                                    format_number(p.depth) + " m is deeper than the sample under the pile (its ground is " +
                                        (exact ? "" : "at most ") + millimetres_up(ground) +
                                        " m above the floor" + (exact ? "" : " before settling") + "): at most " +
                                        millimetres_down(ground) + " m"));
    }
    return problems;
}

} // namespace crushbox
