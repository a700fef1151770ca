#include "run/physics_parameters.hpp"

#include <algorithm>
#include <thread>

#include "physics/critical_time_step.hpp"

namespace crushbox {

ContactMaterial disc_material(const Scenario& s)
{
    return ContactMaterial(s.material.friction, s.material.normal_stiffness, s.material.shear_stiffness);
}

EngineSettings engine_settings(const Scenario& s, double time_step)
{
    EngineSettings es;
    es.method = s.solver.method;
    es.time_step = time_step;
    es.velocity_iterations = s.solver.velocity_iterations;
    es.position_iterations = s.solver.position_iterations;
    es.continuous = s.solver.continuous;
    es.length_unit = s.solver.length_unit;
    es.gravity = Eigen::Vector2d(s.gravity[0], s.gravity[1]);
    es.areal_density = s.material.density * s.material.thickness;
    es.damping = s.solver.damping;
    es.viscous_damping = s.solver.viscous_damping;
    es.min_inertial_radius = s.solver.min_inertial_radius;
    es.multirate_levels = s.solver.method == Method::soft ? s.solver.multirate_levels : 0;
    es.safety = s.solver.safety;
    es.stiffest_contact = soft_stiffest_contact(s);
    if (s.solver.multirate_by_contact)
        es.stiffest_disc_contact = stiffest_contact({s.material.normal_stiffness, s.material.shear_stiffness}, {});
    es.judge_sub_steps = s.breakage.enabled && s.breakage.judge_sub_steps ? s.breakage.max_coordination : -1;
    es.load_window = s.solver.method == Method::box2d && s.breakage.enabled ? s.breakage.load_window : 0;
    es.threads_from = std::size_t(s.solver.threads_from);
    es.threads = s.solver.threads > 0 ? s.solver.threads : int(std::max(1u, std::thread::hardware_concurrency()));
    return es;
}

double soft_stiffest_contact(const Scenario& s)
{
    std::vector<Stiffness> others{{s.container.normal_stiffness, s.container.shear_stiffness}};
    for (const PileSpec& p : s.piles) others.push_back({p.normal_stiffness, p.shear_stiffness});
    return stiffest_contact({s.material.normal_stiffness, s.material.shear_stiffness}, others);
}

BreakageModel breakage_model(const Scenario& s)
{
    BreakageModel b;
    b.strength = strength_model(s);
    b.orientation = s.breakage.orientation;
    b.min_fragment_radius = s.breakage.min_fragment_radius;
    b.min_crush_radius = s.breakage.min_crush_radius;
    b.areal_density = s.material.density * s.material.thickness;
    b.material = disc_material(s);
    return b;
}

ContactMaterial container_material(const ContainerSpec& c)
{
    return ContactMaterial(c.friction, c.normal_stiffness, c.shear_stiffness);
}

ContactMaterial pile_material(const PileSpec& p)
{
    return ContactMaterial(p.friction, p.normal_stiffness, p.shear_stiffness);
}

StrengthModel strength_model(const Scenario& s)
{
    return StrengthModel{s.breakage.max_coordination, s.breakage.strength_at_1mm, s.breakage.size_exponent,
                         s.material.thickness};
}

HealthLimits health_limits(const Scenario& s, const TimeStepChoice& time_step)
{
    HealthLimits h;
    h.container_width = s.container.width;
    h.container_height = s.container.height;
    h.max_overlap_fraction = s.solver.max_overlap;
    h.ceiling = 10 * s.container.height;   // a disc above this has flown away
    h.method = s.solver.method;
    use_time_step(h, time_step);
    return h;
}

void use_time_step(HealthLimits& h, const TimeStepChoice& time_step)
{
    h.time_step = time_step.seconds;
    h.critical_time_step = time_step.critical_s;
}

} // namespace crushbox
