#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "files/bed_file.hpp"
#include "model/input_error.hpp"
#include "model/sample_generation.hpp"
#include "test_support.hpp"

using namespace crushbox;
namespace fs = std::filesystem;

using test_support::TempDir;
using test_support::slurp;

namespace {



void spit(const std::string& path, const std::string& text)
{
    std::ofstream out(path, std::ios::binary);
    out << text;
}

// A bed with every kind of value: generated discs, then velocities, fragments and awkward numbers.
Bed sample_bed()
{
    GenerateSpec spec;
    spec.count = 300;
    spec.radius_spread = 0.2;
    Bed bed;
    bed.width = 0.40;
    bed.height = 0.80;
    const Particles g = generate_sample(spec, bed.width, bed.height, 5).discs;
    for (std::size_t i = 0; i < g.size(); ++i) {
        Disc d = g.get(i);
        d.vx = 1.0e-3 * std::sin(static_cast<double>(i));
        d.vy = -0.1 / (1.0 + i);
        d.omega = (i % 3 == 0) ? -0.0 : 1.0e-300 * i;
        d.generation = static_cast<int>(i % 4);
        if (i == 7) d.id = 100000;  // ids need not be dense
        bed.discs.add(d);
    }
    bed.discs.next_id = 100100;
    return bed;
}

// The InputError read_bed throws for `path`, or a failed check when it throws nothing.
Problem read_problem(const std::string& path)
{
    try {
        read_bed(path);
    } catch (const InputError& e) {
        REQUIRE(e.problems().size() == 1);
        return e.problems()[0];
    }
    FAIL("read_bed did not throw for " << path);
    return {};
}

std::string replace_line(const std::string& text, int line, const std::string& with)
{
    std::istringstream in(text);
    std::string out, l;
    for (int n = 1; std::getline(in, l); ++n) out += (n == line ? with : l) + "\n";
    return out;
}

} // namespace

TEST_CASE("bed file: write -> read -> write is byte-identical, and the values read are the values written")
{
    TempDir dir;
    const Bed bed = sample_bed();
    write_bed(dir.file("a.bed"), bed);
    const Bed back = read_bed(dir.file("a.bed"));
    write_bed(dir.file("b.bed"), back);
    CHECK(slurp(dir.file("a.bed")) == slurp(dir.file("b.bed")));

    CHECK(back.width == bed.width);
    CHECK(back.height == bed.height);
    CHECK(back.discs.next_id == bed.discs.next_id);
    CHECK(back.discs.ids() == bed.discs.ids());
    CHECK(back.discs.x == bed.discs.x);
    CHECK(back.discs.y == bed.discs.y);
    CHECK(back.discs.radius == bed.discs.radius);
    CHECK(back.discs.vx == bed.discs.vx);
    CHECK(back.discs.vy == bed.discs.vy);
    CHECK(back.discs.omega == bed.discs.omega);
    CHECK(back.discs.generation == bed.discs.generation);
    CHECK(std::signbit(back.discs.omega[0]));  // -0 stays -0

    // the documented layout, and no temporary file left beside it
    const std::string text = slurp(dir.file("a.bed"));
    CHECK(text.rfind("crushbox-bed 1\ncontainer 0.40000000000000002 0.80000000000000004\nnext_id 100100\ndiscs 300\n"
                     "columns id x_m y_m radius_m generation vx_m_s vy_m_s omega_rad_s\n0 ", 0) == 0);
    CHECK(text.size() > 10);
    CHECK(text.substr(text.size() - 8) == "end 300\n");
    CHECK(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator()) == 2);
}

TEST_CASE("bed file: an empty sample round-trips")
{
    TempDir dir;
    Bed bed;
    bed.width = 1;
    bed.height = 2;
    write_bed(dir.file("empty.bed"), bed);
    const Bed back = read_bed(dir.file("empty.bed"));
    CHECK(back.discs.size() == 0);
    CHECK(back.width == 1);
}

TEST_CASE("bed file: writing over an existing file replaces it, and an unwritable path throws")
{
    TempDir dir;
    spit(dir.file("a.bed"), "old");
    write_bed(dir.file("a.bed"), sample_bed());
    CHECK(read_bed(dir.file("a.bed")).discs.size() == 300);
    CHECK_THROWS_AS(write_bed(dir.file("no/such/folder/a.bed"), sample_bed()), std::runtime_error);
}

