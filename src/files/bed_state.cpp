#include "files/bed_state.hpp"

#include <algorithm>
#include <cctype>
#include <climits>
#include <cmath>
#include <set>

#include "model/constants.hpp"
#include "model/pile_geometry.hpp"
#include "model/scenario_choices.hpp"

namespace crushbox::bed_format {

namespace {

constexpr const char* kPileColumns =
    "columns name shape x_m tip_elevation_m width_m wall_thickness_m tip_angle_deg length_m friction "
    "normal_stiffness_N_m shear_stiffness_N_m vertices_m tip_edges inner_edges";
constexpr std::size_t kPileFields = 14;

std::string format_pile(const HeldPile& h)
{
    const PileSpec& p = h.spec;
    std::string out = p.name + " " + word_of(p.shape);
    for (double v : {p.x, h.tip_elevation_m, p.width, p.wall_thickness, p.tip_angle, p.length, p.friction,
                     p.normal_stiffness, p.shear_stiffness}) {
        out += ' ';
        append_number(out, v);
    }
    std::vector<double> xy;
    for (const auto& [x, y] : p.vertices) xy.push_back(x), xy.push_back(y);
    return out + " " + joined(xy) + " " + joined(p.faces.tip) + " " + joined(p.faces.inner_shaft);
}

// A section of lines: `KEYWORD COUNT` (`count_what` in [0, max_count]), its columns line exactly,
// then COUNT lines of `fields` values each (`item`: "pile line 2 of 3"), each given to `each`
template <class Each>
void read_section(BedReader& r, const std::string& keyword, const std::string& count_what, std::int64_t max_count,
                  const std::string& columns, std::size_t fields, const std::string& item, Each&& each)
{
    std::vector<Token> t = r.keyed(keyword, 1, keyword + " COUNT");
    const std::int64_t count = r.integer(t[1], count_what, 0, max_count);
    t = r.require("'" + columns + "'");
    if (BedReader::join(t) != columns)
        r.fail(r.line(), 1, "expected the columns line '" + columns + "', found '" + BedReader::quote(t) + "'");
    for (std::int64_t k = 0; k < count; ++k) {
        t = r.require(item + " " + std::to_string(k + 1) + " of " + std::to_string(count));
        if (t.size() != fields)
            r.fail(r.line(), 1, "expected " + std::to_string(fields) + " values (" + columns.substr(8) + "), found " +
                                    std::to_string(t.size()));
        each(t);
    }
}

constexpr const char* kFigureColumns =
    "columns name final_tip_N final_outer_shaft_N final_inner_shaft_N depth_m steps particles_start "
    "particles_end crushed max_generation ground_heave_m mean_diameter_m speed_m_s follows generation_counts";
constexpr std::size_t kFigureFields = 15;

std::string format_figures(const std::string& name, const DrivenFigures& f)
{
    std::string out = name;
    for (double v : {f.tip_N, f.outer_shaft_N, f.inner_shaft_N, f.depth_m}) {
        out += ' ';
        append_number(out, v);
    }
    for (long long v : {f.steps, f.particles_start, f.particles_end, f.crushed, (long long)f.max_generation})
        out += " " + std::to_string(v);
    for (double v : {f.ground_heave_m, f.mean_diameter_m, f.speed_m_s}) {
        out += ' ';
        append_number(out, v);
    }
    return out + " " + std::to_string(f.follows) + " " + joined(f.generation_counts);
}

// version 4, after the pile lines: `figures F`, the columns line, F lines naming piles of the section
void read_figures(BedReader& r, Bed& bed)
{
    read_section(r, "figures", "figures count", std::int64_t(bed.piles.size()), kFigureColumns, kFigureFields, "figures line",
                 [&](const std::vector<Token>& t) {
        const std::string name(t[0].text);
        auto pile = std::find_if(bed.piles.begin(), bed.piles.end(), [&](const HeldPile& h) { return h.spec.name == name; });
        if (pile == bed.piles.end()) r.fail(t[0], "figures of pile '" + name + "', which the bed's piles do not list");
        if (pile->figures) r.fail(t[0], "figures of pile '" + name + "' appear twice");
        DrivenFigures f;
        double* forces[] = {&f.tip_N, &f.outer_shaft_N, &f.inner_shaft_N, &f.depth_m};
        const char* force_what[] = {"final_tip_N", "final_outer_shaft_N", "final_inner_shaft_N", "depth_m"};
        for (int i = 0; i < 4; ++i) *forces[i] = r.real(t[1 + i], force_what[i]);
        long long* counts[] = {&f.steps, &f.particles_start, &f.particles_end, &f.crushed};
        const char* count_what[] = {"steps", "particles_start", "particles_end", "crushed"};
        for (int i = 0; i < 4; ++i) *counts[i] = r.integer(t[5 + i], count_what[i], 0, INT64_MAX);
        f.max_generation = int(r.integer(t[9], "max_generation", 0, INT32_MAX));
        f.ground_heave_m = r.real(t[10], "ground_heave_m");
        f.mean_diameter_m = r.real(t[11], "mean_diameter_m");
        f.speed_m_s = r.real(t[12], "speed_m_s");
        const std::int64_t own = pile - bed.piles.begin();
        f.follows = int(r.integer(t[13], "follows (the index of a pile line, or -1)", -1, std::int64_t(bed.piles.size()) - 1));
        if (f.follows == own) r.fail(t[13], "pile '" + name + "' follows itself");
        for (double c : real_list(r, t[14], "generation count")) {
            if (c != std::floor(c) || c < 0 || c > 9e15) r.fail(t[14], "generation count " + num(c) + " (an integer >= 0)");
            f.generation_counts.push_back((long long)c);
        }
        if (f.generation_counts.size() != std::size_t(f.max_generation) + 1)
            r.fail(t[14], std::to_string(f.generation_counts.size()) + " generation counts for max_generation " +
                              std::to_string(f.max_generation) + " (max_generation + 1 of them)");
        pile->figures = std::move(f);
    });
}

constexpr const char* kLoadColumns = "columns disc_id other_kind other_index face average_N decay window_steps age";
constexpr std::size_t kLoadFields = 8;

std::string format_load(const WindowedLoad& l)
{
    std::string out = std::to_string(l.a.index) + " " + std::to_string(int(l.b.kind)) + " " + std::to_string(l.b.index) + " " +
                      std::to_string(int(l.b.kind == BodyKind::pile ? l.b.face : Face::tip));
    for (double v : {l.average_N, l.decay, l.window_steps}) {
        out += ' ';
        append_number(out, v);
    }
    return out + " " + std::to_string(l.age);
}

// version 4, after the figures: `loads L`, the columns line, L lines of discs and bodies of the bed (a
// version 4 bed of a build before the load window has none: `end` follows the figures)
void read_loads(BedReader& r, Bed& bed)
{
    read_section(r, "loads", "loads count", INT32_MAX, kLoadColumns, kLoadFields, "load line", [&](const std::vector<Token>& t) {
        WindowedLoad l;
        l.a = BodyRef{BodyKind::disc, r.integer(t[0], "load disc id", 0, INT64_MAX), Face::tip};
        if (!bed.discs.slots.contains(l.a.index)) r.fail(t[0], "load of disc " + std::to_string(l.a.index) + ", which is not in the bed");
        const auto kind = BodyKind(r.integer(t[1], "load other_kind (0 disc, 1 wall, 2 pile)", 0, 2));
        const std::int64_t other = r.integer(t[2], "load other_index", 0, INT64_MAX);
        const auto face = Face(r.integer(t[3], "load face (0 tip, 1 outer shaft, 2 inner shaft)", 0, 2));
        l.b = BodyRef{kind, other, kind == BodyKind::pile ? face : Face::tip};
        if (kind == BodyKind::disc && !bed.discs.slots.contains(other))
            r.fail(t[2], "load on disc " + std::to_string(other) + ", which is not in the bed");
        if (kind == BodyKind::wall && other > 3) r.fail(t[2], "load on wall " + std::to_string(other) + " (walls are 0 to 3)");
        if (kind == BodyKind::pile && other >= std::int64_t(bed.piles.size()))
            r.fail(t[2], "load on pile " + std::to_string(other) + ", and the bed holds " + std::to_string(bed.piles.size()) + " piles");
        l.average_N = r.real(t[4], "load average_N");
        l.decay = r.real(t[5], "load decay");
        l.window_steps = r.real(t[6], "load window_steps");
        l.age = r.integer(t[7], "load age", 0, INT64_MAX);
        if (!(l.decay >= 0 && l.decay <= 1)) r.fail(t[5], "load decay is " + num(l.decay) + " (in [0, 1])");
        if (!(l.window_steps > 0)) r.fail(t[6], "load window_steps is " + num(l.window_steps) + " (must be > 0)");
        bed.loads.push_back(l);
    });
}

} // namespace

std::string format_state(const Bed& bed)
{
    std::string out = "state " + std::to_string(bed.step) + " ";
    append_number(out, bed.time_s);
    out += "\npiles " + std::to_string(bed.piles.size()) + "\n" + kPileColumns + "\n";
    std::size_t driven = 0;
    for (const HeldPile& h : bed.piles) {
        out += format_pile(h) + "\n";
        driven += h.figures.has_value();
    }
    out += "figures " + std::to_string(driven) + "\n" + kFigureColumns + "\n";
    for (const HeldPile& h : bed.piles)
        if (h.figures) out += format_figures(h.spec.name, *h.figures) + "\n";
    out += "loads " + std::to_string(bed.loads.size()) + "\n" + kLoadColumns + "\n";
    for (const WindowedLoad& l : bed.loads) out += format_load(l) + "\n";
    return out;
}

// version 3 or 4, after the springs: `state STEP TIME_S`, then the piles (and version 4's figures and loads);
// `t` holds the state line
void read_state(BedReader& r, const std::vector<Token>& t, Bed& bed, bool figures)
{
    if (t.size() != 3 || t[0].text != "state")
        r.fail(r.line(), 1, "expected 'state STEP TIME_S' (bed format version 3 or 4), found '" + BedReader::quote(t) + "'");
    bed.end_state = true;
    bed.step = r.integer(t[1], "state step", 0, INT64_MAX);
    bed.time_s = r.real(t[2], "state time");
    std::set<std::string> names;
    read_section(r, "piles", "pile count", 1000, kPileColumns, kPileFields, "pile line", [&](const std::vector<Token>& t) {
        HeldPile h;
        PileSpec& p = h.spec;
        p.name = std::string(t[0].text);
        const bool plain = std::all_of(p.name.begin(), p.name.end(), [](char ch) {
            return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.';
        });
        if (!plain) r.fail(t[0], "pile name '" + p.name + "' (letters, digits, '_', '-' and '.', as piles[].name)");
        if (!names.insert(p.name).second) r.fail(t[0], "pile '" + p.name + "' appears twice (names are unique)");
        if (!parse_word(std::string(t[1].text), p.shape))
            r.fail(t[1], "pile shape '" + std::string(t[1].text) + "' (one of " + choice_list<PileShape>() + ")");
        double* reals[] = {&p.x, &h.tip_elevation_m, &p.width, &p.wall_thickness, &p.tip_angle, &p.length,
                           &p.friction, &p.normal_stiffness, &p.shear_stiffness};
        const char* what[] = {"pile x", "pile tip_elevation", "pile width", "pile wall_thickness", "pile tip_angle",
                              "pile length", "pile friction", "pile normal_stiffness", "pile shear_stiffness"};
        for (int i = 0; i < 9; ++i) *reals[i] = r.real(t[2 + i], what[i]);
        for (int i : {2, 3, 5, 7, 8})
            if (!(*reals[i] > 0)) r.fail(t[2 + i], std::string(what[i]) + " is " + num(*reals[i]) + " (must be > 0)");
        if (!(p.friction >= 0)) r.fail(t[8], "pile friction is " + num(p.friction) + " (must be >= 0)");
        if (!(p.tip_angle >= 1 && p.tip_angle <= 89)) r.fail(t[6], "pile tip_angle is " + num(p.tip_angle) + " (degrees in [1, 89])");
        const std::vector<double> xy = real_list(r, t[11], "pile vertex coordinate");
        if (xy.size() % 2) r.fail(t[11], "pile vertices_m has " + std::to_string(xy.size()) + " numbers (x,y pairs)");
        for (std::size_t i = 0; i + 1 < xy.size(); i += 2) p.vertices.push_back({xy[i], xy[i + 1]});
        for (int list = 0; list < 2; ++list)
            for (double e : real_list(r, t[12 + list], "pile edge index")) {
                if (e != std::floor(e) || e < 0 || e > 1e6) r.fail(t[12 + list], "pile edge index " + num(e) + " (an integer >= 0)");
                (list == 0 ? p.faces.tip : p.faces.inner_shaft).push_back(int(e));
            }
        if (p.shape == PileShape::polygon) {
            std::vector<Eigen::Vector2d> points;
            for (const auto& [x, y] : p.vertices) points.emplace_back(x, y);
            if (const std::string why = check_polygon(points, p.faces.tip, p.faces.inner_shaft); !why.empty())
                r.fail(t[11], "pile '" + p.name + "': " + why);
        } else if (p.shape == PileShape::triangular && (p.width / 2) / std::tan(p.tip_angle * pi / 180) >= p.length) {
            r.fail(t[6], "pile '" + p.name + "': its tip is longer than the pile");
        }
        bed.piles.push_back(std::move(h));
    });
    if (figures) {
        read_figures(r, bed);
        // a version 4 bed written before it carried the load window ends after the figures: no loads
        if (!r.next_begins("end")) read_loads(r, bed);
    }
}

} // namespace crushbox::bed_format
