#include "vtp_writer.hpp"
#include "atomic_file.hpp"

#include <charconv>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>


namespace crushbox {

namespace {

// CellData "kind" (header comment)
constexpr int kind_disc = 0;
constexpr int kind_polyline = 1;
constexpr int kind_contact = 2;

// values per text line inside a DataArray (readability only)
constexpr std::size_t values_per_line = 9;

// ---- writing ----

// shortest text that reads back to the same double (as format_number, ten times faster)
std::string text_of(double v)
{
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
    return std::string(buffer, result.ptr);
}
std::string text_of(long long v) { return std::to_string(v); }

// one ASCII <DataArray>; `tuples` >= 0 adds NumberOfTuples (FieldData needs it)
template <class T>
void data_array(std::ostream& out, const char* type, const char* name, int components,
                const std::vector<T>& values, long tuples = -1)
{
    out << "        <DataArray type=\"" << type << "\" Name=\"" << name << "\" NumberOfComponents=\""
        << components << "\"";
    if (tuples >= 0) out << " NumberOfTuples=\"" << tuples << "\"";
    out << " format=\"ascii\">\n";
    for (std::size_t i = 0; i < values.size(); ++i) {
        out << (i % values_per_line == 0 ? "          " : " ") << text_of(values[i]);
        if (i % values_per_line == values_per_line - 1 || i + 1 == values.size()) out << "\n";
    }
    out << "        </DataArray>\n";
}

// VTK's ASCII String array: each character as a (signed) number, each string ended by 0
void string_array(std::ostream& out, const char* name, const std::vector<std::string>& strings)
{
    std::vector<long long> codes;
    for (const std::string& s : strings) {
        for (char c : s) codes.push_back(static_cast<signed char>(c));
        codes.push_back(0);
    }
    out << "        <DataArray type=\"String\" Name=\"" << name << "\" NumberOfTuples=\"" << strings.size()
        << "\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < codes.size(); ++i) {
        out << (i % values_per_line == 0 ? "          " : " ") << codes[i];
        if (i % values_per_line == values_per_line - 1 || i + 1 == codes.size()) out << "\n";
    }
    out << "        </DataArray>\n";
}

// the point and cell arrays of the whole piece, gathered in the order of the header comment
struct Piece {
    std::vector<double> points;                 // x y z per point, m
    std::vector<double> radius, velocity, max_force;
    std::vector<long long> generation, id;
    std::vector<long long> vert_connectivity, vert_offsets;
    std::vector<long long> line_connectivity, line_offsets;
    std::vector<long long> kind;
    std::vector<double> normal_N;

