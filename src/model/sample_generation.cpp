#include "model/sample_generation.hpp"
#include "model/constants.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <vector>

namespace crushbox {

namespace {

// lattice spacing between kMinSpacing and kMaxSpacing largest radii: a gap of 0.1 to 1 radius
constexpr double kMinSpacing = 2.1;
constexpr double kMaxSpacing = 3.0;
// every disc keeps this fraction of the largest radius clear of its site's room, so that
// neighbours stay at least twice that apart and discs never touch a wall
constexpr double kClearance = 0.01;
constexpr int kBisections = 60;
// random sequential placement: the column's packing fraction, and tries per disc before the
// column grows by one largest diameter
constexpr double kRandomFraction = 0.45;
constexpr int kRandomTries = 2000;

// A hexagonal lattice of sites filled row by row from the floor; row 0 sits on the floor.
struct Lattice {
    double spacing = 0;  // m, between neighbouring sites
    double pitch = 0;    // m, between rows
    double shift = 0;    // m, horizontal offset of odd rows
    double left = 0;     // m, x of the first site of an even row
    int per_even = 0;    // sites in an even row
    int per_odd = 0;     // sites in an odd row
    int rows = 0;        // rows needed for the discs

    int per_row(int row) const { return row % 2 == 0 ? per_even : per_odd; }
    double x(int row, int i) const { return left + (row % 2 == 0 ? 0.0 : shift) + i * spacing; }
    double y(int row) const { return 0.5 * spacing + row * pitch; }
    // top of the room of the last row's sites
    double top() const { return rows == 0 ? 0.0 : spacing + (rows - 1) * pitch; }
};

Lattice make_lattice(double spacing, double width, int count)
{
    Lattice l;
    l.spacing = spacing;
    l.per_even = static_cast<int>(std::floor(width / spacing));
    l.per_odd = static_cast<int>(std::floor((width - 0.5 * spacing) / spacing));
    double extent = std::max(l.per_even * spacing, (l.per_odd + 0.5) * spacing);
    if (l.per_odd > 0) {
        l.pitch = 0.5 * std::sqrt(3.0) * spacing;
        l.shift = 0.5 * spacing;
    } else {
        // room for a single column only: stack the sites straight up
        l.pitch = spacing;
        l.per_odd = l.per_even;
        extent = l.per_even * spacing;
    }
    // centre the lattice between the walls
    l.left = 0.5 * (width - extent) + 0.5 * spacing;
    const int pair = l.per_even + l.per_odd;
    const int rest = count % pair;
    l.rows = 2 * (count / pair) + (rest == 0 ? 0 : rest <= l.per_even ? 1 : 2);
    return l;
}

// The loosest lattice (largest spacing) whose sites fit below height; the closest one when none does.
Lattice choose_lattice(double max_radius, double width, double height, int count)
{
    const double closest = kMinSpacing * max_radius;
    const double loosest = std::min(kMaxSpacing * max_radius, width);
    auto fits = [&](double s) { return make_lattice(s, width, count).top() <= height; };
    if (fits(loosest)) return make_lattice(loosest, width, count);
    if (!fits(closest)) return make_lattice(closest, width, count);
    double lo = closest, hi = loosest;
    for (int k = 0; k < kBisections; ++k) {
        const double mid = 0.5 * (lo + hi);
        (fits(mid) ? lo : hi) = mid;
    }
    return make_lattice(lo, width, count);
}

// uniform in [0, 1) from the top 53 bits: the same on every standard library
double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

std::string num(double v, int digits)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    return buf;
}

// Random sequential addition in a column of width x top, a cell grid of one largest diameter for
// the overlap test; clearance as for the lattice.
void place_randomly(const GenerateSpec& spec, double width, double max_radius, double clearance, std::mt19937_64& rng,
                    GenerateResult& result)
{
    std::vector<double> radii(spec.count);
    double area = 0;
    for (double& r : radii) {
        r = spec.radius * (1 + spec.radius_spread * (2 * uniform01(rng) - 1));
        area += pi * r * r;
    }
    double top = std::max(area / (width * kRandomFraction), 2 * max_radius + 2 * clearance);
    const double cell = 2 * max_radius + 2 * clearance;
    const int columns = std::max(1, int(width / cell));
    std::vector<std::vector<int>> grid;   // disc indices by cell (row * columns + column); rows grow with the column
    auto cell_of = [&](double x, double y) {
        const int cx = std::min(columns - 1, std::max(0, int(x / width * columns)));
        return std::pair<int, int>(cx, int(y / cell));
    };
    std::vector<Disc> placed;
    for (double r : radii) {
        for (int tries = 0;; ++tries) {
            if (tries == kRandomTries) {
                top += cell;
                tries = 0;
            }
            const double lo = r + clearance, x_hi = width - r - clearance, y_hi = top - r - clearance;
            if (x_hi < lo) throw std::invalid_argument("container too narrow for random placement");
            const double x = lo + (x_hi - lo) * uniform01(rng);
            const double y = lo + std::max(0.0, y_hi - lo) * uniform01(rng);
            const auto [cx, cy] = cell_of(x, y);
            bool free = true;
            // the 3 x 3 neighbourhood of cells
            for (int gy = std::max(0, cy - 1); free && gy <= cy + 1 && gy < int(grid.size() / columns); ++gy)
                for (int gx = std::max(0, cx - 1); free && gx <= std::min(columns - 1, cx + 1); ++gx)
                    for (int j : grid[std::size_t(gy) * columns + gx]) {
                        const double dx = placed[j].x - x, dy = placed[j].y - y, reach = placed[j].radius + r + 2 * clearance;
                        if (dx * dx + dy * dy < reach * reach) { free = false; break; }
                    }
            if (!free) continue;
            if (std::size_t(cy + 1) * columns > grid.size()) grid.resize(std::size_t(cy + 1) * columns);
            grid[std::size_t(cy) * columns + cx].push_back(int(placed.size()));
            Disc d;
            d.x = x;
            d.y = y;
            d.radius = r;
            placed.push_back(d);
            break;
        }
    }
    for (const Disc& d : placed) result.discs.add(d);
    result.region_top = top;
    result.packing_fraction_region = area / (width * top);
}

} // namespace

