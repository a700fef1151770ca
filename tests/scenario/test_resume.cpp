// Exact resume (docs/beds-and-resume.md): a run killed at a checkpoint step - while settling, while compacting,
// early and late in a drive, just after a crush - and resumed writes the same files, byte for byte
// (the wall_s column and the timings of summary.yaml aside), as the run that was never killed.
//
// The kill comes from outside, as a user's or the machine's would: the scenarios write a checkpoint
// at every checkpoint step (output.checkpoint_every 1e-9 s), and the test sends SIGKILL as soon as
// the checkpoint of the step it aims at is on disk (kill_after_checkpoint, run_binary.hpp). The kill
// may land one checkpoint step later; the checkpoint's stage is read back to be sure each kill lands
// where the test says. The soft method's rebuilds are also checked against a run that never
// rebuilds (output.checkpoint_steps 0), so that state a capture forgets cannot hide.
#include <doctest/doctest.h>

#include <map>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "model/physics_revision.hpp"
#include "run/checkpoint.hpp"
#include "run/run_state.hpp"
#include "run_binary.hpp"

using namespace scenario_test;
namespace fs = std::filesystem;

namespace {

const std::string scenario = source("tests/scenario/files/resume_drive.yaml");

// summary.yaml without its timings (wall_s, steps_per_s, profile_s)
std::string summary_without_timings(const std::string& path)
{
    std::stringstream in(read_text(path));
    std::string s;
    for (std::string line; std::getline(in, line);)
        if (line.rfind("wall_s:", 0) && line.rfind("steps_per_s:", 0) && line.rfind("profile_s:", 0)) s += line + "\n";
    return s;
}

// every output file of `a` equals that of `b`, the wall_s column and the timings aside
void check_same_files(const std::string& a, const std::string& b)
{
    for (const std::string name : {"preparation.csv", "crush_events.csv", "particles_final.csv"}) {
        CAPTURE(name);
        CHECK(read_text(a + "/" + name) == read_text(b + "/" + name));
    }
    CHECK(without_column(a + "/series.csv", "wall_s") == without_column(b + "/series.csv", "wall_s"));
    CHECK(summary_without_timings(a + "/summary.yaml") == summary_without_timings(b + "/summary.yaml"));
    // run.yaml: the same but for the command line (the output folder)
    auto resolved = [](const std::string& dir) {
        const std::string text = read_text(dir + "/run.yaml");
        return text.substr(text.find("\n# command:") + 1).substr(text.substr(text.find("\n# command:") + 1).find('\n'));
    };
    CHECK(resolved(a) == resolved(b));
    CHECK_FALSE(fs::exists(b + "/state"));   // no checkpoint and no empty state/ left
}

// the soft method's resume scene: every shear spring must come back with the discs
const std::string soft_scenario = source("tests/scenario/files/soft_resume.yaml");

// the uninterrupted run of a scenario, made once per process (ctest runs each test case in its own)
const std::string& reference(const std::string& of = scenario)
{
    static std::map<std::string, std::string> made;
    auto it = made.find(of);
    if (it != made.end()) return it->second;
    const std::string dir = fresh_dir("resume_reference_" + std::to_string(made.size()) + "_" + std::to_string(getpid()));
    const Result r = run_crushbox("run " + of + " --quiet --out " + dir);
    REQUIRE(r.status == 0);
    return made[of] = dir;
}

// the first `bytes` of a file
std::string head(const std::string& path, std::uintmax_t bytes) { return read_text(path).substr(0, bytes); }

// the steps between checkpoint steps of the test scenarios (output.checkpoint_steps, the default)
constexpr long long grid = 1000;

// kills a run right after the checkpoint of `step` (or the next), checks its stage, resumes, compares
// with the reference; returns the step of the checkpoint it resumed from
long long kill_and_resume(long long step, const std::string& stage, bool driving, const std::string& scenario = scenario)
{
    CAPTURE(step);
    CAPTURE(scenario);
    const std::string out = fresh_dir("resume_at_" + std::to_string(step));
    const long long at = kill_after_checkpoint({"run", scenario, "--quiet", "--out", out}, out, step);
    REQUIRE(at >= step);
    REQUIRE(at <= step + grid);
    REQUIRE_FALSE(fs::exists(out + "/summary.yaml"));

    // the kill landed where it should, and the rows before the checkpoint are the reference's
    const crushbox::Checkpoint c = crushbox::read_checkpoint(out);
    CHECK(c.step == at);
    if (scenario == soft_scenario) CHECK(c.springs.size() > 5);   // the frictional state a capture must keep
    CHECK(std::string(crushbox::word_of(c.preparation.stage)) == stage);
    CHECK((c.drive.pile >= 0) == driving);
    CHECK(head(out + "/preparation.csv", c.preparation_bytes) == head(reference(scenario) + "/preparation.csv", c.preparation_bytes));
    CHECK(head(out + "/crush_events.csv", c.crush_bytes) == head(reference(scenario) + "/crush_events.csv", c.crush_bytes));

    // resumed from the checkpoint, not from the start: it says where, and takes fewer steps
    const Result resumed = run_crushbox("run " + scenario + " --resume --out " + out);
    INFO(resumed.output);
    REQUIRE(resumed.status == 0);
    CHECK(resumed.output.find("resumed " + out + " at step " + std::to_string(at) + ",") != std::string::npos);
    check_same_files(reference(scenario), out);
    return at;
}

// the first checkpoint step at or after the first crush of the drive
long long first_checkpoint_after_crush(const std::string& of = scenario)
{
    const Table events = read_csv(reference(of) + "/crush_events.csv");
    REQUIRE(events.size() > 0);
    const long long crush_step = (long long)events.num(0, "step");
    return (crush_step / grid + 1) * grid;
}


std::size_t rows_of(const std::string& path) { return read_csv(path).size(); }

// starts a run (its stderr in out.log), sends `signal` once its series.csv has more than `rows` rows,
// and returns its exit status
int signal_in_drive(const std::vector<std::string>& args, const std::string& out, int signal, std::size_t rows)
{
    const pid_t pid = spawn(args, out + ".log");
    bool driving = false;
    for (int i = 0; i < 600 && !driving; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        driving = fs::exists(out + "/series.csv") && rows_of(out + "/series.csv") > rows;
    }
    REQUIRE(driving);
    kill(pid, signal);
    int status = 0;
    waitpid(pid, &status, 0);
    REQUIRE(WIFEXITED(status));
    return WEXITSTATUS(status);
}

} // namespace