    long long add_point(double x, double y, double r, long long gen, double vx, double vy, double force,
                        long long disc_id)
    {
        points.insert(points.end(), {x, y, 0.0});
        radius.push_back(r);
        generation.push_back(gen);
        velocity.insert(velocity.end(), {vx, vy, 0.0});
        max_force.push_back(force);
        id.push_back(disc_id);
        return static_cast<long long>(radius.size()) - 1;
    }
    long long add_plain_point(const Eigen::Vector2d& p) { return add_point(p.x(), p.y(), 0, -1, 0, 0, 0, -1); }
    void add_line(const std::vector<long long>& point_indices, int cell_kind, double force)
    {
        line_connectivity.insert(line_connectivity.end(), point_indices.begin(), point_indices.end());
        line_offsets.push_back(static_cast<long long>(line_connectivity.size()));
        kind.push_back(cell_kind);
        normal_N.push_back(force);
    }
};

Piece gather(const Frame& frame)
{
    Piece p;
    for (const FrameDisc& d : frame.discs) {
        const long long i = p.add_point(d.x, d.y, d.radius, d.generation, d.vx, d.vy, d.max_force_N, d.id);
        p.vert_connectivity.push_back(i);
        p.vert_offsets.push_back(i + 1);
        p.kind.push_back(kind_disc);
        p.normal_N.push_back(0);
    }
    for (const FramePolyline& line : frame.lines) {
        std::vector<long long> indices;
        for (const Eigen::Vector2d& q : line.points) indices.push_back(p.add_plain_point(q));
        p.add_line(indices, kind_polyline, 0);
    }
    for (const FrameContact& c : frame.contacts)
        p.add_line({p.add_plain_point(c.a), p.add_plain_point(c.b)}, kind_contact, c.normal_N);
    return p;
}

// ---- reading: a small XML walk that collects every <DataArray> by its parent element ----

struct XmlArray {
    std::map<std::string, std::string> attributes;
    std::string text;
};

// sections["PointData"]["radius"], sections["Points"][""] (the array's Name, "" when none), ...
using Sections = std::map<std::string, std::map<std::string, XmlArray>>;

[[noreturn]] void fail(const std::string& path, const std::string& what)
{
    throw std::runtime_error(path + ": " + what + " (not a frame written by crushbox)");
}

Sections parse_xml(const std::string& path, const std::string& xml)
{
    Sections sections;
    std::vector<std::string> open;
    std::size_t at = 0;
    auto skip_past = [&](const char* end) {
        const std::size_t e = xml.find(end, at);
        if (e == std::string::npos) fail(path, "unterminated XML markup");
        at = e + std::string(end).size();
    };
    while ((at = xml.find('<', at)) != std::string::npos) {
        if (xml.compare(at, 2, "<?") == 0) { skip_past("?>"); continue; }
        if (xml.compare(at, 4, "<!--") == 0) { skip_past("-->"); continue; }
        const std::size_t close = xml.find('>', at);
        if (close == std::string::npos) fail(path, "unterminated XML tag");
        std::string tag = xml.substr(at + 1, close - at - 1);
        at = close + 1;
        if (!tag.empty() && tag[0] == '/') {
            const std::string name = tag.substr(1, tag.find_first_of(" \t\r\n", 1) - 1);
            if (open.empty() || open.back() != name) fail(path, "XML element </" + name + "> does not match");
            open.pop_back();
            continue;
        }
        const bool self_closing = !tag.empty() && tag.back() == '/';
        if (self_closing) tag.pop_back();
        std::istringstream s(tag);
        std::string name;
        s >> name;
        XmlArray element;
        // attributes: key="value"
        std::size_t a = name.size();
        while ((a = tag.find('=', a)) != std::string::npos) {
            const std::size_t key_start = tag.find_last_of(" \t\r\n", a) + 1;
            const std::size_t q1 = tag.find('"', a);
            const std::size_t q2 = q1 == std::string::npos ? q1 : tag.find('"', q1 + 1);
            if (q2 == std::string::npos) fail(path, "unquoted XML attribute in <" + name + ">");
            element.attributes[tag.substr(key_start, a - key_start)] = tag.substr(q1 + 1, q2 - q1 - 1);
            a = q2 + 1;
        }
        if (name == "DataArray") {
            const std::size_t end = xml.find('<', at);
            element.text = xml.substr(at, end == std::string::npos ? std::string::npos : end - at);
            const std::string section = open.empty() ? "" : open.back();
            sections[section][element.attributes["Name"]] = element;
        }
        if (!self_closing) open.push_back(name);
    }
    if (!open.empty()) fail(path, "XML element <" + open.back() + "> is not closed");
    return sections;
}

class Arrays {
public:
    Arrays(std::string path, Sections sections) : path_(std::move(path)), sections_(std::move(sections)) {}

