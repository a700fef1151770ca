#include "sweep/sweep_grid.hpp"

#include <algorithm>
#include <cstdio>

#include "model/text_join.hpp"

namespace crushbox {

std::string encode_folder_part(const std::string& text)
{
    std::string s;
    for (unsigned char c : text) {
        const bool kept = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                          c == '_' || c == '+' || c == '-';
        if (kept) {
            s += char(c);
        } else {
            char hex[4];
            std::snprintf(hex, sizeof hex, "%%%02X", c);
            s += hex;
        }
    }
    return s;
}

std::string folder_name(const std::vector<Setting>& settings)
{
    return join_text(settings, ",", [](const Setting& x) { return encode_folder_part(x.key) + "=" + encode_folder_part(x.value); });
}

SweepPlan expand_grid(const SweepSpec& spec)
{
    SweepPlan plan;
    std::size_t total = 1;
    for (const GridAxis& axis : spec.grid) total *= axis.values.size();
    if (spec.grid.empty()) total = 0;

    // combination k: the digits of k in the mixed radix of the axis sizes, the last axis fastest
    for (std::size_t k = 0; k < total; ++k) {
        DriveRun run;
        run.index = int(k);
        run.settings.resize(spec.grid.size());
        std::size_t rest = k;
        for (std::size_t a = spec.grid.size(); a-- > 0;) {
            const GridAxis& axis = spec.grid[a];
            run.settings[a] = Setting{axis.key, axis.values[rest % axis.values.size()]};
            rest /= axis.values.size();
        }
        run.folder = folder_name(run.settings);

        // its bed: the values of the per keys, made once
        if (spec.has_bed) {
            std::vector<Setting> per;
            for (const Setting& x : run.settings)
                if (std::count(spec.bed_per.begin(), spec.bed_per.end(), x.key)) per.push_back(x);
            const std::string folder = "beds/" + (per.empty() ? std::string("shared") : folder_name(per));
            auto found = std::find_if(plan.beds.begin(), plan.beds.end(), [&](const BedRun& b) { return b.folder == folder; });
            if (found == plan.beds.end()) {
                plan.beds.push_back(BedRun{int(plan.beds.size()), per, folder});
                found = plan.beds.end() - 1;
            }
            run.bed = found->index;
        }
        plan.runs.push_back(run);
    }
    return plan;
}

} // namespace crushbox
