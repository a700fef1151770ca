#include "sweep/depth_profiles.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "model/number_format.hpp"
#include "sweep/sweep_table.hpp"

namespace crushbox {

std::vector<PileRows> pile_rows(const std::string& series_csv)
{
    std::ifstream in(series_csv);
    if (!in) throw std::runtime_error("cannot read " + series_csv);
    std::string line;
    std::getline(in, line);
    const std::vector<std::string> header = split_csv_line(line);
    auto column = [&](const std::string& name) {
        for (std::size_t i = 0; i < header.size(); ++i)
            if (header[i] == name) return i;
        throw std::runtime_error(series_csv + ": no column " + name);
    };
    const std::size_t pile = column("pile"), depth = column("depth_m");
    std::vector<std::size_t> wanted;
    for (const std::string& c : profile_columns) wanted.push_back(column(c));
    std::vector<PileRows> piles;
    while (std::getline(in, line)) {
        const std::vector<std::string> cells = split_csv_line(line);
        if (cells.size() != header.size()) continue;   // a last line cut short
        if (piles.empty() || piles.back().pile != cells[pile]) piles.push_back({cells[pile], {}});
        std::vector<double> values;
        for (std::size_t c : wanted) values.push_back(std::atof(cells[c].c_str()));
        piles.back().rows[std::llround(std::atof(cells[depth].c_str()) * depth_keys_per_m)] = values;
    }
    return piles;
}

DepthProfile depth_profile(const std::string& group, const std::vector<std::map<long long, std::vector<double>>>& runs)
{
    DepthProfile p;
    p.group = group;
    for (const std::string& c : profile_columns) p.at[c];   // a group no run finished in: every column, no depth
    std::set<long long> depths;
    for (const auto& run : runs)
        for (const auto& [key, values] : run) depths.insert(key);
    for (long long key : depths) {
        p.depth_m.push_back(double(key) / depth_keys_per_m);   // 0.014, not 0.013999999999999999
        for (std::size_t c = 0; c < profile_columns.size(); ++c) {
            std::vector<double> values;
            for (const auto& run : runs)
                if (auto it = run.find(key); it != run.end()) values.push_back(it->second[c]);
            p.at[profile_columns[c]].push_back(statistics(values));
        }
    }
    return p;
}

std::map<long long, std::vector<double>> binned_rows(const std::map<long long, std::vector<double>>& rows, double bin_m)
{
    const long long bin = std::max(1LL, std::llround(bin_m * depth_keys_per_m));
    std::map<long long, std::pair<std::vector<double>, int>> sums;   // bin centre -> column sums, rows
    for (const auto& [key, values] : rows) {
        const long long k = key >= 0 ? key / bin : -((-key + bin - 1) / bin);   // floor(key / bin)
        auto& [sum, n] = sums[k * bin + bin / 2];
        if (sum.empty()) sum.assign(values.size(), 0.0);
        for (std::size_t c = 0; c < values.size(); ++c) sum[c] += values[c];
        ++n;
    }
    std::map<long long, std::vector<double>> binned;
    for (auto& [centre, sum_n] : sums) {
        auto& [sum, n] = sum_n;
        for (double& v : sum) v /= n;
        binned[centre] = sum;
    }
    return binned;
}

double chart_bin_m(double max_depth_m)
{
    constexpr double widest = 0.01, fewest_bins = 45;
    return max_depth_m > 0 ? std::min(widest, max_depth_m / fewest_bins) : widest;
}

std::string depth_profiles_csv(const std::vector<DepthProfile>& profiles)
{
    std::string s = "group,depth_m,column,count,mean,stderr\n";
    for (const DepthProfile& p : profiles)
        for (const std::string& c : profile_columns)
            for (std::size_t i = 0; i < p.depth_m.size(); ++i) {
                const Statistics& st = p.at.at(c)[i];
                s += csv_cell(p.group) + "," + format_number(p.depth_m[i]) + "," + c + "," + std::to_string(st.count) + "," +
                     format_number(st.mean) + "," + (std::isfinite(st.standard_error) ? format_number(st.standard_error) : "") + "\n";
            }
    return s;
}

} // namespace crushbox