    const XmlArray& find(const std::string& section, const std::string& name) const
    {
        const auto s = sections_.find(section);
        if (s != sections_.end()) {
            const auto a = s->second.find(name);
            if (a != s->second.end()) return a->second;
        }
        fail(path_, "no " + section + " array '" + name + "'");
    }
    // the numbers of an array; count >= 0 checks how many there are
    std::vector<double> doubles(const std::string& section, const std::string& name, long count = -1) const
    {
        std::vector<double> v;
        const std::string& text = find(section, name).text;
        const char* p = text.c_str();
        for (char* end = nullptr;; p = end) {
            const double x = std::strtod(p, &end);
            if (end == p) break;
            v.push_back(x);
        }
        check(v.size(), *p, section, name, count);
        return v;
    }
    std::vector<long long> integers(const std::string& section, const std::string& name, long count = -1) const
    {
        std::vector<long long> v;
        const std::string& text = find(section, name).text;
        const char* p = text.c_str();
        for (char* end = nullptr;; p = end) {
            const long long x = std::strtoll(p, &end, 10);
            if (end == p) break;
            v.push_back(x);
        }
        check(v.size(), *p, section, name, count);
        return v;
    }
    std::vector<std::string> strings(const std::string& section, const std::string& name, long count) const
    {
        const std::vector<long long> codes = integers(section, name);
        if (!codes.empty() && codes.back() != 0) fail(path_, section + " array '" + name + "' does not end a string");
        std::vector<std::string> v(1);
        for (long long code : codes) {
            if (code == 0) v.emplace_back();
            else v.back() += static_cast<char>(code);
        }
        v.pop_back();
        if (static_cast<long>(v.size()) != count)
            fail(path_, section + " array '" + name + "' has " + std::to_string(v.size()) + " strings, expected " +
                            std::to_string(count));
        return v;
    }

private:
    void check(std::size_t size, char stop, const std::string& section, const std::string& name, long count) const
    {
        if (stop != '\0' && stop != ' ' && stop != '\n' && stop != '\t' && stop != '\r')
            fail(path_, section + " array '" + name + "' holds something that is not a number");
        if (count >= 0 && static_cast<long>(size) != count)
            fail(path_, section + " array '" + name + "' has " + std::to_string(size) + " values, expected " +
                            std::to_string(count));
    }
    std::string path_;
    Sections sections_;
};

Eigen::Vector2d point_at(const std::vector<double>& xyz, long long i, const std::string& path)
{
    if (i < 0 || 3 * static_cast<std::size_t>(i) + 2 >= xyz.size()) fail(path, "a cell names a point that is not there");
    return {xyz[3 * i], xyz[3 * i + 1]};
}

} // namespace

void write_vtp(const std::string& path, const Frame& frame)
{
    const Piece p = gather(frame);
    const long n_points = static_cast<long>(p.radius.size());
    const long n_verts = static_cast<long>(p.vert_offsets.size());
    const long n_lines = static_cast<long>(p.line_offsets.size());

    std::vector<std::string> line_names;
    for (const FramePolyline& line : frame.lines) line_names.push_back(line.name);

    std::ostringstream out;
    out << "<?xml version=\"1.0\"?>\n"
        << "<!-- crushbox frame " << frame.index << ": discs as vertices, walls, piles and contacts as lines -->\n"
        << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
        << "  <PolyData>\n"
        << "    <FieldData>\n";
    data_array(out, "Float64", "TimeValue", 1, std::vector<double>{frame.time_s}, 1);
    data_array(out, "Int32", "frame_index", 1, std::vector<long long>{frame.index}, 1);
    data_array(out, "Float64", "depth_m", 1, std::vector<double>{frame.depth_m}, 1);
    string_array(out, "pile", {frame.pile});
    data_array(out, "Float64", "container_size", 2,
               std::vector<double>{frame.container_width, frame.container_height}, 1);
    data_array(out, "Float64", "pile_axes", 1, frame.pile_axes, static_cast<long>(frame.pile_axes.size()));
    string_array(out, "line_names", line_names);
    out << "    </FieldData>\n"
        << "    <Piece NumberOfPoints=\"" << n_points << "\" NumberOfVerts=\"" << n_verts << "\" NumberOfLines=\""
        << n_lines << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
        << "      <PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
    data_array(out, "Float64", "radius", 1, p.radius);
    data_array(out, "Int32", "generation", 1, p.generation);
    data_array(out, "Float64", "velocity", 3, p.velocity);
    data_array(out, "Float64", "max_force_N", 1, p.max_force);
    data_array(out, "Int64", "id", 1, p.id);
    out << "      </PointData>\n"
        << "      <CellData Scalars=\"normal_N\">\n";
    data_array(out, "Int32", "kind", 1, p.kind);
    data_array(out, "Float64", "normal_N", 1, p.normal_N);
    out << "      </CellData>\n"
        << "      <Points>\n";
    data_array(out, "Float64", "Points", 3, p.points);
    out << "      </Points>\n"
        << "      <Verts>\n";
    data_array(out, "Int64", "connectivity", 1, p.vert_connectivity);
    data_array(out, "Int64", "offsets", 1, p.vert_offsets);
    out << "      </Verts>\n"
        << "      <Lines>\n";
    data_array(out, "Int64", "connectivity", 1, p.line_connectivity);
    data_array(out, "Int64", "offsets", 1, p.line_offsets);
    out << "      </Lines>\n"
        << "    </Piece>\n"
        << "  </PolyData>\n"
        << "</VTKFile>\n";

    write_file_atomically(path, out.str());
}

