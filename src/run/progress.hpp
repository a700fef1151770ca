#pragma once
// The progress line of SPEC section 1: on stderr, only when it is a terminal, at most twice a second.
#include <string>

namespace crushbox {

struct ProgressInfo {
    std::string stage;            // settle, compact, unload, drive <pile>
    double depth_m = 0, target_m = 0;
    std::size_t particles = 0;
    long long crushes = 0;
    double steps_per_s = 0;
    double elapsed_s = 0;
    double remaining_s = -1;      // < 0 when unknown
};

class Progress {
public:
    void enable(bool on);
    void show(const ProgressInfo& info, double wall_s);   // throttled
    void finish();                                         // ends the line

private:
    bool on_ = false;
    bool shown_ = false;
    double last_s_ = -1;
};

} // namespace crushbox
