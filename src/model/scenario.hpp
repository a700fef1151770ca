#pragma once
// The scenario of SPEC section 2 as plain structs with in-class defaults (SI units, angles in degrees).
// Read once from YAML (third_party_adapters/yaml/yaml_scenario), validated once (scenario_check), then constant.
//
// Each struct has a `describe(visitor)` that names its keys once, in file order; the YAML reader,
// the YAML writer of `crushbox check` and the unknown-key check all walk the same list.
#include <array>
#include <string>
#include <vector>

namespace crushbox {

// solver.time_step: seconds, or "auto" (soft method only)
struct TimeStep {
    bool automatic = true;    // chosen from the scene (src/run/time_step_choice.hpp)
    double seconds = 1.0e-4;  // s, when not automatic
};

struct SolverSettings {
    std::string method = "box2d";     // box2d | soft
    TimeStep time_step;
    double safety = 0.2;              // fraction of the critical step, soft with time_step: auto
    int velocity_iterations = 8;      // box2d
    int position_iterations = 3;      // box2d
    bool continuous = false;          // box2d continuous collision
    double length_unit = 1.0e-3;      // m per Box2D length unit
    double damping = 0.7;             // soft: PFC local damping coefficient
    double viscous_damping = 0.0;     // soft: normal viscous damping, fraction of critical
    double min_inertial_radius = 0.0; // m, soft: smaller discs move with this radius's inertia; 0 = off
    int threads = 0;                  // soft: worker threads, 0 = all cores
    double max_overlap = 1.0;         // health: deepest disc-disc overlap allowed, fraction of the smaller radius

    template <class V> void describe(V& v)
    {
        v("method", method, "box2d|soft");
        v("time_step", time_step);
        v("safety", safety);
        v("velocity_iterations", velocity_iterations);
        v("position_iterations", position_iterations);
        v("continuous", continuous);
        v("length_unit", length_unit);
        v("damping", damping);
        v("viscous_damping", viscous_damping);
        v("min_inertial_radius", min_inertial_radius);
        v("threads", threads);
        v("max_overlap", max_overlap);
    }
};

struct Material {
    double density = 2500;             // kg/m^3
    double thickness = 1.0;            // m, L of the Brazilian formula
    double friction = 0.7;
    double normal_stiffness = 1.0e8;   // N/m, soft only
    double shear_stiffness = 1.0e8;    // N/m, soft only

    template <class V> void describe(V& v)
    {
        v("density", density);
        v("thickness", thickness);
        v("friction", friction);
        v("normal_stiffness", normal_stiffness);
        v("shear_stiffness", shear_stiffness);
    }
};

struct BreakageSettings {
    bool enabled = true;
    int max_coordination = 3;
    double strength_at_1mm = 3.0e6;        // Pa
    double size_exponent = -1.0;
    double min_fragment_radius = 2.0e-4;   // m
    std::string orientation = "split";     // split | along
    int every = 1;                         // steps between breakage passes

    template <class V> void describe(V& v)
    {
        v("enabled", enabled);
        v("max_coordination", max_coordination);
        v("strength_at_1mm", strength_at_1mm);
        v("size_exponent", size_exponent);
        v("min_fragment_radius", min_fragment_radius);
        v("orientation", orientation, "split|along");
        v("every", every);
    }
};

struct ContainerSpec {
    double width = 0.40;               // m
    double height = 0.80;              // m
    double friction = 0.7;
    double normal_stiffness = 1.0e9;   // N/m, soft only
    double shear_stiffness = 1.0e9;    // N/m, soft only

    template <class V> void describe(V& v)
    {
        v("width", width);
        v("height", height);
        v("friction", friction);
        v("normal_stiffness", normal_stiffness);
        v("shear_stiffness", shear_stiffness);
    }
};

struct GenerateSettings {
    int count = 6500;
    double radius = 0.003;         // m
    double radius_spread = 0.0;    // radii uniform in radius * [1 - spread, 1 + spread]
    std::string pattern = "lattice";   // lattice (jittered hexagonal) | random (random sequential)

    template <class V> void describe(V& v)
    {
        v("count", count);
        v("radius", radius);
        v("radius_spread", radius_spread);
        v("pattern", pattern, "lattice|random");
    }
};

// exactly one of generate / discs / bed; `source` records which one the file chose
struct SampleSpec {
    std::string source = "generate";           // generate | discs | bed
    GenerateSettings generate;
    std::vector<std::array<double, 3>> discs;  // [x, y, r] in m
    std::string bed;                           // path relative to the scenario file

