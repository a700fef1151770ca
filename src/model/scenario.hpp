#pragma once
// The scenario of docs/scenario-keys.md as plain structs with in-class defaults (SI units, angles in degrees).
// Read once from YAML (third_party_adapters/yaml/yaml_scenario), validated once (scenario_check), then constant.
//
// Each struct has a `describe(visitor)` that names its keys once, in file order, each with its
// KeyDoc (unit, the method that uses it, one line of meaning, the words a choice allows): the YAML
// reader, the YAML writer of `crushbox check`, the unknown-key check, the ignored-key warnings and
// `crushbox keys` (the key reference, docs/scenario-keys.md) all walk the same list.
#include <array>
#include <string>
#include <vector>

#include "model/scenario_choices.hpp"

namespace crushbox {

// What the key reference says about one key. `choices` ("a|b") are the only words allowed;
// `shapes` ("open|triangular") names the pile shapes that use a pile key (nullptr: every shape).
struct KeyDoc {
    const char* unit = "";
    const char* meaning = "";
    Method method = Method::both;
    const char* choices = nullptr;
    const char* shapes = nullptr;

    constexpr KeyDoc box2d() const { return with_method(Method::box2d); }
    constexpr KeyDoc soft() const { return with_method(Method::soft); }
    constexpr KeyDoc choice(const char* words) const
    {
        KeyDoc d = *this;
        d.choices = words;
        return d;
    }
    constexpr KeyDoc only(const char* pile_shapes) const
    {
        KeyDoc d = *this;
        d.shapes = pile_shapes;
        return d;
    }

private:
    constexpr KeyDoc with_method(Method m) const
    {
        KeyDoc d = *this;
        d.method = m;
        return d;
    }
};

// a key's unit ("" when it has none) and meaning
constexpr KeyDoc doc(const char* unit, const char* meaning) { return KeyDoc{unit, meaning}; }

// whether a pile of `shape` uses the key (every key that names no shapes)
inline bool used_by_shape(const KeyDoc& doc, PileShape shape)
{
    return !doc.shapes || (std::string("|") + doc.shapes + "|").find(std::string("|") + word_of(shape) + "|") != std::string::npos;
}

// solver.time_step: seconds, or "auto" (src/run/time_step_choice.hpp)
struct TimeStep {
    bool automatic = true;    // chosen from the scene (src/run/time_step_choice.hpp)
    double seconds = 1.0e-4;  // s, when not automatic
};

constexpr int max_multirate_levels = 10;   // solver.multirate_levels: at most 1,024 sub-steps a step

struct SolverSettings {
    Method method = Method::soft;     // soft | box2d (the default: docs/speed-accuracy.md)
    TimeStep time_step;
    double safety = 0.2;              // fraction of the critical step, soft with time_step: auto
    int velocity_iterations = 8;      // box2d
    int position_iterations = 3;      // box2d
    bool continuous = false;          // box2d continuous collision
    double length_unit = 1.0e-3;      // m per Box2D length unit
    double damping = 0.0;             // soft: PFC local damping coefficient (docs/pile-speed.md: a drag on a driven bed)
    double viscous_damping = 0.2;     // soft: normal viscous damping, fraction of critical
    double min_inertial_radius = 0.0; // m, soft: smaller discs move with this radius's inertia; 0 = off
    int multirate_levels = 0;         // soft: finer steps time_step / 2^L, L at most this, for light discs (docs/multirate.md); 0 = off
    bool multirate_by_contact = true;  // soft multi-rate: a disc-disc contact's level from the discs' own stiffness, not the stiffest any disc meets
    int threads = 0;                  // soft: worker threads, 0 = all cores
    int threads_from = 50000;         // soft: candidate pairs from which a step is shared between threads
    double max_overlap = 1.0;         // box2d health: deepest disc-disc overlap allowed, fraction of the smaller radius

