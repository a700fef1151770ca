// What the order of insertion does to Box2D's broad-phase tree: a bed's discs put into a b2BroadPhase
// as the soft engine does (solver.length_unit 1 mm, each disc's box grown by the 0.3 r skin), once in
// the bed file's order and once in Z-order (src/model/z_order.hpp, what the soft engine uses), then
// every proxy's pairs found, as after each rebuild of the engine (every 1,000 steps).
//
//   broad_phase_order [BED [REPEATS]]     defaults scenarios/beds/paper_soft.bed, 5
//
// Prints, per order: Box2D's tree quality (GetTreeQuality: the summed perimeters of the tree's nodes
// over the root's; lower is better), its height, the pairs found (the same in both orders) and the
// time of the insertions and of the pair search, the median over the repeats, which alternate
// between the two orders so that load from other processes hits both alike. A benchmark: it prints
// numbers and asserts nothing.
#include <box2d/b2_broad_phase.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <numeric>
#include <string>
#include <vector>

#include "files/bed_file.hpp"
#include "model/input_error.hpp"
#include "model/z_order.hpp"

namespace {

using namespace crushbox;
using Clock = std::chrono::steady_clock;

constexpr double unit_m = 1e-3;          // solver.length_unit
constexpr double skin_fraction = 0.3;    // third_party_adapters/box2d/box2d_broad_phase.cpp
constexpr double wall_thickness_m = 0.02; // src/run/preparation.cpp

struct PairCounter {
    long pairs = 0;
    void AddPair(void*, void*) { ++pairs; }
};

struct Result {
    float quality = 0;
    int height = 0;
    long pairs = 0;
    double insert_s = 0, pairs_s = 0;
};

b2AABB box_of(double lo_x, double lo_y, double hi_x, double hi_y)
{
    b2AABB box;
    box.lowerBound.Set(float(lo_x / unit_m), float(lo_y / unit_m));
    box.upperBound.Set(float(hi_x / unit_m), float(hi_y / unit_m));
    return box;
}

Result build(const Bed& bed, const std::vector<std::size_t>& order)
{
    Result r;
    b2BroadPhase broad_phase;
    // the container first, as the engine is built: floor and side walls outside [0, width] x [0, height]
    const double t = wall_thickness_m, w = bed.width, h = bed.height;
    broad_phase.CreateProxy(box_of(-t, -t, w + t, 0), nullptr);
    broad_phase.CreateProxy(box_of(-t, 0, 0, h), nullptr);
    broad_phase.CreateProxy(box_of(w, 0, w + t, h), nullptr);
    const Particles& p = bed.discs;
    const auto t0 = Clock::now();
    for (std::size_t i : order) {
        const double half = p.radius[i] * (1 + skin_fraction);
        broad_phase.CreateProxy(box_of(p.x[i] - half, p.y[i] - half, p.x[i] + half, p.y[i] + half), nullptr);
    }
    const auto t1 = Clock::now();
    PairCounter counter;
    broad_phase.UpdatePairs(&counter);
    const auto t2 = Clock::now();
    r.quality = broad_phase.GetTreeQuality();
    r.height = broad_phase.GetTreeHeight();
    r.pairs = counter.pairs;
    r.insert_s = std::chrono::duration<double>(t1 - t0).count();
    r.pairs_s = std::chrono::duration<double>(t2 - t1).count();
    return r;
}

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v[v.size() / 2];
}

} // namespace

int main(int argc, char** argv)
{
    const std::string path = argc > 1 ? argv[1] : "scenarios/beds/paper_soft.bed";
    const int repeats = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
    Bed bed;
    try {
        bed = read_bed(path);
    } catch (const InputError& e) {
        std::fprintf(stderr, "broad_phase_order: %s\n", e.what());
        return 2;
    }
    const Particles& p = bed.discs;
    std::vector<std::size_t> file_order(p.size());
    std::iota(file_order.begin(), file_order.end(), std::size_t(0));
    std::vector<Eigen::Vector2d> points;
    for (std::size_t i = 0; i < p.size(); ++i) points.emplace_back(p.x[i], p.y[i]);
    const std::vector<std::size_t> curve = z_order(points);

    std::printf("bed %s: %zu discs, %d repeats\n", path.c_str(), p.size(), repeats);
    std::printf("%-8s %12s %7s %8s %14s %18s %16s\n", "order", "tree quality", "height", "pairs", "insert (ms)",
                "pair search (ms)", "per proxy (us)");
    struct Row { const char* name; const std::vector<std::size_t>* order; Result last; std::vector<double> insert, search; };
    Row rows[] = {{"file", &file_order, {}, {}, {}}, {"z-order", &curve, {}, {}, {}}};
    for (int k = 0; k < repeats; ++k)
        for (Row& row : rows) {
            row.last = build(bed, *row.order);
            row.insert.push_back(row.last.insert_s);
            row.search.push_back(row.last.pairs_s);
        }
    for (const Row& row : rows)
        std::printf("%-8s %12.1f %7d %8ld %14.2f %18.2f %16.2f\n", row.name, row.last.quality, row.last.height, row.last.pairs,
                    1e3 * median(row.insert), 1e3 * median(row.search), 1e6 * median(row.search) / double(p.size()));
    return 0;
}