TEST_CASE("bed file: a missing, foreign or empty file is an input error")
{
    TempDir dir;
    Problem p = read_problem(dir.file("missing.bed"));
    CHECK(p.message.find("not found") != std::string::npos);
    CHECK(p.key_path == "sample.bed");
    CHECK(p.file == dir.file("missing.bed"));

    spit(dir.file("foreign.bed"), "x,y,r\n0.1,0.1,0.003\n");
    CHECK(read_problem(dir.file("foreign.bed")).message.find("not a crushbox bed file") != std::string::npos);
    spit(dir.file("empty.bed"), "");
    CHECK(read_problem(dir.file("empty.bed")).message.find("not a crushbox bed file") != std::string::npos);
    CHECK(read_problem(dir.path.string()).message.find("folder") != std::string::npos);
}

TEST_CASE("bed file: a truncated file is an input error")
{
    TempDir dir;
    write_bed(dir.file("a.bed"), sample_bed());
    const std::string text = slurp(dir.file("a.bed"));

    // cut in the middle of a disc line
    spit(dir.file("half.bed"), text.substr(0, text.size() / 2));
    Problem p = read_problem(dir.file("half.bed"));
    CHECK(p.message.find("truncated") != std::string::npos);
    CHECK(p.line > 5);

    // only the end line lost
    spit(dir.file("noend.bed"), text.substr(0, text.size() - std::string("end 300\n").size()));
    p = read_problem(dir.file("noend.bed"));
    CHECK(p.message.find("truncated") != std::string::npos);
    CHECK(p.message.find("'end 300'") != std::string::npos);

    // the end line cut short
    spit(dir.file("end30.bed"), text.substr(0, text.size() - 2));
    p = read_problem(dir.file("end30.bed"));
    CHECK(p.message.find("truncated") != std::string::npos);
    CHECK(p.message.find("'end 30' does not match the header's 'discs 300'") != std::string::npos);

    // every cut, at any byte, is caught
    for (std::size_t n = text.size() - 120; n < text.size() - 1; ++n) {
        spit(dir.file("cut.bed"), text.substr(0, n));
        CHECK(read_problem(dir.file("cut.bed")).message.find("truncated") != std::string::npos);
    }

    // disc lines lost but the end line kept
    spit(dir.file("short.bed"), replace_line(text, 6 + 299, "end 300"));
    p = read_problem(dir.file("short.bed"));
    CHECK(p.message.find("truncated: 'end' after 299 disc lines") != std::string::npos);
}

TEST_CASE("bed file: another format version is refused, naming both versions")
{
    TempDir dir;
    write_bed(dir.file("a.bed"), sample_bed());
    spit(dir.file("v5.bed"), replace_line(slurp(dir.file("a.bed")), 1, "crushbox-bed 5"));
    const Problem p = read_problem(dir.file("v5.bed"));
    CHECK(p.message.find("version 5 is not supported (this crushbox reads versions 1 to 4)") != std::string::npos);
    CHECK(p.line == 1);
}

TEST_CASE("bed file: a soft bed's shear springs round-trip in version 2, and a bed without springs stays version 1")
{
    TempDir dir;
    Bed bed = sample_bed();
    write_bed(dir.file("plain.bed"), bed);
    CHECK(slurp(dir.file("plain.bed")).rfind("crushbox-bed 1\n", 0) == 0);

    const std::int64_t a = bed.discs.id_of(0), b = bed.discs.id_of(1);
    ShearSpring to_disc{BodyRef{BodyKind::disc, a, Face::tip}, BodyRef{BodyKind::disc, b, Face::tip}, 0, -12.5};
    ShearSpring to_floor{BodyRef{BodyKind::disc, b, Face::tip}, BodyRef{BodyKind::wall, 0, Face::tip}, 0, 1.0 / 3};
    ShearSpring to_pile{BodyRef{BodyKind::disc, a, Face::tip}, BodyRef{BodyKind::pile, 1, Face::tip}, 7, 2e-300};
    bed.springs = {to_disc, to_floor, to_pile};
    write_bed(dir.file("soft.bed"), bed);
    const std::string text = slurp(dir.file("soft.bed"));
    CHECK(text.rfind("crushbox-bed 2\n", 0) == 0);
    const Bed back = read_bed(dir.file("soft.bed"));
    REQUIRE(back.springs.size() == 3);
    for (std::size_t i = 0; i < 3; ++i) {
        CHECK(back.springs[i].a.index == bed.springs[i].a.index);
        CHECK(back.springs[i].b.kind == bed.springs[i].b.kind);
        CHECK(back.springs[i].b.index == bed.springs[i].b.index);
        CHECK(back.springs[i].feature == bed.springs[i].feature);
        CHECK(back.springs[i].shear_N == bed.springs[i].shear_N);   // exact: 17 digits
    }
    // write -> read -> write gives the same bytes
    write_bed(dir.file("again.bed"), back);
    CHECK(slurp(dir.file("again.bed")) == text);

    // a spring naming a disc the bed does not hold is refused at its line
    const std::string bad = replace_line(text, int(8 + bed.discs.size()), "999999 1 0 0 1.5");
    spit(dir.file("bad.bed"), bad);
    const Problem p = read_problem(dir.file("bad.bed"));
    CHECK(p.message.find("spring of disc 999999") != std::string::npos);
    CHECK(p.line == int(8 + bed.discs.size()));
}