    template <class V> void describe(V& v)
    {
        v("method", method, doc("", "contact engine: box2d (rigid contacts solved by Box2D) or soft (linear springs and Coulomb friction, PFC-style)").choice(choice_list<Method>()));
        v("time_step", time_step, doc("s", "time step, or auto: chosen from the discs present, again whenever fragments appear (soft: safety x the critical step of the lightest disc, or with multirate_levels the heaviest's; box2d: the largest step at which a contact sinks at most 0.2 of the smallest radius before it carries the crushing force, at most 1e-4 s)"));
        v("safety", safety, doc("", "fraction of the critical time step used with time_step: auto").soft());
        v("velocity_iterations", velocity_iterations, doc("", "Box2D velocity iterations per step").box2d());
        v("position_iterations", position_iterations, doc("", "Box2D position iterations per step").box2d());
        v("continuous", continuous, doc("", "Box2D continuous collision (slow; against tunnelling)").box2d());
        v("length_unit", length_unit, doc("m", "metres per Box2D length unit (the adapter's scaling)").box2d());
        v("damping", damping,
          doc("", "PFC local damping coefficient (PFC's default and the paper's is 0.7: it resists every moving disc, and "
                  "raises a driven pile's resistance with its speed, docs/pile-speed.md)").soft());
        v("viscous_damping", viscous_damping,
          doc("", "normal viscous damping of each contact, fraction of critical (LAMMPS-style; 0.2: restitution 0.53)").soft());
        v("min_inertial_radius", min_inertial_radius,
          doc("m", "smaller discs move with the inertia of a disc this size (gravity and breakage keep the true mass); 0 = off").soft());
        v("multirate_levels", multirate_levels,
          doc("", "multi-rate stepping: a disc whose stable step (safety x its critical step) is shorter than time_step moves at "
                  "time_step / 2^L, L at most this many levels, and each contact at the finer level of its two discs "
                  "(docs/multirate.md); 0 = one step for all").soft());
        v("multirate_by_contact", multirate_by_contact,
          doc("", "with multirate_levels: a disc's level (and that of its contacts with other discs) from the stiffest "
                  "contact two discs make, its contacts with walls and piles at the level the stiffest of those needs; "
                  "false: every level from the stiffest contact any disc can make, walls' and piles' included "
                  "(docs/multirate.md)").soft());
        v("threads", threads, doc("", "worker threads, 0 = all cores; results do not depend on it").soft());
        v("threads_from", threads_from,
          doc("contacts", "candidate contact pairs from which a step is shared between the threads (the paper drive's 6,500 discs, about 19,000 pairs, ran slower on 2 threads than on one even on 2 idle cores (docs/performance.md), so it stays on one thread)").soft());
        v("max_overlap", max_overlap,
          doc("", "health check: deepest disc-disc overlap allowed, fraction of the smaller radius (the soft method counts "
                  "deep overlaps instead: docs/health.md)").box2d());
    }
};

struct Material {
    double density = 2500;             // kg/m^3
    double thickness = 1.0;            // m, L of the Brazilian formula
    double friction = 0.7;
    double normal_stiffness = 1.0e8;   // N/m, soft; box2d's load window
    double shear_stiffness = 1.0e8;    // N/m, soft only

    template <class V> void describe(V& v)
    {
        v("density", density, doc("kg/m^3", "density of the discs and their fragments"));
        v("thickness", thickness, doc("m", "disc thickness L (Brazilian formula); forces are per this thickness"));
        v("friction", friction, doc("", "Coulomb friction coefficient of the discs"));
        v("normal_stiffness", normal_stiffness, doc("N/m", "normal stiffness per disc, as in PFC (a contact is the series of its two); box2d: sets breakage.load_window's contact time"));
        v("shear_stiffness", shear_stiffness, doc("N/m", "shear stiffness per disc").soft());
    }
};

struct BreakageSettings {
    bool enabled = true;
    int max_coordination = 3;
    double strength_at_1mm = 3.0e6;        // Pa
    double size_exponent = -1.0;
    double min_fragment_radius = 2.0e-4;   // m
    double min_crush_radius = 0.0;         // m, 0 = off
    Orientation orientation = Orientation::split;
    int every = 1;                         // steps between breakage passes
    bool judge_sub_steps = false;          // soft multi-rate: fine discs judged at their own sub-steps (docs/multirate.md)
    double load_window = 1.0;              // box2d: contact times the breakage load is averaged over (docs/breakage.md); 0 = one step