GenerateResult generate_sample(const GenerateSpec& spec, double width, double height, std::uint64_t seed)
{
    if (spec.count < 0) throw std::invalid_argument("sample.generate.count must be >= 0");
    if (!(spec.radius > 0) || !std::isfinite(spec.radius))
        throw std::invalid_argument("sample.generate.radius must be a finite number > 0");
    if (!(spec.radius_spread >= 0 && spec.radius_spread < 1))
        throw std::invalid_argument("sample.generate.radius_spread must be in [0, 1)");
    if (!(height > 0) || !std::isfinite(height) || !std::isfinite(width))
        throw std::invalid_argument("container width and height must be finite numbers > 0");

    const double max_radius = spec.radius * (1 + spec.radius_spread);
    if (!(width >= kMinSpacing * max_radius))
        throw std::invalid_argument("container width " + num(width, 6) + " m is narrower than one disc with its room (" +
                                    num(kMinSpacing * max_radius, 6) + " m)");

    GenerateResult result;
    if (spec.count == 0) return result;
    if (spec.random) {
        std::mt19937_64 rng(seed);
        place_randomly(spec, width, max_radius, kClearance * max_radius, rng, result);
        return result;
    }
    const Lattice lattice = choose_lattice(max_radius, width, height, spec.count);
    const double clearance = kClearance * max_radius;

    std::mt19937_64 rng(seed);
    double disc_area = 0;  // m^2
    int remaining = spec.count;
    for (int row = 0; remaining > 0; ++row) {
        const int sites = lattice.per_row(row);
        const int placed = std::min(sites, remaining);
        for (int k = 0; k < placed; ++k) {
            // a partial last row spreads its discs evenly over its sites
            const int i = placed == sites ? k : static_cast<int>((2LL * k + 1) * sites / (2LL * placed));
            Disc d;
            d.radius = spec.radius * (1 + spec.radius_spread * (2 * uniform01(rng) - 1));
            // uniform displacement within the free room (a disc of radius room), by rejection
            const double room = 0.5 * lattice.spacing - d.radius - clearance;
            double u, v;
            do {
                u = 2 * uniform01(rng) - 1;
                v = 2 * uniform01(rng) - 1;
            } while (u * u + v * v >= 1);
            d.x = lattice.x(row, i) + room * u;
            d.y = lattice.y(row) + room * v;
            result.discs.add(d);
            disc_area += pi * d.radius * d.radius;
        }
        remaining -= placed;
    }
    result.region_top = lattice.top();
    result.packing_fraction_region = disc_area / (width * result.region_top);
    return result;
}

