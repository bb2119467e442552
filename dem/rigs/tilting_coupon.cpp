#include "dem/rigs/tilting_coupon.h"

#include "core/errors.h"
#include "dem/simulation.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <utility>

namespace chute::dem::rigs {

namespace {

/// Coupon triangles per side: enough that the bed spans several, so the run exercises the mesh
/// walls as a liner does, few enough to cost nothing.
constexpr int coupon_divisions = 8;

double pack_height(const TiltingCouponSetup& rig) {
  const double R = rig.particle_radius;
  const double solid =
      static_cast<double>(rig.particle_count) * 4.0 / 3.0 * std::numbers::pi * R * R * R;
  // The pack region holds whole spheres: their centres fill it shrunk by R on every side.
  const double side = 2.0 * (rig.bed_half_length - R);
  return solid / (pour_fraction * side * side) + 2.0 * R;
}

} // namespace

void TiltingCouponSetup::validate(const std::string& key) const {
  materials.validate(key + ".materials");
  require_positive(particle_radius, key + ".particle_radius", "m");
  require_particle_count(particle_count, key + ".particle_count");
  require_positive(bed_half_length, key + ".bed_half_length", "m");
  if (!(bed_half_length >= 2.0 * particle_radius))
    throw InputError(key + ".bed_half_length",
                     fmt::format("= {:g} m is out of range (expected >= 2 R = {:g} m)",
                                 bed_half_length, 2.0 * particle_radius));
  require_positive(coupon_half_length, key + ".coupon_half_length", "m");
  if (!(coupon_half_length > bed_half_length))
    throw InputError(key + ".coupon_half_length",
                     fmt::format("= {:g} m is out of range (expected > bed_half_length = {:g} m: "
                                 "the bed must lie on the coupon)",
                                 coupon_half_length, bed_half_length));
  require_positive(settle_time, key + ".settle_time", "s");
  require_in_range(max_tilt, 1.0e-3, 0.5 * std::numbers::pi, key + ".max_tilt", "rad");
  if (!(std::isfinite(start_tilt) && start_tilt >= 0.0 && start_tilt < max_tilt))
    throw InputError(key + ".start_tilt",
                     fmt::format("= {:g} rad is out of range (expected 0 <= start_tilt < max_tilt "
                                 "= {:g} rad)",
                                 start_tilt, max_tilt));
  require_in_range(tilt_step, 1.0e-4, 0.1, key + ".tilt_step", "rad");
  require_positive(dwell, key + ".dwell", "s");
  if ((max_tilt - start_tilt) / tilt_step > 10000.0)
    throw InputError(key + ".tilt_step",
                     fmt::format("= {:g} rad would take more than 10000 steps from {:g} to {:g} "
                                 "rad (expected a coarser step)",
                                 tilt_step, start_tilt, max_tilt));
  require_positive(slip_speed, key + ".slip_speed", "m/s");
  require_positive(gravity, key + ".gravity", "m/s^2");
  require_in_range(rayleigh_fraction, 0.01, 0.3, key + ".rayleigh_fraction", "");
}

SimulationSetup tilting_coupon_setup(const TiltingCouponSetup& rig) {
  rig.validate();
  const double R = rig.particle_radius;
  const double b = rig.bed_half_length;
  const double half = rig.coupon_half_length;
  const double top = 0.1 * R + pack_height(rig);
  SimulationSetup s;
  s.properties = rig.materials.properties();
  s.model = rig.materials.model;
  s.gravity = tilted_gravity(rig.gravity, 0.0);
  // Spheres that roll off the coupon leave through the floor of the domain and are not weighed.
  s.domain = {{-half - 4.0 * R, -4.0 * R, -half - 4.0 * R},
              {half + 4.0 * R, top + 10.0 * R, half + 4.0 * R}};
  s.rayleigh_fraction = rig.rayleigh_fraction;
  s.end_time =
      rig.settle_time + std::ceil((rig.max_tilt - rig.start_tilt) / rig.tilt_step) * rig.dwell;
  s.end_time_key = "tilting_coupon.max_tilt";
  s.seed = rig.seed;
  s.packs.push_back({particle_species,
                     {{R, 1.0}},
                     {{-b + R, 0.1 * R, -b + R}, {b - R, top, b - R}},
                     rig.particle_count,
                     {}});
  s.meshes.emplace_back(flat_coupon(half, coupon_divisions, "coupon"), wall_species);
  s.output.progress_interval = 0.0;
  return s;
}

double coulomb_slip_angle(double wall_friction) {
  return std::atan(wall_friction);
}

double detection_margin(double slip_speed, double dwell, double angle, double gravity) {
  return slip_speed * std::cos(angle) / (gravity * dwell);
}

TiltingCouponResult run_tilting_coupon(const TiltingCouponSetup& rig) {
  const auto start = std::chrono::steady_clock::now();
  Simulation sim(tilting_coupon_setup(rig));
  sim.run_until(rig.settle_time);

  TiltingCouponResult r;
  r.time_step = sim.time_step();
  r.warnings = sim.warnings();
  {
    const ParticleStore& p = sim.particles();
    for (std::size_t i = 0; i < p.n_local; ++i) {
      r.bed_mass += p.mass[i];
      r.bed_height = std::max(r.bed_height, p.position[i].y + p.radius[i]);
    }
    r.bed_particles = p.n_local;
    r.settled_kinetic_energy = sim.diagnostics().kinetic_energy;
    const double footprint = 4.0 * rig.bed_half_length * rig.bed_half_length;
    r.normal_stress = r.bed_mass * rig.gravity / footprint;
  }
  if (r.bed_particles == 0)
    throw InputError("tilting_coupon.particle_count",
                     "left no sphere on the coupon after settling (enlarge the coupon)");

  // The wall layer's centre of mass and slope velocity: the spheres touching the coupon (centre
  // within 1.05 R of its plane y = 0), mass-weighted. Wall friction is slip at the wall; an
  // unconfined bed tilted past its own angle of repose slumps above a layer that holds, and that
  // slump is not wall slip. Few spheres rolling off the free edges do not count either.
  const auto slope_state = [&sim] {
    const ParticleStore& p = sim.particles();
    double mass = 0.0;
    double momentum = 0.0;
    double moment = 0.0;
    for (std::size_t i = 0; i < p.n_local; ++i) {
      if (p.position[i].y > 1.05 * p.radius[i])
        continue;
      mass += p.mass[i];
      momentum += p.mass[i] * p.velocity[i].x;
      moment += p.mass[i] * p.position[i].x;
    }
    return mass > 0.0 ? std::pair{moment / mass, momentum / mass} : std::pair{0.0, 0.0};
  };
  const double x0 = slope_state().first;
  const auto step_count =
      static_cast<std::uint64_t>(std::ceil((rig.max_tilt - rig.start_tilt) / rig.tilt_step));
  for (std::uint64_t k = 1; k <= step_count; ++k) {
    const double angle =
        std::min(rig.start_tilt + static_cast<double>(k) * rig.tilt_step, rig.max_tilt);
    sim.set_gravity(tilted_gravity(rig.gravity, angle));
    sim.run_until(sim.time() + rig.dwell);
    const auto [x, v] = slope_state();
    r.trace.push_back({angle, v, x - x0});
    // Below the slip angle the jolt of a step dies out within the dwell; above it the bed
    // accelerates the whole dwell long.
    if (v > rig.slip_speed) {
      r.slipped = true;
      r.first_sliding_angle = angle;
      r.slip_angle = angle - 0.5 * rig.tilt_step;
      break;
    }
  }
  r.steps = sim.steps();
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

} // namespace chute::dem::rigs
