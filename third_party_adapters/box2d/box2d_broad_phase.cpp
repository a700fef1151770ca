// The soft engine's broad phase (src/physics/broad_phase.hpp) on Box2D 2.4.1's b2BroadPhase over a
// b2DynamicTree: a proxy per disc, per wall box and per pile edge, fattened AABBs re-inserted only
// when a body leaves its fat box, and new pairs reported for moved proxies. Only which pairs are
// candidates comes from here: the solver (src/physics/soft_solver.hpp) computes the contacts in
// double precision, since floats 0.4 m from the origin are 3e-8 m apart while a disc resting under
// its own weight overlaps by m g / kn = 1.4e-8 m (README, How it works). Broad-phase boxes are in
// solver.length_unit units (1 mm), where Box2D's 0.1 unit margin suits.
#include <box2d/b2_broad_phase.h>

#include <cassert>
#include <cmath>

#include "box2d/engines.hpp"
#include "model/slot_map.hpp"
#include "model/z_order.hpp"
#include "physics/soft_engine.hpp"
#include "physics/soft_solver.hpp"

namespace crushbox {
namespace {

// A disc's proxy is its box grown by this fraction of its radius (then by Box2D's 0.1-unit margin),
// while the test of whether it left that box uses the disc's own box: a disc is re-inserted only
// after moving 0.3 r, like the skin of LAMMPS's neighbour lists. More pairs become candidates (those
// apart cost a squared distance each), far fewer re-insertions; the forces are the same bit for bit
// whatever the skin, since only touching pairs add anything, in key order.
constexpr double skin_fraction = 0.3;

// a proxy's owner packed in its user data: kind, feature (pile edge), index
constexpr int kind_shift = 60;
constexpr int feature_shift = 40;
constexpr std::uint64_t index_mask = (std::uint64_t(1) << feature_shift) - 1;
constexpr std::uint64_t feature_mask = (std::uint64_t(1) << (kind_shift - feature_shift)) - 1;

struct Owner {
    BodyKind kind;
    std::int64_t index;
    std::int32_t feature;
};

void* pack(Owner o)
{
    return reinterpret_cast<void*>(std::uintptr_t((std::uint64_t(o.kind) << kind_shift) |
                                                  ((std::uint64_t(o.feature) & feature_mask) << feature_shift) |
                                                  (std::uint64_t(o.index) & index_mask)));
}

Owner unpack(void* p)
{
    const std::uint64_t b = reinterpret_cast<std::uintptr_t>(p);
    return Owner{BodyKind((b >> kind_shift) & 0xF), std::int64_t(b & index_mask), std::int32_t((b >> feature_shift) & feature_mask)};
}

class Box2dBroadPhase final : public BroadPhase {
public:
    explicit Box2dBroadPhase(SoftSolver& solver) : solver_(solver), per_unit_(1 / solver.settings().length_unit) {}

    // the disc's proxy is made at the next update, with the others added since (place_discs)
    void disc_added(std::int64_t id) override
    {
        proxy_.push_back(-1);
        centre_box_.emplace_back();
        unplaced_.push_back(id);
    }

    void disc_removed(std::size_t hole) override
    {
        if (proxy_[hole] >= 0) broad_phase_.DestroyProxy(proxy_[hole]);
        SlotMap::fill_hole(proxy_, hole);   // the solver's last disc moved into the hole: its data with it
        SlotMap::fill_hole(centre_box_, hole);
        removed_ = true;
    }

    void wall_set(Wall wall) override
    {
        wall_proxy_[int(wall)] = broad_phase_.CreateProxy(box(solver_.wall_lo(wall), solver_.wall_hi(wall)),
                                                          pack(Owner{BodyKind::wall, std::int64_t(wall), 0}));
    }

    void wall_removed(Wall wall) override
    {
        std::int32_t& proxy = wall_proxy_[int(wall)];
        if (proxy < 0) return;
        broad_phase_.DestroyProxy(proxy);
        proxy = -1;
        removed_ = true;
    }

    void pile_added(int pile) override
    {
        if (std::size_t(pile) >= pile_proxies_.size()) pile_proxies_.resize(pile + 1);
        for (int e = 0; e < solver_.pile_edge_count(pile); ++e) {
            const auto ends = solver_.pile_edge(pile, e);
            pile_proxies_[pile].push_back(broad_phase_.CreateProxy(box(ends[0].cwiseMin(ends[1]), ends[0].cwiseMax(ends[1])),
                                                                   pack(Owner{BodyKind::pile, pile, e})));
        }
    }