// resume_drive (dt 5e-5 s, checkpoint steps every 1000): settles for its 6,000 steps (0.3 s), compacts
// until about 8,000, unloads (the wall lets go at once, the bed comes to rest) until about 9,970 and
// drives from there to about 25,970 (a kill aimed at a step may land at the next checkpoint step,
// which is in the same stage)
TEST_CASE("resume: killed while settling, the resumed run is the uninterrupted one")
{
    kill_and_resume(3000, "settle", false);
}

TEST_CASE("resume: killed while compacting")
{
    kill_and_resume(6000, "compact", false);
}

TEST_CASE("resume: killed while the unloaded bed comes to rest")
{
    kill_and_resume(8500, "unload", false);
}

TEST_CASE("resume: killed early in the drive")
{
    kill_and_resume(11000, "done", true);
}

TEST_CASE("resume: killed late in the drive")
{
    kill_and_resume(24000, "done", true);
}

TEST_CASE("resume: killed just after a crush")
{
    const long long step = first_checkpoint_after_crush();
    const long long at = kill_and_resume(step, "done", true);
    // a crush in the last checkpoint interval or the one before (the break happened just before)
    const Table events = read_csv(reference() + "/crush_events.csv");
    CHECK(events.num(0, "step") > at - 2 * grid);
}

