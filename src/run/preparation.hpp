#pragma once
// Sample preparation (SPEC section 2 `preparation`, paper section 4): settle under gravity,
// compact with the top wall (friction off) until contact forces near crushing, unload, remove it.
#include "run_context.hpp"

namespace crushbox {

// Runs settle and compact on ctx.particles (already in the engine), writing preparation.csv rows.
void prepare_sample(RunContext& ctx, CsvWriter& preparation_csv);

// The container: floor and two side walls, boxes outside [0, width] x [0, height].
ContactMaterial container_material(const ContainerSpec& container);
void add_container(Engine& engine, const ContainerSpec& container);

// Kinetic energy (J per thickness) and the fastest disc's speed (m/s).
double kinetic_energy(const Particles& particles, double areal_density);
double max_speed(const Particles& particles);

} // namespace crushbox
