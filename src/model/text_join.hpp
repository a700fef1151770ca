#pragma once
// Items joined into one line of text with a separator between them: the lists of messages, CSV lines,
// YAML flow lists and labels. The separator goes between every two items, an empty item included.
// And a scenario key's dotted path (piles.0.x), the one way YAML readers and key lists build it.
#include <string>
#include <utility>

namespace crushbox {

// `items` as text (`to_text` of each) with `separator` between them; "" when there are none
template <class Range, class ToText>
std::string join_text(const Range& items, const std::string& separator, ToText&& to_text)
{
    std::string out;
    bool first = true;
    for (const auto& item : items) {
        if (!first) out += separator;
        out += to_text(item);
        first = false;
    }
    return out;
}

// `items`, each already text, with `separator` between them
template <class Range> std::string join_text(const Range& items, const std::string& separator)
{
    return join_text(items, separator, [](const auto& item) -> const auto& { return item; });
}

// a key's dotted path below its parent's ("piles.0" and "x": "piles.0.x"; no parent: the key)
inline std::string key_path(const std::string& parent, const std::string& key)
{
    return parent.empty() ? key : parent + "." + key;
}

} // namespace crushbox
