#pragma once
// The soft method's solver (solver.method soft): discs on PFC's linear contacts (linear_contact.hpp),
// explicit central-difference (leapfrog) integration with PFC's local damping, static or kinematic
// walls, kinematic piles. Plain code in double precision: the candidate pairs come from outside
// (soft_engine.cpp takes them from a broad phase, broad_phase.hpp: Box2D's in the program).
//
// One step (PFC's cycle):   forces at x(t) with v(t - dt/2)  ->  v(t + dt/2) = v + dt F_damped / m
//                           ->  x(t + dt) = x + dt v(t + dt/2)  ->  walls and piles to their targets
// Every sum is taken in an order fixed by the contacts' keys and the disc slots, never by threads
// or by the broad phase's history, so results do not depend on solver.threads and a resumed run
// repeats an uninterrupted one.
//
// Multi-rate (solver.multirate_levels, docs/multirate.md; soft_multirate.cpp): a disc whose stable
// step is shorter than the step moves at step / 2^L, and each contact is taken at the finer level of
// its two discs, its impulse given to both at its own instants (an asynchronous leapfrog). A step
// whose discs all need level 0, with each other and with walls and piles, is the one-rate step above.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "model/slot_map.hpp"
#include "physics/contact_summary.hpp"
#include "physics/engine.hpp"
#include "physics/soft_contact.hpp"

namespace crushbox {

class SoftSolver {
public:
    explicit SoftSolver(const EngineSettings& settings);

    // bodies; a disc's slot is stable until a removal moves the last disc into the hole (slots())
    void add_disc(const Disc& disc, const ContactMaterial& material);
    // returns the hole the last disc moved into (SlotMap::remove)
    std::size_t remove_disc(std::int64_t id);
    void set_wall(Wall wall, Eigen::Vector2d lo, Eigen::Vector2d hi, const ContactMaterial& material);
    void remove_wall(Wall wall);
    // pile edges in the pile frame (a loop's edge i joins vertex i and i + 1), with their faces
    void add_pile(int pile, const PileOutline& outline, Eigen::Vector2d position, const ContactMaterial& material);
    void move_wall_to(Wall wall, Eigen::Vector2d centre);
    void move_pile_to(int pile, Eigen::Vector2d position);
    void set_frictionless(bool frictionless) { frictionless_ = frictionless; }
    void set_time_step(double seconds)
    {
        settings_.time_step = seconds;
        for (std::size_t i = 0; i < discs_.size(); ++i) {
            levels_[i] = level_of(discs_[i], disc_stiffness());
            body_levels_[i] = level_of(discs_[i], settings_.stiffest_contact);
        }
    }
    void set_local_damping(double alpha) { settings_.damping = alpha; }
    // candidates: new pairs from the broad phase (duplicates and known pairs are fine), then those
    // whose bodies' boxes no longer overlap are dropped by `still_close(contact)`
    void add_candidates(std::vector<SoftContact>& fresh);
    // (`bodies_removed`: a body was removed since the last call, so its pairs go too)
    template <class StillClose> void drop_candidates(StillClose still_close, bool bodies_removed);

    void step();
    // whether a step uses the threads (solver.threads > 1, from solver.threads_from candidate pairs)
    bool threaded() const { return settings_.threads > 1 && contacts_.size() >= settings_.threads_from; }
    // whether the last step() did
    bool last_step_threaded() const { return last_step_threaded_; }
    int last_step_levels() const { return last_step_levels_; }

