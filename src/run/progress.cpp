#include "progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace crushbox {
namespace {
constexpr double refresh_s = 0.5;   // s between redraws
}

void Progress::enable(bool on) { on_ = on && isatty(fileno(stderr)); }

void Progress::show(const ProgressInfo& i, double wall_s)
{
    if (!on_ || wall_s - last_s_ < refresh_s) return;
    last_s_ = wall_s;
    char eta[32] = "?";
    if (i.remaining_s >= 0) std::snprintf(eta, sizeof eta, "%.0f s", i.remaining_s);
    std::fprintf(stderr, "\r\033[K%s  depth %.4f / %.4f m  particles %zu  crushes %lld  %.0f steps/s  %.0f s elapsed, %s left",
                 i.stage.c_str(), i.depth_m, i.target_m, i.particles, i.crushes, i.steps_per_s, i.elapsed_s, eta);
    std::fflush(stderr);
    shown_ = true;
}

void Progress::finish()
{
    if (shown_) std::fprintf(stderr, "\n");
    shown_ = false;
}

} // namespace crushbox
