#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "model/text_join.hpp"

using namespace crushbox;

TEST_CASE("join_text: a separator between every two items, none around them")
{
    CHECK(join_text(std::vector<std::string>{}, ", ") == "");
    CHECK(join_text(std::vector<std::string>{"a"}, ", ") == "a");
    CHECK(join_text(std::vector<std::string>{"a", "b", "c"}, ", ") == "a, b, c");
    // an empty item keeps its separators: a CSV line whose first cell is empty still has all its commas
    CHECK(join_text(std::vector<std::string>{"", "b"}, ",") == ",b");
    CHECK(join_text(std::vector<std::string>{"a", "", ""}, ",") == "a,,");
}

TEST_CASE("join_text: each item through the given conversion")
{
    const std::vector<int> counts{6500, 120, 7};
    CHECK(join_text(counts, ", ", [](int c) { return std::to_string(c); }) == "6500, 120, 7");
    const char* words[] = {"settle", "compact"};
    CHECK(join_text(words, "|", [](const char* w) { return std::string(w); }) == "settle|compact");
}
