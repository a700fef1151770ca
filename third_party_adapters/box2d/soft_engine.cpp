// The soft engine (solver.method soft): crushbox's Engine on src/physics/soft_solver, with Box2D
// 2.4.1's broad phase (b2BroadPhase over a b2DynamicTree) finding the candidate pairs.
//
// Box2D keeps the part it does well: a proxy per disc, per wall box and per pile edge, fattened
// AABBs re-inserted only when a body leaves its fat box, and new pairs reported for moved proxies.
// The contact geometry and forces are computed by the solver in double precision, not by Box2D's
// float collide functions: a disc resting under its own weight overlaps by m g / kn = 1.4e-8 m
// (3 mm disc, paper stiffness), while floats 0.4 m from the origin are 3e-8 m apart, so float
// geometry would lose the very overlaps that carry a soft bed's weight (README, How it works).
// Broad-phase boxes are in solver.length_unit units (1 mm), where Box2D's 0.1 unit margin suits.
#include <box2d/b2_broad_phase.h>

#include <cassert>
#include <cmath>

#include "box2d/engines.hpp"
#include "model/z_order.hpp"
#include "physics/contact_summary.hpp"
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

class SoftEngine final : public Engine {
public:
    explicit SoftEngine(const EngineSettings& s) : settings_(s), per_unit_(1 / s.length_unit), solver_(s) {}

    // the disc's proxy is made at the next step, with the others added since (place_discs)
    void add_disc(const Disc& d, const ContactMaterial& material) override
    {
        solver_.add_disc(d, material, -1);
        centre_box_.emplace_back();
        unplaced_.push_back(d.id);
    }

    void remove_disc(std::int64_t id) override
    {
        const std::size_t slot = std::size_t(solver_.slot_of(id));
        const std::int32_t proxy = solver_.proxy(slot);
        if (proxy >= 0) broad_phase_.DestroyProxy(proxy);
        solver_.remove_disc(id);   // the last disc moves into the hole: its centre box with it
        centre_box_[slot] = centre_box_.back();
        centre_box_.pop_back();
        removed_ = true;
    }

    void add_wall(Wall wall, Eigen::Vector2d lo, Eigen::Vector2d hi, const ContactMaterial& material, bool) override
    {
        remove_wall(wall);
        solver_.set_wall(wall, lo, hi, material);
        wall_proxy_[int(wall)] = broad_phase_.CreateProxy(box(lo, hi), pack(Owner{BodyKind::wall, std::int64_t(wall), 0}));
    }

    void remove_wall(Wall wall) override
    {
        std::int32_t& proxy = wall_proxy_[int(wall)];
        if (proxy < 0) return;
        broad_phase_.DestroyProxy(proxy);
        proxy = -1;
        solver_.remove_wall(wall);
        removed_ = true;
    }

    void add_pile(int pile, const PileOutline& outline, Eigen::Vector2d position, const ContactMaterial& material) override
    {
        solver_.add_pile(pile, outline, position, material);
        if (std::size_t(pile) >= pile_proxies_.size()) pile_proxies_.resize(pile + 1);
        for (int e = 0; e < solver_.pile_edge_count(pile); ++e) {
            const auto ends = solver_.pile_edge(pile, e);
            pile_proxies_[pile].push_back(broad_phase_.CreateProxy(box(ends[0].cwiseMin(ends[1]), ends[0].cwiseMax(ends[1])),
                                                                   pack(Owner{BodyKind::pile, pile, e})));
        }
    }

    void move_wall_to(Wall wall, Eigen::Vector2d position) override { solver_.move_wall_to(wall, position); }
    void move_pile_to(int pile, Eigen::Vector2d position) override { solver_.move_pile_to(pile, position); }
    Eigen::Vector2d wall_position(Wall wall) const override { return solver_.wall_centre(wall); }
    Eigen::Vector2d pile_position(int pile) const override { return solver_.pile_position(pile); }

    void set_frictionless(bool frictionless) override
    {
        solver_.set_frictionless(frictionless);
        solver_.reset_energy_reference();
    }

    void step() override
    {
        update_broad_phase();
        solver_.step();
        contacts_current_ = false;
    }

    // built on demand (pictures, frames): a step's summary walks the solver's candidates instead
    const std::vector<ContactForce>& contacts() const override
    {
        if (!contacts_current_) report_contacts();
        return contacts_;
    }

