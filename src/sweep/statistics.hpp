#pragma once
// The statistics of one figure over the runs of a group (groups.csv).
#include <vector>

namespace crushbox {

struct Statistics {
    int count = 0;
    double mean = 0;             // NaN when count = 0
    double std = 0;              // sample standard deviation (n - 1); NaN when count < 2
    double standard_error = 0;   // std / sqrt(count); NaN when count < 2
};

Statistics statistics(const std::vector<double>& values);

} // namespace crushbox
