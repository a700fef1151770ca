#pragma once
// breakage.load_window (docs/breakage.md, "The box2d load window"): the breakage rule reads each
// contact's normal force averaged over a fixed physical time instead of one step's.
//
// A rigid contact (box2d) stops an approaching disc within one step, so the force it reports,
// impulse / dt, grows without limit as dt falls, and so does the count of discs whose P1 exceeds
// the crushing force. The impulse itself, the momentum the contact passed on, does not depend on
// dt. Averaged over a window T longer than a step, the force of an impact of impulse J is about
// J / T whatever dt, and a steady force is itself: the breakage load then has a limit as dt -> 0.
// The window is a number of contact times, T = load_window x pi sqrt(m_eff / kn), the duration
// of an impact between the same bodies under the soft method's linear law (kn the series of the
// two bodies' normal stiffnesses, m_eff the reduced mass; a wall or pile counts as infinitely
// heavy), so that a rigid grain's breakage load sits where a soft grain's would.
//
// The average is exponential, the exact discretisation of dF/dt = (F - F_avg) / T for a force
// constant over each step:
//   F_avg(k) = a F_avg(k-1) + (1 - a) F(k),    a = exp(-dt / T)
// A contact not loaded for n steps decays as a^n (taken when it is next loaded).
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "model/bodies.hpp"

namespace crushbox {

class LoadWindow {
public:
    // the next step: contacts loaded now are averaged with this step's force
    void advance();
    // F_avg of the contact of `a` and `b` (either order) loaded with `force_N` this step under steps
    // of `dt` (s); asked again in the same step, the same value. `window_s()` gives the contact's
    // window (s), a function of the two bodies alone (ids are never reused): it is called when the
    // contact is new, and a = exp(-dt / T) is computed again only when dt changes.
    template <class WindowSeconds>
    double average(const BodyRef& a, const BodyRef& b, double force_N, double dt, WindowSeconds&& window_s)
    {
        auto [it, inserted] = entries_.try_emplace(key_of(a, b));
        Entry& e = it->second;
        if (!inserted && e.step == now_) return e.average_N;
        if (inserted || !(e.window_s > 0)) e.window_s = window_s();
        if (inserted || e.dt != dt) {
            e.decay = std::exp(-dt / e.window_s);
            e.window_steps = e.window_s / dt;
            e.dt = dt;
        }
        return load(e, inserted, force_N);
    }
    // the same with the window given (s)
    double average(const BodyRef& a, const BodyRef& b, double force_N, double dt, double window_s)
    {
        return average(a, b, force_N, dt, [window_s] { return window_s; });
    }
    // a contact not loaded this step: its decayed average if it was loaded within its window (the
    // breakage rule counts it as loaded: a rigid contact carries its load in some steps, not all),
    // else 0
    double recent(const BodyRef& a, const BodyRef& b) const;
    // forgets contacts whose average has decayed below `negligible_N` (N)
    void prune(double negligible_N);

    std::vector<WindowedLoad> records() const;           // sorted by the pair, for the checkpoint
    void set_records(const std::vector<WindowedLoad>&);  // as at the step records() was taken
    std::size_t size() const { return entries_.size(); }

private:
    // a body as one number: kind, index, face, in that order of significance (so that numbers sort
    // as the bodies do)
    struct Key {
        std::uint64_t a = 0, b = 0;
        bool operator==(const Key& o) const { return a == o.a && b == o.b; }
    };
    struct KeyHash {
        std::size_t operator()(const Key& k) const;
    };
    struct Entry {
        double average_N = 0;
        double decay = 0;
        double window_steps = 0;   // the window in steps (T / dt) of the last load
        long long step = 0;
        double window_s = 0;       // T, s (0: not known yet, as after set_records)
        double dt = 0;             // s, the step decay and window_steps were computed for
    };
    static Key key_of(const BodyRef& a, const BodyRef& b);
    // F_avg(k) = a^n F_avg(k - n) + (1 - a) F(k), n steps since the last load (a new contact: 0)
    double load(Entry& e, bool inserted, double force_N) const;

    long long now_ = 0;
    std::unordered_map<Key, Entry, KeyHash> entries_;   // only looked up; records() sorts
};

// s, the window of a contact: `contact_times` x pi sqrt(m_eff / kn); `mass_b_kg` <= 0 for a wall or pile
double load_window_seconds(double contact_times, double mass_a_kg, double mass_b_kg, double kn);

} // namespace crushbox
