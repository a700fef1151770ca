#include "model/ground_surface.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace crushbox {

double ground_surface(const Particles& p, double x_lo, double x_hi)
{
    double top = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (p.x[i] + p.radius[i] >= x_lo && p.x[i] - p.radius[i] <= x_hi) top = std::max(top, p.y[i] + p.radius[i]);
    return top;
}

double mean_surface(const Particles& p, double x_lo, double x_hi, double column)
{
    const int n = std::max(1, int(std::floor((x_hi - x_lo) / column)));
    std::vector<double> top(n, 0.0);
    for (std::size_t i = 0; i < p.size(); ++i) {
        const int k = int(std::floor((p.x[i] - x_lo) / column));
        if (k >= 0 && k < n) top[k] = std::max(top[k], p.y[i] + p.radius[i]);
    }
    double sum = 0;
    for (double t : top) sum += t;
    return sum / n;
}

} // namespace crushbox
