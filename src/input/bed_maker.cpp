#include "input/bed_maker.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <vector>

namespace crushbox {
namespace {

namespace fs = std::filesystem;

// the line without its comment: YAML's `#` begins one at the line's start or after a blank,
// outside quotes
std::string without_comment(const std::string& line)
{
    char quote = 0;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (quote) {
            if (c == quote) quote = 0;
        } else if (c == '"' || c == '\'') {
            quote = c;
        } else if (c == '#' && (i == 0 || line[i - 1] == ' ' || line[i - 1] == '\t')) {
            return line.substr(0, i);
        }
    }
    return line;
}

// the value after `save_bed:` on a line, without quotes; "" when the line has none
std::string save_bed_value(const std::string& raw)
{
    const std::string line = without_comment(raw);
    const std::string key = "save_bed:";
    const auto at = line.find(key);
    if (at == std::string::npos ||
        (at > 0 && line[at - 1] != ' ' && line[at - 1] != '\t' && line[at - 1] != '{' && line[at - 1] != ','))
        return "";
    const std::size_t begin = line.find_first_not_of(" \t", at + key.size());
    if (begin == std::string::npos) return "";
    if (line[begin] == '"' || line[begin] == '\'') {
        const auto end = line.find(line[begin], begin + 1);
        return end == std::string::npos ? "" : line.substr(begin + 1, end - begin - 1);
    }
    const auto end = line.find_first_of(" \t\r,}", begin);
    return line.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
}

// the path as a run opens it, symbolic links followed ("" where it cannot be resolved)
fs::path resolved(const fs::path& p)
{
    std::error_code ec;
    const fs::path absolute = fs::absolute(p, ec);
    if (ec) return {};
    const fs::path r = fs::weakly_canonical(absolute, ec);
    return ec ? fs::path() : r;
}

bool makes(const fs::path& scenario, const fs::path& bed)
{
    std::ifstream in(scenario);
    std::string line;
    while (std::getline(in, line)) {
        const std::string value = save_bed_value(line);
        if (!value.empty() && resolved(scenario.parent_path() / value) == bed) return true;
    }
    return false;
}

} // namespace

std::string find_bed_maker(const std::string& bed_path, const std::string& scenario_folder, const std::string& reader)
{
    const fs::path bed = resolved(bed_path);
    const fs::path folder = resolved(scenario_folder.empty() ? "." : scenario_folder);
    const fs::path self = reader.empty() ? fs::path() : resolved(reader);
    if (bed.empty() || folder.empty()) return "";
    for (const fs::path& dir : {folder, folder.parent_path()}) {
        std::error_code ec;
        std::vector<fs::path> files;
        for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
            if (it->path().extension() == ".yaml" && it->is_regular_file(ec)) files.push_back(it->path());
        std::sort(files.begin(), files.end());
        for (const fs::path& f : files) {
            if (f == self || !makes(f, bed)) continue;
            const fs::path here = fs::current_path(ec);
            const fs::path relative = f.lexically_relative(here);
            const bool under = !ec && !relative.empty() && *relative.begin() != "..";
            return (under ? relative : f).string();
        }
    }
    return "";
}

} // namespace crushbox
