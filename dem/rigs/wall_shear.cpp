#include "dem/rigs/wall_shear.h"

#include "core/errors.h"
#include "dem/simulation.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <numbers>
#include <numeric>

namespace chute::dem::rigs {

namespace {

double sphere_mass(const WallShearSetup& rig) {
  const double R = rig.particle_radius;
  return rig.materials.particle.density * 4.0 / 3.0 * std::numbers::pi * R * R * R;
}

double gravity_for(const WallShearSetup& rig, double sigma) {
  const double area = 4.0 * rig.frame_half_length * rig.frame_half_length;
  return sigma * area / (static_cast<double>(rig.particle_count) * sphere_mass(rig));
}

double total_time(const WallShearSetup& rig) {
  const auto n = static_cast<double>(rig.normal_stresses.size());
  return rig.settle_time + rig.measure_time * n + rig.transient_time * (n - 1.0);
}

} // namespace

void WallShearSetup::validate(const std::string& key) const {
  materials.validate(key + ".materials");
  require_positive(particle_radius, key + ".particle_radius", "m");
  require_particle_count(particle_count, key + ".particle_count");
  if (!(frame_half_length >= 3.0 * particle_radius))
    throw InputError(key + ".frame_half_length",
                     fmt::format("= {:g} m is out of range (expected >= 3 R = {:g} m)",
                                 frame_half_length, 3.0 * particle_radius));
  if (normal_stresses.empty())
    throw InputError(key + ".normal_stresses", "is empty (expected at least one normal stress)");
  for (std::size_t i = 0; i < normal_stresses.size(); ++i)
    require_in_range(normal_stresses[i], 1.0, 1.0e6, fmt::format("{}.normal_stresses[{}]", key, i),
                     "Pa");
  require_in_range(shear_speed, 1.0e-4, 1.0, key + ".shear_speed", "m/s");
  require_positive(settle_time, key + ".settle_time", "s");
  require_positive(transient_time, key + ".transient_time", "s");
  require_positive(measure_time, key + ".measure_time", "s");
  require_in_range(rayleigh_fraction, 0.01, 0.3, key + ".rayleigh_fraction", "");
  // The pressing gravity stays within what the time step resolves: at most 1000 g.
  for (std::size_t i = 0; i < normal_stresses.size(); ++i) {
    const double g = gravity_for(*this, normal_stresses[i]);
    if (!(g <= 9810.0))
      throw InputError(fmt::format("{}.normal_stresses[{}]", key, i),
                       fmt::format("= {:g} Pa needs a gravity of {:.3g} m/s^2 on {} spheres "
                                   "(expected at most 1000 g: more spheres or a smaller frame)",
                                   normal_stresses[i], g, particle_count));
  }
}

SimulationSetup wall_shear_setup(const WallShearSetup& rig) {
  rig.validate();
  const double R = rig.particle_radius;
  const double b = rig.frame_half_length;
  const double travel = rig.shear_speed * total_time(rig);
  // The coupon reaches past the frame on every side through the whole travel.
  const double half = b + travel + 4.0 * R;
  const double solid =
      static_cast<double>(rig.particle_count) * 4.0 / 3.0 * std::numbers::pi * R * R * R;
  const double side = 2.0 * (b - R);
  const double top = 0.1 * R + solid / (pour_fraction * side * side) + 2.0 * R;
  SimulationSetup s;
  s.properties = rig.materials.properties();
  Material frame = s.properties.species[0];
  frame.name = "frame";
  frame.is_wall = true;
  frame.density = 0.0;
  s.properties.species.push_back(frame);
  // 3 x 3 row-major: the frame is frictionless, adhesion-free; wall-wall entries are unused.
  Interaction smooth = rig.materials.particle_particle;
  smooth.friction = 0.0;
  smooth.rolling_friction = 0.0;
  smooth.cohesion_energy_density = 0.0;
  smooth.pull_off_force = 0.0;
  smooth.surface_energy = 0.0;
  const Interaction& pp = rig.materials.particle_particle;
  const Interaction& pw = rig.materials.particle_wall;
  s.properties.interactions = {pp, pw, smooth, pw, pw, smooth, smooth, smooth, smooth};
  s.model = rig.materials.model;
  s.gravity = {0.0, -gravity_for(rig, rig.normal_stresses.front()), 0.0};
  s.domain = {{-half - travel - 4.0 * R, -4.0 * R, -half - 4.0 * R},
              {half + travel + 4.0 * R, top + 10.0 * R, half + 4.0 * R}};
  s.rayleigh_fraction = rig.rayleigh_fraction;
  s.end_time = total_time(rig);
  s.end_time_key = "wall_shear.measure_time";
  s.seed = rig.seed;
  s.packs.push_back({particle_species,
                     {{R, 1.0}},
                     {{-b + R, 0.1 * R, -b + R}, {b - R, top, b - R}},
                     rig.particle_count,
                     {}});
  s.planes = {{"frame_x_lo", frame_species, {-b, 0.0, 0.0}, {1.0, 0.0, 0.0}},
              {"frame_x_hi", frame_species, {b, 0.0, 0.0}, {-1.0, 0.0, 0.0}},
              {"frame_z_lo", frame_species, {0.0, 0.0, -b}, {0.0, 0.0, 1.0}},
              {"frame_z_hi", frame_species, {0.0, 0.0, b}, {0.0, 0.0, -1.0}}};
  MeshMotion slide;
  slide.velocity = {rig.shear_speed, 0.0, 0.0};
  s.meshes.emplace_back(flat_coupon(half, 16, "coupon"), wall_species, slide);
  s.output.progress_interval = 0.0;
  return s;
}

WallShearResult run_wall_shear(const WallShearSetup& rig) {
  const auto start = std::chrono::steady_clock::now();
  Simulation sim(wall_shear_setup(rig));
  WallShearResult r;
  r.time_step = sim.time_step();
  r.warnings = sim.warnings();
  r.bed_mass = static_cast<double>(rig.particle_count) * sphere_mass(rig);
  const double area = 4.0 * rig.frame_half_length * rig.frame_half_length;
  for (std::size_t i = 0; i < rig.normal_stresses.size(); ++i) {
    WallShearPoint p;
    p.target_stress = rig.normal_stresses[i];
    p.gravity = gravity_for(rig, p.target_stress);
    sim.set_gravity({0.0, -p.gravity, 0.0});
    sim.run_until(sim.time() + (i == 0 ? rig.settle_time : rig.transient_time));
    sim.track_wall_loads();
    sim.run_until(sim.time() + rig.measure_time);
    const Simulation::WallLoads loads = sim.wall_loads();
    const double normal =
        std::accumulate(loads.normal_impulse.begin(), loads.normal_impulse.end(), 0.0) /
        loads.duration;
    const double shear =
        std::accumulate(loads.shear_impulse.begin(), loads.shear_impulse.end(), 0.0) /
        loads.duration;
    p.normal_stress = normal / area;
    p.shear_stress = shear / area;
    p.secant_angle = normal > 0.0 ? std::atan(shear / normal) : 0.0;
    r.points.push_back(p);
  }
  r.steps = sim.steps();
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

} // namespace chute::dem::rigs
