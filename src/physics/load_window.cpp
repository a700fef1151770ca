#include "physics/load_window.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "model/constants.hpp"

namespace crushbox {
namespace {

auto ordered(const BodyRef& r) { return std::make_tuple(int(r.kind), r.index, int(r.face)); }

} // namespace

bool LoadWindow::Key::operator==(const Key& o) const { return ordered(a) == ordered(o.a) && ordered(b) == ordered(o.b); }

std::size_t LoadWindow::KeyHash::operator()(const Key& k) const
{
    std::uint64_t h = 1469598103934665603ull;   // FNV-1a over the fields
    for (std::uint64_t v : {std::uint64_t(k.a.kind), std::uint64_t(k.a.index), std::uint64_t(k.a.face),
                            std::uint64_t(k.b.kind), std::uint64_t(k.b.index), std::uint64_t(k.b.face)})
        h = (h ^ v) * 1099511628211ull;
    return std::size_t(h);
}

LoadWindow::Key LoadWindow::key_of(const BodyRef& a, const BodyRef& b)
{
    // the disc of lower id first, so that Box2D's fixture order does not matter
    return ordered(b) < ordered(a) ? Key{b, a} : Key{a, b};
}

void LoadWindow::advance() { ++now_; }

double LoadWindow::average(const BodyRef& a, const BodyRef& b, double force_N, double dt, double window_s)
{
    auto [it, inserted] = entries_.try_emplace(key_of(a, b));
    Entry& e = it->second;
    if (!inserted && e.step == now_) return e.average_N;
    const double decay = std::exp(-dt / window_s);
    // F_avg(k) = a^n F_avg(k - n) + (1 - a) F(k), n steps since the last load (a new contact: 0)
    const double before = inserted ? 0.0 : e.average_N * std::pow(decay, double(now_ - e.step));
    e.average_N = before + (1.0 - decay) * force_N;
    e.decay = decay;
    e.window_steps = window_s / dt;
    e.step = now_;
    return e.average_N;
}

double LoadWindow::recent(const BodyRef& a, const BodyRef& b) const
{
    const auto it = entries_.find(key_of(a, b));
    if (it == entries_.end()) return 0;
    const Entry& e = it->second;
    const double age = double(now_ - e.step);
    if (age == 0 || age > e.window_steps) return age == 0 ? e.average_N : 0.0;
    return e.average_N * std::pow(e.decay, age);
}

void LoadWindow::prune(double negligible_N)
{
    for (auto it = entries_.begin(); it != entries_.end();) {
        const Entry& e = it->second;
        if (e.step < now_ && e.average_N * std::pow(e.decay, double(now_ - e.step)) < negligible_N) it = entries_.erase(it);
        else ++it;
    }
}

std::vector<WindowedLoad> LoadWindow::records() const
{
    std::vector<WindowedLoad> out;
    out.reserve(entries_.size());
    for (const auto& [k, e] : entries_) out.push_back(WindowedLoad{k.a, k.b, e.average_N, e.decay, e.window_steps, now_ - e.step});
    std::sort(out.begin(), out.end(), [](const WindowedLoad& x, const WindowedLoad& y) {
        return std::make_tuple(ordered(x.a), ordered(x.b)) < std::make_tuple(ordered(y.a), ordered(y.b));
    });
    return out;
}

void LoadWindow::set_records(const std::vector<WindowedLoad>& records)
{
    entries_.clear();
    for (const WindowedLoad& r : records) entries_[key_of(r.a, r.b)] = Entry{r.average_N, r.decay, r.window_steps, now_ - r.age};
}

double load_window_seconds(double contact_times, double mass_a_kg, double mass_b_kg, double kn)
{
    // the reduced mass; a wall or pile does not move under the disc
    const double m_eff = mass_b_kg > 0 ? mass_a_kg * mass_b_kg / (mass_a_kg + mass_b_kg) : mass_a_kg;
    return contact_times * pi * std::sqrt(m_eff / kn);
}

} // namespace crushbox
