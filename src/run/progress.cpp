#include "run/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace crushbox {
namespace {
constexpr double refresh_s = 0.5;     // s between redraws on a terminal
constexpr double log_every_s = 60;    // s: a log line at least this often
constexpr double log_step = 0.1;      // and one each time another tenth of the target is reached
}

double time_left(double elapsed_s, double particle_steps, double steps, double n_start, double n_now, double steps_left)
{
    if (!(steps > 0) || !(particle_steps > 0)) return -1;
    const double cost = elapsed_s / particle_steps;   // s per particle-step
    const double growth = (n_now - n_start) / steps;   // particles per step
    return cost * (steps_left * n_now + 0.5 * growth * steps_left * steps_left);
}

std::string progress_text(const ProgressInfo& i)
{
    char done[32], target[32], eta[32] = "?", speed[40] = "", text[300];
    std::snprintf(done, sizeof done, i.format, i.done);
    std::snprintf(target, sizeof target, i.format, i.target);
    if (i.remaining_s >= 0) std::snprintf(eta, sizeof eta, "%s%.0f s", i.left_is_bound ? "up to about " : "", i.remaining_s);
    if (i.speed_m_s >= 0) std::snprintf(speed, sizeof speed, " at %.3g m/s", i.speed_m_s);
    std::snprintf(text, sizeof text, "%s %s %s / %s %s%s  particles %zu  crushes %lld  %.0f steps/s  %.0f s elapsed, %s left",
                  i.stage.c_str(), i.quantity.c_str(), done, target, i.unit.c_str(), speed, i.particles, i.crushes,
                  i.steps_per_s, i.elapsed_s, eta);
    return text;
}

void Progress::enable(bool on)
{
    mode_ = !on ? Mode::off : isatty(fileno(stderr)) ? Mode::terminal : Mode::log;
}

void Progress::show(const ProgressInfo& i, double wall_s)
{
    if (mode_ == Mode::terminal) {
        if (wall_s - last_s_ < refresh_s) return;
        last_s_ = wall_s;
        std::fprintf(stderr, "\r\033[K%s", progress_text(i).c_str());
        std::fflush(stderr);
        shown_ = true;
        return;
    }
    if (mode_ != Mode::log) return;
    // a new stage starts at 0 %; then the next tenth, or a minute
    const double fraction = i.target > 0 ? i.done / i.target : 0;
    const bool new_stage = i.stage != stage_;
    if (new_stage) next_fraction_ = 0;
    if (!new_stage && fraction < next_fraction_ && wall_s - last_s_ < log_every_s) return;
    stage_ = i.stage;
    last_s_ = wall_s;
    next_fraction_ = log_step * (std::floor(std::max(fraction, 0.0) / log_step + 1e-9) + 1);
    std::fprintf(stderr, "crushbox: %s\n", progress_text(i).c_str());
    std::fflush(stderr);
}

void Progress::finish()
{
    if (shown_) std::fprintf(stderr, "\n");
    shown_ = false;
}

} // namespace crushbox
