#include "model/ground_surface.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace crushbox {

std::vector<char> soil_discs(const Particles& p)
{
    const std::size_t n = p.size();
    std::vector<char> soil(n, 0);
    if (n == 0) return soil;
    double r_max = 0;
    for (double r : p.radius) r_max = std::max(r_max, r);
    // cells as wide as the farthest two touching discs can be apart: each pair is in neighbouring cells
    const double cell = 2 * r_max * (1 + touch_gap);
    // the two cell indices packed into one number (unsigned: a negative index shifts without undefined behaviour)
    auto key = [](std::int64_t i, std::int64_t j) { return (std::uint64_t(i) << 32) ^ (std::uint64_t(j) & 0xffffffffu); };
    std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells;
    std::vector<std::int64_t> ci(n), cj(n);
    for (std::size_t k = 0; k < n; ++k) {
        ci[k] = std::int64_t(std::floor(p.x[k] / cell));
        cj[k] = std::int64_t(std::floor(p.y[k] / cell));
        cells[key(ci[k], cj[k])].push_back(k);
    }
    for (std::size_t a = 0; a < n; ++a) {
        if (p.y[a] - p.radius[a] <= touch_gap * p.radius[a]) soil[a] = 1;   // on the floor
        for (std::int64_t di = -1; di <= 1 && !soil[a]; ++di)
            for (std::int64_t dj = -1; dj <= 1 && !soil[a]; ++dj) {
                const auto found = cells.find(key(ci[a] + di, cj[a] + dj));
                if (found == cells.end()) continue;
                for (std::size_t b : found->second) {
                    if (b == a) continue;
                    const double reach = (1 + touch_gap) * (p.radius[a] + p.radius[b]);
                    const double dx = p.x[a] - p.x[b], dy = p.y[a] - p.y[b];
                    if (dx * dx + dy * dy <= reach * reach) {
                        soil[a] = 1;
                        break;
                    }
                }
            }
    }
    return soil;
}

double ground_surface(const Particles& p, double x_lo, double x_hi, const std::vector<char>* soil)
{
    double top = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
        if ((!soil || (*soil)[i]) && p.x[i] + p.radius[i] >= x_lo && p.x[i] - p.radius[i] <= x_hi)
            top = std::max(top, p.y[i] + p.radius[i]);
    return top;
}

double mean_surface(const Particles& p, double x_lo, double x_hi, double column, const std::vector<char>* soil)
{
    const int n = std::max(1, int(std::floor((x_hi - x_lo) / column)));
    std::vector<double> top(n, 0.0);
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (soil && !(*soil)[i]) continue;
        const int k = int(std::floor((p.x[i] - x_lo) / column));
        if (k >= 0 && k < n) top[k] = std::max(top[k], p.y[i] + p.radius[i]);
    }
    double sum = 0;
    for (double t : top) sum += t;
    return sum / n;
}

} // namespace crushbox