Frame read_vtp(const std::string& path)
{
    std::ifstream file(path, std::ios::binary);
    if (!file) throw std::runtime_error("cannot read " + path);
    std::ostringstream text;
    text << file.rdbuf();
    const Arrays arrays(path, parse_xml(path, text.str()));

    Frame frame;
    frame.time_s = arrays.doubles("FieldData", "TimeValue", 1)[0];
    frame.index = static_cast<int>(arrays.integers("FieldData", "frame_index", 1)[0]);
    frame.depth_m = arrays.doubles("FieldData", "depth_m", 1)[0];
    frame.pile = arrays.strings("FieldData", "pile", 1)[0];
    const std::vector<double> size = arrays.doubles("FieldData", "container_size", 2);
    frame.container_width = size[0];
    frame.container_height = size[1];
    frame.pile_axes = arrays.doubles("FieldData", "pile_axes");

    // points and their arrays
    const std::vector<double> xyz = arrays.doubles("Points", "Points");
    if (xyz.size() % 3 != 0) fail(path, "Points does not hold 3 coordinates per point");
    const long n_points = static_cast<long>(xyz.size() / 3);
    const std::vector<double> radius = arrays.doubles("PointData", "radius", n_points);
    const std::vector<long long> generation = arrays.integers("PointData", "generation", n_points);
    const std::vector<double> velocity = arrays.doubles("PointData", "velocity", 3 * n_points);
    const std::vector<double> max_force = arrays.doubles("PointData", "max_force_N", n_points);
    const std::vector<long long> id = arrays.integers("PointData", "id", n_points);

    // cells: verts, then lines
    const std::vector<long long> verts = arrays.integers("Verts", "connectivity");
    const std::vector<long long> vert_offsets = arrays.integers("Verts", "offsets");
    const std::vector<long long> lines = arrays.integers("Lines", "connectivity");
    const std::vector<long long> line_offsets = arrays.integers("Lines", "offsets");
    const long n_cells = static_cast<long>(vert_offsets.size() + line_offsets.size());
    const std::vector<long long> kind = arrays.integers("CellData", "kind", n_cells);
    const std::vector<double> normal_N = arrays.doubles("CellData", "normal_N", n_cells);

    long long begin = 0;
    for (std::size_t c = 0; c < vert_offsets.size(); begin = vert_offsets[c++]) {
        if (vert_offsets[c] != begin + 1 || begin < 0 || begin >= static_cast<long long>(verts.size()))
            fail(path, "a vertex cell does not hold exactly one point");
        const long long i = verts[begin];
        point_at(xyz, i, path);
        FrameDisc d;
        d.id = id[i];
        d.x = xyz[3 * i];
        d.y = xyz[3 * i + 1];
        d.radius = radius[i];
        d.generation = static_cast<int>(generation[i]);
        d.vx = velocity[3 * i];
        d.vy = velocity[3 * i + 1];
        d.max_force_N = max_force[i];
        frame.discs.push_back(d);
    }

    long n_polylines = 0;
    for (std::size_t c = 0; c < line_offsets.size(); ++c)
        if (kind[vert_offsets.size() + c] == kind_polyline) ++n_polylines;
    const std::vector<std::string> names = arrays.strings("FieldData", "line_names", n_polylines);

    begin = 0;
    for (std::size_t c = 0; c < line_offsets.size(); begin = line_offsets[c++]) {
        const long long end = line_offsets[c];
        if (end < begin || end > static_cast<long long>(lines.size())) fail(path, "line offsets out of order");
        const std::size_t cell = vert_offsets.size() + c;
        if (kind[cell] == kind_polyline) {
            FramePolyline line;
            line.name = names[frame.lines.size()];
            for (long long k = begin; k < end; ++k) line.points.push_back(point_at(xyz, lines[k], path));
            frame.lines.push_back(line);
        } else if (kind[cell] == kind_contact) {
            if (end - begin != 2) fail(path, "a contact cell does not join exactly two points");
            FrameContact contact;
            contact.a = point_at(xyz, lines[begin], path);
            contact.b = point_at(xyz, lines[begin + 1], path);
            contact.normal_N = normal_N[cell];
            frame.contacts.push_back(contact);
        } else {
            fail(path, "a line cell of kind " + std::to_string(kind[cell]) + " (0 disc, 1 polyline, 2 contact)");
        }
    }
    return frame;
}

} // namespace crushbox