    template <class V> void describe(V& v)
    {
        v("enabled", enabled, doc("", "whether discs break at all"));
        v("max_coordination", max_coordination, doc("", "only discs with at most this many loaded contacts can break"));
        v("strength_at_1mm", strength_at_1mm, doc("Pa", "tensile strength sigma_max of a disc of radius 1 mm"));
        v("size_exponent", size_exponent, doc("", "sigma_max(r) = strength_at_1mm * (r / 1 mm)^size_exponent"));
        v("min_fragment_radius", min_fragment_radius, doc("m", "smaller fragments are not created (their mass joins the fines)"));
        v("min_crush_radius", min_crush_radius,
          doc("m", "comminution limit: smaller discs do not break, whatever their load (Ciantia et al. 2015; "
                   "docs/breakage.md); 0 = off"));
        v("orientation", orientation, doc("", "split: crack plane along the load, the two large halves either side; along: rotated 90 degrees").choice(choice_list<Orientation>()));
        v("every", every, doc("", "steps between breakage passes"));
        v("judge_sub_steps", judge_sub_steps,
          doc("", "with solver.multirate_levels: a disc on a finer level is judged on the most critical of its own "
                  "sub-steps (at most max_coordination loaded contacts, the largest P1), not only on its contacts as "
                  "the step ends (docs/multirate.md)").soft());
        v("load_window", load_window,
          doc("contact times", "box2d: the breakage rule reads each contact's normal force averaged (exponentially) over this many "
                               "contact times pi sqrt(m_eff / kn), kn from the bodies' normal_stiffness, instead of one step's "
                               "impulse / dt, which grows without limit as the step falls (docs/breakage.md); 0 = one step").box2d());
    }
};

struct ContainerSpec {
    double width = 0.40;               // m
    double height = 0.80;              // m
    double friction = 0.7;
    double normal_stiffness = 1.0e9;   // N/m, soft; box2d's load window
    double shear_stiffness = 1.0e9;    // N/m, soft only

    template <class V> void describe(V& v)
    {
        v("width", width, doc("m", "inner width of the open-topped box (bottom-left corner at 0, 0)"));
        v("height", height, doc("m", "height of the side walls"));
        v("friction", friction, doc("", "friction coefficient of the walls"));
        v("normal_stiffness", normal_stiffness, doc("N/m", "normal stiffness of the walls; box2d: sets breakage.load_window's contact time"));
        v("shear_stiffness", shear_stiffness, doc("N/m", "shear stiffness of the walls").soft());
    }
};

struct GenerateSettings {
    int count = 6500;
    double radius = 0.003;         // m
    double radius_spread = 0.0;    // radii uniform in radius * [1 - spread, 1 + spread]
    SamplePattern pattern = SamplePattern::lattice;   // jittered hexagonal | random sequential

    template <class V> void describe(V& v)
    {
        v("count", count, doc("", "number of discs"));
        v("radius", radius, doc("m", "mean disc radius"));
        v("radius_spread", radius_spread, doc("", "radii uniform in radius * [1 - spread, 1 + spread]"));
        v("pattern", pattern, doc("", "lattice: a jittered hexagonal lattice, any density; random: random sequential placement in a column as tall as the count needs").choice(choice_list<SamplePattern>()));
    }
};

// exactly one of generate / discs / bed; `source` records which one the file chose
struct SampleSpec {
    SampleSource source = SampleSource::generate;
    GenerateSettings generate;
    std::vector<std::array<double, 3>> discs;  // [x, y, r] in m
    std::string bed;                           // path relative to the scenario file

    template <class V> void describe(V& v)
    {
        // the reader takes all three (to report more than one), the writer only the chosen one
        if (v.include("generate", source == SampleSource::generate))
            v.section("generate", generate, "discs placed without overlap, then settled (one of generate / discs / bed)");
        if (v.include("discs", source == SampleSource::discs)) v("discs", discs, doc("m", "explicit discs [[x, y, r], ...]"));
        if (v.include("bed", source == SampleSource::bed))
            v("bed", bed, doc("", "a saved prepared sample (path relative to the scenario; not prepared again, but the soft method settles it first: docs/preparation.md), or a run's final.bed: goes on from its end, its piles held in place"));
    }
};

struct SettleSettings {
    double max_time = 3.0;             // s of simulated time
    double speed_tolerance = 1.0e-3;   // m/s: settled when the fastest disc is slower
    double balance_tolerance = 0.005;  // and the walls carry the weight to within this fraction

