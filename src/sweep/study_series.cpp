#include "sweep/study_series.hpp"

#include <cstdlib>

#include "model/number_format.hpp"

namespace crushbox {

namespace {

std::string compact_field(const std::string& field)
{
    if (field.find_first_of(".eE") == std::string::npos) return field;
    char* end = nullptr;
    const double v = std::strtod(field.c_str(), &end);
    if (end == field.c_str() || *end != '\0') return field;
    return format_number(significant(v, study_series_digits));
}

} // namespace

std::string study_series_text(const std::string& csv)
{
    std::string out;
    out.reserve(csv.size());
    std::size_t start = 0;
    for (std::size_t i = 0; i <= csv.size(); ++i) {
        if (i < csv.size() && csv[i] != ',' && csv[i] != '\n') continue;
        out += compact_field(csv.substr(start, i - start));
        if (i < csv.size()) out += csv[i];
        start = i + 1;
    }
    return out;
}

} // namespace crushbox