TEST_CASE("resume: SIGTERM and SIGINT write the last checkpoint, exit 143 / 130, and --resume goes on exactly")
{
    for (const int signal : {SIGTERM, SIGINT}) {
        CAPTURE(signal);
        const std::string out = fresh_dir("resume_signal_" + std::to_string(signal));
        CHECK(signal_in_drive({"run", scenario, "--quiet", "--out", out}, out, signal, 10) == 128 + signal);
        CHECK(read_text(out + ".log").find("--resume goes on from step") != std::string::npos);
        REQUIRE(fs::exists(crushbox::checkpoint_path(out)));
        const Result resumed = run_crushbox("run " + scenario + " --quiet --resume --out " + out);
        REQUIRE(resumed.status == 0);
        check_same_files(reference(), out);
    }
}

TEST_CASE("resume: a run begun at another physics revision is refused, exit 2, its files left as they were")
{
    const std::string out = fresh_dir("resume_revision");
    REQUIRE(signal_in_drive({"run", scenario, "--quiet", "--out", out}, out, SIGTERM, 10) == 128 + SIGTERM);
    REQUIRE(fs::exists(crushbox::checkpoint_path(out)));
    const std::string yaml = read_text(out + "/run.yaml"), series = read_text(out + "/series.csv");
    const std::string now = crushbox::physics_revision_prefix + std::to_string(crushbox::physics_revision) + "\n";
    const std::size_t at = yaml.find(now);
    REQUIRE(at != std::string::npos);
    std::string older = yaml;
    older.replace(at, now.size(), crushbox::physics_revision_prefix + std::to_string(crushbox::physics_revision - 1) + "\n");
    write_file(out + "/run.yaml", older);

    const Result r = run_crushbox("run " + scenario + " --quiet --resume --out " + out);
    INFO(r.output);
    CHECK(r.status == 2);
    CHECK(r.output.find(out + "/run.yaml: this run was begun at physics revision " + std::to_string(crushbox::physics_revision - 1) +
                        ", this build's is " + std::to_string(crushbox::physics_revision)) != std::string::npos);
    CHECK(read_text(out + "/run.yaml") == older);
    CHECK(read_text(out + "/series.csv") == series);
    CHECK(fs::exists(crushbox::checkpoint_path(out)));
    // at this build's revision it goes on, to the run never stopped
    write_file(out + "/run.yaml", yaml);
    REQUIRE(run_crushbox("run " + scenario + " --quiet --resume --out " + out).status == 0);
    check_same_files(reference(), out);
}

TEST_CASE("resume: another scenario's checkpoint is refused")
{
    const std::string out = fresh_dir("resume_other");
    fs::create_directories(out + "/state");
    write_file(out + "/state/checkpoint.txt", "crushbox-checkpoint 1\nscenario 12345\n");
    const Result r = run_crushbox("run " + scenario + " --quiet --resume --out " + out);
    CHECK(r.status == 2);
    CHECK(r.output.find("checkpoint") != std::string::npos);
}