    void summarize(const Particles& particles, int pile_count, ContactSummary& summary) const override
    {
        // the solver's own, taken as it summed the forces: loads from its slots to the particles'
        if (const ContactSummary* own = solver_.step_summary(); own && own->load.size() == particles.size()) {
            // everything but the loads as it is; the loads moved from slots to particles
            static_cast<StepForces&>(summary) = *own;
            summary.piles.resize(std::size_t(pile_count));
            // the particles in the solver's slot order (the run adds and removes both alike): one copy
            if (solver_.slots_are(particles.id)) {
                summary.load = own->load;
                return;
            }
            summary.load.resize(particles.size());
            bool same_discs = true;
            for (std::size_t i = 0; i < particles.size() && same_discs; ++i) {
                const std::int64_t slot = solver_.slot_of(particles.id[i]);
                if (slot >= 0) summary.load[i] = own->load[std::size_t(slot)];
                else same_discs = false;   // not the solver's discs: the walk below
            }
            if (same_discs) return;
        }
        // after a breakage pass: a walk over the candidates (the same sums, in the same order)
        begin_summary(particles.size(), pile_count, summary);
        for (const SoftContact& c : solver_.candidates()) {
            if (!c.touching || !(c.normal_N > 0)) continue;
            add_to_summary(summary, particles, BodyRef{BodyKind::disc, c.key.a, Face::tip}, BodyRef{c.key.kind, c.key.b, c.face},
                           c.normal_N, c.shear_N, c.normal, c.key.kind == BodyKind::disc ? c.overlap_fraction : std::nan(""));
        }
    }

    void read_discs(Particles& p) const override
    {
        const std::int64_t n = std::int64_t(p.size());
        const bool in_slot_order = solver_.slots_are(p.id);   // then slot i is particle i: no look-up
#pragma omp parallel for schedule(static) num_threads(settings_.threads) if (solver_.threaded())
        for (std::int64_t i = 0; i < n; ++i) {
            const std::size_t slot = in_slot_order ? std::size_t(i) : std::size_t(solver_.slot_of(p.id[i]));
            const Eigen::Vector2d x = solver_.position(slot), v = solver_.velocity(slot);
            p.x[i] = x.x();
            p.y[i] = x.y();
            p.vx[i] = v.x();
            p.vy[i] = v.y();
            p.omega[i] = solver_.spin(slot);
        }
    }

    const EngineSettings& settings() const override { return settings_; }
    void set_time_step(double seconds) override
    {
        settings_.time_step = seconds;
        solver_.set_time_step(seconds);
    }
    std::vector<ShearSpring> shear_springs() const override { return solver_.shear_springs(); }
    void set_shear_springs(const std::vector<ShearSpring>& springs) override { solver_.set_shear_springs(springs); }
    const EnergyBalance* energy() const override { return &solver_.energy(); }
    bool last_step_threaded() const override { return solver_.last_step_threaded(); }
    bool state_exported() const override { return true; }

    // b2BroadPhase::UpdatePairs reports each new pair of overlapping fat boxes here
    void AddPair(void* user_a, void* user_b)
    {
        Owner a = unpack(user_a), b = unpack(user_b);
        if (a.kind != BodyKind::disc) std::swap(a, b);
        if (a.kind != BodyKind::disc) return;   // walls and piles do not meet each other
        if (b.kind == BodyKind::disc && b.index < a.index) std::swap(a, b);
        SoftContact c;
        c.key = PairKey{a.index, b.kind, b.index, b.feature};
        c.proxy_a = proxy_of(a);
        c.proxy_b = proxy_of(b);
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
        const b2AABB& fat = broad_phase_.GetFatAABB(solver_.proxy(slot));
        const double unit = settings_.length_unit, r = solver_.radius(slot);
        auto inward = [&](float edge, double by) {
            const double m = double(edge) * unit;
            return m + by + (by > 0 ? 1 : -1) * centre_guard * std::abs(m);
        };
        centre_box_[slot] = CentreBox{inward(fat.lowerBound.x, r), inward(fat.lowerBound.y, r), inward(fat.upperBound.x, -r),
                                      inward(fat.upperBound.y, -r)};
    }

