#pragma once
// "did you mean" for a misspelt key or name: the closest known one by edit distance.
#include <algorithm>
#include <string>
#include <vector>

namespace crushbox {

// Levenshtein distance (insertions, deletions, substitutions)
inline std::size_t edit_distance(const std::string& a, const std::string& b)
{
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = up;
        }
    }
    return row[b.size()];
}

// the known word nearest to `word` (at most 2 edits, and at most a third of its length), or ""
template <class Words> std::string closest_word(const std::string& word, const Words& known)
{
    std::string best;
    std::size_t best_distance = 3;
    for (const std::string& k : known) {
        const std::size_t d = edit_distance(word, k);
        if (d < best_distance && d <= std::max<std::size_t>(1, k.size() / 3)) best = k, best_distance = d;
    }
    return best;
}

} // namespace crushbox
