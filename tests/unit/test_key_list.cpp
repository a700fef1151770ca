#include <doctest/doctest.h>

#include <set>

#include "input/key_list.hpp"
#include "input/key_reference.hpp"

using namespace crushbox;

TEST_CASE("key list: every key once, in file order, each with a meaning, items numbered or labelled")
{
    Scenario s;
    s.piles.assign(2, PileSpec{});
    const KeyList list = list_keys(s);
    std::set<std::string> seen;
    for (const KeyEntry& k : list.keys) {
        CAPTURE(k.path);
        CHECK(seen.insert(k.path).second);
        CHECK(std::string(k.doc.meaning).size() > 5);
    }
    CHECK(list.keys.front().path == "name");
    CHECK(seen.count("piles.1.faces.inner_shaft"));
    CHECK(seen.count("sample.discs"));   // all three sample sources
    CHECK(list_keys(s, "N").keys.back().path == "output.checkpoint_steps");
    CHECK(seen.count("solver.time_step"));
}

TEST_CASE("key list: values as YAML text, and the keys changed from their defaults")
{
    Scenario s;
    s.material.shear_stiffness = 1e5;
    s.piles.push_back(PileSpec{});
    s.piles[1].vertices = {{0, 0}, {1, 0}, {0, 1}};
    const std::vector<KeyEntry> changed = changed_keys(s);
    REQUIRE(changed.size() == 2);
    CHECK(changed[0].path == "material.shear_stiffness");
    CHECK(changed[0].value == "100000");
    CHECK(changed[0].doc.method == Method::soft);
    CHECK(changed[1].path == "piles.1.vertices");
    CHECK(changed[1].value == "[[0, 0], [1, 0], [0, 1]]");
    CHECK(used_by_shape(changed[1].doc, PileShape::polygon));
    CHECK_FALSE(used_by_shape(changed[1].doc, PileShape::flat));
}

TEST_CASE("key reference: one table per mapping, a shapes column for piles only")
{
    const std::string md = key_reference_markdown();
    CHECK(md.find("## `solver`\n\nHow contacts are solved and checked.\n") != std::string::npos);
    CHECK(md.find("| `solver.method` | `soft` |  | both | contact engine") != std::string::npos);
    CHECK(md.find("(one of: box2d, soft)") != std::string::npos);
    CHECK(md.find("| `piles.N.wall_thickness` | `0.001` | m | both | open |") != std::string::npos);
    CHECK(md.find("runs/&lt;name&gt;") != std::string::npos);   // no bare tag for Markdown to swallow
}