    std::int32_t proxy_of(const Owner& o) const
    {
        switch (o.kind) {
        case BodyKind::disc: return solver_.proxy(std::size_t(solver_.slot_of(o.index)));
        case BodyKind::wall: return wall_proxy_[o.index];
        case BodyKind::pile: return pile_proxies_[o.index][o.feature];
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
            const std::int32_t proxy = broad_phase_.CreateProxy(skin_box(slot), pack(Owner{BodyKind::disc, solver_.id_of(slot), 0}));
            solver_.set_proxy(slot, proxy);
            keep_centre_box(slot);
        }
    }

    // proxies follow their bodies (Box2D re-inserts only those that left their fat boxes); new
    // pairs join the solver's candidates, pairs whose fat boxes parted leave them
    void update_broad_phase()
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
            const Eigen::Vector2d v = solver_.velocity(slot) * (settings_.time_step * per_unit_);
            move(solver_.proxy(slot), skin_box(slot), b2Vec2(float(v.x()), float(v.y())));
            keep_centre_box(slot);
        };
        const std::int64_t n = std::int64_t(solver_.disc_count());
        if (solver_.threaded()) {
            left_.resize(std::size_t(n));
#pragma omp parallel for schedule(static) num_threads(settings_.threads)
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
            solver_.drop_candidates([this](std::int32_t a, std::int32_t b) {
                const bool moved = (std::size_t(a) < moved_.size() && moved_[a]) || (std::size_t(b) < moved_.size() && moved_[b]);
                return !moved || broad_phase_.TestOverlap(a, b);
            }, removed_);
            moved_.assign(moved_.size(), 0);
            moves_pending_ = false;
            steps_since_drop_ = 0;
        }
        removed_ = false;
    }

    // the loaded contacts, in the solver's key order
    void report_contacts() const
    {
        contacts_.clear();
        for (const SoftContact& c : solver_.candidates()) {
            const std::int64_t slot_a = solver_.slot_of(c.key.a);   // current, also after a breakage pass
            if (!c.touching || !(c.normal_N > 0) || slot_a < 0) continue;
            ContactForce f;
            f.a = BodyRef{BodyKind::disc, c.key.a, Face::tip};
            f.b = BodyRef{c.key.kind, c.key.b, c.face};
            f.normal_N = c.normal_N;
            f.tangent_N = c.shear_N;
            // midway through the overlap, from a's centre at the end of the step (the force was taken
            // at its start: dt |v| apart, below a picture's or frame's resolution)
            f.point = solver_.position(std::size_t(slot_a)) + c.lever_a * c.normal;
            f.normal = c.normal;
            contacts_.push_back(f);
        }
        contacts_current_ = true;
    }

    EngineSettings settings_;
    double per_unit_;                                 // broad-phase length units (solver.length_unit) per m
    SoftSolver solver_;
    b2BroadPhase broad_phase_;
    std::array<std::int32_t, 4> wall_proxy_{-1, -1, -1, -1};
    std::vector<std::vector<std::int32_t>> pile_proxies_;   // per pile, per edge
    std::vector<SoftContact> fresh_;                  // scratch of update_broad_phase
    static constexpr int drop_every = 8;              // steps between passes that drop parted pairs
    std::vector<char> moved_;                         // by proxy: re-inserted since the last drop pass
    bool moves_pending_ = false;                      // a proxy was re-inserted since the last drop pass
    int steps_since_drop_ = 0;
    std::vector<char> left_;                          // by slot: left its fat box this step (threads)
    struct CentreBox {
        double lo_x = 0, lo_y = 0, hi_x = -1, hi_y = -1;   // m (empty until the disc has a proxy)
    };
    static constexpr double centre_guard = 1e-6;      // relative to the coordinate (the conversion rounds at 1e-16)
    std::vector<CentreBox> centre_box_;               // by slot (keep_centre_box; walls and piles ask Box2D)
    bool removed_ = false;                            // a body was removed since the last step
    std::vector<std::int64_t> unplaced_;              // ids of discs added since the last step (no proxy yet)
    mutable std::vector<ContactForce> contacts_;      // contacts(), built on demand
    mutable bool contacts_current_ = false;
};

} // namespace

std::unique_ptr<Engine> make_soft_engine(const EngineSettings& settings)
{
    return std::make_unique<SoftEngine>(settings);
}

} // namespace crushbox
