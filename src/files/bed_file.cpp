#include "files/bed_file.hpp"
#include "files/atomic_file.hpp"
#include "files/bed_format.hpp"
#include "files/bed_state.hpp"

#include <algorithm>
#include <cassert>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unordered_map>
#include <vector>

#include "model/input_error.hpp"

namespace crushbox {

using namespace bed_format;

namespace {

constexpr double wall_penetration_allowed = 0.1;   // of the radius: a settled disc sinks into a wall by a few um

constexpr const char* kMagic = "crushbox-bed";
constexpr int kVersion = 2;              // written when the bed has shear springs (soft); else version 1
constexpr int kVersionNoSprings = 1;
constexpr int kVersionStateOnly = 3;     // a run's end state (final.bed), read only
constexpr int kVersionState = 4;         // a run's end state with the figures of the piles it drove
constexpr const char* kColumns = "columns id x_m y_m radius_m generation vx_m_s vy_m_s omega_rad_s";
constexpr const char* kSpringColumns = "columns disc_id other_kind other_index feature shear_N";
constexpr int kSpringFields = 5;
constexpr const char* kStateSpringColumns = "columns disc_id other_kind other_index feature face shear_N";
constexpr int kDiscFields = 8;
// Particles keeps a table indexed by id, so ids (below next_id) are bounded to keep it allocatable
constexpr std::int64_t kMaxNextId = INT32_MAX;
constexpr std::size_t kMinDiscLine = 2 * kDiscFields;  // bytes: 8 one-character fields, 7 spaces, "\n"

std::string format_bed(const Bed& bed)
{
    const Particles& p = bed.discs;
    std::string out;
    out.reserve(160 * (p.size() + 8));
    const int version = bed.end_state ? kVersionState : bed.springs.empty() ? kVersionNoSprings : kVersion;
    out += std::string(kMagic) + " " + std::to_string(version) + "\n";
    out += "container ";
    append_number(out, bed.width);
    out += " ";
    append_number(out, bed.height);
    out += "\nnext_id ";
    append_number(out, p.next_id);
    out += "\ndiscs " + std::to_string(p.size()) + "\n";
    out += std::string(kColumns) + "\n";
    for (std::size_t i = 0; i < p.size(); ++i) {
        append_number(out, p.id_of(i));
        for (double v : {p.x[i], p.y[i], p.radius[i]}) {
            out += ' ';
            append_number(out, v);
        }
        out += ' ' + std::to_string(p.generation[i]);
        for (double v : {p.vx[i], p.vy[i], p.omega[i]}) {
            out += ' ';
            append_number(out, v);
        }
        out += '\n';
    }
    if (!bed.springs.empty() || bed.end_state) {
        out += "springs " + std::to_string(bed.springs.size()) + "\n";
        out += std::string(bed.end_state ? kStateSpringColumns : kSpringColumns) + "\n";
        for (const ShearSpring& s : bed.springs) {
            append_number(out, s.a.index);
            out += ' ' + std::to_string(int(s.b.kind)) + ' ';
            append_number(out, s.b.index);
            out += ' ' + std::to_string(s.feature) + ' ';
            if (bed.end_state) out += std::to_string(int(s.b.face)) + ' ';
            append_number(out, s.shear_N);
            out += '\n';
        }
    }
    if (bed.end_state) out += format_state(bed);
    out += "end " + std::to_string(p.size()) + "\n";
    return out;
}

std::string read_text(const std::string& path)
{
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::exists(path, ec)) throw InputError(Problem{path, 0, 0, kKeyPath, "bed file not found"});
    if (fs::is_directory(path, ec)) throw InputError(Problem{path, 0, 0, kKeyPath, "is a folder, not a bed file"});
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    if (in) text << in.rdbuf();
    if (!in || in.bad()) throw InputError(Problem{path, 0, 0, kKeyPath, std::string("cannot read the bed file (") + std::strerror(errno) + ")"});
    return text.str();
}

} // namespace

void write_bed(const std::string& path, const Bed& bed)
{
    [[maybe_unused]] const Particles& p = bed.discs;
    assert(p.x.size() == p.size() && p.y.size() == p.size() && p.radius.size() == p.size() && p.vx.size() == p.size() &&
           p.vy.size() == p.size() && p.omega.size() == p.size() && p.generation.size() == p.size());
    const std::string text = format_bed(bed);

    try {
        write_file_atomically(path, text);
    } catch (const WriteError& e) {
        throw WriteError(std::string("bed file: ") + e.what());
    }
}

Bed read_bed(const std::string& path) { return parse_bed(path, read_text(path)); }

