#include "sweep/sweep_local.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include "run/checkpoint.hpp"
#include "sweep/sweep_run_state.hpp"
#include "yaml/yaml_summary.hpp"

namespace crushbox {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

enum class JobState { waiting, running, succeeded, skipped, failed, not_started };

constexpr double poll_s = 0.1;              // s between looks at the children
constexpr double redraw_s = 0.5;            // s between redraws of the progress line on a terminal
constexpr double plain_line_every_s = 60;   // s between progress lines in a log

struct Slot {
    JobState state = JobState::waiting;
    pid_t pid = -1;
    Clock::time_point started;
    bool resumed = false;   // went on from a checkpoint: its wall time is only the rest of a run
    double before_s = 0;    // resumed: the wall time its checkpoint records, run before this sweep
};

// SIGINT or SIGTERM to the sweep: passed on once to every running run (each in its own process
// group, so that a terminal's Ctrl-C reaches them only this way), no new run starts
volatile std::sig_atomic_t stop_signal = 0;
extern "C" void on_stop_signal(int signal) { stop_signal = signal; }

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// forks and execs the crushbox binary; the child's output goes to DIR/log.txt
pid_t start_child(const SweepJob& job, bool resume, const std::string& program)
{
    fs::create_directories(job.dir);
    std::vector<std::string> args = job.arguments;
    if (resume) args.push_back("--resume");
    std::vector<char*> argv;
    std::string name = "crushbox";
    argv.push_back(name.data());
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const std::string log = (fs::path(job.dir) / run_log_file).string();
    std::fflush(nullptr);
    const pid_t pid = fork();
    if (pid == 0) {
        setpgid(0, 0);
        signal(SIGINT, SIG_DFL);
        signal(SIGTERM, SIG_DFL);
        const int out = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int in = open("/dev/null", O_RDONLY);
        if (out >= 0) dup2(out, 1), dup2(out, 2);
        if (in >= 0) dup2(in, 0);
        execv(program.c_str(), argv.data());
        _exit(127);
    }
    if (pid < 0) throw std::runtime_error("cannot start a run (fork failed)");
    return pid;
}

// the first error line of a failed run's log, for the report
std::string first_error(const std::string& dir)
{
    std::ifstream in(fs::path(dir) / run_log_file);
    std::string line, first;
    while (std::getline(in, line)) {
        if (line.find("error") != std::string::npos || line.find("unhealthy") != std::string::npos) return line;
        if (first.empty() && !line.empty()) first = line;
    }
    return first;
}

std::string status_meaning(int status)
{
    if (status == 2) return "bad input";
    if (status == 3) return "unhealthy";
    if (status == 130 || status == 143) return "stopped by a signal";
    if (status > 128) return "killed by signal " + std::to_string(status - 128);
    return "error";
}

} // namespace

std::string format_duration(double seconds)
{
    const long s = std::lround(std::max(seconds, 0.0));
    char buffer[40];
    if (s < 60) std::snprintf(buffer, sizeof buffer, "%ld s", s);
    else if (s < 3600) std::snprintf(buffer, sizeof buffer, "%ld min %02ld s", s / 60, s % 60);
    else std::snprintf(buffer, sizeof buffer, "%ld h %02ld min", s / 3600, (s % 3600) / 60);
    return buffer;
}

double sweep_time_left(const KindPace& beds, const KindPace& drives, int workers)
{
    double left = 0;
    int runs = 0;
    for (const KindPace* k : {&beds, &drives}) {
        if (k->left == 0) continue;
        if (k->ended == 0) return -1;
        const double mean = k->seconds / k->ended;
        left += mean * double(k->left - int(k->running.size()));
        for (const double ran : k->running) left += std::max(mean - ran, 0.0);
        runs += k->left;
    }
    return left / std::max(std::min(workers, runs), 1);
}