    template <class V> void describe(V& v)
    {
        v("max_time", max_time,
          doc("s", "longest settling under gravity (simulated time); the soft method settles a sample.bed too "
                   "before its drives (docs/preparation.md); 0: no settling"));
        v("speed_tolerance", speed_tolerance, doc("m/s", "at rest when the fastest disc is slower than this"));
        v("balance_tolerance", balance_tolerance,
          doc("", "and the container carries the discs' weight to within this fraction (mean over 2 ms); "
                  "settling and, after the top wall let go, unloading end at rest (docs/preparation.md)"));
    }
};

struct CompactSettings {
    bool enabled = true;
    double force_fraction = 0.9;   // of the crushing force of the largest disc
    double wall_speed = 0.05;      // m/s
    bool frictionless = true;
    FrictionRestore restore_friction = FrictionRestore::after_unload;

    template <class V> void describe(V& v)
    {
        v("enabled", enabled, doc("", "whether a top wall compacts the settled sample"));
        v("force_fraction", force_fraction, doc("", "push the top wall down until the largest contact force reaches this fraction of the crushing force of the largest disc"));
        v("wall_speed", wall_speed, doc("m/s", "speed of the top wall, down and back up"));
        v("frictionless", frictionless, doc("", "discs and walls are frictionless while compacting"));
        v("restore_friction", restore_friction, doc("", "when friction comes back: after_unload, or before_unload (the unloaded bed keeps what friction locks in)").choice(choice_list<FrictionRestore>()));
    }
};

struct PreparationSpec {
    SettleSettings settle;
    CompactSettings compact;
    std::string save_bed;          // path relative to the scenario file; "" = not saved
    double damping = 0.7;          // soft: PFC local damping while settling, compacting and unloading

    template <class V> void describe(V& v)
    {
        v("damping", damping,
          doc("", "PFC local damping coefficient while the sample settles, is compacted and unloads (solver.damping "
                  "is the drives'): a bed comes to rest sooner under it (docs/preparation.md)").soft());
        v.section("settle", settle, "settling under gravity");
        v.section("compact", compact, "compaction by a top wall, then unloading");
        v("save_bed", save_bed, doc("", "path (relative to the scenario) where the prepared sample is written; \"\" = not saved"));
    }
};

struct PileFaces {
    std::vector<int> tip;          // edge indices
    std::vector<int> inner_shaft;

    template <class V> void describe(V& v)
    {
        v("tip", tip, doc("", "edge indices of the tip (edge i joins vertex i and i + 1)").only("polygon"));
        v("inner_shaft", inner_shaft, doc("", "edge indices of the inner shaft; the other edges are outer shaft").only("polygon"));
    }
};

struct PileSpec {
    std::string name = "pile";
    PileShape shape = PileShape::flat;
    double width = 0.03;                             // m: outer (flat, triangular), inner (open)
    double wall_thickness = 0.001;                   // m, open
    double tip_angle = 45;                           // degrees from the vertical, triangular
    std::vector<std::array<double, 2>> vertices;     // m, polygon outline, CCW, origin at the tip centre
    PileFaces faces;
    double length = 0.60;                            // m
    double x = 0.20;                                 // m, axis
    double start_gap = 0.002;                        // m above the local ground surface
    double speed = 0.2;                              // m/s
    double advance_per_step = 0;                     // m per step, instead of speed; 0 = speed
    double depth = 0.45;                             // m below the local ground surface at the start
    std::string to_tip_of;                           // name of an earlier pile, instead of depth
    double friction = 0.7;
    double normal_stiffness = 1.0e9;                 // N/m, soft; box2d's load window
    double shear_stiffness = 1.0e9;                  // N/m, soft only

