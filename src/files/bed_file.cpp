#include "files/bed_file.hpp"
#include "files/atomic_file.hpp"

#include <algorithm>
#include <cassert>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <set>
#include <stdexcept>
#include <type_traits>
#include <unordered_map>
#include <vector>

#include "model/constants.hpp"
#include "model/input_error.hpp"
#include "model/pile_geometry.hpp"
#include "model/scenario_choices.hpp"

namespace crushbox {

namespace {

constexpr double wall_penetration_allowed = 0.1;   // of the radius: a settled disc sinks into a wall by a few um

constexpr const char* kMagic = "crushbox-bed";
constexpr int kVersion = 2;              // written when the bed has shear springs (soft); else version 1
constexpr int kVersionNoSprings = 1;
constexpr int kVersionState = 3;         // a run's end state (final.bed)
constexpr const char* kColumns = "columns id x_m y_m radius_m generation vx_m_s vy_m_s omega_rad_s";
constexpr const char* kSpringColumns = "columns disc_id other_kind other_index feature shear_N";
constexpr int kSpringFields = 5;
constexpr const char* kStateSpringColumns = "columns disc_id other_kind other_index feature face shear_N";
constexpr const char* kPileColumns =
    "columns name shape x_m tip_elevation_m width_m wall_thickness_m tip_angle_deg length_m friction "
    "normal_stiffness_N_m shear_stiffness_N_m vertices_m tip_edges inner_edges";
constexpr int kPileFields = 14;
constexpr const char* kKeyPath = "sample.bed";
constexpr int kDiscFields = 8;
// Particles keeps a table indexed by id, so ids (below next_id) are bounded to keep it allocatable
constexpr std::int64_t kMaxNextId = INT32_MAX;
constexpr std::size_t kMinDiscLine = 2 * kDiscFields;  // bytes: 8 one-character fields, 7 spaces, "\n"
constexpr int kDigits = 17;          // "%.17g": every double reads back exactly
constexpr std::size_t kQuoteMax = 40;  // characters of a foreign line quoted in a message

void append_number(std::string& out, double v)
{
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, kDigits);
    assert(r.ec == std::errc());
    out.append(buf, r.ptr);
}

void append_number(std::string& out, std::int64_t v) { out += std::to_string(v); }

// a comma-joined list, "-" when empty
template <class T> std::string joined(const std::vector<T>& values)
{
    std::string out;
    for (const T& v : values) {
        if (!out.empty()) out += ',';
        if constexpr (std::is_same_v<T, double>) append_number(out, v);
        else out += std::to_string(v);
    }
    return out.empty() ? "-" : out;
}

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
    if (bed.end_state) {
        out += "state " + std::to_string(bed.step) + " ";
        append_number(out, bed.time_s);
        out += "\npiles " + std::to_string(bed.piles.size()) + "\n" + kPileColumns + "\n";
        for (const HeldPile& h : bed.piles) out += format_pile(h) + "\n";
    }
    out += "end " + std::to_string(p.size()) + "\n";
    return out;
}

// A name in the destination's folder that no other writer in this process or another uses.
// One token of a line: its text and the 1-based column where it starts.
struct Token {
    std::string_view text;
    int column = 0;
};

// Reads the lines of a bed file in order, turning every problem into an InputError at its line.
class BedReader {
public:
    BedReader(std::string path, std::string text) : path_(std::move(path)), text_(std::move(text)) {}

    [[noreturn]] void fail(int line, int column, const std::string& message) const
    {
        // a bad last line without its line break is most likely a cut-off write
        const std::string cut = "file is truncated (line " + std::to_string(line) + " ends without a line break): ";
        throw InputError(Problem{path_, line, column, kKeyPath, (unterminated_ && line == line_ ? cut : "") + message});
    }
    [[noreturn]] void fail(const Token& t, const std::string& message) const { fail(line_, t.column, message); }

    int line() const { return line_; }
    std::size_t remaining() const { return text_.size() - std::min(pos_, text_.size()); }

    // The next line split into tokens; false at the end of the file.
    bool next(std::vector<Token>& tokens, std::string_view& raw)
    {
        if (pos_ >= text_.size()) {
            unterminated_ = false;
            return false;
        }
        std::size_t end = text_.find('\n', pos_);
        unterminated_ = end == std::string::npos;
        if (unterminated_) end = text_.size();
        raw = std::string_view(text_).substr(pos_, end - pos_);
        if (!raw.empty() && raw.back() == '\r') raw.remove_suffix(1);
        pos_ = end + 1;
        ++line_;
        tokens.clear();
        for (std::size_t i = 0; i < raw.size();) {
            if (raw[i] == ' ' || raw[i] == '\t') {
                ++i;
                continue;
            }
            std::size_t j = i;
            while (j < raw.size() && raw[j] != ' ' && raw[j] != '\t') ++j;
            tokens.push_back(Token{raw.substr(i, j - i), static_cast<int>(i) + 1});
            i = j;
        }
        return true;
    }

    // The next line, which must exist; `what` names what was expected there.
    std::vector<Token> require(const std::string& what)
    {
        std::vector<Token> tokens;
        std::string_view raw;
        if (!next(tokens, raw)) fail(line_, 0, "file is truncated: it ends after line " + std::to_string(line_) + ", where " + what + " was expected");
        return tokens;
    }

