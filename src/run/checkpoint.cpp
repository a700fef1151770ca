#include "run/checkpoint.hpp"
#include "files/atomic_file.hpp"

#include <algorithm>
#include <type_traits>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "model/input_error.hpp"
#include "model/number_format.hpp"

namespace crushbox {
namespace {

constexpr long long max_next_id = 100000000;   // ids a checkpoint may hold (memory for the id tables)

// The file's records, in order: the one list that the writer and the reader both walk. `io.line`
// is one line of fields after its tag; `io.list` a count line and then one line per item; an item's
// line may end with a variable-length tail (`io.tail`). Each Io reads or writes every field type
// it meets; what a value may be is checked as it is read, or after (parse_checkpoint). The
// version and the scenario's fingerprint (a full 64-bit number) come before, the end line after.
template <class Io, class C> void records(Io& io, C& c)
{
    io.line("run", c.step, c.time_s, c.crushes, c.fines_kg, c.wall_s, c.frames_written, c.escaped, c.escaped_kg);
    io.line("files", c.series_bytes, c.crush_bytes, c.preparation_bytes);
    auto& g = c.diagnostics;
    auto& t = c.profile;
    io.line("diagnostics", g.max_overlap_fraction, g.max_deep_overlaps, g.window_walls_N, g.window_load_N, g.balance_error_sum,
            g.balance_error_max, g.balance_rows, t.solve_s, t.gather_s, t.break_s, t.rebuild_s, t.threaded_steps);
    auto& q = c.preparation;
    io.line("preparation", q.stage, q.next_row_s, q.settle_end_s, q.judge_from_s, q.target_N, q.top_wall_face_m,
            q.frictionless, q.max_contact_N, q.top_wall_N, q.block_down_N, q.block_steps, q.block_end_s, q.balance, q.balance_before,
            q.rest_from_s, q.settle_unsettled, q.unload_unsettled);
    io.list("results", "pile", c.results, [](Io& io, auto& r) {
        io.fields(r.name, r.final_forces.tip_N, r.final_forces.outer_shaft_N, r.final_forces.inner_shaft_N, r.depth_m,
                  r.tip_elevation_m, r.steps, r.particles_start, r.particles_end, r.crushed, r.max_generation,
                  r.ground_heave_m, r.mean_diameter_m);
        io.tail(r.generation_counts);
    });
    auto& d = c.drive;
    io.line("drive", d.pile, d.surface, d.side_before, d.tip_start, d.tip_final, d.tip, d.next_row, d.next_frame, d.next_frame_advance,
            d.row.sum.tip_N, d.row.sum.outer_shaft_N, d.row.sum.inner_shaft_N, d.row.steps, d.row.moved_m, d.row.time_s,
            d.crushes_before, d.steps_before, d.particles_start);
    io.list("recent", "f", d.recent, [](Io& io, auto& r) {
        io.fields(r.first, r.second.tip_N, r.second.outer_shaft_N, r.second.inner_shaft_N);
    });
    io.list("springs", "s", c.springs, [](Io& io, auto& k) {
        io.fields(k.a.kind, k.a.index, k.a.face, k.b.kind, k.b.index, k.b.face, k.feature, k.shear_N);
    });
    io.list("loads", "l", c.loads, [](Io& io, auto& l) {
        io.fields(l.a.kind, l.a.index, l.a.face, l.b.kind, l.b.index, l.b.face, l.average_N, l.decay, l.window_steps, l.age);
    });
    io.discs(c.particles);
}

// writes numbers in their shortest exact form, separated by spaces
class Writer {
public:
    template <class... T> void line(const char* tag, const T&... v)
    {
        s_ += tag;
        fields(v...);
        s_ += "\n";
    }
    template <class... T> void fields(const T&... v) { (put(v), ...); }
    template <class T> void tail(const std::vector<T>& v)
    {
        for (const T& x : v) put(x);
    }
    template <class T, class F> void list(const char* tag, const char* item, const T& items, F each)
    {
        line(tag, items.size());
        for (const auto& x : items) {
            s_ += item;
            each(*this, x);
            s_ += "\n";
        }
    }
    void discs(const Particles& p)
    {
        line("discs", p.size(), (long long)p.next_id);
        for (std::size_t i = 0; i < p.size(); ++i)
            line("d", (long long)p.id_of(i), p.x[i], p.y[i], p.radius[i], p.generation[i], p.vx[i], p.vy[i], p.omega[i]);
    }
    std::string text() const { return s_; }

private:
    void put(double v) { s_ += " " + format_number(v); }
    void put(const std::string& v) { s_ += " " + v; }
    void put(PrepStage v) { put(std::string(word_of(v))); }
    void put(bool v) { s_ += v ? " 1" : " 0"; }
    template <class E, std::enable_if_t<std::is_enum_v<E>, int> = 0> void put(E v) { put((long long)v); }
    template <class I, std::enable_if_t<std::is_integral_v<I>, int> = 0> void put(I v) { s_ += " " + std::to_string(v); }
    std::string s_;
};

// reads the lines back, each of which must start with its tag; counts are read as signed numbers so
// that "-1" is refused, not taken as a huge count
class Reader {
public:
    Reader(std::istream& in, std::string path) : in_(in), path_(std::move(path)) {}
    template <class... T> void line(const char* tag, T&... v)
    {
        expect(tag);
        fields(v...);
        check(tag);
    }
    template <class... T> void fields(T&... v) { (get(v), ...); }
    template <class T> void tail(std::vector<T>& v)
    {
        if (fields_.fail()) return;
        for (T x; fields_ >> x;) v.push_back(x);
        if (fields_.eof()) fields_.clear();   // the line's end, not a bad number
    }
    template <class T, class F> void list(const char* tag, const char* item, T& items, F each)
    {
        expect(tag);
        const std::size_t n = count(tag);
        check(tag);
        for (std::size_t i = 0; i < n; ++i) {
            expect(item);
            typename T::value_type x{};
            each(*this, x);
            check(item);
            items.push_back(x);
        }
    }
    void discs(Particles& p)
    {
        expect("discs");
        const std::size_t n = count("discs");
        long long next_id = -1;
        fields_ >> next_id;
        check("discs");
        if (next_id < 0 || next_id > max_next_id) fail("next_id out of range");
        for (std::size_t i = 0; i < n; ++i) {
            Disc d;
            long long id = -1;
            line("d", id, d.x, d.y, d.radius, d.generation, d.vx, d.vy, d.omega);
            if (id < 0 || id >= next_id) fail("a disc id outside [0, next_id)");
            if (p.slots.contains(id)) fail("a disc id twice");
            if (!(d.radius > 0) || d.generation < 0) fail("a disc radius <= 0 or generation < 0");
            d.id = id;
            p.add(d);
        }
        p.next_id = next_id;
    }
    void expect(const std::string& tag)
    {
        std::string text;
        ++line_;
        if (!std::getline(in_, text)) fail("the checkpoint ends early (expected '" + tag + "')");
        fields_ = std::istringstream(text);
        std::string word;
        fields_ >> word;
        if (word != tag) fail("expected '" + tag + "', found '" + word + "'");
    }
    void read_fingerprint(std::uint64_t& v)
    {
        std::uint64_t n = 0;
        fields_ >> n;   // unsigned: all 64 bits
        check("scenario");
        v = n;
    }
    [[noreturn]] void fail(const std::string& why) const
    {
        throw InputError(Problem{path_, line_, 0, "", why + " (run without --resume to start again)"});
    }

private:
    void check(const std::string& tag)
    {
        static const std::map<std::string, std::string> words = {{"pile", "pile result"}, {"f", "force"}, {"s", "spring"}, {"d", "disc"}};
        const auto word = words.find(tag);
        if (fields_.fail()) fail("unreadable " + (word != words.end() ? word->second : tag));
    }
    std::size_t count(const char* what)
    {
        long long v = -1;
        fields_ >> v;
        if (!fields_.fail() && (v < 0 || v > max_next_id)) fail(std::string("a count of ") + what + " out of range");
        return std::size_t(std::max(v, 0LL));
    }
    void get(std::uintmax_t& v)   // file sizes and particle counts, read signed so that -1 is refused
    {
        long long n = -1;
        fields_ >> n;
        if (!fields_.fail() && n < 0) fail("a negative size or count");
        v = std::uintmax_t(std::max(n, 0LL));
    }
    void get(bool& v)
    {
        int n = -1;
        fields_ >> n;
        if (!fields_.fail() && n != 0 && n != 1) fail("a flag is 0 or 1");
        v = n == 1;
    }
    void get(PrepStage& v)
    {
        std::string word;
        fields_ >> word;
        // a checkpoint is written after a step: preparation has started
        if (!fields_.fail() && (!parse_word(word, v) || v == PrepStage::start)) fail("unknown preparation stage '" + word + "'");
    }
    template <class E, std::enable_if_t<std::is_enum_v<E>, int> = 0> void get(E& v)
    {
        int n = -1;
        fields_ >> n;
        if (!fields_.fail() && (n < 0 || n > max_enum(v))) fail("a spring's body kind or face out of range");
        v = E(n);
    }
    template <class T, std::enable_if_t<!std::is_enum_v<T>, int> = 0> void get(T& v) { fields_ >> v; }
    static int max_enum(BodyKind) { return int(BodyKind::pile); }
    static int max_enum(Face) { return int(Face::inner_shaft); }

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
    Writer w;
    w.line("crushbox-checkpoint", checkpoint_format_version);
    w.line("scenario", c.scenario_fingerprint);
    records(w, c);
    w.line("end");
    const std::filesystem::path path = checkpoint_path(out_dir);
    std::filesystem::create_directories(path.parent_path());
    write_file_atomically(path.string(), w.text());
}

int checkpoint_file_version(const std::string& out_dir)
{
    std::ifstream in(checkpoint_path(out_dir));
    std::string tag;
    int version = 0;
    if (!(in >> tag >> version) || tag != "crushbox-checkpoint") return 0;
    return version;
}

double checkpoint_file_wall_s(const std::string& out_dir)
{
    if (checkpoint_file_version(out_dir) != checkpoint_format_version) return -1;
    std::ifstream in(checkpoint_path(out_dir));
    std::string line, tag;
    for (int k = 0; k < 3 && std::getline(in, line); ++k) {
        std::istringstream words(line);
        double step = 0, time_s = 0, crushes = 0, fines_kg = 0, wall_s = 0;
        if (words >> tag && tag == "run" && words >> step >> time_s >> crushes >> fines_kg >> wall_s) return wall_s;
    }
    return -1;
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
    r.line("crushbox-checkpoint", version);
    if (version != checkpoint_format_version) r.fail("checkpoint version " + std::to_string(version) + " is not supported");
    r.expect("scenario");
    r.read_fingerprint(c.scenario_fingerprint);
    records(r, c);
    r.expect("end");
    // what the values may be
    for (const PileResult& p : c.results)
        if (p.max_generation < 0 || p.max_generation > 1000) r.fail("max_generation out of range");
    if (c.drive.pile < -1) r.fail("a pile index below -1");
    return c;
}

} // namespace crushbox
