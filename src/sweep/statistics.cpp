#include "sweep/statistics.hpp"

#include <cmath>
#include <limits>

namespace crushbox {

Statistics statistics(const std::vector<double>& values)
{
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    Statistics s;
    s.count = int(values.size());
    s.mean = s.std = s.standard_error = nan;
    if (values.empty()) return s;
    double sum = 0;
    for (double v : values) sum += v;
    s.mean = sum / s.count;
    if (s.count < 2) return s;
    // two passes: the squares of the deviations, not of the values (no cancellation)
    double squares = 0;
    for (double v : values) squares += (v - s.mean) * (v - s.mean);
    s.std = std::sqrt(squares / (s.count - 1));
    s.standard_error = s.std / std::sqrt(double(s.count));
    return s;
}

} // namespace crushbox
