#pragma once
// Scenario keys whose value is one of a few words (solver.method: box2d or soft): an enum in the
// code, compared as one, and a word only where a file is read or written. Each such enum names its
// words once, in a ChoiceWords specialisation (scenario.hpp); the YAML reader, the YAML writer and
// `crushbox keys` go through the functions here.
#include <array>
#include <cstddef>
#include <string>
#include <type_traits>
#include <utility>

#include "model/text_join.hpp"

namespace crushbox {

// specialised per enum: `static constexpr std::array<std::pair<E, const char*>, N> table`, the
// allowed values with their words, in the order the key reference lists them
template <class E> struct ChoiceWords;

template <class E, class = void> struct is_choice : std::false_type {};
template <class E> struct is_choice<E, std::void_t<decltype(ChoiceWords<E>::table)>> : std::true_type {};
template <class E> constexpr bool is_choice_v = is_choice<E>::value;

// the word of `value` ("" for a value that has none)
template <class E> const char* word_of(E value)
{
    for (const auto& [e, word] : ChoiceWords<E>::table)
        if (e == value) return word;
    return "";
}

// `word`'s value; false when the word is not one of E's
template <class E> bool parse_word(const std::string& word, E& value)
{
    for (const auto& [e, w] : ChoiceWords<E>::table)
        if (word == w) {
            value = e;
            return true;
        }
    return false;
}

// the words "a|b|c" (KeyDoc::choices)
template <class E> const char* choice_list()
{
    static const std::string list = [] {
        return join_text(ChoiceWords<E>::table, "|", [](const auto& entry) { return std::string(entry.second); });
    }();
    return list.c_str();
}

} // namespace crushbox