    // read-out
    const EngineSettings& settings() const { return settings_; }
    std::size_t disc_count() const { return discs_.size(); }
    const SlotMap& slots() const { return slots_; }
    std::int64_t slot_of(std::int64_t id) const { return slots_.slot_of(id); }
    std::int64_t id_of(std::size_t slot) const { return slots_.id_of(slot); }
    Eigen::Vector2d position(std::size_t slot) const { return {discs_[slot].x, discs_[slot].y}; }
    Eigen::Vector2d velocity(std::size_t slot) const { return {discs_[slot].vx, discs_[slot].vy}; }
    double spin(std::size_t slot) const { return discs_[slot].w; }
    double radius(std::size_t slot) const { return discs_[slot].r; }
    bool has_wall(Wall wall) const { return walls_[int(wall)].present; }
    Eigen::Vector2d wall_centre(Wall wall) const { return 0.5 * (walls_[int(wall)].lo + walls_[int(wall)].hi); }
    Eigen::Vector2d wall_lo(Wall wall) const { return walls_[int(wall)].lo; }
    Eigen::Vector2d wall_hi(Wall wall) const { return walls_[int(wall)].hi; }
    Eigen::Vector2d pile_position(int pile) const { return piles_.at(pile).position; }
    // a pile edge's end points in the world (m)
    std::array<Eigen::Vector2d, 2> pile_edge(int pile, int edge) const;
    int pile_edge_count(int pile) const { return int(piles_.at(pile).edges.size()); }
    const std::vector<SoftContact>& candidates() const { return contacts_; }
    // the last step's contact summary, taken while its forces were summed (loads by the solver's disc
    // slots); nullptr once a body was added or removed since
    const ContactSummary* step_summary() const { return summary_current_ ? &summary_ : nullptr; }
    const EnergyBalance& energy() const { return energy_; }
    // the reference of the energy check is taken again (bodies or friction changed)
    void reset_energy_reference() { reset_energy_ = true; }

    std::vector<ShearSpring> shear_springs() const;
    void set_shear_springs(const std::vector<ShearSpring>& springs);

private:
    struct Box {
        bool present = false;
        Eigen::Vector2d lo{0, 0}, hi{0, 0};      // m
        Eigen::Vector2d velocity{0, 0};          // m/s, this step
        Eigen::Vector2d target_centre{0, 0};
        ContactMaterial material;
    };
    struct Edge {
        Eigen::Vector2d p0, p1;                  // m, pile frame
        Face face = Face::tip;
        bool start_is_tip_corner = false;        // vertex p0 belongs to a tip face
    };
    struct Pile {
        std::vector<Edge> edges;
        Eigen::Vector2d position{0, 0}, velocity{0, 0}, target{0, 0};
        ContactMaterial material;
    };

    // the contact walk (soft_contact_forces.cpp)
    void cache_law(SoftContact& c) const;
    // at the step's start, or `tau` s into it (multi-rate sub-steps: walls and piles moved on), over `dt` s
    bool contact_force(SoftContact& c, ContactLoad& out, double dt, double tau) const;
    bool contact_force_at(SoftContact& c, ContactLoad& out, double dt, double tau) const;
    void apply(const SoftContact& c, const ContactLoad& load, double& work);
    void add_body_side(const SoftContact& c, const ContactLoad& load, double& work);
    void contact_forces_serial();
    void contact_forces_threaded();
    void build_incidence();
    void integrate(bool parallel);
    void finish_step();
    // multi-rate (soft_multirate.cpp): each contact's level; the finest one, or any disc's own if finer
    int assign_contact_levels();
    // whether a disc needs a finer step than time_step, on a contact with a disc, a wall or a pile
    bool needs_sub_steps() const;
    void step_multirate(int top);
    void summarize_contact(const SoftContact& c, const ContactLoad& load);

    // one disc: the first cache line holds what a contact and the broad phase read
    struct DiscState {
        double x = 0, y = 0;           // m
        double vx = 0, vy = 0, w = 0;  // m/s, rad/s (mid-step)
        double r = 0;                  // m
        double inv_mass = 0;           // 1/kg, inertial
        double inv_inertia = 0;        // 1/(kg m^2), inertial
        double mass = 0;               // kg, true (gravity)
        double inertial_mass = 0, inertia = 0;   // kg, kg m^2
        double kn = 0, ks = 0, mu = 0; // N/m, N/m, friction
    };
    void refresh_contacts();
    // the level a disc needs on a contact of stiffness k (N/m); its own level is that of a contact with another disc
    int level_of(const DiscState& d, double k) const;
    double disc_stiffness() const { return settings_.stiffest_disc_contact > 0 ? settings_.stiffest_disc_contact : settings_.stiffest_contact; }

