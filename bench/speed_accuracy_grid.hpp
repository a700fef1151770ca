#pragma once
// The settings of the speed/accuracy benchmark (bench/speed_accuracy.cpp): both contact methods, each
// with its converged reference and a refinement of it, the pile's speed held fixed.
//
// Every run is given its time step explicitly and its advance per step = pile speed x time step, so that
// the pile moves at the same speed (m/s) whatever the numerics; only the speed settings change it.
// box2d: the time step is the setting's. soft: safety x the critical step sqrt(m / k) of the lightest
// inertia the run can meet: a disc of min_inertial_radius, or with it 0 the smallest fragment the bed's
// discs can make (docs/breakage.md: R/2, R/3, R/6 down to min_fragment_radius). That is the step
// `time_step: auto` reaches once such a fragment exists, fixed from the first step (auto would start
// at the step of the 3 mm disc and lower it as fragments form, changing the pile's speed).
#include <algorithm>
#include <string>
#include <vector>

#include "model/constants.hpp"
#include "model/scenario.hpp"
#include "physics/critical_time_step.hpp"

namespace speed_accuracy {

constexpr double pile_speed = 1.0;            // m/s, every setting but the speed ones
constexpr double bed_radius = 0.003;          // m, the discs of bench/reference_bed.yaml
constexpr double min_fragment_radius = 5e-4;  // m, bench/reference.yaml (fragments of 3 mm: 1.5, 1, 0.5 mm)

enum class Role { setting, reference, refined };

struct Setting {
    std::string name;
    std::string method = "box2d";
    Role role = Role::setting;
    double time_step = 1e-4;          // s, box2d
    double safety = 0.2;              // soft: fraction of the critical step
    double damping = 0.7;             // soft: local damping
    double min_inertial_radius = 1.5e-3;   // m, soft
    int velocity_iterations = 8;      // box2d
    int position_iterations = 3;      // box2d
    double speed = pile_speed;        // m/s of the pile
    bool continuous = false;          // box2d
    int breakage_every = 1;           // steps
    double load_window = 0;           // box2d: breakage.load_window, contact times (0: the one-step load)
    std::string bed_method;           // the method whose beds it runs on (empty: its own)