Bed parse_bed(const std::string& path, std::string text)
{
    BedReader r(path, std::move(text));
    std::vector<Token> t;
    std::string_view raw;
    std::vector<Face> springs_face;   // versions 3 and 4
    std::vector<int> spring_lines;

    // magic word and version
    const std::string first_line = std::string(kMagic) + " " + std::to_string(kVersion);
    if (!r.next(t, raw) || t.empty()) r.fail(1, 1, "not a crushbox bed file (empty first line; expected '" + first_line + "')");
    if (t[0].text != kMagic)
        r.fail(1, 1, "not a crushbox bed file (first line '" + BedReader::quote(t) + "'; expected '" + first_line + "')");
    if (t.size() != 2) r.fail(1, 1, std::string("expected '") + kMagic + " VERSION' on the first line, found '" + BedReader::quote(t) + "'");
    const std::int64_t version = r.integer(t[1], "bed format version", 0, INT64_MAX);
    if (version != kVersion && version != kVersionNoSprings && version != kVersionStateOnly && version != kVersionState)
        r.fail(t[1], "bed format version " + std::to_string(version) + " is not supported (this crushbox reads versions " +
                         std::to_string(kVersionNoSprings) + " to " + std::to_string(kVersionState) + ")");
    const bool state = version == kVersionStateOnly || version == kVersionState;

    // header: container, next_id, count, columns
    Bed bed;
    t = r.keyed("container", 2, "container WIDTH HEIGHT");
    bed.width = r.real(t[1], "container width");
    bed.height = r.real(t[2], "container height");
    if (!(bed.width > 0)) r.fail(t[1], "container width is " + num(bed.width) + " m (must be > 0)");
    if (!(bed.height > 0)) r.fail(t[2], "container height is " + num(bed.height) + " m (must be > 0)");
    t = r.keyed("next_id", 1, "next_id ID");
    const std::int64_t next_id = r.integer(t[1], "next_id", 0, kMaxNextId);
    const int next_id_line = r.line();
    t = r.keyed("discs", 1, "discs COUNT");
    const std::int64_t count = r.integer(t[1], "disc count", 0, INT32_MAX);
    t = r.require("'" + std::string(kColumns) + "'");
    if (BedReader::join(t) != kColumns)
        r.fail(r.line(), 1, "expected the columns line '" + std::string(kColumns) + "', found '" + BedReader::quote(t) + "'");

    // disc lines
    Particles& p = bed.discs;
    std::unordered_map<std::int64_t, int> id_line;  // id -> line where it appeared
    id_line.reserve(std::min(static_cast<std::size_t>(count), r.remaining() / kMinDiscLine));
    const std::string counted = std::to_string(count);
    for (std::int64_t k = 0; k < count; ++k) {
        t = r.require("disc line " + std::to_string(k + 1) + " of " + counted);
        if (!t.empty() && t[0].text == "end")
            r.fail(r.line(), 1, "file is truncated: 'end' after " + std::to_string(k) + " disc lines, but the header says " + counted);
        if (t.size() != kDiscFields)
            r.fail(r.line(), 1, "expected " + std::to_string(kDiscFields) + " values (id x y radius generation vx vy omega), found " +
                                    std::to_string(t.size()));
        Disc d;
        d.id = r.integer(t[0], "disc id", 0, INT64_MAX);
        if (d.id >= next_id)
            r.fail(t[0], "disc id " + std::to_string(d.id) + " is not below next_id " + std::to_string(next_id) + " (line " +
                             std::to_string(next_id_line) + "; next_id must exceed every id)");
        d.x = r.real(t[1], "x");
        d.y = r.real(t[2], "y");
        d.radius = r.real(t[3], "radius");
        d.generation = static_cast<int>(r.integer(t[4], "generation", 0, INT32_MAX));
        d.vx = r.real(t[5], "vx");
        d.vy = r.real(t[6], "vy");
        d.omega = r.real(t[7], "omega");
        const std::string name = "disc " + std::to_string(d.id);
        if (!(d.radius > 0)) r.fail(t[3], name + " has radius " + num(d.radius) + " m (must be > 0)");
        // a settled disc rests slightly inside a wall (the rigid solver's slop): allow a sliver of it
        // a run's end state (versions 3 and 4) holds what the run's health check allowed: a centre pressed
        // up to its radius into a wall (docs/health.md)
        const double reach = state ? -d.radius : d.radius * (1 - wall_penetration_allowed);
        const std::string bound = state ? "-r" : "0.9 r";
        if (d.x < reach || d.x > bed.width - reach)
            r.fail(t[1], name + " at x = " + num(d.x) + " m with radius " + num(d.radius) + " m is outside the container (x must be in [" + bound + ", " +
                             num(bed.width) + " - " + bound + "])");
        if (d.y < reach)
            r.fail(t[2], name + " at y = " + num(d.y) + " m with radius " + num(d.radius) + " m is below the floor (y must be >= " + bound + ")");
        const auto [it, fresh] = id_line.emplace(d.id, r.line());
        if (!fresh) r.fail(t[0], name + " appears twice (also on line " + std::to_string(it->second) + "); ids must be unique");
        p.add(d);
    }
    p.next_id = next_id;

    // version 2: the soft method's shear springs, by the ids of the bodies they join
    t = r.require("'end " + counted + "'");
    if (version == kVersion || state) {
        if (t.size() != 2 || t[0].text != "springs")
            r.fail(r.line(), 1, "expected 'springs COUNT' (bed format version " + std::to_string(version) + "), found '" + BedReader::quote(t) + "'");
        const std::int64_t springs = r.integer(t[1], "spring count", 0, INT32_MAX);
        const std::string columns = state ? kStateSpringColumns : kSpringColumns;
        t = r.require("'" + columns + "'");
        if (BedReader::join(t) != columns)
            r.fail(r.line(), 1, "expected the columns line '" + columns + "', found '" + BedReader::quote(t) + "'");
        const std::size_t fields = kSpringFields + (state ? 1 : 0);
        for (std::int64_t k = 0; k < springs; ++k) {
            t = r.require("spring line " + std::to_string(k + 1) + " of " + std::to_string(springs));
            if (t.size() != fields)
                r.fail(r.line(), 1, "expected " + std::to_string(fields) + " values (" + columns.substr(8) + "), found " + std::to_string(t.size()));
            if (state) {
                const Token face = t[4];
                t.erase(t.begin() + 4);
                springs_face.push_back(Face(r.integer(face, "spring face (0 tip, 1 outer shaft, 2 inner shaft)", 0, 2)));
            }
            ShearSpring s;
            s.a = BodyRef{BodyKind::disc, r.integer(t[0], "spring disc id", 0, INT64_MAX), Face::tip};
            if (!id_line.count(s.a.index)) r.fail(t[0], "spring of disc " + std::to_string(s.a.index) + ", which is not in the bed");
            const std::int64_t kind = r.integer(t[1], "spring other_kind (0 disc, 1 wall, 2 pile)", 0, 2);
            s.b = BodyRef{BodyKind(kind), r.integer(t[2], "spring other_index", 0, INT64_MAX), Face::tip};
            if (s.b.kind == BodyKind::disc && !id_line.count(s.b.index))
                r.fail(t[2], "spring to disc " + std::to_string(s.b.index) + ", which is not in the bed");
            if (s.b.kind == BodyKind::wall && s.b.index > 3) r.fail(t[2], "spring to wall " + std::to_string(s.b.index) + " (walls are 0 to 3)");
            s.feature = int(r.integer(t[3], "spring feature", 0, INT32_MAX));
            s.shear_N = r.real(t[4], "spring shear_N");
            if (state) s.b.face = springs_face.back();
            bed.springs.push_back(s);
            spring_lines.push_back(r.line());
        }
        t = r.require("'end " + counted + "'");
    }
    if (state) {
        read_state(r, t, bed, version == kVersionState);
        t = r.require("'end " + counted + "'");
        for (std::size_t k = 0; k < bed.springs.size(); ++k)
            if (const ShearSpring& s = bed.springs[k]; s.b.kind == BodyKind::pile && s.b.index >= std::int64_t(bed.piles.size()))
                r.fail(spring_lines[k], 3, "a spring of disc " + std::to_string(s.a.index) + " joins pile " + std::to_string(s.b.index) +
                                        ", and the bed holds " + std::to_string(bed.piles.size()) + " piles");
    }

    // the end line, then nothing
    if (t.empty() || t[0].text != "end" || t.size() != 2)
        r.fail(r.line(), 1, "expected 'end " + counted + "' after " + counted + " disc lines, found '" + BedReader::quote(t) + "'");
    const std::int64_t end_count = r.integer(t[1], "end count", 0, INT64_MAX);
    if (end_count != count) r.fail(t[1], "'end " + std::to_string(end_count) + "' does not match the header's 'discs " + counted + "'");
    while (r.next(t, raw))
        if (!t.empty()) r.fail(r.line(), 1, "unexpected content after 'end': '" + BedReader::quote(t) + "'");
    return bed;
}

} // namespace crushbox
