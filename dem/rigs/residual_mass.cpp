#include "dem/rigs/residual_mass.h"

#include "core/errors.h"
#include "dem/simulation.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

namespace chute::dem::rigs {

namespace {

constexpr double max_plate_angle = 85.0 * std::numbers::pi / 180.0;
constexpr int plate_divisions = 8;
/// The volume fraction a stream may need behind its rectangle, with room below the insertion's
/// own limit of 0.3.
constexpr double max_stream_fraction = 0.25;

void check_angle(double beta, const std::string& key) {
  if (!(std::isfinite(beta) && beta >= 0.0 && beta <= max_plate_angle))
    throw InputError(key, fmt::format("= {:g} rad is out of range (expected 0 to {:g} rad, 0 to "
                                      "85 deg: a vertical plate catches nothing from a vertical "
                                      "stream)",
                                      beta, max_plate_angle));
}

void validate_scalars(const ResidualMassSetup& rig, const std::string& key) {
  rig.materials.validate(key + ".materials");
  require_positive(rig.particle_radius, key + ".particle_radius", "m");
  require_positive(rig.plate_half_length, key + ".plate_half_length", "m");
  require_positive(rig.stream_half_width, key + ".stream_half_width", "m");
  if (!(rig.stream_half_width >= 2.0 * rig.particle_radius))
    throw InputError(key + ".stream_half_width",
                     fmt::format("= {:g} m is out of range (expected >= 2 R = {:g} m)",
                                 rig.stream_half_width, 2.0 * rig.particle_radius));
  if (!(rig.stream_half_width < rig.plate_half_length))
    throw InputError(key + ".stream_half_width",
                     fmt::format("= {:g} m is out of range (expected < plate_half_length = {:g} "
                                 "m: the stream must land on the plate)",
                                 rig.stream_half_width, rig.plate_half_length));
  require_positive(rig.drop_height, key + ".drop_height", "m");
  if (!(rig.drop_height >= 6.0 * rig.particle_radius))
    throw InputError(key + ".drop_height",
                     fmt::format("= {:g} m is out of range (expected >= 6 R = {:g} m: the "
                                 "insertion slab must clear the plate)",
                                 rig.drop_height, 6.0 * rig.particle_radius));
  require_positive(rig.stream_speed, key + ".stream_speed", "m/s");
  require_positive(rig.mass_flow_rate, key + ".mass_flow_rate", "kg/s");
  // The stream must fit its rectangle: the insertion needs ṁ / (ρ v A_c) of the slab, A_c the
  // rectangle shrunk by R (docs/dem/insertion-and-time-step.md); refused here under the rig's key.
  const double open_side = 2.0 * (rig.stream_half_width - rig.particle_radius);
  const double fraction = rig.mass_flow_rate / (rig.materials.particle.density * rig.stream_speed *
                                                open_side * open_side);
  if (!(fraction <= max_stream_fraction))
    throw InputError(key + ".mass_flow_rate",
                     fmt::format("= {:g} kg/s is out of range (expected <= {:g} kg/s: at "
                                 "stream_speed {:g} m/s through the stream's square the spheres "
                                 "would fill {:.2f} of it, more than {:g})",
                                 rig.mass_flow_rate,
                                 rig.mass_flow_rate * max_stream_fraction / fraction,
                                 rig.stream_speed, fraction, max_stream_fraction));
  require_positive(rig.stream_time, key + ".stream_time", "s");
  require_non_negative(rig.drain_time, key + ".drain_time", "s");
  require_positive(rig.rest_speed, key + ".rest_speed", "m/s");
  require_positive(rig.gravity, key + ".gravity", "m/s^2");
  require_in_range(rig.rayleigh_fraction, 0.01, 0.3, key + ".rayleigh_fraction", "");
}

} // namespace

void ResidualMassSetup::validate(const std::string& key) const {
  validate_scalars(*this, key);
  if (plate_angles.empty())
    throw InputError(key + ".plate_angles", "is empty (expected at least one angle)");
  for (std::size_t i = 0; i < plate_angles.size(); ++i)
    check_angle(plate_angles[i], fmt::format("{}.plate_angles[{}]", key, i));
}

SimulationSetup residual_mass_setup(const ResidualMassSetup& rig, double plate_angle) {
  validate_scalars(rig, "residual_mass");
  check_angle(plate_angle, "residual_mass.plate_angles");
  const double R = rig.particle_radius;
  const double half = rig.plate_half_length;
  const double w = rig.stream_half_width;
  const Vec3 down = tilted_gravity(1.0, plate_angle); // unit vector along g
  const Vec3 across{0.0, 0.0, 1.0};
  const Vec3 in_plane = cross(down, across); // the stream rectangle's second side, ⟂ g and z
  SimulationSetup s;
  s.properties = rig.materials.properties();
  s.model = rig.materials.model;
  s.gravity = down * rig.gravity;
  s.rayleigh_fraction = rig.rayleigh_fraction;
  s.seed = rig.seed;
  s.end_time = rig.stream_time + rig.drain_time;
  s.end_time_key = "residual_mass.drain_time";

  StreamInsertion stream;
  stream.species = particle_species;
  stream.sizes = {{R, 1.0}};
  stream.centre = down * -rig.drop_height;
  stream.half_u = in_plane * w;
  stream.half_v = across * w;
  stream.mass_flow_rate = rig.mass_flow_rate;
  stream.velocity = down * rig.stream_speed;
  stream.start_time = 0.0;
  stream.end_time = rig.stream_time;
  s.streams.push_back(stream);

  // The domain holds the plate, the stream and its insertion slab (up to ~5 R behind the plane);
  // a sphere leaves it, and stops costing anything, once it has dropped 4 R below the plate's
  // plane or run 4 R past its edges.
  const Vec3 slab_back = stream.centre - down * (8.0 * R);
  const double margin = 4.0 * R;
  Box box{{-half - margin, -margin, -half - margin}, {half + margin, 0.0, half + margin}};
  for (const Vec3& c : {stream.centre, slab_back})
    for (const double su : {-1.0, 1.0}) {
      const Vec3 corner = c + stream.half_u * su;
      box.lo.x = std::min(box.lo.x, corner.x - margin);
      box.hi.x = std::max(box.hi.x, corner.x + margin);
      box.hi.y = std::max(box.hi.y, corner.y + margin);
    }
  s.domain = box;
  s.meshes.emplace_back(flat_coupon(half, plate_divisions, "plate"), wall_species);
  s.output.progress_interval = 0.0;
  return s;
}

ResidualMassPoint run_residual_mass_point(const ResidualMassSetup& rig, double plate_angle) {
  const auto start = std::chrono::steady_clock::now();
  Simulation sim(residual_mass_setup(rig, plate_angle));
  const double half = rig.plate_half_length;
  // Over the plate: the centre's foot lies on it (spheres in the air above it too, which the
  // drain leaves none of).
  const auto over_plate = [half](const Vec3& x) {
    return std::abs(x.x) <= half && std::abs(x.z) <= half && x.y >= 0.0;
  };
  const auto at_rest = [&sim, &over_plate, &rig] {
    const ParticleStore& p = sim.particles();
    for (std::size_t i = 0; i < p.n_local; ++i)
      if (over_plate(p.position[i]) && norm2(p.velocity[i]) > rig.rest_speed * rig.rest_speed)
        return false;
    return true;
  };
  sim.run_until(rig.stream_time);
  ResidualMassPoint pt;
  const double drain_check = 0.02;
  const double end = rig.stream_time + rig.drain_time;
  // run_until stops within half a step of its target: compare the same way, or a run that
  // never comes to rest would ask for the end time forever.
  while (!(pt.drained = at_rest()) && sim.time() + 0.5 * sim.time_step() < end)
    sim.run_until(std::min(sim.time() + drain_check, end));
  pt.drain_time = sim.time() - rig.stream_time;
  pt.plate_angle = plate_angle;
  const Diagnostics d = sim.diagnostics();
  pt.mass_inserted = d.mass_inserted;
  pt.final_kinetic_energy = d.kinetic_energy;
  const ParticleStore& p = sim.particles();
  for (std::size_t i = 0; i < p.n_local; ++i)
    if (over_plate(p.position[i])) {
      pt.retained_mass += p.mass[i];
      ++pt.retained_particles;
    }
  const double area = 4.0 * half * half;
  pt.retained_mass_per_area = pt.retained_mass / area;
  pt.retained_fraction = pt.mass_inserted > 0.0 ? pt.retained_mass / pt.mass_inserted : 0.0;
  pt.time_step = sim.time_step();
  pt.warnings = sim.warnings();
  pt.steps = sim.steps();
  pt.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return pt;
}

std::optional<double> single_sphere_retention_limit(const RigMaterials& materials, double R,
                                                    double gravity) {
  const ContactModelSpec& model = materials.model;
  if (model.normal != NormalModel::hertz ||
      (model.cohesion != CohesionModel::none && model.cohesion != CohesionModel::sjkr &&
       model.cohesion != CohesionModel::sjkr2))
    return std::nullopt;
  const Material& p = materials.particle;
  const Material& w = materials.wall;
  const double E_star = 1.0 / ((1.0 - p.poisson_ratio * p.poisson_ratio) / p.youngs_modulus +
                               (1.0 - w.poisson_ratio * w.poisson_ratio) / w.youngs_modulus);
  const double k =
      model.cohesion == CohesionModel::none ? 0.0 : materials.particle_wall.cohesion_energy_density;
  const bool exact_area = model.cohesion == CohesionModel::sjkr;
  const double m = p.density * 4.0 / 3.0 * std::numbers::pi * R * R * R;
  // The rolling limit counts only with a rolling model; without one a sphere rolls at any tilt.
  const double mu_roll =
      model.rolling == RollingModel::none ? 0.0 : materials.particle_wall.rolling_friction;
  const double mu = std::min(materials.particle_wall.friction, mu_roll);
  // The elastic normal force at rest on a plate tilted by β: Hertz (4/3) E* √R δ^1.5 balances
  // m g cos β + k A(δ), A = π (2 R δ − δ²) (SJKR, the wall's exact circle) or 2 π R δ (SJKR2).
  const auto resting_force = [&](double beta) {
    const double load = m * gravity * std::cos(beta);
    double lo = 0.0;
    double hi = R;
    for (int it = 0; it < 200; ++it) {
      const double d = 0.5 * (lo + hi);
      const double area = std::numbers::pi * (exact_area ? 2.0 * R * d - d * d : 2.0 * R * d);
      const double excess = 4.0 / 3.0 * E_star * std::sqrt(R) * std::pow(d, 1.5) - load - k * area;
      (excess < 0.0 ? lo : hi) = d;
    }
    return 4.0 / 3.0 * E_star * std::sqrt(R) * std::pow(lo, 1.5);
  };
  const auto holds = [&](double beta) {
    return m * gravity * std::sin(beta) <= mu * resting_force(beta);
  };
  if (holds(0.5 * std::numbers::pi))
    return 0.5 * std::numbers::pi;
  // m g sin β rises and μ N(β) falls with β: one crossing, found by bisection.
  double lo = 0.0;
  double hi = 0.5 * std::numbers::pi;
  for (int it = 0; it < 100; ++it) {
    const double beta = 0.5 * (lo + hi);
    (holds(beta) ? lo : hi) = beta;
  }
  return lo;
}

ResidualMassResult run_residual_mass(const ResidualMassSetup& rig) {
  rig.validate();
  ResidualMassResult r;
  r.plate_area = 4.0 * rig.plate_half_length * rig.plate_half_length;
  for (const double beta : rig.plate_angles)
    r.points.push_back(run_residual_mass_point(rig, beta));
  return r;
}

} // namespace chute::dem::rigs
