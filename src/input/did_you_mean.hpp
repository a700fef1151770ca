#pragma once
// "did you mean" for a misspelt key or name: the closest known one by edit distance, else the one
// it begins.
#include <algorithm>
#include <string>
#include <vector>

namespace crushbox {

// edit distance with adjacent transpositions (optimal string alignment): "widht" is 1 from "width"
inline std::size_t edit_distance(const std::string& a, const std::string& b)
{
    std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
    for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i)
        for (std::size_t j = 1; j <= b.size(); ++j) {
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
    return d[a.size()][b.size()];
}

// the known word nearest to `word` (at most 2 edits, and at most a third of its length), else the
// known word it begins when it has at least 4 characters ("strength" for strength_at_1mm), or ""
template <class Words> std::string closest_word(const std::string& word, const Words& known)
{
    constexpr std::size_t min_prefix = 4;
    std::string best;
    std::size_t best_distance = 3;
    for (const std::string& k : known) {
        const std::size_t d = edit_distance(word, k);
        if (d < best_distance && d <= std::max<std::size_t>(1, k.size() / 3)) best = k, best_distance = d;
    }
    if (best.empty() && word.size() >= min_prefix)
        for (const std::string& k : known)
            if (k.rfind(word, 0) == 0) return k;
    return best;
}

} // namespace crushbox