int largest_fitting_count(const GenerateSpec& spec, double width, double height)
{
    const double max_radius = spec.radius * (1 + spec.radius_spread);
    if (spec.random) {
        // E[r^2] of radii uniform in radius * [1 - s, 1 + s] is radius^2 (1 + s^2 / 3)
        const double mean_area = pi * spec.radius * spec.radius * (1 + spec.radius_spread * spec.radius_spread / 3);
        return static_cast<int>(std::floor(kRandomFraction * width * height / mean_area));
    }
    // the closest lattice: rows whose room ends below height, filled completely
    const Lattice l = make_lattice(kMinSpacing * max_radius, width, 1);
    if (height < l.spacing) return 0;
    const int rows = static_cast<int>(std::floor((height - l.spacing) / l.pitch + 1e-9)) + 1;
    return (rows / 2) * (l.per_even + l.per_odd) + (rows % 2 ? l.per_even : 0);
}

std::string check_discs(const Particles& p, double width, double /*height: the box is open-topped*/)
{
    const std::size_t n = p.size();
    if (n == 0) return "";
    if (!(width > 0) || !std::isfinite(width)) return "container width " + num(width, 6) + " m must be a finite number > 0";

    // each disc alone: finite, positive radius, between the walls and above the floor
    double max_radius = 0, top = 0;  // m
    for (std::size_t i = 0; i < n; ++i) {
        const std::string name = "disc " + std::to_string(p.id_of(i));
        const double x = p.x[i], y = p.y[i], r = p.radius[i];
        if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(r))
            return name + " has a non-finite position or radius (x " + num(x, 6) + ", y " + num(y, 6) + ", r " + num(r, 6) + ")";
        if (!(r > 0)) return name + " has radius " + num(r, 6) + " m (must be > 0)";
        if (x - r < 0 || x + r > width)
            return name + " at x = " + num(x, 6) + " m with radius " + num(r, 6) + " m crosses a side wall (centre must be in [r, " +
                   num(width, 6) + " - r])";
        if (y - r < 0) return name + " at y = " + num(y, 6) + " m with radius " + num(r, 6) + " m is below the floor (y must be >= r)";
        max_radius = std::max(max_radius, r);
        top = std::max(top, y + r);
    }

    // bin the discs into square cells no smaller than the largest contact distance; the cell is also
    // large enough that there are at most about 3 n cells however far apart the discs are
    const double dn = static_cast<double>(n);
    const double cell = std::max({2 * max_radius, std::sqrt(width * top / dn), top / dn, width / dn});  // m
    const std::size_t nx = static_cast<std::size_t>(width / cell) + 1;
    const std::size_t ny = static_cast<std::size_t>(top / cell) + 1;
    auto cell_x = [&](std::size_t i) { return std::min(nx - 1, static_cast<std::size_t>(p.x[i] / cell)); };
    auto cell_y = [&](std::size_t i) { return std::min(ny - 1, static_cast<std::size_t>(p.y[i] / cell)); };
    std::vector<std::size_t> start(nx * ny + 1, 0), members(n);
    for (std::size_t i = 0; i < n; ++i) ++start[cell_y(i) * nx + cell_x(i) + 1];
    for (std::size_t c = 0; c < nx * ny; ++c) start[c + 1] += start[c];
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) members[fill[cell_y(i) * nx + cell_x(i)]++] = i;

    // every pair in neighbouring cells once (j > i); keep the deepest overlap
    std::size_t pairs = 0, worst_i = 0, worst_j = 0;
    double worst = 0;  // m
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t cx = cell_x(i), cy = cell_y(i);
        for (std::size_t gy = (cy == 0 ? 0 : cy - 1); gy <= std::min(ny - 1, cy + 1); ++gy) {
            for (std::size_t gx = (cx == 0 ? 0 : cx - 1); gx <= std::min(nx - 1, cx + 1); ++gx) {
                const std::size_t c = gy * nx + gx;
                for (std::size_t m = start[c]; m < start[c + 1]; ++m) {
                    const std::size_t j = members[m];
                    if (j <= i) continue;
                    const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i];
                    const double reach = p.radius[i] + p.radius[j];
                    if (dx * dx + dy * dy >= reach * reach) continue;
                    const double depth = reach - std::sqrt(dx * dx + dy * dy);
                    if (pairs == 0 || depth > worst) {
                        worst = depth;
                        worst_i = i;
                        worst_j = j;
                    }
                    ++pairs;
                }
            }
        }
    }
    if (pairs == 0) return "";
    return "discs " + std::to_string(p.id_of(worst_i)) + " and " + std::to_string(p.id_of(worst_j)) + " overlap by " + num(worst, 2) +
           " m (" + std::to_string(pairs) + (pairs == 1 ? " overlapping pair)" : " overlapping pairs)");
}

} // namespace crushbox
