#pragma once
// The physics parameters of a scenario, built in one place: the contact materials of discs, the
// container and piles, the strength and breakage models, the engine's settings and the health
// check's limits. The time step itself is chosen in time_step_choice.hpp.
#include "model/scenario.hpp"
#include "physics/breakage_pass.hpp"
#include "physics/engine.hpp"
#include "physics/health.hpp"
#include "run/time_step_choice.hpp"

namespace crushbox {

ContactMaterial disc_material(const Scenario& scenario);
ContactMaterial container_material(const ContainerSpec& container);
ContactMaterial pile_material(const PileSpec& pile);

// sigma_max(r) = strength_at_1mm (r / 1 mm)^size_exponent, for discs of material.thickness
StrengthModel strength_model(const Scenario& scenario);
BreakageModel breakage_model(const Scenario& scenario);

// N/m: the stiffest contact a disc can make, with another disc, the container or a pile (soft)
double soft_stiffest_contact(const Scenario& scenario);

// the engine's settings at `time_step` (s); solver.threads 0 is all cores (results do not depend on it)
EngineSettings engine_settings(const Scenario& scenario, double time_step);

// the health check's limits, with the step in force (`time_step`, chosen again when fragments appear)
HealthLimits health_limits(const Scenario& scenario, const TimeStepChoice& time_step);
void use_time_step(HealthLimits& limits, const TimeStepChoice& time_step);

} // namespace crushbox