    template <class V> void describe(V& v)
    {
        v("name", name, doc("", "unique name (series.csv rows, to_tip_of)"));
        v("shape", shape, doc("", "pile cross-section").choice(choice_list<PileShape>()));
        v("width", width, doc("m", "outer width (flat, triangular), inner width (open)").only("flat|open|triangular"));
        v("wall_thickness", wall_thickness, doc("m", "thickness of each wall of an open pile").only("open"));
        v("tip_angle", tip_angle, doc("degrees", "angle between each tip face and the vertical").only("triangular"));
        v("vertices", vertices, doc("m", "outline [[x, y], ...], counter-clockwise, origin at the tip centre, y up; concave allowed").only("polygon"));
        v.section("faces", faces, "which edges of a polygon are tip and inner shaft; without it, edges facing downward are tip");
        v("length", length, doc("m", "length of the pile (a polygon's comes from its vertices)").only("flat|open|triangular"));
        v("x", x, doc("m", "horizontal position of the axis"));
        v("start_gap", start_gap, doc("m", "gap between the tip and the local ground surface at the start (over a grain in flight, above it by whole series_every: docs/outputs.md)"));
        // with advance_per_step the speed follows from it (run.yaml leaves `speed` out, so it reads back)
        if (v.include("speed", advance_per_step == 0))
            v("speed", speed, doc("m/s", "pile speed, the same whatever the time step does (docs/pile-speed.md)"));
        v("advance_per_step", advance_per_step,
          doc("m", "instead of speed, the paper's form: distance the pile moves down each step (the paper: 1e-6); "
                   "only with a fixed solver.time_step; 0: the pile moves at speed"));
        v("depth", depth, doc("m", "penetration below the local ground surface at the start"));
        v("to_tip_of", to_tip_of, doc("", "instead of depth: drive until the tip reaches that of the named earlier pile"));
        v("friction", friction, doc("", "friction coefficient of the pile"));
        v("normal_stiffness", normal_stiffness, doc("N/m", "normal stiffness of the pile; box2d: sets breakage.load_window's contact time"));
        v("shear_stiffness", shear_stiffness, doc("N/m", "shear stiffness of the pile").soft());
    }
};

struct OutputSpec {
    std::string directory;                             // "" = runs/<name>
    double series_every = 0.001;                       // m of pile advance between rows
    std::vector<double> frames_at{0.10, 0.20, 0.30, 0.45};  // m of depth
    double frames_every = 0;                           // m of pile advance between further frames; 0 = none
    double final_average = 0.03;                       // m of advance
    bool images = true;
    bool vtk = true;
    double checkpoint_every = 60;                      // s of wall time
    long long checkpoint_steps = 1000;                 // steps between checkpoint steps; 0: none

    template <class V> void describe(V& v)
    {
        v("directory", directory, doc("", "output folder; \"\" = runs/<name>; --out overrides"));
        v("series_every", series_every, doc("m", "pile advance between rows of series.csv"));
        v("frames_at", frames_at, doc("m", "depths at which frames and pictures are saved (increasing)"));
        v("frames_every", frames_every,
          doc("m", "also a frame every this much advance of each pile, for a time series or a movie (frames/frames.pvd); 0 = none"));
        v("final_average", final_average, doc("m", "summary forces are the mean over the last this much advance"));
        v("images", images, doc("", "draw PNG pictures and charts"));
        v("vtk", vtk, doc("", "write ParaView frames (.vtp)"));
        v("checkpoint_every", checkpoint_every, doc("s", "wall time between checkpoints (for --resume)"));
        v("checkpoint_steps", checkpoint_steps,
          doc("", "steps between checkpoint steps, where the state is captured (and a box2d engine rebuilt "
                  "from it, docs/beds-and-resume.md); 0: none, and a killed run cannot resume"));
    }
};

struct Scenario {
    std::string name = "flat_tip";
    long long seed = 1;
    std::array<double, 2> gravity{0.0, -9.81};   // m/s^2
    SolverSettings solver;
    Material material;
    BreakageSettings breakage;
    ContainerSpec container;
    SampleSpec sample;
    PreparationSpec preparation;
    std::vector<PileSpec> piles{PileSpec{}};
    OutputSpec output;

    // where the scenario came from (not keys): the file, and its folder for relative paths
    std::string file;
    std::string folder;

    template <class V> void describe(V& v)
    {
        v("name", name, doc("", "the scenario's name, and its default output folder runs/<name>; without it, the scenario file's name without .yaml"));
        v("seed", seed, doc("", "all randomness comes from this"));
        v("gravity", gravity, doc("m/s^2", "gravity vector [x, y]"));
        v.section("solver", solver, "how contacts are solved and checked");
        v.section("material", material, "the discs, and the fragments they make");
        v.section("breakage", breakage, "the Brazilian-test breakage of discs");
        v.section("container", container, "the open-topped box");
        v.section("sample", sample, "the discs to start from: exactly one of generate (the default) / discs / bed");
        v.section("preparation", preparation, "settling and compaction (a bed is not prepared again; the soft method settles it first: docs/preparation.md)");
        v.list("piles", piles, "driven one after another; earlier piles stay where they stopped; an empty list prepares the sample only");
        v.section("output", output, "what is written, and when");
    }
};

} // namespace crushbox