TEST_CASE("resume: a run moved with its bed to another folder resumes exactly there, and with another bed is refused")
{
    // a checkpoint names its scenario by checkpoint_identity (run_start.hpp): the bed by its bytes,
    // not its path, so that a stopped run can go on on another machine (studies/paper/README.md)
    const std::string dir = fresh_dir("resume_moved");
    const std::string bed_scenario = source("tests/scenario/files/tiny_bed.yaml");
    const std::string drive = source("tests/scenario/files/tiny_from_bed.yaml");
    for (const std::string seed : {"1", "2"})
        REQUIRE(run_crushbox("run " + bed_scenario + " --quiet --out " + dir + "/bed" + seed + " --set seed=" + seed +
                             " --set preparation.save_bed=" + dir + "/here/bed" + seed + ".bed").status == 0);
    REQUIRE(read_text(dir + "/here/bed1.bed") != read_text(dir + "/here/bed2.bed"));
    // the drive from bed 1, killed after its checkpoint of step 1,000 (it runs 3,000 steps)
    const std::vector<std::string> sets{"--set", "piles.0.depth=0.03", "--set", "output.checkpoint_every=1.0e-9"};
    std::vector<std::string> args{"run", drive, "--quiet", "--out", dir + "/here/run", "--set", "sample.bed=" + dir + "/here/bed1.bed"};
    args.insert(args.end(), sets.begin(), sets.end());
    REQUIRE(kill_after_checkpoint(args, dir + "/here/run", 1000) >= 1000);
    REQUIRE_FALSE(fs::exists(dir + "/here/run/summary.yaml"));

    // the folder and the beds moved elsewhere, nothing left where they were
    fs::create_directories(dir + "/there");
    for (const std::string name : {"run", "bed1.bed", "bed2.bed"})
        fs::copy(dir + "/here/" + name, dir + "/there/" + name, fs::copy_options::recursive);
    fs::remove_all(dir + "/here");
    const std::string moved = " --out " + dir + "/there/run --set piles.0.depth=0.03 --set output.checkpoint_every=1.0e-9";

    // resumed with another bed at the bed's new path: refused, exit 2, the folder as it was
    const std::string series_before = read_text(dir + "/there/run/series.csv");
    const Result other = run_crushbox("run " + drive + " --quiet --resume" + moved + " --set sample.bed=" + dir + "/there/bed2.bed");
    CHECK(other.status == 2);
    CHECK(other.output.find("the checkpoint belongs to another scenario") != std::string::npos);
    CHECK(read_text(dir + "/there/run/series.csv") == series_before);

    // with its own bed there: resumed from the checkpoint, and the run that was never stopped
    const Result resumed = run_crushbox("run " + drive + " --resume" + moved + " --set sample.bed=" + dir + "/there/bed1.bed");
    INFO(resumed.output);
    REQUIRE(resumed.status == 0);
    CHECK(resumed.output.find("resumed " + dir + "/there/run at step ") != std::string::npos);
    REQUIRE(run_crushbox("run " + drive + " --quiet --out " + dir + "/whole --set sample.bed=" + dir +
                         "/there/bed1.bed --set piles.0.depth=0.03 --set output.checkpoint_every=1.0e-9").status == 0);
    for (const std::string name : {"crush_events.csv", "particles_final.csv"}) {
        CAPTURE(name);
        CHECK(read_text(dir + "/there/run/" + name) == read_text(dir + "/whole/" + name));
    }
    CHECK(without_column(dir + "/there/run/series.csv", "wall_s") == without_column(dir + "/whole/series.csv", "wall_s"));
    CHECK(summary_without_timings(dir + "/there/run/summary.yaml") == summary_without_timings(dir + "/whole/summary.yaml"));
    CHECK(read_csv(dir + "/whole/series.csv").size() > 10);
}

TEST_CASE("resume: nothing to resume is said, a replaced finished run is said, no empty state/ is left")
{
    const std::string tiny = source("tests/scenario/files/tiny_drive.yaml");
    const std::string out = fresh_dir("resume_nothing");
    Result r = run_crushbox("run " + tiny + " --resume --out " + out);
    REQUIRE(r.status == 0);
    CHECK(r.output.find("nothing to resume in " + out + " (no checkpoint): the run starts from the beginning") !=
          std::string::npos);
    CHECK_FALSE(fs::exists(out + "/state"));
    r = run_crushbox("run " + tiny + " --out " + out);
    REQUIRE(r.status == 0);
    CHECK(r.output.find(out + " holds a finished run: it is replaced") != std::string::npos);
    // --quiet: only errors
    r = run_crushbox("run " + tiny + " --quiet --out " + out);
    CHECK(r.output.empty());
}

