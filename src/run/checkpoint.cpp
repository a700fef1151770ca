#include "run/checkpoint.hpp"
#include "files/atomic_file.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "model/input_error.hpp"
#include "model/number_format.hpp"

namespace crushbox {
namespace {

constexpr int format_version = 4;
constexpr long long max_next_id = 100000000;   // ids a checkpoint may hold (memory for the id tables)

const char* stage_names[] = {"settle", "compact", "unload", "done"};

// writes numbers in their shortest exact form, separated by spaces
class Line {
public:
    explicit Line(const std::string& tag) { s_ = tag; }
    Line& operator<<(double v) { return put(format_number(v)); }
    Line& operator<<(long long v) { return put(std::to_string(v)); }
    Line& operator<<(int v) { return put(std::to_string(v)); }
    Line& operator<<(long v) { return put(std::to_string(v)); }
    Line& operator<<(std::size_t v) { return put(std::to_string(v)); }
    Line& operator<<(const std::string& v) { return put(v); }
    std::string str() const { return s_ + "\n"; }

private:
    Line& put(const std::string& t)
    {
        s_ += " " + t;
        return *this;
    }
    std::string s_;
};

// reads the next line, which must start with `tag`
class Reader {
public:
    Reader(std::istream& in, std::string path) : in_(in), path_(std::move(path)) {}
    std::istringstream& expect(const std::string& tag)
    {
        std::string text;
        ++line_;
        if (!std::getline(in_, text)) fail("the checkpoint ends early (expected '" + tag + "')");
        fields_ = std::istringstream(text);
        std::string word;
        fields_ >> word;
        if (word != tag) fail("expected '" + tag + "', found '" + word + "'");
        return fields_;
    }
    void check(const std::istringstream& s, const std::string& what)
    {
        if (s.fail()) fail("unreadable " + what);
    }
    [[noreturn]] void fail(const std::string& why) const
    {
        throw InputError(Problem{path_, line_, 0, "", why + " (run without --resume to start again)"});
    }

private:
    std::istream& in_;
    std::string path_;
    int line_ = 0;
    std::istringstream fields_;
};

} // namespace

std::uint64_t fingerprint(const std::string& text)
{
    std::uint64_t h = 1469598103934665603ull;   // FNV-1a offset basis
    for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;   // FNV prime
    return h;
}

std::string checkpoint_path(const std::string& out_dir) { return out_dir + "/state/checkpoint.txt"; }

void write_checkpoint(const std::string& out_dir, const Checkpoint& c)
{
    std::string s = "crushbox-checkpoint " + std::to_string(format_version) + "\n";
    s += (Line("scenario") << c.scenario_fingerprint).str();
    s += (Line("run") << c.step << c.time_s << c.crushes << c.fines_kg << c.wall_s << c.frames_written).str();
    s += (Line("files") << (long long)c.series_bytes << (long long)c.crush_bytes << (long long)c.preparation_bytes).str();
    const RunDiagnostics& g = c.diagnostics;
    s += (Line("diagnostics") << g.max_overlap_fraction << g.window_walls_N << g.window_load_N << g.balance_error_sum
                              << g.balance_error_max << g.balance_rows << c.profile.solve_s << c.profile.gather_s
                              << c.profile.break_s << c.profile.rebuild_s << c.profile.threaded_steps)
             .str();
    const PreparationState& q = c.preparation;
    s += (Line("preparation") << q.stage << q.next_row_s << q.settle_end_s << q.judge_from_s << q.target_N
                              << q.top_wall_face_m << int(q.frictionless) << q.max_contact_N << q.top_wall_N)
             .str();
    s += (Line("results") << c.results.size()).str();
    for (const PileResult& r : c.results) {
        Line l("pile");
        l << r.name << r.final_forces.tip_N << r.final_forces.outer_shaft_N << r.final_forces.inner_shaft_N << r.depth_m
          << r.tip_elevation_m << r.steps << r.particles_start << r.particles_end << r.crushed << r.max_generation
          << r.ground_heave_m;
        for (long long n : r.generation_counts) l << n;
        s += l.str();
    }
    const DriveState& d = c.drive;
    s += (Line("drive") << d.pile << d.surface << d.side_before << d.tip_start << d.tip_final << d.tip << d.next_row << d.next_frame
                        << d.row.sum.tip_N << d.row.sum.outer_shaft_N << d.row.sum.inner_shaft_N << d.row.steps
                        << d.crushes_before << d.steps_before << d.particles_start)
             .str();
    s += (Line("recent") << d.recent.size()).str();
    for (const auto& [a, f] : d.recent) s += (Line("f") << a << f.tip_N << f.outer_shaft_N << f.inner_shaft_N).str();
    s += (Line("springs") << c.springs.size()).str();
    for (const ShearSpring& k : c.springs)
        s += (Line("s") << int(k.a.kind) << (long long)k.a.index << int(k.a.face) << int(k.b.kind) << (long long)k.b.index
                        << int(k.b.face) << k.feature << k.shear_N)
                 .str();
    const Particles& p = c.particles;
    s += (Line("discs") << p.size() << (long long)p.next_id).str();
    for (std::size_t i = 0; i < p.size(); ++i)
        s += (Line("d") << (long long)p.id[i] << p.x[i] << p.y[i] << p.radius[i] << p.generation[i] << p.vx[i] << p.vy[i]
                        << p.omega[i])
                 .str();
    s += "end\n";

    const std::filesystem::path path = checkpoint_path(out_dir);
    std::filesystem::create_directories(path.parent_path());
    write_file_atomically(path.string(), s);
}

Checkpoint read_checkpoint(const std::string& out_dir)
{
    const std::string path = checkpoint_path(out_dir);
    std::ifstream in(path);
    if (!in) throw InputError(Problem{path, 0, 0, "", "no checkpoint to resume from (run without --resume)"});
    return parse_checkpoint(in, path);
}

Checkpoint parse_checkpoint(std::istream& in, const std::string& path)
{
    Reader r(in, path);
    Checkpoint c;
    int version = 0;
    r.expect("crushbox-checkpoint") >> version;
    if (version != format_version) r.fail("checkpoint version " + std::to_string(version) + " is not supported");
    { auto& s = r.expect("scenario"); s >> c.scenario_fingerprint; r.check(s, "scenario"); }
    { auto& s = r.expect("run"); s >> c.step >> c.time_s >> c.crushes >> c.fines_kg >> c.wall_s >> c.frames_written; r.check(s, "run"); }
    {
        auto& s = r.expect("files");
        long long a = -1, b = -1, q = -1;
        s >> a >> b >> q;
        r.check(s, "files");
        if (a < 0 || b < 0 || q < 0) r.fail("negative file sizes");
        c.series_bytes = std::uintmax_t(a);
        c.crush_bytes = std::uintmax_t(b);
        c.preparation_bytes = std::uintmax_t(q);
    }
    {
        auto& s = r.expect("diagnostics");
        RunDiagnostics& g = c.diagnostics;
        s >> g.max_overlap_fraction >> g.window_walls_N >> g.window_load_N >> g.balance_error_sum >> g.balance_error_max >>
            g.balance_rows >> c.profile.solve_s >> c.profile.gather_s >> c.profile.break_s >> c.profile.rebuild_s >>
            c.profile.threaded_steps;
        r.check(s, "diagnostics");
    }
    {
        auto& s = r.expect("preparation");
        PreparationState& q = c.preparation;
        int frictionless = -1;
        s >> q.stage >> q.next_row_s >> q.settle_end_s >> q.judge_from_s >> q.target_N >> q.top_wall_face_m >> frictionless >>
            q.max_contact_N >> q.top_wall_N;
        r.check(s, "preparation");
        if (std::find(std::begin(stage_names), std::end(stage_names), q.stage) == std::end(stage_names))
            r.fail("unknown preparation stage '" + q.stage + "'");
        if (frictionless != 0 && frictionless != 1) r.fail("frictionless is 0 or 1");
        q.frictionless = frictionless == 1;
    }
    // counts are read as signed numbers so that "-1" is refused, not taken as a huge count
    auto count = [&](std::istringstream& s, const char* what) {
        long long v = -1;
        s >> v;
        r.check(s, what);
        if (v < 0 || v > max_next_id) r.fail(std::string("a count of ") + what + " out of range");
        return std::size_t(v);
    };
    std::size_t n = count(r.expect("results"), "results");
    for (std::size_t i = 0; i < n; ++i) {
        auto& s = r.expect("pile");
        PileResult p;
        s >> p.name >> p.final_forces.tip_N >> p.final_forces.outer_shaft_N >> p.final_forces.inner_shaft_N >> p.depth_m >>
            p.tip_elevation_m >> p.steps >> p.particles_start >> p.particles_end >> p.crushed >> p.max_generation >>
            p.ground_heave_m;
        r.check(s, "pile result");
        if (p.max_generation < 0 || p.max_generation > 1000) r.fail("max_generation out of range");
        for (long long k; s >> k;) p.generation_counts.push_back(k);
        c.results.push_back(p);
    }
    DriveState& d = c.drive;
    {
        auto& s = r.expect("drive");
        s >> d.pile >> d.surface >> d.side_before >> d.tip_start >> d.tip_final >> d.tip >> d.next_row >> d.next_frame >> d.row.sum.tip_N >>
            d.row.sum.outer_shaft_N >> d.row.sum.inner_shaft_N >> d.row.steps >> d.crushes_before >> d.steps_before >>
            d.particles_start;
        r.check(s, "drive");
    }
    if (d.pile < -1) r.fail("a pile index below -1");
    n = count(r.expect("recent"), "recent forces");
    for (std::size_t i = 0; i < n; ++i) {
        auto& s = r.expect("f");
        double a = 0;
        PileForces f;
        s >> a >> f.tip_N >> f.outer_shaft_N >> f.inner_shaft_N;
        r.check(s, "force");
        d.recent.emplace_back(a, f);
    }
    n = count(r.expect("springs"), "springs");
    for (std::size_t i = 0; i < n; ++i) {
        auto& s = r.expect("s");
        int kind_a = -1, face_a = -1, kind_b = -1, face_b = -1;
        long long index_a = 0, index_b = 0;
        ShearSpring k;
        s >> kind_a >> index_a >> face_a >> kind_b >> index_b >> face_b >> k.feature >> k.shear_N;
        r.check(s, "spring");
        if (kind_a < 0 || kind_a > int(BodyKind::pile) || kind_b < 0 || kind_b > int(BodyKind::pile) || face_a < 0 ||
            face_a > int(Face::inner_shaft) || face_b < 0 || face_b > int(Face::inner_shaft))
            r.fail("a spring's body kind or face out of range");
        k.a = BodyRef{BodyKind(kind_a), index_a, Face(face_a)};
        k.b = BodyRef{BodyKind(kind_b), index_b, Face(face_b)};
        c.springs.push_back(k);
    }
    long long next_id = 0;
    {
        auto& s = r.expect("discs");
        n = count(s, "discs");
        s >> next_id;
        r.check(s, "discs");
        if (next_id < 0 || next_id > max_next_id) r.fail("next_id out of range");
    }
    for (std::size_t i = 0; i < n; ++i) {
        auto& s = r.expect("d");
        Disc disc;
        long long id = -1;
        s >> id >> disc.x >> disc.y >> disc.radius >> disc.generation >> disc.vx >> disc.vy >> disc.omega;
        r.check(s, "disc");
        if (id < 0 || id >= next_id) r.fail("a disc id outside [0, next_id)");
        if (id < std::int64_t(c.particles.slot_of_id.size()) && c.particles.slot_of_id[id] >= 0) r.fail("a disc id twice");
        if (!(disc.radius > 0) || disc.generation < 0) r.fail("a disc radius <= 0 or generation < 0");
        disc.id = id;
        c.particles.add(disc);
    }
    c.particles.next_id = next_id;
    r.expect("end");
    return c;
}

} // namespace crushbox
