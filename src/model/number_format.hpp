#pragma once
// Numbers as text for CSV, YAML and bed files: the shortest form that reads back to the same double.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace crushbox {

// A pile's depth as the output files write it: on a grid of 1e-9 m (a zero as 0, not -0). The drive
// moves the tip by adding up its advances of each step, whose round-off (below 1e-11 m over a 45 cm
// drive of 1e-6 m steps) would otherwise show 6 mm as 0.005999999999994159 and the ground as
// -3.2e-15; a nanometre is a thousandth of the smallest advance per step in use. The run itself
// compares the unrounded depth (frames_at, the final depth).
inline double reported_depth(double depth_m) { return std::round(depth_m * 1e9) / 1e9 + 0.0; }

// `v` to `digits` significant digits, for sums whose last digits are round-off: series.csv's time
// (a sum of steps, 1e-11 off after 457,001 steps of 2e-6 s: 10 digits, 0.9140019999893818 s is
// 0.914002 s) and a row's speed (distance over time, both sums: 10 digits, 0.39999999999935365 m/s
// is 0.4 m/s)
inline double significant(double v, int digits)
{
    if (!std::isfinite(v) || v == 0) return v + 0.0;
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
    return std::strtod(buffer, nullptr) + 0.0;
}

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