void count_ended_run(KindPace& kind, int status, bool resumed, double seconds, double recorded_s)
{
    kind.left--;
    if (status != 0) return;
    if (recorded_s > 0) count_finished_run(kind, recorded_s);
    else if (!resumed) count_finished_run(kind, seconds);
}

void count_finished_run(KindPace& kind, double recorded_s)
{
    if (!(recorded_s > 0)) return;
    kind.ended++;
    kind.seconds += recorded_s;
}

double recorded_wall_s(const std::string& run_dir)
{
    try {
        for (const auto& [name, value] : read_summary_figures((fs::path(run_dir) / "summary.yaml").string()))
            if (name == "wall_s") return value;
    } catch (const std::exception&) {
        // no summary, or not one: no time recorded
    }
    return -1;
}

double checkpoint_wall_s(const std::string& run_dir)
{
    return std::max(checkpoint_file_wall_s(run_dir), 0.0);   // unreadable: 0, and the run itself will say so
}

LocalOutcome run_local(const std::vector<SweepJob>& jobs, const LocalOptions& options)
{
    std::vector<Slot> slots(jobs.size());
    LocalOutcome outcome;
    const Clock::time_point start = Clock::now();
    const bool terminal = !options.quiet && isatty(fileno(stderr));
    KindPace beds, drives;   // for the time left
    for (const SweepJob& j : jobs) (j.is_bed ? beds : drives).left++;
    int running = 0;
    double last_line_s = -1e9;
    bool line_open = false;

    auto progress = [&](bool force) {
        if (options.quiet) return;
        const double elapsed = seconds_since(start);
        if (!force && elapsed - last_line_s < (terminal ? redraw_s : plain_line_every_s)) return;
        last_line_s = elapsed;
        const int done = outcome.succeeded + outcome.skipped;
        const int failed = outcome.failed + outcome.not_started;
        std::string text = "crushbox: sweep " + options.name + ": " + std::to_string(done) + "/" + std::to_string(jobs.size()) +
                           " runs done, " + std::to_string(running) + " running, " + std::to_string(failed) + " failed, " +
                           format_duration(elapsed) + " elapsed";
        for (KindPace* k : {&beds, &drives}) k->running.clear();
        for (std::size_t i = 0; i < jobs.size(); ++i)
            if (slots[i].state == JobState::running)
                (jobs[i].is_bed ? beds : drives).running.push_back(slots[i].before_s + seconds_since(slots[i].started));
        if (const double left = sweep_time_left(beds, drives, options.workers); left > 0)
            text += ", about " + format_duration(left) + " left";
        std::fprintf(stderr, terminal ? "\r\033[K%s" : "%s\n", text.c_str());
        line_open = terminal;
    };
    auto report = [&](const std::string& text) {
        std::fprintf(stderr, "%s%s\n", line_open ? "\r\033[K" : "", text.c_str());
        line_open = false;
    };

    stop_signal = 0;
    struct sigaction stop = {}, old_int = {}, old_term = {};
    stop.sa_handler = on_stop_signal;
    sigaction(SIGINT, &stop, &old_int);
    sigaction(SIGTERM, &stop, &old_term);
    bool passed_on = false;

    for (const SweepJob& j : options.outside)
        if (fs::is_directory(j.dir) && run_state(j.dir) == RunState::finished) count_finished_run(j.is_bed ? beds : drives, recorded_wall_s(j.dir));
    // a bed made before is known as made before the first drive is picked (else a drive of a made bed
    // waits for the bed's turn in pass 1, and a new bed starts ahead of it)
    for (std::size_t i = 0; i < jobs.size(); ++i)
        if (jobs[i].is_bed && run_state(jobs[i].dir) == RunState::finished) {
            slots[i].state = JobState::skipped;
            outcome.skipped++;
            beds.left--;
            count_finished_run(beds, recorded_wall_s(jobs[i].dir));
        }

    while (true) {
        if (stop_signal && !passed_on) {
            for (const Slot& slot : slots)
                if (slot.state == JobState::running) kill(slot.pid, stop_signal);
            passed_on = true;
            report("crushbox: sweep: stopping (signal " + std::to_string(stop_signal) + "), waiting for the running runs");
        }

        // start what may start: in order, a drive only once its bed has succeeded; drives whose bed is
        // made before new beds (pass 0), so that with few workers each bed's drives follow it and
        // results come in while the sweep goes on
        for (int pass = 0; pass < 2; ++pass) {
            for (std::size_t i = 0; i < jobs.size() && running < options.workers && !stop_signal; ++i) {
                if (slots[i].state != JobState::waiting || jobs[i].is_bed != (pass == 1)) continue;
                const int dep = jobs[i].depends_on;
                if (dep >= 0 && (slots[dep].state == JobState::waiting || slots[dep].state == JobState::running)) continue;
                if (dep >= 0 && (slots[dep].state == JobState::failed || slots[dep].state == JobState::not_started)) {
                    slots[i].state = JobState::not_started;
                    outcome.not_started++;
                    (jobs[i].is_bed ? beds : drives).left--;
                    report("crushbox: sweep: not started, its bed " + jobs[dep].folder + " failed: " + jobs[i].dir);
                    continue;
                }
                const RunState state = run_state(jobs[i].dir);
                if (state == RunState::finished) {
                    slots[i].state = JobState::skipped;
                    outcome.skipped++;
                    KindPace& kind = jobs[i].is_bed ? beds : drives;
                    kind.left--;
                    count_finished_run(kind, recorded_wall_s(jobs[i].dir));
                    continue;
                }
                slots[i].pid = start_child(jobs[i], state == RunState::resumable, options.program);
                slots[i].resumed = state == RunState::resumable;
                slots[i].before_s = slots[i].resumed ? checkpoint_wall_s(jobs[i].dir) : 0;
                slots[i].state = JobState::running;
                slots[i].started = Clock::now();
                running++;
            }
        }
        if (running == 0) {
            bool waiting = false;
            for (const Slot& s : slots) waiting = waiting || s.state == JobState::waiting;
            if (!waiting || stop_signal) break;
        }

        // collect the children that ended
        int raw = 0;
        const pid_t pid = running > 0 ? waitpid(-1, &raw, WNOHANG) : 0;
        if (pid <= 0) {
            progress(false);
            std::this_thread::sleep_for(std::chrono::duration<double>(poll_s));
            continue;
        }
        std::size_t i = 0;
        while (i < jobs.size() && !(slots[i].state == JobState::running && slots[i].pid == pid)) ++i;
        if (i == jobs.size()) continue;   // not one of ours
        const int status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + (WIFSIGNALED(raw) ? WTERMSIG(raw) : 0);
        write_exit_status(jobs[i].dir, status);
        running--;
        KindPace& kind = jobs[i].is_bed ? beds : drives;
        count_ended_run(kind, status, slots[i].resumed, seconds_since(slots[i].started),
                        status == 0 ? recorded_wall_s(jobs[i].dir) : -1);
        if (status == 0) {
            slots[i].state = JobState::succeeded;
            outcome.succeeded++;
            if (!jobs[i].is_bed && options.after_drive) options.after_drive();
        } else {
            slots[i].state = JobState::failed;
            outcome.failed++;
            outcome.unhealthy += status == 3;
            report("crushbox: sweep: " + std::string(jobs[i].is_bed ? "bed run" : "run") + " failed (exit " +
                   std::to_string(status) + ", " + status_meaning(status) + "): " + jobs[i].dir + "\n    " +
                   first_error(jobs[i].dir));
        }
        progress(true);
    }
    if (line_open) std::fprintf(stderr, "\n");
    sigaction(SIGINT, &old_int, nullptr);
    sigaction(SIGTERM, &old_term, nullptr);
    outcome.stopped_by = stop_signal;
    return outcome;
}

} // namespace crushbox
