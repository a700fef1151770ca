#include "sweep/axis_labels.hpp"

#include <cctype>

#include "files/output_columns.hpp"
#include "input/key_list.hpp"
#include "model/scenario.hpp"

namespace crushbox {
namespace {

std::string with_unit(const std::string& name, const std::string& unit)
{
    return unit.empty() ? name : name + " (" + unit + ")";
}

// the unit of a summary.yaml field, or "" when there is no such field
std::string summary_unit(const std::string& field, bool& found)
{
    for (const OutputFile& f : output_files()) {
        if (std::string(f.name) != "summary.yaml") continue;
        for (const OutputColumn& c : f.columns)
            if (field == c.name) return found = true, c.unit;
    }
    return found = false, "";
}

} // namespace

std::string figure_axis_label(const std::string& figure)
{
    if (figure == "run.steps") return figure;
    // the name itself, the name after a pile prefix, the name before a list or map suffix
    const std::size_t dot = figure.find('.');
    bool found = false;
    for (const std::string& field :
         {figure, dot == std::string::npos ? figure : figure.substr(dot + 1), figure.substr(0, dot)}) {
        const std::string unit = summary_unit(field, found);
        if (found) return with_unit(figure, unit);
    }
    return figure;
}

std::string key_axis_label(const std::string& key)
{
    // list items by number, as the key list names them with "N"
    std::string general;
    for (std::size_t i = 0; i < key.size();) {
        if (std::isdigit((unsigned char)key[i]) && (i == 0 || key[i - 1] == '.')) {
            while (i < key.size() && std::isdigit((unsigned char)key[i])) ++i;
            general += 'N';
        } else {
            general += key[i++];
        }
    }
    for (const KeyEntry& e : list_keys(Scenario{}, "N").keys)
        if (e.path == general) return with_unit(key, e.doc.unit);
    return key;
}

} // namespace crushbox
