#include "physics/load_window.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "model/constants.hpp"

namespace crushbox {
namespace {

// kind (2 bits) | index (60) | face (2): an id is below 2^31 (bed_file.hpp), a wall or pile index small
std::uint64_t packed(const BodyRef& r)
{
    return (std::uint64_t(r.kind) << 62) | (std::uint64_t(r.index) << 2) | std::uint64_t(r.face);
}

BodyRef unpacked(std::uint64_t v)
{
    return BodyRef{BodyKind(v >> 62), std::int64_t((v >> 2) & ((std::uint64_t(1) << 60) - 1)), Face(v & 3)};
}

} // namespace

std::size_t LoadWindow::KeyHash::operator()(const Key& k) const
{
    // two multiplicative hashes mixed (the low bits of an id alone would crowd the buckets)
    const std::uint64_t h = k.a * 0x9E3779B97F4A7C15ull ^ (k.b * 0xC2B2AE3D27D4EB4Full + (k.a >> 29));
    return std::size_t(h ^ (h >> 32));
}

LoadWindow::Key LoadWindow::key_of(const BodyRef& a, const BodyRef& b)
{
    // the disc of lower id first, so that Box2D's fixture order does not matter
    const std::uint64_t pa = packed(a), pb = packed(b);
    return pb < pa ? Key{pb, pa} : Key{pa, pb};
}

void LoadWindow::advance() { ++now_; }

double LoadWindow::load(Entry& e, bool inserted, double force_N) const
{
    // most contacts were loaded the step before: a^1 is a itself (pow(a, 1) == a exactly)
    const long long n = now_ - e.step;
    const double before = inserted ? 0.0 : n == 1 ? e.average_N * e.decay : e.average_N * std::pow(e.decay, double(n));
    e.average_N = before + (1.0 - e.decay) * force_N;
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
    for (const auto& [k, e] : entries_)
        out.push_back(WindowedLoad{unpacked(k.a), unpacked(k.b), e.average_N, e.decay, e.window_steps, now_ - e.step});
    std::sort(out.begin(), out.end(), [](const WindowedLoad& x, const WindowedLoad& y) {
        return std::make_pair(packed(x.a), packed(x.b)) < std::make_pair(packed(y.a), packed(y.b));
    });
    return out;
}

void LoadWindow::set_records(const std::vector<WindowedLoad>& records)
{
    entries_.clear();
    // the window itself is taken again at the next load (Entry::window_s 0), giving the same decay
    for (const WindowedLoad& r : records) entries_[key_of(r.a, r.b)] = Entry{r.average_N, r.decay, r.window_steps, now_ - r.age, 0, 0};
}

double load_window_seconds(double contact_times, double mass_a_kg, double mass_b_kg, double kn)
{
    // the reduced mass; a wall or pile does not move under the disc
    const double m_eff = mass_b_kg > 0 ? mass_a_kg * mass_b_kg / (mass_a_kg + mass_b_kg) : mass_a_kg;
    return contact_times * pi * std::sqrt(m_eff / kn);
}

} // namespace crushbox
