#include "sweep/sweep_table.hpp"

#include <fstream>
#include <stdexcept>

namespace crushbox {

namespace {

std::vector<std::string> values_of(const std::vector<Setting>& settings)
{
    std::vector<std::string> v;
    for (const Setting& s : settings) v.push_back(s.value);
    return v;
}

std::string quoted(const std::string& text)
{
    std::string s = "\"";
    for (char c : text) s += c == '"' ? std::string("\"\"") : std::string(1, c);
    return s + "\"";
}

} // namespace

SweepTable runs_table(const SweepPlan& plan, const SweepSpec& spec)
{
    SweepTable t;
    for (const GridAxis& axis : spec.grid) t.keys.push_back(axis.key);
    for (const DriveRun& r : plan.runs)
        t.rows.push_back(TableRow{r.index, r.folder, r.bed < 0 ? "" : plan.beds[r.bed].bed_file(), values_of(r.settings)});
    return t;
}

SweepTable beds_table(const SweepPlan& plan, const SweepSpec& spec)
{
    SweepTable t;
    for (const GridAxis& axis : spec.grid)
        for (const std::string& k : spec.bed_per)
            if (k == axis.key) t.keys.push_back(k);
    for (const BedRun& b : plan.beds) t.rows.push_back(TableRow{b.index, b.folder, b.bed_file(), values_of(b.settings)});
    return t;
}

std::string table_to_csv(const SweepTable& table)
{
    std::string s = "index,folder,bed";
    for (const std::string& k : table.keys) s += "," + k;
    s += "\n";
    for (const TableRow& r : table.rows) {
        s += std::to_string(r.index) + "," + quoted(r.folder) + "," + quoted(r.bed);
        for (const std::string& v : r.values) s += "," + v;
        s += "\n";
    }
    return s;
}

std::vector<std::string> split_csv_line(const std::string& line)
{
    std::vector<std::string> cells(1);
    bool in_quotes = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (in_quotes) {
            if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') cells.back() += '"', ++i;
            else if (c == '"') in_quotes = false;
            else cells.back() += c;
        } else if (c == '"') {
            in_quotes = true;
        } else if (c == ',') {
            cells.emplace_back();
        } else if (c != '\r') {
            cells.back() += c;
        }
    }
    return cells;
}

std::string csv_cell(const std::string& text)
{
    return text.find_first_of(",\"\n") == std::string::npos ? text : quoted(text);
}

SweepTable read_table(const std::string& path)
{
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot read " + path);
    std::string line;
    std::getline(in, line);
    std::vector<std::string> header = split_csv_line(line);
    if (header.size() < 3 || header[0] != "index" || header[1] != "folder" || header[2] != "bed")
        throw std::runtime_error(path + ":1: not a sweep table (its header starts index,folder,bed)");
    SweepTable t;
    t.keys.assign(header.begin() + 3, header.end());
    for (int number = 2; std::getline(in, line); ++number) {
        if (line.empty()) continue;
        const std::vector<std::string> cells = split_csv_line(line);
        if (cells.size() != header.size())
            throw std::runtime_error(path + ":" + std::to_string(number) + ": " + std::to_string(cells.size()) +
                                     " cells, the header has " + std::to_string(header.size()));
        TableRow r;
        try {
            r.index = std::stoi(cells[0]);
        } catch (const std::exception&) {
            throw std::runtime_error(path + ":" + std::to_string(number) + ": index '" + cells[0] + "' is not a number");
        }
        r.folder = cells[1];
        r.bed = cells[2];
        r.values.assign(cells.begin() + 3, cells.end());
        t.rows.push_back(r);
    }
    return t;
}

} // namespace crushbox
