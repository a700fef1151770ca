#include "input/bed_maker.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <vector>

namespace crushbox {
namespace {

namespace fs = std::filesystem;

// the value after `save_bed:` on a line, without quotes; "" when the line has none
std::string save_bed_value(std::string line)
{
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    const std::string key = "save_bed:";
    const auto at = line.find(key);
    if (at == std::string::npos || (at > 0 && line[at - 1] != ' ' && line[at - 1] != '{' && line[at - 1] != ','))
        return "";
    std::size_t begin = line.find_first_not_of(' ', at + key.size());
    if (begin == std::string::npos) return "";
    if (line[begin] == '"' || line[begin] == '\'') {
        const auto end = line.find(line[begin], begin + 1);
        return end == std::string::npos ? "" : line.substr(begin + 1, end - begin - 1);
    }
    const auto end = line.find_first_of(" ,}", begin);
    return line.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
}

bool makes(const fs::path& scenario, const fs::path& bed)
{
    std::ifstream in(scenario);
    std::string line;
    while (std::getline(in, line)) {
        const std::string value = save_bed_value(line);
        if (value.empty()) continue;
        std::error_code ec;
        if (fs::weakly_canonical(fs::absolute(scenario.parent_path() / value), ec) == bed && !ec) return true;
    }
    return false;
}

} // namespace

std::string find_bed_maker(const std::string& bed_path, const std::string& scenario_folder)
{
    std::error_code ec;
    const fs::path bed = fs::weakly_canonical(fs::absolute(bed_path), ec);
    if (ec) return "";
    const fs::path folder = fs::weakly_canonical(fs::absolute(scenario_folder.empty() ? "." : scenario_folder), ec);
    if (ec) return "";
    for (const fs::path& dir : {folder, folder.parent_path()}) {
        std::vector<fs::path> files;
        for (const auto& entry : fs::directory_iterator(dir, ec))
            if (entry.is_regular_file(ec) && entry.path().extension() == ".yaml") files.push_back(entry.path());
        std::sort(files.begin(), files.end());
        for (const fs::path& f : files) {
            if (!makes(f, bed)) continue;
            const fs::path here = fs::current_path(ec);
            const fs::path relative = f.lexically_relative(here);
            const bool under = !ec && !relative.empty() && *relative.begin() != "..";
            return (under ? relative : f).string();
        }
    }
    return "";
}

} // namespace crushbox
