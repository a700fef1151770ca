#pragma once
// Numbers as text for CSV, YAML and bed files: the shortest form that reads back to the same double.
#include <cstdio>
#include <cstdlib>
#include <string>

namespace crushbox {

inline std::string format_number(double v)
{
    char buffer[32];
    for (int precision = 6; precision <= 17; ++precision) {
        std::snprintf(buffer, sizeof buffer, "%.*g", precision, v);
        if (std::strtod(buffer, nullptr) == v) break;
    }
    return buffer;
}

// As format_number, with a dot before an exponent ("1.0e+08", not "1e+08"): YAML 1.1 readers
// (PyYAML) take a float only with a dot.
inline std::string format_yaml_number(double v)
{
    std::string text = format_number(v);
    const std::size_t e = text.find('e');
    if (e != std::string::npos && text.find('.') == std::string::npos) text.insert(e, ".0");
    return text;
}

} // namespace crushbox
