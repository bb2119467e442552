#include "dem/rigs/sliding_layer.h"

#include "core/errors.h"
#include "dem/simulation.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <numeric>
#include <span>

namespace chute::dem::rigs {

namespace {

/// A wall layer slower than this at the end has not slid [m/s].
constexpr double sliding_speed = 0.05;

double layer_mass(const SlidingLayerSetup& rig) {
  const double R = rig.particle_radius;
  return static_cast<double>(rig.particle_count) * rig.materials.particle.density * 4.0 / 3.0 *
         std::numbers::pi * R * R * R;
}

/// |g| whose component normal to the slope presses the plane at the set stress.
double gravity_for(const SlidingLayerSetup& rig) {
  return rig.normal_stress * rig.box_length * rig.box_width /
         (layer_mass(rig) * std::cos(rig.slope));
}

} // namespace

void SlidingLayerSetup::validate(const std::string& key) const {
  materials.validate(key + ".materials");
  require_positive(particle_radius, key + ".particle_radius", "m");
  require_particle_count(particle_count, key + ".particle_count");
  // The periodic images must not meet themselves: five diameters per period at least.
  for (const auto& [value, name] :
       {std::pair{box_length, "box_length"}, std::pair{box_width, "box_width"}}) {
    require_positive(value, key + "." + name, "m");
    if (!(value >= 10.0 * particle_radius))
      throw InputError(key + "." + name,
                       fmt::format("= {:g} m is out of range (expected at least 5 diameters, "
                                   "{:g} m)",
                                   value, 10.0 * particle_radius));
  }
  require_in_range(slope, 1e-3, 1.5, key + ".slope", "rad");
  require_positive(normal_stress, key + ".normal_stress", "Pa");
  require_positive(settle_time, key + ".settle_time", "s");
  require_positive(run_time, key + ".run_time", "s");
  require_positive(sample_interval, key + ".sample_interval", "s");
  if (window < 3 || window > 1000)
    throw InputError(key + ".window",
                     fmt::format("= {} is out of range (expected 3 to 1000 samples)", window));
  if (!(run_time >= static_cast<double>(window) * sample_interval))
    throw InputError(key + ".run_time",
                     fmt::format("= {:g} s is out of range (expected at least one window, {:g} s)",
                                 run_time, static_cast<double>(window) * sample_interval));
  require_in_range(rayleigh_fraction, 0.01, 0.3, key + ".rayleigh_fraction", "");
  const double g = gravity_for(*this);
  if (!(g <= 9810.0))
    throw InputError(key + ".normal_stress",
                     fmt::format("= {:g} Pa needs a gravity of {:.3g} m/s^2 on {} spheres "
                                 "(expected at most 1000 g: more spheres or a smaller box)",
                                 normal_stress, g, particle_count));
}

double sliding_shear_over_pressure(double slope, double gravity, double acceleration) {
  return std::tan(slope) - acceleration / (gravity * std::cos(slope));
}

double sliding_wall_friction(const SlidingLayerResult& r, double slope) {
  double sum = 0.0;
  std::size_t n = 0;
  for (const SlidingLayerPoint& p : r.points)
    if (p.speed > 0.0 && p.wall_speed >= 0.9 * p.speed) {
      sum += p.shear_over_pressure;
      ++n;
    }
  if (!r.slid || n == 0)
    return std::tan(slope);
  return sum / static_cast<double>(n);
}

SimulationSetup sliding_layer_setup(const SlidingLayerSetup& rig) {
  rig.validate();
  const double R = rig.particle_radius;
  const double L = rig.box_length, W = rig.box_width;
  const double solid =
      static_cast<double>(rig.particle_count) * 4.0 / 3.0 * std::numbers::pi * R * R * R;
  // The pack region is inset by R from the periodic faces, so no sphere starts on an image.
  const double top = 0.1 * R + solid / (pour_fraction * (L - 2.0 * R) * (W - 2.0 * R)) + 2.0 * R;
  SimulationSetup s;
  s.properties = rig.materials.properties();
  s.model = rig.materials.model;
  // Settling: only the component normal to the slope, so the layer consolidates at the stress
  // it will slide under.
  s.gravity = tilted_gravity(gravity_for(rig) * std::cos(rig.slope), 0.0);
  s.domain = {{-0.5 * L, -4.0 * R, -0.5 * W}, {0.5 * L, top + 10.0 * R, 0.5 * W}};
  s.periodic = {true, false, true};
  s.rayleigh_fraction = rig.rayleigh_fraction;
  s.end_time = rig.settle_time + rig.run_time;
  s.end_time_key = "sliding_layer.run_time";
  s.seed = rig.seed;
  s.packs.push_back({particle_species,
                     {{R, 1.0}},
                     {{-0.5 * L + R, 0.1 * R, -0.5 * W + R}, {0.5 * L - R, top, 0.5 * W - R}},
                     rig.particle_count,
                     {}});
  s.planes = {{"liner", wall_species, {0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}}};
  s.output.progress_interval = 0.0;
  return s;
}

SlidingLayerResult run_sliding_layer(const SlidingLayerSetup& rig) {
  const auto start = std::chrono::steady_clock::now();
  Simulation sim(sliding_layer_setup(rig));
  sim.run_until(rig.settle_time);
  SlidingLayerResult r;
  r.time_step = sim.time_step();
  r.warnings = sim.warnings();
  r.gravity = gravity_for(rig);
  {
    const ParticleStore& p = sim.particles();
    for (std::size_t i = 0; i < p.n_local; ++i) {
      r.layer_mass += p.mass[i];
      r.layer_height = std::max(r.layer_height, p.position[i].y + p.radius[i]);
    }
    if (p.n_local != rig.particle_count)
      throw InputError("sliding_layer.particle_count",
                       fmt::format("= {}: {} spheres left the periodic layer while settling",
                                   rig.particle_count, rig.particle_count - p.n_local));
  }
  r.normal_stress =
      r.layer_mass * r.gravity * std::cos(rig.slope) / (rig.box_length * rig.box_width);

  // Mass-weighted velocity along the slope of the layer and of its wall layer.
  const auto velocities = [&sim] {
    const ParticleStore& p = sim.particles();
    double m = 0.0, mv = 0.0, m_wall = 0.0, mv_wall = 0.0;
    for (std::size_t i = 0; i < p.n_local; ++i) {
      m += p.mass[i];
      mv += p.mass[i] * p.velocity[i].x;
      if (p.position[i].y <= 1.05 * p.radius[i]) {
        m_wall += p.mass[i];
        mv_wall += p.mass[i] * p.velocity[i].x;
      }
    }
    return std::pair{m > 0.0 ? mv / m : 0.0, m_wall > 0.0 ? mv_wall / m_wall : 0.0};
  };
  sim.set_gravity(tilted_gravity(r.gravity, rig.slope));
  const double t0 = sim.time();
  const auto samples = static_cast<std::size_t>(std::floor(rig.run_time / rig.sample_interval));
  std::vector<double> t(samples + 1), v(samples + 1), v_wall(samples + 1);
  for (std::size_t k = 0; k <= samples; ++k) {
    if (k > 0)
      sim.run_until(t0 + static_cast<double>(k) * rig.sample_interval);
    t[k] = sim.time() - t0;
    std::tie(v[k], v_wall[k]) = velocities();
  }
  // Consecutive windows: dV/dt by least squares over each window's samples.
  for (std::size_t first = 0; first + rig.window <= t.size(); first += rig.window) {
    const std::size_t n = rig.window;
    const std::span<const double> tw(t.data() + first, n), vw(v.data() + first, n);
    SlidingLayerPoint pt;
    pt.time = std::accumulate(tw.begin(), tw.end(), 0.0) / static_cast<double>(n);
    pt.speed = std::accumulate(vw.begin(), vw.end(), 0.0) / static_cast<double>(n);
    pt.wall_speed = std::accumulate(v_wall.begin() + static_cast<std::ptrdiff_t>(first),
                                    v_wall.begin() + static_cast<std::ptrdiff_t>(first + n), 0.0) /
                    static_cast<double>(n);
    pt.acceleration = fit_line(tw, vw).slope;
    pt.shear_over_pressure = sliding_shear_over_pressure(rig.slope, r.gravity, pt.acceleration);
    r.points.push_back(pt);
  }
  r.slid = v_wall.back() > sliding_speed;
  r.steps = sim.steps();
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

} // namespace chute::dem::rigs
