#include "input/scenario_check.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <set>

#include "input/bed_maker.hpp"
#include "input/key_list.hpp"
#include "model/constants.hpp"
#include "model/number_format.hpp"
#include "model/pile_geometry.hpp"
#include "model/pile_spec.hpp"

namespace crushbox {
namespace {

constexpr double degree = pi / 180;   // rad
constexpr double max_move_units = 2.0;                     // Box2D's b2_maxTranslation, length units per step

// collects located problems; each helper names the rule it enforces in its message
struct Checker {
    const SourceMap& where;
    std::vector<Problem> problems;

    void fail(const std::string& path, const std::string& message) { problems.push_back(where.at(path, message)); }

    void positive(const std::string& path, double v)
    {
        if (!(v > 0)) fail(path, format_number(v) + " is not allowed (a number > 0)");
    }
    void non_negative(const std::string& path, double v)
    {
        if (!(v >= 0)) fail(path, format_number(v) + " is not allowed (a number >= 0)");
    }
    void in_range(const std::string& path, double v, double lo, double hi, const char* allowed)
    {
        if (!(v >= lo && v <= hi)) fail(path, format_number(v) + " is not allowed (" + allowed + ")");
    }
    void at_least(const std::string& path, long long v, long long lo)
    {
        if (v < lo) fail(path, std::to_string(v) + " is not allowed (an integer >= " + std::to_string(lo) + ")");
    }
};

void check_solver(const SolverSettings& s, Checker& c)
{
    if (!s.time_step.automatic && !(s.time_step.seconds > 0))
        c.fail("solver.time_step", format_number(s.time_step.seconds) + " is not allowed (a number of seconds > 0, or auto)");
    c.in_range("solver.safety", s.safety, 1e-6, 1.0, "a number in (0, 1]");
    c.at_least("solver.velocity_iterations", s.velocity_iterations, 1);
    c.at_least("solver.position_iterations", s.position_iterations, 0);
    c.positive("solver.length_unit", s.length_unit);
    c.in_range("solver.damping", s.damping, 0.0, 0.999999, "a number in [0, 1)");
    c.in_range("solver.viscous_damping", s.viscous_damping, 0.0, 0.999999, "a fraction of critical in [0, 1)");
    c.non_negative("solver.min_inertial_radius", s.min_inertial_radius);
    if (s.multirate_levels < 0 || s.multirate_levels > max_multirate_levels)
        c.fail("solver.multirate_levels", std::to_string(s.multirate_levels) + " is not allowed (an integer from 0 to " +
                                              std::to_string(max_multirate_levels) + ")");
    c.at_least("solver.threads", s.threads, 0);
    c.at_least("solver.threads_from", s.threads_from, 1);
    c.in_range("solver.max_overlap", s.max_overlap, 1e-6, 2.0, "a fraction of the smaller radius in (0, 2]");
}

void check_material(const Material& m, Checker& c)
{
    c.positive("material.density", m.density);
    c.positive("material.thickness", m.thickness);
    c.non_negative("material.friction", m.friction);
    c.positive("material.normal_stiffness", m.normal_stiffness);
    c.positive("material.shear_stiffness", m.shear_stiffness);
}

void check_breakage(const BreakageSettings& b, Checker& c)
{
    c.at_least("breakage.max_coordination", b.max_coordination, 0);
    c.positive("breakage.strength_at_1mm", b.strength_at_1mm);
    c.non_negative("breakage.min_fragment_radius", b.min_fragment_radius);
    c.non_negative("breakage.min_crush_radius", b.min_crush_radius);
    c.non_negative("breakage.load_window", b.load_window);
    c.at_least("breakage.every", b.every, 1);
}

void check_sample(const Scenario& s, const SaveBedOf& save_bed_of, Checker& c)
{
    int sources = 0;
    for (const char* key : {"sample.generate", "sample.discs", "sample.bed"}) sources += c.where.has(key);
    if (sources > 1) c.fail("sample", "more than one of generate / discs / bed is given (exactly one is allowed)");

    const SampleSpec& sample = s.sample;
    if (sample.source == SampleSource::generate) {
        c.at_least("sample.generate.count", sample.generate.count, 1);
        c.positive("sample.generate.radius", sample.generate.radius);
        c.in_range("sample.generate.radius_spread", sample.generate.radius_spread, 0.0, 0.9, "a number in [0, 0.9]");
    } else if (sample.source == SampleSource::discs) {
        if (sample.discs.empty()) c.fail("sample.discs", "the list is empty (at least one [x, y, r])");
        const double w = s.container.width;
        for (std::size_t i = 0; i < sample.discs.size(); ++i) {
            const auto& [x, y, r] = sample.discs[i];
            const std::string path = "sample.discs." + std::to_string(i);
            if (!(r > 0)) c.fail(path, "radius " + format_number(r) + " is not allowed (> 0)");
            else if (x - r < 0 || x + r > w || y - r < 0)
                c.fail(path, "disc at (" + format_number(x) + ", " + format_number(y) + ") of radius " + format_number(r) +
                                 " is outside the container (0 <= x - r, x + r <= " + format_number(w) + ", 0 <= y - r)");
            for (std::size_t j = 0; j < i; ++j) {
                const auto& [xj, yj, rj] = sample.discs[j];
                const double overlap = r + rj - std::hypot(x - xj, y - yj);
                if (overlap > 0)
                    c.fail(path, "overlaps disc " + std::to_string(j) + " by " + format_number(overlap) +
                                     " m (discs must not overlap)");
            }
        }
    } else if (sample.bed.empty()) {
        c.fail("sample.bed", "empty path (the path of a bed file, relative to the scenario)");
    } else if (const std::filesystem::path joined = std::filesystem::path(s.folder) / sample.bed;
               !std::filesystem::exists(joined.lexically_normal())) {
        // the path as the run opens it (lexically normal)
        const std::string path = joined.lexically_normal().string();
        const bool end_state = joined.filename() == "final.bed";
        // the bed as the folder's links lead to it (`joined`), not as `path` shortens a `..` past them
        const std::string maker =
            end_state || !save_bed_of ? "" : find_bed_maker(joined.string(), s.folder, s.file, save_bed_of);
        c.fail("sample.bed", "bed file '" + path + "' does not exist (" +
                                 (end_state ? std::string("a run writes final.bed into its output folder when it finishes: "
                                                          "finish that run first")
                                  : !maker.empty()
                                      ? "make it first: crushbox run " + maker + ", whose preparation.save_bed names it"
                                      : std::string("make it first with a scenario whose preparation.save_bed names it "
                                                    "and whose piles list is empty")) +
                                 ")");
    }
}

void check_preparation(const PreparationSpec& p, Checker& c)
{
    c.in_range("preparation.damping", p.damping, 0.0, 0.999999, "a number in [0, 1)");
    c.non_negative("preparation.settle.max_time", p.settle.max_time);
    c.positive("preparation.settle.speed_tolerance", p.settle.speed_tolerance);
    c.in_range("preparation.compact.force_fraction", p.compact.force_fraction, 1e-9, 1.0, "a number in (0, 1]");
    c.positive("preparation.compact.wall_speed", p.compact.wall_speed);
}


// the depth a pile is driven to: its own, or that of the earlier pile whose tip it follows
double followed_depth(const Scenario& s, std::size_t index)
{
    for (std::size_t hops = 0; hops <= s.piles.size(); ++hops) {
        const PileSpec& p = s.piles[index];
        if (p.to_tip_of.empty()) return p.depth;
        std::size_t next = index;
        for (std::size_t j = 0; j < index; ++j)
            if (s.piles[j].name == p.to_tip_of) next = j;
        if (next == index) return 0;   // names no earlier pile: reported on its own
        index = next;
    }
    return 0;
}

void check_pile(const Scenario& s, std::size_t index, std::set<std::string>& earlier, Checker& c)
{
    const PileSpec& p = s.piles[index];
    const std::string at = "piles." + std::to_string(index) + ".";
    const bool plain_name = std::all_of(p.name.begin(), p.name.end(), [](char ch) {
        return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.';
    });
    if (p.name.empty()) c.fail(at + "name", "empty name (a unique name)");
    else if (!plain_name)
        c.fail(at + "name", "'" + p.name + "' is not allowed (letters, digits, '_', '-' and '.': it names CSV rows)");
    else if (earlier.count(p.name)) c.fail(at + "name", "'" + p.name + "' is used by an earlier pile (names must be unique)");

    if (p.shape == PileShape::polygon) {
        // the outline first, then the face lists against it
        const std::vector<Eigen::Vector2d> points = pile_vertices(p);
        if (const std::string why = check_polygon(points); !why.empty()) c.fail(at + "vertices", why);
        else if (const std::string faces = check_polygon(points, p.faces.tip, p.faces.inner_shaft); !faces.empty())
            c.fail(at + "faces", faces);
    } else {
        c.positive(at + "width", p.width);
    }
    if (p.shape == PileShape::open) c.positive(at + "wall_thickness", p.wall_thickness);
    if (p.shape == PileShape::triangular) {
        c.in_range(at + "tip_angle", p.tip_angle, 1.0, 89.0, "degrees in [1, 89]");
        const double tip_height = (p.width / 2) / std::tan(p.tip_angle * degree);
        if (tip_height >= p.length)
            c.fail(at + "tip_angle", "a tip " + format_number(tip_height) + " m tall is longer than the pile (length " +
                                         format_number(p.length) + " m): a larger angle or a longer pile");
    }
    // the pile moves at its speed, or by advance_per_step a step (the paper's form) where the step is
    // fixed: a per-step move under time_step: auto would change the pile's speed with the step
    c.positive(at + "speed", p.speed);
    c.non_negative(at + "advance_per_step", p.advance_per_step);
    if (p.advance_per_step > 0 && s.solver.time_step.automatic)
        c.fail(at + "advance_per_step",
               "moves the pile a distance per step, and with solver.time_step: auto the step changes during the run "
               "(fragments make it smaller), so the pile's speed would change with it: give speed (m/s) instead, or "
               "a fixed solver.time_step");
    else if (p.advance_per_step > 0 && c.where.has(at + "speed"))
        c.fail(at + "speed", "give speed or advance_per_step, not both (advance_per_step moves the pile per step)");
    // Box2D moves no body more than 2 length units in a step (the box2d method's world; the soft
    // method moves its piles itself)
    const double move = s.solver.time_step.automatic || s.solver.method != Method::box2d
                            ? 0.0 : pile_move_per_step(p, s.solver.time_step.seconds);
    const std::string move_key = at + (p.advance_per_step > 0 ? "advance_per_step" : "speed");
    if (move > max_move_units * s.solver.length_unit)
        c.fail(move_key, "moves the pile " + format_number(move) + " m a step, which is not allowed (at most " +
                             format_number(max_move_units * s.solver.length_unit) +
                             " m: 2 x solver.length_unit, Box2D's largest move per step)");
    // a pile with to_tip_of ignores its depth: it goes as deep as the tip it follows
    const double depth = followed_depth(s, index);
    if (depth >= s.container.height)
        c.fail(at + (p.to_tip_of.empty() ? "depth" : "to_tip_of"),
               format_number(depth) + " m is deeper than the container is tall (" + format_number(s.container.height) +
                   " m)" + (p.to_tip_of.empty() ? "" : " (the depth of the pile it follows)"));
    c.positive(at + "length", p.length);
    c.non_negative(at + "start_gap", p.start_gap);
    c.non_negative(at + "friction", p.friction);
    c.positive(at + "normal_stiffness", p.normal_stiffness);
    c.positive(at + "shear_stiffness", p.shear_stiffness);

    // the pile must fit in the container (a polygon's extent comes from its vertices)
    const double half = pile_half_width(p);
    const double w = s.container.width;
    const std::string extent_key = p.shape == PileShape::polygon ? "vertices" : "width";
    if (2 * half > w)
        c.fail(at + extent_key, "the pile is " + format_number(2 * half) + " m wide, wider than the container (" +
                                    format_number(w) + " m)");
    else if (p.x - half < 0 || p.x + half > w)
        c.fail(at + "x", format_number(p.x) + " puts the pile outside the container (" + format_number(half) + " to " +
                             format_number(w - half) + ")");

    // depth, or the tip of an earlier pile
    if (p.to_tip_of.empty()) c.positive(at + "depth", p.depth);
    else if (!earlier.count(p.to_tip_of) && s.sample.source != SampleSource::bed)
        c.fail(at + "to_tip_of", "'" + p.to_tip_of + "' names no earlier pile (the name of a pile listed before this one)");
    // on a bed, it may name a pile the bed holds (a run's final.bed): check_sample_fit reads the bed
    earlier.insert(p.name);
}

// pile keys of another shape, written away from their default: refused, since nothing would read them
void check_shape_keys(const Scenario& s, Checker& c)
{
    const std::string prefix = "piles.";
    for (const KeyEntry& k : changed_keys(s)) {
        if (!k.doc.shapes || !c.where.has(k.path) || k.path.rfind(prefix, 0) != 0) continue;
        const std::size_t index = std::stoul(k.path.substr(prefix.size()));
        const PileShape shape = s.piles.at(index).shape;
        if (used_by_shape(k.doc, shape)) continue;
        std::string shapes = k.doc.shapes;
        const bool several = shapes.find('|') != std::string::npos;
        for (std::size_t bar; (bar = shapes.find('|')) != std::string::npos;) shapes.replace(bar, 1, ", ");
        c.fail(k.path, std::string("shape ") + word_of(shape) + " does not use this key (it is for shape" + (several ? "s " : " ") + shapes +
                           "): remove it, or choose " + (several ? "one of those shapes" : "that shape"));
    }
}

void check_output(const OutputSpec& o, Checker& c)
{
    c.positive("output.series_every", o.series_every);
    for (std::size_t i = 0; i < o.frames_at.size(); ++i) {
        c.non_negative("output.frames_at." + std::to_string(i), o.frames_at[i]);
        if (i > 0 && !(o.frames_at[i] > o.frames_at[i - 1]))
            c.fail("output.frames_at." + std::to_string(i), "depths must increase (" + format_number(o.frames_at[i]) +
                                                                 " after " + format_number(o.frames_at[i - 1]) + ")");
    }
    c.non_negative("output.final_average", o.final_average);
    c.positive("output.checkpoint_every", o.checkpoint_every);
    c.at_least("output.checkpoint_steps", o.checkpoint_steps, 0);
}

} // namespace

std::vector<Problem> check_scenario(const Scenario& s, const SourceMap& where, const SaveBedOf& save_bed_of)
{
    Checker c{where, {}};
    if (s.name.empty() || s.name.find('/') != std::string::npos)
        c.fail("name", "'" + s.name + "' is not allowed (a non-empty name without '/')");
    check_solver(s.solver, c);
    check_material(s.material, c);
    check_breakage(s.breakage, c);
    c.positive("container.width", s.container.width);
    c.positive("container.height", s.container.height);
    c.non_negative("container.friction", s.container.friction);
    check_sample(s, save_bed_of, c);
    check_preparation(s.preparation, c);
    std::set<std::string> earlier;
    for (std::size_t i = 0; i < s.piles.size(); ++i) check_pile(s, i, earlier, c);
    check_shape_keys(s, c);
    check_output(s.output, c);
    return c.problems;
}

} // namespace crushbox