TEST_CASE("bed file: a non-finite or malformed value is refused at its line and column")
{
    TempDir dir;
    write_bed(dir.file("a.bed"), sample_bed());
    const std::string text = slurp(dir.file("a.bed"));

    // line 6 is the first disc; its vy (column 7) becomes nan
    spit(dir.file("nan.bed"), replace_line(text, 6, "0 0.1 0.1 0.003 0 0 nan 0"));
    Problem p = read_problem(dir.file("nan.bed"));
    CHECK(p.message.find("vy is nan (must be finite)") != std::string::npos);
    CHECK(p.line == 6);
    CHECK(p.column == 21);

    spit(dir.file("inf.bed"), replace_line(text, 2, "container inf 0.8"));
    CHECK(read_problem(dir.file("inf.bed")).message.find("container width is inf") != std::string::npos);
    spit(dir.file("word.bed"), replace_line(text, 6, "0 0.1 0.1 abc 0 0 0 0"));
    CHECK(read_problem(dir.file("word.bed")).message.find("radius 'abc' is not a number") != std::string::npos);
    spit(dir.file("fields.bed"), replace_line(text, 6, "0 0.1 0.1 0.003 0 0 0"));
    CHECK(read_problem(dir.file("fields.bed")).message.find("expected 8 values") != std::string::npos);
    spit(dir.file("radius.bed"), replace_line(text, 6, "0 0.1 0.1 -0.003 0 0 0 0"));
    CHECK(read_problem(dir.file("radius.bed")).message.find("radius -0.003 m (must be > 0)") != std::string::npos);
    spit(dir.file("gen.bed"), replace_line(text, 6, "0 0.1 0.1 0.003 -1 0 0 0"));
    CHECK(read_problem(dir.file("gen.bed")).message.find("generation is -1") != std::string::npos);
}

TEST_CASE("bed file: a disc outside the container is refused")
{
    TempDir dir;
    write_bed(dir.file("a.bed"), sample_bed());
    const std::string text = slurp(dir.file("a.bed"));

    spit(dir.file("right.bed"), replace_line(text, 6, "0 0.399 0.1 0.003 0 0 0 0"));
    Problem p = read_problem(dir.file("right.bed"));
    CHECK(p.message.find("disc 0 at x = 0.399 m with radius 0.003 m is outside the container") != std::string::npos);
    CHECK(p.line == 6);
    spit(dir.file("left.bed"), replace_line(text, 6, "0 0.002 0.1 0.003 0 0 0 0"));
    CHECK(read_problem(dir.file("left.bed")).message.find("outside the container") != std::string::npos);
    spit(dir.file("floor.bed"), replace_line(text, 6, "0 0.1 0.001 0.003 0 0 0 0"));
    CHECK(read_problem(dir.file("floor.bed")).message.find("below the floor") != std::string::npos);
    // the box is open-topped: above its top is inside
    spit(dir.file("above.bed"), replace_line(text, 6, "0 0.1 2.5 0.003 0 0 0 0"));
    CHECK(read_bed(dir.file("above.bed")).discs.y[0] == 2.5);
}