TEST_CASE("resume: the soft method, killed while settling and just after a crush, resumes exactly (springs kept)")
{
    kill_and_resume(9000, "settle", false, soft_scenario);
    const long long after_crush = first_checkpoint_after_crush(soft_scenario);
    CHECK(after_crush > 9000);
    kill_and_resume(after_crush, "done", true, soft_scenario);
}

// the same scene at the soft paper scenarios' numerics: multi-rate sub-steps, breakage judged at them
const std::string multirate_scenario = source("tests/scenario/files/soft_resume_multirate.yaml");

TEST_CASE("resume: the soft method with multi-rate sub-steps resumes exactly, fragments on finer levels")
{
    // killed at step 29,000, after the third generation was born (step 27,616 in this scene) and
    // before 30 more crushes: the fragments move on finer levels than the 2 mm discs, and the
    // resumed run's broad phase holds other candidate pairs that are apart than the uninterrupted
    // run's. A multi-rate step that let those pairs set its sub-steps, or split a disc's drift
    // where they asked for its position, parted from the reference at the first row after the kill.
    const long long at = kill_and_resume(29000, "done", true, multirate_scenario);
    const Table events = read_csv(reference(multirate_scenario) + "/crush_events.csv");
    std::size_t third_before = 0, after = 0;
    for (std::size_t k = 0; k < events.size(); ++k) {
        if (events.num(k, "step") < double(at) && events.num(k, "generation") == 3) ++third_before;
        if (events.num(k, "step") > double(at)) ++after;
    }
    CHECK(third_before >= 1);
    CHECK(after >= 10);
}

TEST_CASE("resume: the soft method's checkpoint steps change no bit, and its engine is never rebuilt at them")
{
    // soft_resume settles, is driven into and crushes, its state captured every 1000 steps (the
    // default), every 300, or never (output.checkpoint_steps 0). The soft engine's state is the
    // capture's, so it goes on without a rebuild (profile_s.rebuild 0); a capture that forgot a
    // field shows in the soft resume test, whose resumed run starts from the capture alone.
    auto run = [](const std::string& steps) {
        const std::string out = fresh_dir("resume_rebuilds_" + steps);
        const Result r = run_crushbox("run " + soft_scenario + " --quiet --out " + out + " --set output.checkpoint_steps=" + steps);
        INFO(r.output);
        REQUIRE(r.status == 0);
        return out;
    };
    const std::string never = run("0"), often = run("300"), standard = run("1000");
    const Table events = read_csv(never + "/crush_events.csv");
    CHECK(events.size() >= 3);
    for (const std::string& other : {often, standard}) {
        CAPTURE(other);
        for (const std::string name : {"preparation.csv", "crush_events.csv", "particles_final.csv"}) {
            CAPTURE(name);
            CHECK(read_text(never + "/" + name) == read_text(other + "/" + name));
        }
        CHECK(without_column(never + "/series.csv", "wall_s") == without_column(other + "/series.csv", "wall_s"));
    }
    // no rebuild in any of them
    auto rebuild_s = [](const std::string& dir) { return number_after(read_text(dir + "/summary.yaml"), "rebuild: "); };
    CHECK(rebuild_s(never) == 0);
    CHECK(rebuild_s(often) == 0);
    CHECK(rebuild_s(standard) == 0);
}

TEST_CASE("resume: without checkpoint steps a signal stops the run with nothing to resume, said so")
{
    const std::string out = fresh_dir("resume_no_checkpoints");
    CHECK(signal_in_drive({"run", scenario, "--quiet", "--out", out, "--set", "output.checkpoint_steps=0"}, out, SIGTERM, 3) == 143);
    CHECK(read_text(out + ".log").find("(output.checkpoint_steps 0: no checkpoints): nothing to resume") != std::string::npos);
    CHECK_FALSE(fs::exists(crushbox::checkpoint_path(out)));
}