    template <class V> void describe(V& v)
    {
        // the reader takes all three (to report more than one), the writer only the chosen one
        if (v.include("generate", source == "generate")) v.section("generate", generate);
        if (v.include("discs", source == "discs")) v("discs", discs);
        if (v.include("bed", source == "bed")) v("bed", bed);
    }
};

struct SettleSettings {
    double max_time = 3.0;             // s of simulated time
    double speed_tolerance = 1.0e-3;   // m/s: settled when the fastest disc is slower

    template <class V> void describe(V& v)
    {
        v("max_time", max_time);
        v("speed_tolerance", speed_tolerance);
    }
};

struct CompactSettings {
    bool enabled = true;
    double force_fraction = 0.9;   // of the crushing force of the largest disc
    double wall_speed = 0.05;      // m/s
    bool frictionless = true;
    std::string restore_friction = "after_unload";   // after_unload | before_unload

    template <class V> void describe(V& v)
    {
        v("enabled", enabled);
        v("force_fraction", force_fraction);
        v("wall_speed", wall_speed);
        v("frictionless", frictionless);
        v("restore_friction", restore_friction, "after_unload|before_unload");
    }
};

struct PreparationSpec {
    SettleSettings settle;
    CompactSettings compact;
    std::string save_bed;          // path relative to the scenario file; "" = not saved

    template <class V> void describe(V& v)
    {
        v.section("settle", settle);
        v.section("compact", compact);
        v("save_bed", save_bed);
    }
};

struct PileFaces {
    std::vector<int> tip;          // edge indices
    std::vector<int> inner_shaft;

    template <class V> void describe(V& v)
    {
        v("tip", tip);
        v("inner_shaft", inner_shaft);
    }
};

struct PileSpec {
    std::string name = "pile";
    std::string shape = "flat";                      // flat | open | triangular | polygon
    double width = 0.03;                             // m: outer (flat, triangular), inner (open)
    double wall_thickness = 0.001;                   // m, open
    double tip_angle = 45;                           // degrees from the vertical, triangular
    std::vector<std::array<double, 2>> vertices;     // m, polygon outline, CCW, origin at the tip centre
    PileFaces faces;
    double length = 0.60;                            // m
    double x = 0.20;                                 // m, axis
    double start_gap = 0.002;                        // m above the local ground surface
    double advance_per_step = 1.0e-5;                // m per step
    double depth = 0.45;                             // m below the local ground surface at the start
    std::string to_tip_of;                           // name of an earlier pile, instead of depth
    double friction = 0.7;
    double normal_stiffness = 1.0e9;                 // N/m, soft only
    double shear_stiffness = 1.0e9;                  // N/m, soft only

    template <class V> void describe(V& v)
    {
        v("name", name);
        v("shape", shape, "flat|open|triangular|polygon");
        v("width", width);
        v("wall_thickness", wall_thickness);
        v("tip_angle", tip_angle);
        v("vertices", vertices);
        v.section("faces", faces);
        v("length", length);
        v("x", x);
        v("start_gap", start_gap);
        v("advance_per_step", advance_per_step);
        v("depth", depth);
        v("to_tip_of", to_tip_of);
        v("friction", friction);
        v("normal_stiffness", normal_stiffness);
        v("shear_stiffness", shear_stiffness);
    }
};

struct OutputSpec {
    std::string directory;                             // "" = runs/<name>
    double series_every = 0.001;                       // m of pile advance between rows
    std::vector<double> frames_at{0.10, 0.20, 0.30, 0.45};  // m of depth
    double final_average = 0.03;                       // m of advance
    bool images = true;
    bool vtk = true;
    double checkpoint_every = 60;                      // s of wall time

    template <class V> void describe(V& v)
    {
        v("directory", directory);
        v("series_every", series_every);
        v("frames_at", frames_at);
        v("final_average", final_average);
        v("images", images);
        v("vtk", vtk);
        v("checkpoint_every", checkpoint_every);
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
        v("name", name);
        v("seed", seed);
        v("gravity", gravity);
        v.section("solver", solver);
        v.section("material", material);
        v.section("breakage", breakage);
        v.section("container", container);
        v.section("sample", sample);
        v.section("preparation", preparation);
        v.list("piles", piles);
        v.section("output", output);
    }
};

} // namespace crushbox
