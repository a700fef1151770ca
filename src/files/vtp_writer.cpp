#include "files/vtp_writer.hpp"
#include "files/atomic_file.hpp"

#include <charconv>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace crushbox {

namespace {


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
} // namespace crushbox
