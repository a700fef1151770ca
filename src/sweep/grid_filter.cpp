#include "sweep/grid_filter.hpp"

#include <algorithm>

#include "model/text_join.hpp"

namespace crushbox {

GridFilter parse_grid_filter(const std::vector<std::string>& only, const std::vector<GridAxis>& grid,
                             std::vector<Problem>& problems)
{
    GridFilter filter;
    std::vector<std::string> keys;
    for (const GridAxis& a : grid) keys.push_back(a.key);
    for (const std::string& option : only) {
        const std::size_t eq = option.find('=');
        const std::string key = option.substr(0, eq);
        const auto axis = std::find_if(grid.begin(), grid.end(), [&](const GridAxis& a) { return a.key == key; });
        if (eq == std::string::npos || key.empty() || axis == grid.end()) {
            problems.push_back(Problem{"--only", 0, 0, "", "'" + option + "' is not KEY=VALUE[,VALUE...] with KEY a grid key (the grid's keys: " +
                                                               join_text(keys, ", ") + ")"});
            continue;
        }
        // grid values hold no commas or quotes (docs/sweeps.md), so a CSV line's cells are the values
        std::vector<std::string> values = split_csv_line(option.substr(eq + 1));
        for (const std::string& v : values)
            if (std::find(axis->values.begin(), axis->values.end(), v) == axis->values.end())
                problems.push_back(Problem{"--only", 0, 0, key, "'" + v + "' is not one of the grid's values (" + join_text(axis->values, ", ") + ")"});
        filter.keep.emplace_back(key, std::move(values));
    }
    return filter;
}

SweepTable filtered(const SweepTable& table, const GridFilter& filter)
{
    SweepTable out{table.keys, {}};
    for (const TableRow& row : table.rows) {
        bool kept = true;
        for (const auto& [key, values] : filter.keep) {
            const auto column = std::find(table.keys.begin(), table.keys.end(), key);
            if (column == table.keys.end()) continue;
            const std::string& v = row.values[std::size_t(column - table.keys.begin())];
            kept = kept && std::find(values.begin(), values.end(), v) != values.end();
        }
        if (kept) out.rows.push_back(row);
    }
    return out;
}

} // namespace crushbox