    // A `keyword value...` line with exactly `values` values.
    std::vector<Token> keyed(const std::string& keyword, std::size_t values, const std::string& shape)
    {
        std::vector<Token> t = require("'" + shape + "'");
        if (t.empty() || t[0].text != keyword || t.size() != values + 1)
            fail(line_, 1, "expected '" + shape + "', found '" + quote(t) + "'");
        return t;
    }

    double real(const Token& t, const std::string& what) const
    {
        double v = 0;
        const char* b = t.text.data();
        const char* e = b + t.text.size();
        const auto r = std::from_chars(b, e, v);
        if (r.ec != std::errc() || r.ptr != e) fail(t, what + " '" + std::string(t.text) + "' is not a number");
        if (!std::isfinite(v)) fail(t, what + " is " + std::string(t.text) + " (must be finite)");
        return v;
    }

    std::int64_t integer(const Token& t, const std::string& what, std::int64_t min, std::int64_t max) const
    {
        std::int64_t v = 0;
        const char* b = t.text.data();
        const char* e = b + t.text.size();
        const auto r = std::from_chars(b, e, v);
        if (r.ec != std::errc() || r.ptr != e) fail(t, what + " '" + std::string(t.text) + "' is not an integer");
        if (v < min || v > max) fail(t, what + " is " + std::to_string(v) + " (must be in [" + std::to_string(min) + ", " + std::to_string(max) + "])");
        return v;
    }

    // the tokens of a line joined by single spaces
    static std::string join(const std::vector<Token>& t)
    {
        std::string s;
        for (const Token& k : t) s += (s.empty() ? "" : " ") + std::string(k.text);
        return s;
    }
    // the same, cut short for a message
    static std::string quote(const std::vector<Token>& t)
    {
        const std::string s = join(t);
        return s.size() > kQuoteMax ? s.substr(0, kQuoteMax) + "..." : s;
    }

private:
    std::string path_;
    std::string text_;
    std::size_t pos_ = 0;
    int line_ = 0;
    bool unterminated_ = false;  // the current line is the last and has no "\n"
};

std::string num(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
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

// a comma-joined list of numbers ("-": none)
std::vector<double> real_list(const BedReader& r, const Token& t, const std::string& what)
{
    std::vector<double> values;
    if (t.text == "-") return values;
    for (std::size_t from = 0; from <= t.text.size();) {
        const std::size_t comma = std::min(t.text.find(',', from), t.text.size());
        values.push_back(r.real(Token{t.text.substr(from, comma - from), t.column + int(from)}, what));
        from = comma + 1;
    }
    return values;
}

// version 3, after the springs: `state STEP TIME_S`, then the piles; `t` holds the state line
void read_state(BedReader& r, std::vector<Token>& t, Bed& bed)
{
    if (t.size() != 3 || t[0].text != "state")
        r.fail(r.line(), 1, "expected 'state STEP TIME_S' (bed format version 3), found '" + BedReader::quote(t) + "'");
    bed.end_state = true;
    bed.step = r.integer(t[1], "state step", 0, INT64_MAX);
    bed.time_s = r.real(t[2], "state time");
    t = r.keyed("piles", 1, "piles COUNT");
    const std::int64_t count = r.integer(t[1], "pile count", 0, 1000);
    t = r.require("'" + std::string(kPileColumns) + "'");
    if (BedReader::join(t) != kPileColumns)
        r.fail(r.line(), 1, "expected the columns line '" + std::string(kPileColumns) + "', found '" + BedReader::quote(t) + "'");
    std::set<std::string> names;
    for (std::int64_t k = 0; k < count; ++k) {
        t = r.require("pile line " + std::to_string(k + 1) + " of " + std::to_string(count));
        if (t.size() != kPileFields)
            r.fail(r.line(), 1, "expected " + std::to_string(kPileFields) + " values (" + std::string(kPileColumns).substr(8) +
                                    "), found " + std::to_string(t.size()));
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
    }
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
    std::vector<Face> springs_face;   // version 3
    std::vector<int> spring_lines;

    // magic word and version
    const std::string first_line = std::string(kMagic) + " " + std::to_string(kVersion);
    if (!r.next(t, raw) || t.empty()) r.fail(1, 1, "not a crushbox bed file (empty first line; expected '" + first_line + "')");
    if (t[0].text != kMagic)
        r.fail(1, 1, "not a crushbox bed file (first line '" + BedReader::quote(t) + "'; expected '" + first_line + "')");
    if (t.size() != 2) r.fail(1, 1, std::string("expected '") + kMagic + " VERSION' on the first line, found '" + BedReader::quote(t) + "'");
    const std::int64_t version = r.integer(t[1], "bed format version", 0, INT64_MAX);
    if (version != kVersion && version != kVersionNoSprings && version != kVersionState)
        r.fail(t[1], "bed format version " + std::to_string(version) + " is not supported (this crushbox reads versions " +
                         std::to_string(kVersionNoSprings) + " to " + std::to_string(kVersionState) + ")");
    const bool state = version == kVersionState;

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
        // a run's end state (version 3) holds what the run's health check allowed: a centre pressed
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
        read_state(r, t, bed);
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
