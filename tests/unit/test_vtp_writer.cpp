#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "files/pvd_file.hpp"
#include "files/vtp_writer.hpp"
#include "test_support.hpp"

using namespace crushbox;
namespace fs = std::filesystem;

using test_support::TempDir;
using test_support::slurp;

namespace {



// Well-formed enough for any XML parser: every element closed in order, attributes quoted,
// one root element. Returns "" or what is wrong.
std::string xml_problem(const std::string& xml, std::string& root)
{
    std::vector<std::string> open;
    int roots = 0;
    for (std::size_t at = 0; (at = xml.find('<', at)) != std::string::npos;) {
        if (xml.compare(at, 4, "<!--") == 0) { at = xml.find("-->", at) + 3; continue; }
        if (xml.compare(at, 2, "<?") == 0) { at = xml.find("?>", at) + 2; continue; }
        const std::size_t end = xml.find('>', at);
        if (end == std::string::npos) return "unterminated tag";
        std::string tag = xml.substr(at + 1, end - at - 1);
        at = end + 1;
        if (tag.find('<') != std::string::npos) return "'<' inside a tag";
        std::size_t quotes = 0;
        for (char c : tag) quotes += c == '"';
        if (quotes % 2) return "unbalanced quotes in <" + tag + ">";
        if (tag[0] == '/') {
            if (open.empty() || open.back() != tag.substr(1)) return "</" + tag.substr(1) + "> closes nothing open";
            open.pop_back();
            continue;
        }
        const bool self_closing = tag.back() == '/';
        const std::string name = tag.substr(0, tag.find_first_of(" /"));
        if (open.empty()) ++roots, root = tag;
        if (!self_closing) open.push_back(name);
    }
    if (!open.empty()) return "<" + open.back() + "> not closed";
    if (roots != 1) return std::to_string(roots) + " root elements";
    return "";
}

Frame sample_frame()
{
    Frame f;
    f.index = 12;
    f.depth_m = 0.123456789012345;
    f.pile = "second pile";
    f.time_s = 3.0000000000000004;
    f.container_width = 0.4;
    f.container_height = 0.8;
    f.pile_axes = {0.2, 0.29};
    f.discs = {
        {1, 0.1, 0.2, 0.003, 0, 0.25, -1e-7, 1234.5},
        {2, 0.1 + 1.0 / 3.0, 0.2061, 0.0015, 1, -2.5e-3, 1e-300, 0},
        {9007199254740993, 0.39, 0.79, 5e-4, 4, 0, 0, 9.42e3},   // an id beyond 2^53: integers, not doubles
        {7, 0.2, 0.15, 0.001, 2, 1, 2, 3},
    };
    f.contacts = {
        {{0.1, 0.2}, {0.1 + 1.0 / 3.0, 0.2061}, 1.2131e4},
        {{0.2, 0.15}, {0.2, 0.149}, 0.5},
    };
    f.lines = {
        {"container", {{0, 0.8}, {0, 0}, {0.4, 0}, {0.4, 0.8}}},
        {"second pile", {{0.275, 0.15}, {0.305, 0.15}, {0.305, 0.75}, {0.275, 0.75}, {0.275, 0.15}}},
        {"open pile", {{0.1, 0.1}, {0.101, 0.1}, {0.101, 0.7}, {0.1, 0.7}, {0.1, 0.1}}},
        {"open pile", {{0.131, 0.1}, {0.132, 0.1}, {0.132, 0.7}, {0.131, 0.7}, {0.131, 0.1}}},
    };
    return f;
}

// the print precision of write_vtp is exact; allow a last-digit difference anyway
void check_close(double a, double b) { CHECK(std::abs(a - b) <= 1e-14 * std::max(std::abs(a), std::abs(b))); }

void check_same(const Frame& a, const Frame& b)
{
    CHECK(a.index == b.index);
    check_close(a.depth_m, b.depth_m);
    CHECK(a.pile == b.pile);
    check_close(a.time_s, b.time_s);
    check_close(a.container_width, b.container_width);
    check_close(a.container_height, b.container_height);
    REQUIRE(a.pile_axes.size() == b.pile_axes.size());
    for (std::size_t i = 0; i < a.pile_axes.size(); ++i) check_close(a.pile_axes[i], b.pile_axes[i]);
    REQUIRE(a.discs.size() == b.discs.size());
    for (std::size_t i = 0; i < a.discs.size(); ++i) {
        const FrameDisc &p = a.discs[i], &q = b.discs[i];
        CHECK(p.id == q.id);
        CHECK(p.generation == q.generation);
        check_close(p.x, q.x), check_close(p.y, q.y), check_close(p.radius, q.radius);
        check_close(p.vx, q.vx), check_close(p.vy, q.vy), check_close(p.max_force_N, q.max_force_N);
    }
    REQUIRE(a.contacts.size() == b.contacts.size());
    for (std::size_t i = 0; i < a.contacts.size(); ++i) {
        const FrameContact &p = a.contacts[i], &q = b.contacts[i];
        check_close(p.a.x(), q.a.x()), check_close(p.a.y(), q.a.y());
        check_close(p.b.x(), q.b.x()), check_close(p.b.y(), q.b.y());
        check_close(p.normal_N, q.normal_N);
    }
    REQUIRE(a.lines.size() == b.lines.size());
    for (std::size_t i = 0; i < a.lines.size(); ++i) {
        CHECK(a.lines[i].name == b.lines[i].name);
        REQUIRE(a.lines[i].points.size() == b.lines[i].points.size());
        for (std::size_t k = 0; k < a.lines[i].points.size(); ++k) {
            check_close(a.lines[i].points[k].x(), b.lines[i].points[k].x());
            check_close(a.lines[i].points[k].y(), b.lines[i].points[k].y());
        }
    }
}

} // namespace

