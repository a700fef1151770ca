#pragma once
// The progress line of docs/command-line.md, on stderr: on a terminal one line redrawn in place (at most
// twice a second); otherwise (a log file, a cluster job) one plain line at each stage's start and
// each time the stage passes another 10 % of its target, or 60 s after the last line.
#include <string>

namespace crushbox {

struct ProgressInfo {
    std::string stage;            // settle, compact, drive <pile>
    std::string quantity;         // what is measured against the target: t, force, depth
    std::string unit;             // of that quantity: s, N, m
    const char* format = "%.3f";  // printf format of the quantity and its target
    double done = 0, target = 0;
    std::size_t particles = 0;
    long long crushes = 0;
    double steps_per_s = 0;
    double elapsed_s = 0;
    double remaining_s = -1;      // < 0 when unknown
    double speed_m_s = -1;        // a drive: the pile's speed; < 0: none shown
    bool left_is_bound = false;   // remaining_s is to the time limit, at the pace so far (a stage that may end before it)
};

// s, a drive's time left: a step costs in proportion to the particles (crushing adds them), whose
// number is taken to keep growing as it has since the start. elapsed_s and particle_steps (the
// sum of the particle count over the `steps` done) since the start; -1 before the first step.
//   left = c (L n + g L^2 / 2),  c = elapsed_s / particle_steps,  g = (n - n_start) / steps
double time_left(double elapsed_s, double particle_steps, double steps, double n_start, double n_now, double steps_left);

// "settle t 0.09 / 0.60 s  particles 600  crushes 0  21000 steps/s  3 s elapsed, up to about 17 s left";
// a drive's: "drive flat depth 0.012 / 0.450 m at 0.1 m/s  particles ..."
std::string progress_text(const ProgressInfo& info);

class Progress {
public:
    void enable(bool on);                                 // on: a terminal line, or log lines when stderr is no terminal
    void show(const ProgressInfo& info, double wall_s);   // throttled
    void finish();                                        // ends the terminal line

private:
    enum class Mode { off, terminal, log };
    Mode mode_ = Mode::off;
    bool shown_ = false;
    double last_s_ = -1;          // wall time of the last line, s
    std::string stage_;           // the stage of the last line
    double next_fraction_ = 0;    // log mode: the next 10 % mark of the stage
};

} // namespace crushbox