TEST_CASE("bed file: duplicate ids, a stale next_id and trailing content are refused")
{
    TempDir dir;
    write_bed(dir.file("a.bed"), sample_bed());
    const std::string text = slurp(dir.file("a.bed"));

    spit(dir.file("dup.bed"), replace_line(text, 7, "0 0.1 0.1 0.003 0 0 0 0"));
    Problem p = read_problem(dir.file("dup.bed"));
    CHECK(p.message.find("disc 0 appears twice (also on line 6)") != std::string::npos);
    CHECK(p.line == 7);
    spit(dir.file("next.bed"), replace_line(text, 3, "next_id 5"));
    p = read_problem(dir.file("next.bed"));
    CHECK(p.message.find("disc id 5 is not below next_id 5") != std::string::npos);
    CHECK(p.line == 11);
    spit(dir.file("huge.bed"), replace_line(text, 3, "next_id 123456789012345"));
    CHECK(read_problem(dir.file("huge.bed")).message.find("next_id is 123456789012345 (must be in [0, 2147483647])") != std::string::npos);
    spit(dir.file("tail.bed"), text + "0 0.1 0.1 0.003 0 0 0 0\n");
    CHECK(read_problem(dir.file("tail.bed")).message.find("unexpected content after 'end'") != std::string::npos);
    spit(dir.file("columns.bed"), replace_line(text, 5, "columns id x y r"));
    CHECK(read_problem(dir.file("columns.bed")).message.find("expected the columns line") != std::string::npos);
}

