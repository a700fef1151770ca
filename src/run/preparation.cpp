#include "run/preparation.hpp"
#include "model/constants.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "model/ground_surface.hpp"
#include "run/physics_parameters.hpp"
#include "run/stage_loop.hpp"

namespace crushbox {
namespace {

constexpr double row_interval_s = 1e-2;        // s of preparation between rows (docs/output-files.md)
constexpr double wall_thickness_m = 0.02;      // m, thickness of the container's wall boxes

void write_row(RunContext& ctx, CsvWriter& csv, bool top_wall, double balance)
{
    const auto& w = ctx.contacts.wall_N;
    CsvWriter::Cell top_y = top_wall ? CsvWriter::Cell(ctx.engine->wall_position(Wall::top).y() - wall_thickness_m / 2)
                                     : CsvWriter::Cell("");
    csv.row({ctx.stage, ctx.time_s, top_y, w[int(Wall::top)], w[int(Wall::bottom)], w[int(Wall::left)],
             w[int(Wall::right)], ctx.contacts.max_contact_N, kinetic_energy(ctx.particles, ctx.breakage.areal_density),
             ctx.particles.size(), balance < 0 ? CsvWriter::Cell("") : CsvWriter::Cell(balance),
             max_speed(ctx.particles)});
}

// the discs' weight (N per thickness)
double weight_N(const RunContext& ctx)
{
    const double g = std::hypot(ctx.scenario.gravity[0], ctx.scenario.gravity[1]);
    double w = 0;
    for (double r : ctx.particles.radius) w += ctx.breakage.areal_density * disc_area(r) * g;
    return w;
}

// the container's vertical balance, a block of balance_block_s at a time: the mean downward force
// of the discs on all walls (normal and friction, the top wall's upward push taken off) over the
// discs' weight. Single steps are noisy (a rigid contact's impulse, a soft bed's vibration); a
// block's mean is not.
void add_to_balance(RunContext& ctx, PreparationState& st)
{
    st.block_down_N += ctx.contacts.container_down_N;
    ++st.block_steps;
    if (ctx.time_s + 1e-12 < st.block_end_s) return;
    const double weight = weight_N(ctx);
    st.balance_before = st.balance;
    st.balance = weight > 0 ? st.block_down_N / double(st.block_steps) / weight : 1.0;
    st.block_down_N = 0;
    st.block_steps = 0;
    st.block_end_s = ctx.time_s + balance_block_s;
}

// a new judgement of the balance from now (a stage that has just begun, the top wall just gone)
void restart_balance(const RunContext& ctx, PreparationState& st)
{
    st.block_down_N = 0;
    st.block_steps = 0;
    st.block_end_s = ctx.time_s + balance_block_s;
    st.balance = st.balance_before = -1;
}

// at rest: the fastest disc slow and the last two whole blocks' balance within the tolerance (one
// block of a bed still creeping can pass by chance)
bool at_rest(const RunContext& ctx, const PreparationState& st)
{
    const SettleSettings& s = ctx.scenario.preparation.settle;
    auto within = [&](double balance) { return balance >= 0 && std::abs(balance - 1) <= s.balance_tolerance; };
    return within(st.balance) && within(st.balance_before) && max_speed(ctx.particles) < s.speed_tolerance;
}

// a stage that ran out of time before the bed was at rest: a warning on preparation.settle.max_time
// with the balance and the speed
void warn_unsettled(const RunContext& ctx, const PreparationState& st, const char* stage, const char* limit)
{
    const SettleSettings& s = ctx.scenario.preparation.settle;
    char balance[32] = "(not yet measured)";
    if (st.balance >= 0) std::snprintf(balance, sizeof balance, "%.3g %%", 100 * st.balance);
    char text[512];
    std::snprintf(text, sizeof text,
                  "%s ended on %s before the bed was at rest: the container carries %s of the discs' weight "
                  "(preparation.settle.balance_tolerance %.3g %%), the fastest disc moves at %.3g m/s (speed_tolerance "
                  "%.3g m/s); summary.yaml lists the stage under unsettled_stages",
                  stage, limit, balance, 100 * s.balance_tolerance, max_speed(ctx.particles), s.speed_tolerance);
    ctx.warn("preparation.settle.max_time", text);
}

// one preparation.csv row every row_interval_s of simulated time
void maybe_write_row(RunContext& ctx, CsvWriter& csv, PreparationState& st, bool top_wall)
{
    if (ctx.time_s + 1e-12 < st.next_row_s) return;
    st.next_row_s += row_interval_s;
    write_row(ctx, csv, top_wall, st.balance);
}

// the progress line: the stage's quantity (name, unit, printf format) against its target; `left_s`
// the wall time left at most (a stage that ends on a time limit or sooner), < 0 unknown
void show_progress(RunContext& ctx, const char* quantity, const char* unit, const char* format, double done, double target,
                   double left_s = -1)
{
    const double wall = ctx.wall_s();
    ProgressInfo info{ctx.stage, quantity, unit, format, done, target, ctx.particles.size(), ctx.crushes,
                      ctx.step / std::max(wall, 1e-9), wall, left_s};
    info.left_is_bound = left_s >= 0;
    ctx.progress.show(info, wall);
}

void start_settle(RunContext& ctx, PreparationState& st)
{
    // discs placed at rest are "slow" before they fall: judge speed only after the highest could land
    // (a bed's discs lie on each other already: judged from the start)
    const double g = std::hypot(ctx.scenario.gravity[0], ctx.scenario.gravity[1]);
    const bool placed = ctx.scenario.sample.source != SampleSource::bed;
    const double drop_s = g > 0 && placed ? std::sqrt(2 * ground_surface(ctx.particles, 0, ctx.scenario.container.width) / g) : 0;
    st.settle_end_s = ctx.time_s + ctx.scenario.preparation.settle.max_time;
    st.judge_from_s = ctx.time_s + drop_s;
    st.stage = PrepStage::settle;
    restart_balance(ctx, st);
}

// what the preparation's stages share: the run, its preparation.csv and the state a checkpoint keeps
class PreparationStage : public Stage {
protected:
    PreparationStage(RunContext& ctx, CsvWriter& csv, PreparationState& st, StageKind kind)
        : ctx_(ctx), csv_(csv), st_(st), kind_(kind), compact_(ctx.scenario.preparation.compact),
          dt_(ctx.engine->settings().time_step), sim_start_s_(ctx.time_s), wall_start_s_(ctx.wall_s())
    {
        ctx.stage = stage_name(kind);
    }
    // the wall time `sim_left_s` of simulated time takes at this stage's pace so far (< 0 before a step)
    double wall_for(double sim_left_s) const
    {
        const double sim = ctx_.time_s - sim_start_s_;
        return sim > 0 ? std::max(sim_left_s, 0.0) * (ctx_.wall_s() - wall_start_s_) / sim : -1;
    }
    StageKind kind() const override { return kind_; }
    // the top wall's bottom face moved by `dm` (m), the wall told to be there after the step
    void move_top_wall(double dm)
    {
        st_.top_wall_face_m += dm;
        ctx_.engine->move_wall_to(Wall::top, Eigen::Vector2d(ctx_.scenario.container.width / 2,
                                                             st_.top_wall_face_m + wall_thickness_m / 2));
    }
    RunContext& ctx_;
    CsvWriter& csv_;
    PreparationState& st_;
    StageKind kind_;
    const CompactSettings& compact_;
    double dt_;   // s, the step in force (no breakage while preparing, so it stays)
    double sim_start_s_, wall_start_s_;   // s, simulated and wall time when the stage (or its resume) began
};

// settle: until the bed is at rest (judged once the highest disc could have landed), or max_time
class Settle final : public PreparationStage {
public:
    Settle(RunContext& ctx, CsvWriter& csv, PreparationState& st) : PreparationStage(ctx, csv, st, StageKind::settle) {}
    bool more() const override { return ctx_.time_s < st_.settle_end_s; }
    void after_step() override
    {
        add_to_balance(ctx_, st_);
        maybe_write_row(ctx_, csv_, st_, false);
        const double max_time = ctx_.scenario.preparation.settle.max_time;
        show_progress(ctx_, "t", "s", "%.2f", ctx_.time_s - (st_.settle_end_s - max_time), max_time,
                      wall_for(st_.settle_end_s - ctx_.time_s));
    }
    bool finished() const override { return (ctx_.time_s >= st_.judge_from_s && at_rest(ctx_, st_)) || !more(); }
};

// load: the top wall down until the largest contact force reaches the target
class Compact final : public PreparationStage {
public:
    Compact(RunContext& ctx, CsvWriter& csv, PreparationState& st) : PreparationStage(ctx, csv, st, StageKind::compact) {}
    bool more() const override { return ctx_.contacts.max_contact_N < st_.target_N && st_.top_wall_face_m > 0; }
    void before_step() override { move_top_wall(-compact_.wall_speed * dt_); }
    void after_step() override
    {
        maybe_write_row(ctx_, csv_, st_, true);
        show_progress(ctx_, "force", "N", "%.4g", ctx_.contacts.max_contact_N, st_.target_N);
    }
    bool finished() const override { return !more(); }
};

// unload: the top wall up until it carries nothing, then on (the wall clear of the bed) until the bed
// is at rest, for at most settle.max_time
class Unload final : public PreparationStage {
public:
    Unload(RunContext& ctx, CsvWriter& csv, PreparationState& st) : PreparationStage(ctx, csv, st, StageKind::unload) {}
    bool more() const override
    {
        return st_.rest_from_s < 0 || ctx_.time_s < st_.rest_from_s + ctx_.scenario.preparation.settle.max_time;
    }
    void before_step() override { move_top_wall(compact_.wall_speed * dt_); }
    void after_step() override
    {
        if (st_.rest_from_s < 0 && !(ctx_.contacts.wall_N[int(Wall::top)] > 0)) {
            st_.rest_from_s = ctx_.time_s;   // let go: from here the bed comes to rest
            restart_balance(ctx_, st_);
        } else if (st_.rest_from_s >= 0) {
            add_to_balance(ctx_, st_);
        }
        maybe_write_row(ctx_, csv_, st_, true);
        // the time since the wall let go of the bed (0 while it carries some) against settle.max_time
        const double max_time = ctx_.scenario.preparation.settle.max_time;
        show_progress(ctx_, "t", "s", "%.2f", st_.rest_from_s < 0 ? 0.0 : ctx_.time_s - st_.rest_from_s, max_time,
                      st_.rest_from_s < 0 ? -1 : wall_for(st_.rest_from_s + max_time - ctx_.time_s));
    }
    bool finished() const override { return (st_.rest_from_s >= 0 && at_rest(ctx_, st_)) || !more(); }
};

// the top wall starts one radius above the highest disc; friction goes for the compaction
void start_compact(RunContext& ctx, PreparationState& st)
{
    const CompactSettings& c = ctx.scenario.preparation.compact;
    const double largest_radius =
        ctx.particles.size() ? *std::max_element(ctx.particles.radius.begin(), ctx.particles.radius.end()) : 0;
    st.target_N = c.force_fraction * crushing_force(largest_radius, ctx.breakage.strength);
    st.top_wall_face_m = ground_surface(ctx.particles, 0, ctx.scenario.container.width) + largest_radius;
    add_top_wall(ctx, st.top_wall_face_m);
    if (c.frictionless) ctx.engine->set_frictionless(true), st.frictionless = true;
    st.stage = PrepStage::compact;
}


} // namespace

bool relaxes_bed(const Scenario& s)
{
    return s.sample.source == SampleSource::bed && s.solver.method == Method::soft && s.preparation.settle.max_time > 0;
}

double kinetic_energy(const Particles& p, double areal_density)
{
    double e = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double r = p.radius[i];
        const double m = areal_density * disc_area(r);
        e += 0.5 * m * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]) + 0.25 * m * r * r * p.omega[i] * p.omega[i];
    }
    return e;
}