    // its family: a method with its own reference (box2d, box2d_window, soft)
    std::string family() const { return load_window > 0 ? method + "_window" : method; }
    std::string beds_of() const { return bed_method.empty() ? method : bed_method; }
};

// the families, in the chart's order; and the methods that make beds
inline const std::vector<std::string>& families()
{
    static const std::vector<std::string> f = {"box2d", "box2d_window", "soft"};
    return f;
}

// m: the smallest fragment a disc of radius r can end as, fragments below `smallest` not being made
inline double smallest_fragment(double r, double smallest)
{
    double least = r;
    for (double f : {r / 2, r / 3, r / 6})
        if (f >= smallest) least = std::min(least, smallest_fragment(f, smallest));
    return least;
}

// s: the step a setting runs at
inline double time_step(const Setting& s)
{
    if (s.method != "soft") return s.time_step;
    const crushbox::Scenario defaults;   // bench/reference.yaml keeps the default stiffnesses and density
    const double r = std::max(s.min_inertial_radius, smallest_fragment(bed_radius, min_fragment_radius));
    const double mass = defaults.material.density * defaults.material.thickness * crushbox::disc_area(r);
    const double k = crushbox::stiffest_contact(
        {defaults.material.normal_stiffness, defaults.material.shear_stiffness},
        {{defaults.container.normal_stiffness, defaults.container.shear_stiffness},
         {crushbox::PileSpec{}.normal_stiffness, crushbox::PileSpec{}.shear_stiffness}});
    return s.safety * crushbox::critical_time_step(mass, k);
}

inline double advance_per_step(const Setting& s) { return s.speed * time_step(s); }

// `family`: box2d, box2d_window (box2d with breakage.load_window 1) or soft
template <class Change>
Setting with(std::string family, std::string name, Change change, Role role = Role::setting)
{
    Setting s;
    s.method = family == "soft" ? "soft" : "box2d";
    s.load_window = family == "box2d_window" ? 1.0 : 0.0;
    s.name = family + "_" + name;
    s.role = role;
    change(s);
    return s;
}

// every setting, each method's reference and refinement first
inline std::vector<Setting> full_grid()
{
    auto same = [](Setting&) {};
    return {
        // box2d: the reference is finer than every box2d setting (time step, iterations); refined halves its step
        with("box2d", "reference", [](Setting& s) { s.time_step = 6.25e-6, s.velocity_iterations = 30, s.position_iterations = 10; }, Role::reference),
        with("box2d", "refined", [](Setting& s) { s.time_step = 3.125e-6, s.velocity_iterations = 30, s.position_iterations = 10; }, Role::refined),
        with("box2d", "dt_1e-4", same),
        with("box2d", "dt_5e-5", [](Setting& s) { s.time_step = 5e-5; }),
        with("box2d", "dt_2.5e-5", [](Setting& s) { s.time_step = 2.5e-5; }),
        with("box2d", "dt_1.25e-5", [](Setting& s) { s.time_step = 1.25e-5; }),
        with("box2d", "iterations_4_2", [](Setting& s) { s.velocity_iterations = 4, s.position_iterations = 2; }),
        with("box2d", "iterations_16_6", [](Setting& s) { s.velocity_iterations = 16, s.position_iterations = 6; }),
        with("box2d", "iterations_30_10", [](Setting& s) { s.velocity_iterations = 30, s.position_iterations = 10; }),
        with("box2d", "speed_2", [](Setting& s) { s.speed = 2 * pile_speed; }),
        with("box2d", "continuous", [](Setting& s) { s.continuous = true; }),
        with("box2d", "breakage_every_10", [](Setting& s) { s.breakage_every = 10; }),
        with("box2d", "dt_2.5e-5_iterations_16_6", [](Setting& s) { s.time_step = 2.5e-5, s.velocity_iterations = 16, s.position_iterations = 6; }),
        // box2d with the load window of one contact time: the reference is finer than every setting of it
        with("box2d_window", "reference", [](Setting& s) { s.time_step = 1.5625e-6, s.velocity_iterations = 30, s.position_iterations = 10; }, Role::reference),
        with("box2d_window", "refined", [](Setting& s) { s.time_step = 7.8125e-7, s.velocity_iterations = 30, s.position_iterations = 10; }, Role::refined),
        with("box2d_window", "dt_1e-4", same),
        with("box2d_window", "dt_2.5e-5", [](Setting& s) { s.time_step = 2.5e-5; }),
        with("box2d_window", "dt_1.25e-5", [](Setting& s) { s.time_step = 1.25e-5; }),
        with("box2d_window", "dt_6.25e-6", [](Setting& s) { s.time_step = 6.25e-6; }),
        with("box2d_window", "dt_3.125e-6", [](Setting& s) { s.time_step = 3.125e-6; }),
        with("box2d_window", "dt_1.5625e-6", [](Setting& s) { s.time_step = 1.5625e-6; }),
        // soft: the reference is finer than every soft setting (safety, no density scaling); refined halves its step
        with("soft", "reference", [](Setting& s) { s.safety = 0.05, s.min_inertial_radius = 0; }, Role::reference),
        with("soft", "refined", [](Setting& s) { s.safety = 0.025, s.min_inertial_radius = 0; }, Role::refined),
        with("soft", "safety_0.2", same),
        with("soft", "safety_0.1", [](Setting& s) { s.safety = 0.1; }),
        with("soft", "safety_0.4", [](Setting& s) { s.safety = 0.4; }),
        with("soft", "damping_0.3", [](Setting& s) { s.damping = 0.3; }),
        with("soft", "speed_2", [](Setting& s) { s.speed = 2 * pile_speed; }),
        with("soft", "speed_4", [](Setting& s) { s.speed = 4 * pile_speed; }),
        with("soft", "inertial_0", [](Setting& s) { s.min_inertial_radius = 0; }),
        with("soft", "inertial_0_safety_0.4", [](Setting& s) { s.min_inertial_radius = 0, s.safety = 0.4; }),
        with("soft", "safety_0.4_speed_2", [](Setting& s) { s.safety = 0.4, s.speed = 2 * pile_speed; }),
        // the soft reference on the box2d beds: the two methods' converged answers on the same grains
        with("soft", "reference_on_box2d_beds", [](Setting& s) { s.safety = 0.05, s.min_inertial_radius = 0, s.bed_method = "box2d"; }),
    };
}

// --quick: each method's reference and its default-like setting
inline std::vector<Setting> quick_grid()
{
    std::vector<Setting> grid;
    for (const Setting& s : full_grid())
        if (s.role == Role::reference || s.name == "box2d_dt_1e-4" || s.name == "box2d_window_dt_1e-4" ||
            s.name == "soft_safety_0.2")
            grid.push_back(s);
    return grid;
}

} // namespace speed_accuracy
