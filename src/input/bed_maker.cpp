#include "input/bed_maker.hpp"

#include <algorithm>
#include <filesystem>
#include <vector>

namespace crushbox {
namespace {

namespace fs = std::filesystem;

// the path as a run opens it, symbolic links followed ("" where it cannot be resolved)
fs::path resolved(const fs::path& p)
{
    std::error_code ec;
    const fs::path absolute = fs::absolute(p, ec);
    if (ec) return {};
    const fs::path r = fs::weakly_canonical(absolute, ec);
    return ec ? fs::path() : r;
}

bool makes(const fs::path& scenario, const fs::path& bed, const SaveBedOf& save_bed_of)
{
    const std::string value = save_bed_of(scenario.string());
    return !value.empty() && resolved(scenario.parent_path() / value) == bed;
}

} // namespace

std::string find_bed_maker(const std::string& bed_path, const std::string& scenario_folder, const std::string& reader,
                           const SaveBedOf& save_bed_of)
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
            if (f == self || !makes(f, bed, save_bed_of)) continue;
            const fs::path here = fs::current_path(ec);
            const fs::path relative = f.lexically_relative(here);
            const bool under = !ec && !relative.empty() && *relative.begin() != "..";
            return (under ? relative : f).string();
        }
    }
    return "";
}

} // namespace crushbox