TEST_CASE("vtp: a frame with discs, contacts, walls and piles reads back as written")
{
    TempDir dir;
    const Frame f = sample_frame();
    write_vtp(dir.file("0012.vtp"), f);
    check_same(read_vtp(dir.file("0012.vtp")), f);
    CHECK_FALSE(fs::exists(dir.file("0012.vtp.tmp")));   // written beside, then renamed
}

TEST_CASE("vtp: the file is well-formed VTK PolyData with the named arrays")
{
    TempDir dir;
    write_vtp(dir.file("f.vtp"), sample_frame());
    const std::string xml = slurp(dir.file("f.vtp"));
    std::string root;
    CHECK(xml_problem(xml, root) == "");
    CHECK(root.find("VTKFile type=\"PolyData\"") == 0);
    CHECK(xml.rfind("<?xml", 0) == 0);
    // 4 discs + 4 + 5 + 5 + 5 polyline points + 2 x 2 contact ends; 4 vertex cells, 4 + 2 line cells
    CHECK(xml.find("NumberOfPoints=\"27\" NumberOfVerts=\"4\" NumberOfLines=\"6\"") != std::string::npos);
    for (const char* name : {"radius", "generation", "velocity", "max_force_N", "id", "normal_N", "kind", "TimeValue",
                             "line_names", "pile_axes", "Points", "connectivity", "offsets"})
        CHECK_MESSAGE(xml.find("Name=\"" + std::string(name) + "\"") != std::string::npos, name);
    CHECK(xml.find("Name=\"velocity\" NumberOfComponents=\"3\"") != std::string::npos);
}

TEST_CASE("vtp: an empty frame (no discs, no lines) reads back")
{
    TempDir dir;
    Frame f;
    f.index = 0;
    write_vtp(dir.file("0000.vtp"), f);
    const Frame back = read_vtp(dir.file("0000.vtp"));
    check_same(back, f);
    CHECK(back.pile.empty());
}

TEST_CASE("vtp: rewriting a frame replaces it")
{
    TempDir dir;
    Frame f = sample_frame();
    write_vtp(dir.file("f.vtp"), f);
    f.discs.resize(1);
    f.contacts.clear();
    write_vtp(dir.file("f.vtp"), f);
    check_same(read_vtp(dir.file("f.vtp")), f);
}

TEST_CASE("vtp: a file that is not a crushbox frame is refused with its name")
{
    TempDir dir;
    {
        std::ofstream(dir.file("bad.vtp")) << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\"><PolyData>"
                                              "<Piece NumberOfPoints=\"0\"></Piece></PolyData></VTKFile>\n";
    }
    CHECK_THROWS_WITH_AS(read_vtp(dir.file("bad.vtp")), doctest::Contains("bad.vtp"), std::runtime_error);
    {
        std::ofstream(dir.file("cut.vtp")) << "<VTKFile><PolyData>";
    }
    CHECK_THROWS_AS(read_vtp(dir.file("cut.vtp")), std::runtime_error);
    CHECK_THROWS_WITH_AS(read_vtp(dir.file("missing.vtp")), doctest::Contains("missing.vtp"), std::runtime_error);
}

TEST_CASE("frames.pvd: a frame saved again after a resume replaces those from its index on")
{
    // frames/frames.pvd names its frames from frames/, the run's frames.pvd from the run's folder
    for (const std::string folder : {"", "frames/"}) {
        CAPTURE(folder);
        const test_support::TempDir dir;
        const std::string path = dir.file("frames.pvd");
        crushbox::add_to_pvd(path, 0, 0.5, folder);
        crushbox::add_to_pvd(path, 1, 0.75, folder);
        crushbox::add_to_pvd(path, 2, 1.0, folder);
        crushbox::add_to_pvd(path, 1, 0.7, folder);   // the run resumed from a checkpoint before frame 1
        const std::vector<crushbox::PvdEntry> e = crushbox::read_pvd(path);
        REQUIRE(e.size() == 2);
        CHECK(e[0].index == 0);
        CHECK(e[0].time_s == 0.5);
        CHECK(e[1].index == 1);
        CHECK(e[1].time_s == 0.7);
        std::ifstream in(path);
        const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        CHECK(text.find("file=\"" + folder + "0001.vtp\"") != std::string::npos);
        CHECK(text.find("file=\"" + folder + "0002.vtp\"") == std::string::npos);
    }
}