    // b2BroadPhase::UpdatePairs reports each new pair of overlapping fat boxes here
    void AddPair(void* user_a, void* user_b)
    {
        Owner a = unpack(user_a), b = unpack(user_b);
        if (a.kind != BodyKind::disc) std::swap(a, b);
        if (a.kind != BodyKind::disc) return;   // walls and piles do not meet each other
        if (b.kind == BodyKind::disc && b.index < a.index) std::swap(a, b);
        SoftContact c;
        c.key = PairKey{a.index, b.kind, b.index, b.feature};
        fresh_.push_back(c);
    }

private:
    b2AABB box(Eigen::Vector2d lo, Eigen::Vector2d hi) const
    {
        b2AABB aabb;
        aabb.lowerBound = b2Vec2(float(lo.x() * per_unit_), float(lo.y() * per_unit_));
        aabb.upperBound = b2Vec2(float(hi.x() * per_unit_), float(hi.y() * per_unit_));
        return aabb;
    }
    b2AABB disc_box(Eigen::Vector2d centre, double r) const
    {
        return box(centre - Eigen::Vector2d(r, r), centre + Eigen::Vector2d(r, r));
    }
    // the box a disc's proxy is given: its own, grown by the skin
    b2AABB skin_box(std::size_t slot) const { return disc_box(solver_.position(slot), solver_.radius(slot) * (1 + skin_fraction)); }

    // where the centre of the disc in `slot` may go while its own box stays inside the fat box Box2D
    // just gave its proxy: the fat box (exact floats, in units) in metres, shrunk by the radius and
    // by a guard far above the rounding of that conversion, so that the test errs towards re-inserting
    void keep_centre_box(std::size_t slot)
    {
        const b2AABB& fat = broad_phase_.GetFatAABB(proxy_[slot]);
        const double unit = solver_.settings().length_unit, r = solver_.radius(slot);
        auto inward = [&](float edge, double by) {
            const double m = double(edge) * unit;
            return m + by + (by > 0 ? 1 : -1) * centre_guard * std::abs(m);
        };
        centre_box_[slot] = CentreBox{inward(fat.lowerBound.x, r), inward(fat.lowerBound.y, r), inward(fat.upperBound.x, -r),
                                      inward(fat.upperBound.y, -r)};
    }

    // the proxies of a contact's two bodies (present ones)
    std::int32_t proxy_a(const SoftContact& c) const { return proxy_[std::size_t(solver_.slot_of(c.key.a))]; }
    std::int32_t proxy_b(const SoftContact& c) const
    {
        switch (c.key.kind) {
        case BodyKind::disc: return proxy_[std::size_t(solver_.slot_of(c.key.b))];
        case BodyKind::wall: return wall_proxy_[c.key.b];
        case BodyKind::pile: return pile_proxies_[c.key.b][c.key.feature];
        }
        return -1;
    }

    // proxies for the discs added since the last step. Box2D's tree takes one leaf at a time, each
    // beside the node that grows least; a whole bed inserted in its file order (row by row) gives a
    // tree of overlapping boxes whose queries visit a large part of it, so the discs go in along a
    // Z-order curve (bench/broad_phase_order: tree quality 346 against 561 on the soft paper bed). Which
    // pairs are found does not depend on the order, so neither do the forces.
    void place_discs()
    {
        if (unplaced_.empty()) return;
        std::vector<std::size_t> slots;
        std::vector<Eigen::Vector2d> points;
        for (std::int64_t id : unplaced_) {
            const std::int64_t slot = solver_.slot_of(id);
            if (slot < 0) continue;   // removed again before a step
            slots.push_back(std::size_t(slot));
            points.push_back(solver_.position(std::size_t(slot)));
        }
        unplaced_.clear();
        for (std::size_t k : z_order(points)) {
            const std::size_t slot = slots[k];
            proxy_[slot] = broad_phase_.CreateProxy(skin_box(slot), pack(Owner{BodyKind::disc, solver_.id_of(slot), 0}));
            keep_centre_box(slot);
        }
    }

