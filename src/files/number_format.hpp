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

} // namespace crushbox
