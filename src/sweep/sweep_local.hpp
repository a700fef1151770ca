#pragma once
// The local workers of crushbox sweep: each run is a child process of the crushbox binary itself (a
// crash of one cannot take the sweep down), at most `workers` at a time, a drive only after its bed
// succeeded. A finished run is skipped, a run with a checkpoint is continued with --resume. Each
// child's stdout and stderr go to DIR/log.txt, its exit status to DIR/exit_status. On stderr: the
// progress line of the sweep (done, running, failed, time left) and one line per failed run.
// SIGINT / SIGTERM stop the sweep: passed on to the running runs, which are waited for.
#include <functional>
#include <string>
#include <vector>

#include "sweep/sweep_jobs.hpp"

namespace crushbox {

struct LocalOptions {
    std::string program = "/proc/self/exe";   // the crushbox binary the children run
    int workers = 1;
    bool quiet = false;                       // only the failed runs are reported
    std::string name;                         // the sweep's, for the progress line
    std::function<void()> after_drive;        // called when a drive (not a bed) has finished; may be empty
    // the sweep folder's other runs, not run here (those --only leaves out, beds no drive needs): each
    // finished one counts in the time left at its recorded wall time, as one skipped as finished does
    std::vector<SweepJob> outside;
};

struct LocalOutcome {
    int succeeded = 0;    // ran now and exited 0
    int skipped = 0;      // finished before
    int failed = 0;       // exited other than 0 (unhealthy included)
    int unhealthy = 0;    // exited 3
    int not_started = 0;  // their bed failed
    int stopped_by = 0;   // SIGINT or SIGTERM that stopped the sweep (passed on to the running runs), else 0
};

LocalOutcome run_local(const std::vector<SweepJob>& jobs, const LocalOptions& options);

// Runs of one kind (beds or drives) for the time left: the whole wall time of those that ended
// normally (each run's summary.yaml `wall_s`, which a resumed run carries on from its checkpoint;
// those finished before this sweep began count too), how many did, how many are still to run or
// running, and the seconds each running one has run so far (a resumed one's from its start, its
// checkpoint's wall time included).
struct KindPace {
    double seconds = 0;
    int ended = 0;
    int left = 0;
    std::vector<double> running;
};

// s, a sweep's time left: each kind's mean run so far for each run not begun, and what the mean
// leaves of each running one (none where it has run longer), over the workers those runs can keep
// busy (at most one each); < 0 (unknown) while a kind with runs left has none ended yet (a bed's
// minutes say nothing of a drive's hours)
double sweep_time_left(const KindPace& beds, const KindPace& drives, int workers);

// A run of the kind ended with exit `status` after `seconds` of this sweep, `recorded_s` its whole wall
// time as its summary.yaml gives it (< 0: none): one run fewer left, and a pace only at a normal end
// (status 0; a failed run may have stopped at once), its recorded time, else `seconds` where it ran
// from its start (not `resumed`: then only its rest ran here).
void count_ended_run(KindPace& kind, int status, bool resumed, double seconds, double recorded_s);

// A run of the kind that finished before this sweep began, `recorded_s` as above: a pace, no run left.
void count_finished_run(KindPace& kind, double recorded_s);

// The wall time a stopped run's checkpoint records (what a resumed run ran before), 0 when it has
// none that can be read.
double checkpoint_wall_s(const std::string& run_dir);

// The whole wall time a finished run's folder records (its summary.yaml `wall_s`), < 0 when it
// records none.
double recorded_wall_s(const std::string& run_dir);

// "45 s", "3 min 20 s", "2 h 05 min"
std::string format_duration(double seconds);

} // namespace crushbox