double max_speed(const Particles& p)
{
    double v2 = 0;
    for (std::size_t i = 0; i < p.size(); ++i) v2 = std::max(v2, p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]);
    return std::sqrt(v2);
}

// each stage from where `st` stands: a resumed run enters the stage its checkpoint was made in
void prepare_sample(RunContext& ctx, CsvWriter& csv, PreparationState& st, const std::function<void()>& after_step)
{
    const CompactSettings& c = ctx.scenario.preparation.compact;
    if (st.stage == PrepStage::start) start_settle(ctx, st);
    if (st.stage == PrepStage::settle) {
        Settle settle(ctx, csv, st);
        run_stage(ctx, settle, after_step);
        if (ctx.scenario.preparation.settle.max_time > 0 && !at_rest(ctx, st)) {
            st.settle_unsettled = true;
            warn_unsettled(ctx, st, "settling", "it");
        }
        write_row(ctx, csv, false, st.balance);   // the bed as settling leaves it
        if (c.enabled && ctx.scenario.sample.source != SampleSource::bed) start_compact(ctx, st);
        else st.stage = PrepStage::done;
    }
    if (st.stage == PrepStage::compact) {
        Compact compact(ctx, csv, st);
        run_stage(ctx, compact, after_step);
        // friction comes back before the wall rises (what it locks in stays in the bed) or after it is gone
        if (c.frictionless && c.restore_friction == FrictionRestore::before_unload) ctx.engine->set_frictionless(false), st.frictionless = false;
        st.stage = PrepStage::unload;
    }
    if (st.stage == PrepStage::unload) {
        Unload unload(ctx, csv, st);
        run_stage(ctx, unload, after_step);
        if (ctx.scenario.preparation.settle.max_time > 0 && !at_rest(ctx, st)) {
            st.unload_unsettled = true;
            warn_unsettled(ctx, st, "unloading", "it, counted from when the top wall let go,");
        }
        // the last row: the forces the unloaded sample leaves on the walls, as the wall goes
        write_row(ctx, csv, true, st.balance);
        ctx.engine->remove_wall(Wall::top);
        if (st.frictionless) ctx.engine->set_frictionless(false), st.frictionless = false;
    }
    st.stage = PrepStage::done;
    ctx.progress.finish();
}

void add_top_wall(RunContext& ctx, double face_m)
{
    const double width = ctx.scenario.container.width;
    ctx.engine->add_wall(Wall::top, Eigen::Vector2d(-wall_thickness_m, face_m),
                         Eigen::Vector2d(width + wall_thickness_m, face_m + wall_thickness_m),
                         container_material(ctx.scenario.container), true);
}

void add_container(Engine& engine, const ContainerSpec& c)
{
    const double t = wall_thickness_m;
    const ContactMaterial m = container_material(c);
    engine.add_wall(Wall::bottom, {-t, -t}, {c.width + t, 0}, m, false);
    engine.add_wall(Wall::left, {-t, 0}, {0, c.height}, m, false);
    engine.add_wall(Wall::right, {c.width, 0}, {c.width + t, c.height}, m, false);
}

} // namespace crushbox