    EngineSettings settings_;
    Eigen::Vector2d gravity_;
    bool frictionless_ = false;
    bool reset_energy_ = true;
    bool contacts_stale_ = false;                   // a removal moved a disc, or a wall or pile was made: contacts' slots and laws to refresh
    SlotMap slots_;                                 // disc id <-> slot of every per-disc array here
    std::vector<DiscState> discs_;                  // by slot
    // what the contacts of this step put on a disc (one line per disc: a contact adds to two)
    struct DiscSum {
        double fx = 0, fy = 0;          // N
        double torque = 0;              // N m
        double elastic_J = 0;           // J, the springs of the contacts where the disc is a
    };
    std::vector<DiscSum> sums_;                     // by slot (multi-rate: impulses, N s and N m s)
    std::vector<std::uint8_t> levels_;              // by slot: the disc's multi-rate level (and of its contacts with discs)
    std::vector<std::uint8_t> body_levels_;         // by slot: the level of its contacts with walls and piles
    // multi-rate step: the contacts of each level in key order, each disc's sub-step, the discs to kick
    std::vector<std::vector<std::uint32_t>> by_level_;
    // the contacts of the levels above 0 copied in the order the sub-steps take them (level by level,
    // key order), with room for their loads, so that the many sub-steps walk memory in order; what
    // the sub-steps change copied back after
    std::vector<SoftContact> packed_contacts_;
    std::vector<ContactLoad> packed_loads_;
    std::vector<std::size_t> packed_begin_;         // by level: where its contacts start in packed_contacts_
    std::vector<std::int32_t> sub_step_;            // by slot: the sub-step of its last kick
    std::vector<std::array<double, 2>> anchor_;     // by slot: m, its position then
    std::vector<std::vector<std::uint32_t>> fine_discs_;   // the discs of each level above 0
    std::vector<DiscSum> forces_;                   // by slot: the forces of the contacts taken this sub-step, N and N m
    // breakage.judge_sub_steps: a finer disc's load at this sub-step, and its most critical one so far
    std::vector<LoadState> instant_load_, critical_load_;   // by slot
    std::vector<std::uint8_t> critical_found_;      // by slot
    std::vector<std::uint32_t> kicks_;
    std::vector<std::uint8_t> kicked_;              // by slot
    int last_step_levels_ = 0;
    std::array<Box, 4> walls_{};
    std::vector<Pile> piles_;
    std::vector<SoftContact> contacts_;             // sorted by key
    std::vector<SoftContact> pending_springs_;      // sorted by key: restored springs the broad phase has not found yet
    // threads (contact_forces_threaded): each contact's load, then sums by disc over its contacts in key order
    std::vector<ContactLoad> loads_;                // by contact
    std::vector<std::uint32_t> incident_begin_;     // by slot, into incident_ (one more than the discs)
    std::vector<std::uint32_t> incident_;           // contact index * 2 + (1: the disc is b), key order per disc
    std::vector<std::uint32_t> body_contacts_;      // contacts with a wall or pile, key order
    bool incidence_stale_ = true;                   // contacts were added, dropped or re-slotted
    EnergyBalance energy_;
    ContactSummary summary_;                        // step_summary()
    bool summary_current_ = false;
    bool last_step_threaded_ = false;
};

template <class StillClose> void SoftSolver::drop_candidates(StillClose still_close, bool bodies_removed)
{
    std::size_t keep = 0;
    for (std::size_t i = 0; i < contacts_.size(); ++i) {
        const SoftContact& c = contacts_[i];
        const bool alive = !bodies_removed || (slot_of(c.key.a) >= 0 && (c.key.kind != BodyKind::disc || slot_of(c.key.b) >= 0) &&
                                               (c.key.kind != BodyKind::wall || walls_[c.key.b].present));
        if (!alive || !still_close(c)) continue;
        if (keep != i) contacts_[keep] = c;   // most contacts stay where they are
        ++keep;
    }
    if (keep != contacts_.size()) incidence_stale_ = true;
    contacts_.resize(keep);
}

} // namespace crushbox
