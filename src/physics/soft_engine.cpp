// The soft engine: the Engine calls onto the soft solver and its broad phase, and the read-outs
// (positions, the step's contact summary, the loaded contacts) from the solver's slots to the
// particles'. The run adds and removes discs in the particles and the engine by the same calls in
// the same order, so their slot maps agree (model/slot_map.hpp) and a read-out copies slot by slot;
// an engine built otherwise (a test's, in another order) is read through the ids.
#include "physics/soft_engine.hpp"

#include <cmath>

#include "physics/contact_summary.hpp"
#include "physics/soft_solver.hpp"

namespace crushbox {
namespace {

class SoftEngine final : public Engine {
public:
    SoftEngine(const EngineSettings& s, const BroadPhaseFactory& broad_phase)
        : settings_(s), solver_(s), broad_phase_(broad_phase(solver_))
    {
    }

    void add_disc(const Disc& d, const ContactMaterial& material) override
    {
        solver_.add_disc(d, material);
        broad_phase_->disc_added(d.id);
    }

    void remove_disc(std::int64_t id) override { broad_phase_->disc_removed(solver_.remove_disc(id)); }

    void add_wall(Wall wall, Eigen::Vector2d lo, Eigen::Vector2d hi, const ContactMaterial& material, bool) override
    {
        remove_wall(wall);
        solver_.set_wall(wall, lo, hi, material);
        broad_phase_->wall_set(wall);
    }

    void remove_wall(Wall wall) override
    {
        if (!solver_.has_wall(wall)) return;
        broad_phase_->wall_removed(wall);
        solver_.remove_wall(wall);
    }

    void add_pile(int pile, const PileOutline& outline, Eigen::Vector2d position, const ContactMaterial& material) override
    {
        solver_.add_pile(pile, outline, position, material);
        broad_phase_->pile_added(pile);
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
        broad_phase_->update();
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
            if (solver_.slots() == particles.slots) {
                summary.load = own->load;
                return;
            }
            summary.load.resize(particles.size());
            bool same_discs = true;
            for (std::size_t i = 0; i < particles.size() && same_discs; ++i) {
                const std::int64_t slot = solver_.slot_of(particles.id_of(i));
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
        const bool in_slot_order = solver_.slots() == p.slots;   // then slot i is particle i: no look-up
#pragma omp parallel for schedule(static) num_threads(settings_.threads) if (solver_.threaded())
        for (std::int64_t i = 0; i < n; ++i) {
            const std::size_t slot = in_slot_order ? std::size_t(i) : std::size_t(solver_.slot_of(p.id_of(std::size_t(i))));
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
    void set_local_damping(double alpha) override
    {
        settings_.damping = alpha;
        solver_.set_local_damping(alpha);
    }
    std::vector<ShearSpring> shear_springs() const override { return solver_.shear_springs(); }
    void set_shear_springs(const std::vector<ShearSpring>& springs) override { solver_.set_shear_springs(springs); }
    const EnergyBalance* energy() const override { return &solver_.energy(); }
    bool last_step_threaded() const override { return solver_.last_step_threaded(); }
    int last_step_levels() const override { return solver_.last_step_levels(); }
    bool state_exported() const override { return true; }

private:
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
    SoftSolver solver_;
    std::unique_ptr<BroadPhase> broad_phase_;     // follows solver_'s bodies
    mutable std::vector<ContactForce> contacts_;  // contacts(), built on demand
    mutable bool contacts_current_ = false;
};

} // namespace

std::unique_ptr<Engine> make_soft_engine_on(const EngineSettings& settings, const BroadPhaseFactory& broad_phase)
{
    return std::make_unique<SoftEngine>(settings, broad_phase);
}

} // namespace crushbox
