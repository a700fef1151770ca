// The id <-> slot map (src/model/slot_map.hpp) and the choice words (src/model/choice.hpp,
// scenario_choices.hpp).
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "model/particles.hpp"
#include "model/scenario_choices.hpp"
#include "model/slot_map.hpp"

using namespace crushbox;

TEST_CASE("slot map: a removal moves the last id into the hole and per-slot arrays follow with fill_hole")
{
    SlotMap m;
    std::vector<char> tag;
    for (std::int64_t id : {10, 3, 7, 42}) {
        CHECK(m.add(id) == tag.size());
        tag.push_back(char('a' + tag.size()));   // a b c d by slot
    }
    CHECK(m.slot_of(7) == 2);
    CHECK(m.slot_of(5) == -1);     // never added
    CHECK(m.slot_of(-1) == -1);
    CHECK(m.slot_of(1000) == -1);  // beyond every id

    // removing 3 (slot 1): 42, the last, takes slot 1
    const std::size_t hole = m.remove(3);
    SlotMap::fill_hole(tag, hole);
    CHECK(hole == 1);
    CHECK(m.ids() == std::vector<std::int64_t>{10, 42, 7});
    CHECK(tag == std::vector<char>{'a', 'd', 'c'});
    CHECK(m.slot_of(42) == 1);
    CHECK_FALSE(m.contains(3));

    // removing the last slot moves nothing
    SlotMap::fill_hole(tag, m.remove(7));
    CHECK(m.ids() == std::vector<std::int64_t>{10, 42});
    CHECK(tag == std::vector<char>{'a', 'd'});

    // the same calls in the same order give equal maps; another order does not
    SlotMap same, other;
    for (std::int64_t id : {10, 3, 7, 42}) same.add(id);
    same.remove(3);
    same.remove(7);
    for (std::int64_t id : {42, 10}) other.add(id);
    CHECK(same == m);
    CHECK_FALSE(other == m);
}

TEST_CASE("particles: every array follows the slot map through a removal")
{
    Particles p;
    for (int i = 0; i < 4; ++i) p.add(Disc{-1, double(i), 10.0 + i, 0.001 * (i + 1), 0.1 * i, 0.2 * i, 0.3 * i, i});
    p.remove(1);
    REQUIRE(p.size() == 3);
    // disc 3 (x 3, y 13, r 0.004, generation 3) now in slot 1
    CHECK(p.id_of(1) == 3);
    CHECK(p.slot_of(3) == 1);
    CHECK(p.x[1] == 3.0);
    CHECK(p.y[1] == 13.0);
    CHECK(p.radius[1] == 0.004);
    CHECK(p.vx[1] == doctest::Approx(0.3));
    CHECK(p.omega[1] == doctest::Approx(0.9));
    CHECK(p.generation[1] == 3);
    CHECK(p.next_id == 4);   // ids are not reused
}

TEST_CASE("choice words: each value has one word and each word one value, in the order the key reference lists")
{
    CHECK(std::string(choice_list<Method>()) == "box2d|soft");   // `both` is no word
    CHECK(std::string(choice_list<PileShape>()) == "flat|open|triangular|polygon");
    CHECK(std::string(choice_list<PrepStage>()) == "start|settle|compact|unload|done");
    CHECK(std::string(word_of(Method::both)) == "");
    PileShape shape = PileShape::flat;
    CHECK(parse_word("triangular", shape));
    CHECK(shape == PileShape::triangular);
    CHECK_FALSE(parse_word("Triangular", shape));   // words are exact
    CHECK(shape == PileShape::triangular);          // and a refused one changes nothing
    for (const auto& [value, word] : ChoiceWords<FrictionRestore>::table) {
        FrictionRestore back{};
        CHECK(parse_word(word, back));
        CHECK(back == value);
    }
    CHECK(is_choice_v<Orientation>);
    CHECK_FALSE(is_choice_v<SampleSource>);   // chosen by which section is present, not by a word
}
