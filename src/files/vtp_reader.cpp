// Reading back the frames that write_vtp wrote (our own layout only), for `crushbox render DIR`.
#include <charconv>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "files/vtp_writer.hpp"

namespace crushbox {

namespace {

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