TEST_CASE("bed file: a run's end state (version 4) round-trips its step, time, springs with their faces, held piles and their figures")
{
    TempDir dir;
    Bed bed = sample_bed();
    bed.end_state = true;
    bed.step = 123456789;
    bed.time_s = 0.1 + 0.2;   // 0.30000000000000004: read back to the bit
    const std::int64_t a = bed.discs.id_of(0);
    bed.springs = {ShearSpring{BodyRef{BodyKind::disc, a, Face::tip}, BodyRef{BodyKind::pile, 1, Face::inner_shaft}, 5, -0.25}};
    HeldPile flat;
    flat.spec.name = "first";
    flat.spec.x = 0.1;
    flat.spec.width = 0.03;
    flat.spec.friction = 0.35;
    flat.tip_elevation_m = 0.07169986587313;
    DrivenFigures driven;
    driven.tip_N = 16185.389284550132;
    driven.outer_shaft_N = 3636.8613615567474;
    driven.depth_m = 0.45;
    driven.steps = 361600;
    driven.particles_start = 6500;
    driven.particles_end = 16278;
    driven.crushed = 3206;
    driven.max_generation = 3;
    driven.generation_counts = {5350, 8548, 1812, 568};
    driven.ground_heave_m = 0.0334116882324218;
    driven.mean_diameter_m = 0.0031;
    driven.speed_m_s = 0.8;
    flat.figures = driven;
    HeldPile polygon;
    polygon.spec.name = "shaped";
    polygon.spec.shape = PileShape::polygon;
    polygon.spec.x = 0.3;
    polygon.spec.vertices = {{-0.01, 0.0}, {0.01, 0.0}, {0.01, 0.5}, {-0.01, 0.5}};
    polygon.spec.faces.tip = {0};
    polygon.spec.normal_stiffness = 2.5e8;
    polygon.tip_elevation_m = 0.5;
    bed.piles = {flat, polygon};
    // box2d's averaged loads: on a pile's shaft, a wall, another disc
    const std::int64_t b = bed.discs.id_of(1);
    bed.loads = {WindowedLoad{BodyRef{BodyKind::disc, a, Face::tip}, BodyRef{BodyKind::pile, 1, Face::outer_shaft}, 12.5, 0.1 + 0.8, 40.5, 3},
                 WindowedLoad{BodyRef{BodyKind::disc, a, Face::tip}, BodyRef{BodyKind::wall, 2, Face::tip}, 1e-3, 0.5, 2, 0},
                 WindowedLoad{BodyRef{BodyKind::disc, a, Face::tip}, BodyRef{BodyKind::disc, b, Face::tip}, 7, 0.25, 4, 11}};
    write_bed(dir.file("end.bed"), bed);
    const std::string text = slurp(dir.file("end.bed"));
    CHECK(text.rfind("crushbox-bed 4\n", 0) == 0);
    // the figures of the pile the run drove, none of the other (held by it, from an older bed)
    CHECK(text.find("\nfigures 1\n") != std::string::npos);
    CHECK(text.find("\nfirst 16185.389284550132 3636.8613615567474 0 0.45000000000000001 361600 6500 16278 3206 3 "
                    "0.033411688232421799 0.0030999999999999999 0.80000000000000004 -1 5350,8548,1812,568\n") != std::string::npos);
    CHECK(text.find("\nstate 123456789 0.30000000000000004\npiles 2\n") != std::string::npos);
    CHECK(text.find("\nshaped polygon 0.29999999999999999 0.5 ") != std::string::npos);
    CHECK(text.find(" -0.01,0,0.01,0,0.01,0.5,-0.01,0.5 0 -\n") != std::string::npos);

    const Bed back = read_bed(dir.file("end.bed"));
    CHECK(back.end_state);
    CHECK(back.step == bed.step);
    CHECK(back.time_s == bed.time_s);
    REQUIRE(back.springs.size() == 1);
    CHECK(back.springs[0].b.face == Face::inner_shaft);
    CHECK(back.springs[0].feature == 5);
    REQUIRE(back.piles.size() == 2);
    CHECK(back.piles[0].spec.name == "first");
    CHECK(back.piles[0].spec.shape == PileShape::flat);
    CHECK(back.piles[0].spec.friction == 0.35);
    CHECK(back.piles[0].tip_elevation_m == flat.tip_elevation_m);
    CHECK(back.piles[1].spec.shape == PileShape::polygon);
    CHECK(back.piles[1].spec.vertices == polygon.spec.vertices);
    CHECK(back.piles[1].spec.faces.tip == std::vector<int>{0});
    CHECK(back.piles[1].spec.faces.inner_shaft.empty());
    CHECK(back.piles[1].spec.normal_stiffness == 2.5e8);
    REQUIRE(back.piles[0].figures);
    CHECK(back.piles[0].figures->tip_N == driven.tip_N);
    CHECK(back.piles[0].figures->ground_heave_m == driven.ground_heave_m);
    CHECK(back.piles[0].figures->crushed == 3206);
    CHECK(back.piles[0].figures->generation_counts == driven.generation_counts);
    CHECK(back.piles[0].figures->speed_m_s == 0.8);
    CHECK(back.piles[0].figures->follows == -1);
    CHECK_FALSE(back.piles[1].figures);
    REQUIRE(back.loads.size() == 3);
    CHECK(back.loads[0].b.kind == BodyKind::pile);
    CHECK(back.loads[0].b.face == Face::outer_shaft);
    CHECK(back.loads[0].decay == 0.1 + 0.8);   // 0.90000000000000002: to the bit
    CHECK(back.loads[0].window_steps == 40.5);
    CHECK(back.loads[0].age == 3);
    CHECK(back.loads[1].b.kind == BodyKind::wall);
    CHECK(back.loads[1].b.index == 2);
    CHECK(back.loads[2].b.index == b);
    CHECK(back.loads[2].age == 11);
    CHECK(text.find("\nloads 3\ncolumns disc_id other_kind other_index face average_N decay window_steps age\n" +
                    std::to_string(a) + " 2 1 1 12.5 0.90000000000000002 40.5 3\n") != std::string::npos);
    write_bed(dir.file("again.bed"), back);
    CHECK(slurp(dir.file("again.bed")) == text);

    // version 3, before piles carried figures, still reads: the same piles, no figures
    std::string v3 = replace_line(text, 1, "crushbox-bed 3");
    const auto figures_at = v3.find("figures 1\n");
    v3.erase(figures_at, v3.find("\nend ", figures_at) + 1 - figures_at);
    spit(dir.file("v3.bed"), v3);
    const Bed old = read_bed(dir.file("v3.bed"));
    REQUIRE(old.piles.size() == 2);
    CHECK(old.piles[0].tip_elevation_m == flat.tip_elevation_m);
    CHECK_FALSE(old.piles[0].figures);
    // version 4 as written before it carried the load window (the figures, then `end`) still reads:
    // the figures, no loads
    std::string no_loads = text;
    const auto loads_at = no_loads.find("loads 3\n");
    no_loads.erase(loads_at, no_loads.find("\nend ", loads_at) + 1 - loads_at);
    spit(dir.file("v4_no_loads.bed"), no_loads);
    const Bed before_loads = read_bed(dir.file("v4_no_loads.bed"));
    REQUIRE(before_loads.piles.size() == 2);
    CHECK(before_loads.piles[0].figures);
    CHECK(before_loads.loads.empty());

    // refused at their lines: an unknown shape, a pile spring beyond the piles, a crossing outline
    // lines: 5 of header, the discs, springs (3), state, piles, columns
    const int first_pile_line = int(bed.discs.size()) + 12;
    auto refused = [&](const std::string& changed, int line, const std::string& expected) {
        spit(dir.file("bad.bed"), changed);
        const Problem p = read_problem(dir.file("bad.bed"));
        CAPTURE(p.message);
        CHECK(p.message.find(expected) != std::string::npos);
        CHECK(p.line == line);
    };
    std::string shape = text;
    shape.replace(shape.find("first flat"), 10, "first round");
    refused(shape, first_pile_line, "pile shape 'round' (one of flat|open|triangular|polygon)");
    std::string spring = text;
    spring.replace(spring.find(" 2 1 5 2 -0.25"), 14, " 2 7 5 2 -0.25");
    refused(spring, first_pile_line - 4, "joins pile 7, and the bed holds 2 piles");
    std::string crossing = text;
    crossing.replace(crossing.find("-0.01,0,0.01,0,0.01,0.5,-0.01,0.5"), 33, "-0.01,0,0.01,0.5,0.01,0,-0.01,0.5");
    refused(crossing, first_pile_line + 1, "pile 'shaped': ");
    std::string no_state = text;
    no_state.replace(no_state.find("state 123456789"), 15, "stat 123456789");
    refused(no_state, first_pile_line - 3, "expected 'state STEP TIME_S' (bed format version 3 or 4)");
    // the figures: of a pile the section does not list, twice, with too few generation counts
    const int figures_line = first_pile_line + 4;
    std::string stranger = text;
    stranger.replace(stranger.find("\nfirst 16185"), 6, "\nthird");
    refused(stranger, figures_line, "figures of pile 'third', which the bed's piles do not list");
    std::string twice = text;
    const auto line_at = twice.find("\nfirst 16185") + 1;
    const std::string line = twice.substr(line_at, twice.find('\n', line_at) + 1 - line_at);
    twice.replace(twice.find("figures 1\n"), 10, "figures 2\n");
    twice.insert(line_at + line.size(), line);
    refused(twice, figures_line + 1, "figures of pile 'first' appear twice");
    std::string counts = text;
    counts.replace(counts.find(",568\n"), 5, "\n");
    refused(counts, figures_line, "3 generation counts for max_generation 3");
    std::string more = text;
    more.replace(more.find("figures 1\n"), 10, "figures 3\n");
    refused(more, figures_line - 2, "figures count");
    // a figures line short of a value, another columns line, a pile that follows itself or no pile
    std::string short_line = text;
    short_line.replace(short_line.find(" -1 5350,"), 4, " ");
    refused(short_line, figures_line, "expected 15 values (name final_tip_N");
    std::string columns = text;
    columns.replace(columns.find(" follows generation_counts"), 8, "");
    refused(columns, figures_line - 1, "expected the columns line 'columns name final_tip_N");
    std::string itself = text;
    itself.replace(itself.find(" -1 5350,"), 4, " 0 ");
    refused(itself, figures_line, "pile 'first' follows itself");
    std::string beyond = text;
    beyond.replace(beyond.find(" -1 5350,"), 4, " 2 ");
    refused(beyond, figures_line, "follows (the index of a pile line, or -1)");
    // the loads: on a pile the bed does not hold, of a disc not in it, a decay above 1
    const int first_load_line = figures_line + 3;
    const std::string load_line = std::to_string(a) + " 2 1 1 12.5 0.90000000000000002 40.5 3\n";
    auto with_load = [&](const std::string& line) {
        std::string changed = text;
        changed.replace(changed.find(load_line), load_line.size(), line);
        return changed;
    };
    refused(with_load(std::to_string(a) + " 2 5 1 12.5 0.9 40.5 3\n"), first_load_line, "load on pile 5, and the bed holds 2 piles");
    refused(with_load("99999 2 1 1 12.5 0.9 40.5 3\n"), first_load_line, "load of disc 99999, which is not in the bed");
    refused(with_load(std::to_string(a) + " 2 1 1 12.5 1.5 40.5 3\n"), first_load_line, "load decay is 1.5 (in [0, 1])");
    refused(with_load(std::to_string(a) + " 2 1 1 12.5 0.9 0 3\n"), first_load_line, "load window_steps is 0 (must be > 0)");
}