    // proxies follow their bodies (Box2D re-inserts only those that left their fat boxes); new
    // pairs join the solver's candidates, pairs whose fat boxes parted leave them
    void update() override
    {
        place_discs();
        bool any_moved = false;
        // a proxy still inside its fat box is left alone (most of a bed, most steps)
        auto move = [&](std::int32_t proxy, const b2AABB& aabb, b2Vec2 displacement) {
            broad_phase_.MoveProxy(proxy, aabb, displacement);
            if (std::size_t(proxy) >= moved_.size()) moved_.resize(2 * proxy + 1, 0);
            moved_[proxy] = 1;
            any_moved = true;
        };
        auto follow = [&](std::int32_t proxy, const b2AABB& aabb, b2Vec2 displacement) {
            if (!broad_phase_.GetFatAABB(proxy).Contains(aabb)) move(proxy, aabb, displacement);
        };
        // discs: the centre boxes kept here by slot, in a flat array, are read instead of Box2D's
        // tree nodes; with threads, which discs left theirs is judged in parallel, and they move in
        // slot order
        auto left_fat_box = [this](std::size_t slot) {
            const Eigen::Vector2d x = solver_.position(slot);
            const CentreBox& b = centre_box_[slot];
            return !((x.x() >= b.lo_x) & (x.x() <= b.hi_x) & (x.y() >= b.lo_y) & (x.y() <= b.hi_y));   // NaN: left
        };
        auto follow_disc = [&](std::size_t slot) {
            const Eigen::Vector2d v = solver_.velocity(slot) * (solver_.settings().time_step * per_unit_);
            move(proxy_[slot], skin_box(slot), b2Vec2(float(v.x()), float(v.y())));
            keep_centre_box(slot);
        };
        const std::int64_t n = std::int64_t(solver_.disc_count());
        if (solver_.threaded()) {
            left_.resize(std::size_t(n));
#pragma omp parallel for schedule(static) num_threads(solver_.settings().threads)
            for (std::int64_t slot = 0; slot < n; ++slot) left_[std::size_t(slot)] = left_fat_box(std::size_t(slot));
            for (std::int64_t slot = 0; slot < n; ++slot)
                if (left_[std::size_t(slot)]) follow_disc(std::size_t(slot));
        } else {
            for (std::int64_t slot = 0; slot < n; ++slot)
                if (left_fat_box(std::size_t(slot))) follow_disc(std::size_t(slot));
        }
        for (int w = 0; w < 4; ++w)
            if (wall_proxy_[w] >= 0) follow(wall_proxy_[w], box(solver_.wall_lo(Wall(w)), solver_.wall_hi(Wall(w))), b2Vec2(0, 0));
        for (std::size_t p = 0; p < pile_proxies_.size(); ++p)
            for (std::size_t e = 0; e < pile_proxies_[p].size(); ++e) {
                const auto ends = solver_.pile_edge(int(p), int(e));
                follow(pile_proxies_[p][e], box(ends[0].cwiseMin(ends[1]), ends[0].cwiseMax(ends[1])), b2Vec2(0, 0));
            }
        fresh_.clear();
        broad_phase_.UpdatePairs(this);
        solver_.add_candidates(fresh_);
        // only a pair with a re-inserted proxy can have parted (new and removed bodies were re-inserted
        // too). Parted pairs are dropped every drop_every steps, or at once when a body went: until
        // then they cost a squared distance each and add nothing (the same forces, bit for bit).
        moves_pending_ = moves_pending_ || any_moved;
        if (removed_ || (moves_pending_ && ++steps_since_drop_ >= drop_every)) {
            solver_.drop_candidates([this](const SoftContact& c) {
                const std::int32_t a = proxy_a(c), b = proxy_b(c);
                const bool moved = (std::size_t(a) < moved_.size() && moved_[a]) || (std::size_t(b) < moved_.size() && moved_[b]);
                return !moved || broad_phase_.TestOverlap(a, b);
            }, removed_);
            moved_.assign(moved_.size(), 0);
            moves_pending_ = false;
            steps_since_drop_ = 0;
        }
        removed_ = false;
    }

    SoftSolver& solver_;
    double per_unit_;                                 // broad-phase length units (solver.length_unit) per m
    b2BroadPhase broad_phase_;
    std::array<std::int32_t, 4> wall_proxy_{-1, -1, -1, -1};
    std::vector<std::vector<std::int32_t>> pile_proxies_;   // per pile, per edge
    std::vector<SoftContact> fresh_;                  // scratch of update
    static constexpr int drop_every = 8;              // steps between passes that drop parted pairs
    std::vector<char> moved_;                         // by proxy: re-inserted since the last drop pass
    bool moves_pending_ = false;                      // a proxy was re-inserted since the last drop pass
    int steps_since_drop_ = 0;
    std::vector<char> left_;                          // by slot: left its fat box this step (threads)
    struct CentreBox {
        double lo_x = 0, lo_y = 0, hi_x = -1, hi_y = -1;   // m (empty until the disc has a proxy)
    };
    static constexpr double centre_guard = 1e-6;      // relative to the coordinate (the conversion rounds at 1e-16)
    std::vector<std::int32_t> proxy_;                 // by the solver's slot (-1: none yet)
    std::vector<CentreBox> centre_box_;               // by slot (keep_centre_box; walls and piles ask Box2D)
    bool removed_ = false;                            // a body was removed since the last step
    std::vector<std::int64_t> unplaced_;              // ids of discs added since the last step (no proxy yet)
};

} // namespace

std::unique_ptr<Engine> make_soft_engine(const EngineSettings& settings)
{
    return make_soft_engine_on(settings, [](SoftSolver& solver) { return std::make_unique<Box2dBroadPhase>(solver); });
}

} // namespace crushbox
