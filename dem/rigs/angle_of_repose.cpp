#include "dem/rigs/angle_of_repose.h"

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

/// Half side of the square pack region inside the polygon tube: the inscribed circle's
/// inscribed square.
double pack_half_side(const AngleOfReposeSetup& rig) {
  const double inscribed = rig.cylinder_radius * std::cos(std::numbers::pi / rig.segments);
  return inscribed / std::sqrt(2.0);
}

/// Top of the pack region: whole spheres, centres in the region shrunk by R.
double pack_top(const AngleOfReposeSetup& rig) {
  const double R = rig.particle_radius;
  const double solid =
      static_cast<double>(rig.particle_count) * 4.0 / 3.0 * std::numbers::pi * R * R * R;
  const double side = 2.0 * (pack_half_side(rig) - R);
  return 0.1 * R + solid / (pour_fraction * side * side) + 2.0 * R;
}

/// The tube's foot at t = 0: below the base by the distance it rises during the settling.
double tube_foot(const AngleOfReposeSetup& rig) {
  return -rig.lift_speed * rig.settle_time;
}

} // namespace

void AngleOfReposeSetup::validate(const std::string& key) const {
  materials.validate(key + ".materials");
  require_positive(particle_radius, key + ".particle_radius", "m");
  require_particle_count(particle_count, key + ".particle_count");
  if (segments < 8 || segments > 720)
    throw InputError(key + ".segments",
                     fmt::format("= {} is out of range (expected 8 to 720)", segments));
  require_positive(cylinder_radius, key + ".cylinder_radius", "m");
  if (!(cylinder_radius >= 4.0 * particle_radius))
    throw InputError(key + ".cylinder_radius",
                     fmt::format("= {:g} m is out of range (expected >= 4 R = {:g} m)",
                                 cylinder_radius, 4.0 * particle_radius));
  require_positive(base_radius, key + ".base_radius", "m");
  if (!(base_radius > cylinder_radius + 4.0 * particle_radius))
    throw InputError(key + ".base_radius",
                     fmt::format("= {:g} m is out of range (expected > cylinder_radius + 4 R = "
                                 "{:g} m: the heap must spread on the base)",
                                 base_radius, cylinder_radius + 4.0 * particle_radius));
  require_positive(settle_time, key + ".settle_time", "s");
  require_positive(lift_speed, key + ".lift_speed", "m/s");
  require_non_negative(rest_time, key + ".rest_time", "s");
  require_positive(rest_speed, key + ".rest_speed", "m/s");
  require_positive(gravity, key + ".gravity", "m/s^2");
  require_in_range(rayleigh_fraction, 0.01, 0.3, key + ".rayleigh_fraction", "");
}

geometry::TriMesh polygon_disc(double radius, int segments, const std::string& part) {
  CHUTE_REQUIRE(radius > 0.0 && segments >= 3, "polygon_disc arguments");
  geometry::TriMesh m;
  m.part = part;
  m.liner = "wall";
  const auto n = static_cast<std::uint32_t>(segments);
  m.vertices.push_back({0.0, 0.0, 0.0});
  for (std::uint32_t i = 0; i < n; ++i) {
    const double phi = 2.0 * std::numbers::pi * i / n;
    m.vertices.push_back({radius * std::cos(phi), 0.0, radius * std::sin(phi)});
  }
  const auto rim = [n](std::uint32_t i) { return 1 + i % n; };
  for (std::uint32_t i = 0; i < n; ++i) {
    // (centre, p_i+1, p_i) is counter-clockwise seen from +y. Spokes inside the flat disc are
    // inactive, the polygon's edges and corners active.
    m.triangles.push_back({0, rim(i + 1), rim(i)});
    m.normals.push_back({0.0, 1.0, 0.0});
    m.flags.push_back({{false, true, false}, {false, true, true}});
  }
  return m;
}

geometry::TriMesh polygon_tube(double radius, double y0, double y1, int segments,
                               const std::string& part) {
  CHUTE_REQUIRE(radius > 0.0 && y1 > y0 && segments >= 3, "polygon_tube arguments");
  geometry::TriMesh m;
  m.part = part;
  m.liner = "wall";
  const auto n = static_cast<std::uint32_t>(segments);
  for (const double y : {y0, y1})
    for (std::uint32_t i = 0; i < n; ++i) {
      const double phi = 2.0 * std::numbers::pi * i / n;
      m.vertices.push_back({radius * std::cos(phi), y, radius * std::sin(phi)});
    }
  const auto foot = [n](std::uint32_t i) { return i % n; };
  const auto lip = [n](std::uint32_t i) { return n + i % n; };
  for (std::uint32_t i = 0; i < n; ++i) {
    const double mid = 2.0 * std::numbers::pi * (i + 0.5) / n;
    const geometry::Vec3 inward{-std::cos(mid), 0.0, -std::sin(mid)};
    // (a, b, c) and (a, c, d), a b the foot and c d the lip: counter-clockwise seen from the
    // axis. The ends are active; seams and diagonals lie inside the smoothly curved tube.
    m.triangles.push_back({foot(i), foot(i + 1), lip(i + 1)});
    m.normals.push_back(inward);
    m.flags.push_back({{true, false, false}, {true, true, true}});
    m.triangles.push_back({foot(i), lip(i + 1), lip(i)});
    m.normals.push_back(inward);
    m.flags.push_back({{false, true, false}, {true, true, true}});
  }
  return m;
}

SimulationSetup angle_of_repose_setup(const AngleOfReposeSetup& rig) {
  rig.validate();
  const double R = rig.particle_radius;
  const double top = pack_top(rig);
  const double y0 = tube_foot(rig);
  const double y1 = top + 2.0 * R;
  // The longest lift: the foot rises past the top of the loose pack (the run stops it as soon as
  // the foot clears the settled pack's highest sphere).
  const double longest_lift = (y1 - y0) / rig.lift_speed;
  SimulationSetup s;
  s.properties = rig.materials.properties();
  s.model = rig.materials.model;
  s.gravity = {0.0, -rig.gravity, 0.0};
  s.rayleigh_fraction = rig.rayleigh_fraction;
  s.seed = rig.seed;
  s.end_time = longest_lift + rig.rest_time;
  s.end_time_key = "angle_of_repose.rest_time";
  const double a = pack_half_side(rig);
  s.packs.push_back(
      {particle_species, {{R, 1.0}}, {{-a, 0.1 * R, -a}, {a, top, a}}, rig.particle_count, {}});
  const double side = rig.base_radius + 4.0 * R;
  s.domain = {{-side, std::min(-4.0 * R, y0 - 2.0 * R), -side},
              {side, y1 + rig.lift_speed * s.end_time + 4.0 * R, side}};
  s.meshes.emplace_back(polygon_disc(rig.base_radius, rig.segments, "base"), wall_species);
  s.meshes.emplace_back(polygon_tube(rig.cylinder_radius, y0, y1, rig.segments, "cylinder"),
                        wall_species, MeshMotion{{0.0, rig.lift_speed, 0.0}, {}, {}});
  s.output.progress_interval = 0.0;
  return s;
}

HeapProfile heap_profile(std::span<const Vec3> centres, std::span<const double> radii,
                         double base_radius, double bin_width, double fit_from, double fit_to) {
  CHUTE_REQUIRE(centres.size() == radii.size(), "one radius per centre");
  CHUTE_REQUIRE(base_radius > 0.0 && bin_width > 0.0 && 0.0 <= fit_from && fit_from < fit_to &&
                    fit_to <= 1.0,
                "heap_profile arguments");
  const auto bins = static_cast<std::size_t>(std::ceil(base_radius / bin_width));
  // Each radial bin's surface is the highest sphere top in each of `sectors` azimuthal sectors,
  // averaged over the sectors that hold a sphere: one sphere perched on the flank moves the
  // profile by 1/sectors of its height, not all of it.
  constexpr std::size_t sectors = 8;
  std::vector<double> top(bins * sectors, -1.0);
  HeapProfile p;
  for (std::size_t i = 0; i < centres.size(); ++i) {
    const Vec3& c = centres[i];
    const double r = std::hypot(c.x, c.z);
    if (r > base_radius || c.y < 0.0)
      continue;
    const std::size_t k = std::min(static_cast<std::size_t>(r / bin_width), bins - 1);
    const double phi = std::atan2(c.z, c.x) + std::numbers::pi; // [0, 2 pi]
    const std::size_t sector =
        std::min(static_cast<std::size_t>(phi / (2.0 * std::numbers::pi) * sectors), sectors - 1);
    double& t = top[k * sectors + sector];
    t = std::max(t, c.y + radii[i]);
  }
  std::vector<double> bin_top(bins, -1.0);
  for (std::size_t k = 0; k < bins; ++k) {
    double sum = 0.0;
    std::size_t filled = 0;
    for (std::size_t q = 0; q < sectors; ++q)
      if (top[k * sectors + q] >= 0.0) {
        sum += top[k * sectors + q];
        ++filled;
      }
    if (filled > 0) {
      bin_top[k] = sum / static_cast<double>(filled);
      p.apex_height = std::max(p.apex_height, bin_top[k]);
    }
  }
  top = std::move(bin_top);
  std::size_t apex_bin = 0;
  for (std::size_t k = 0; k < bins; ++k) {
    if (top[k] < 0.0)
      continue;
    p.bin_radius.push_back((static_cast<double>(k) + 0.5) * bin_width);
    p.bin_height.push_back(top[k]);
    if (top[k] == p.apex_height)
      apex_bin = p.bin_radius.size() - 1;
  }
  // The flank: bins beyond the apex whose top lies in [fit_from, fit_to] of the apex height.
  const auto on_flank = [&](std::size_t k) {
    return k > apex_bin && p.bin_height[k] >= fit_from * p.apex_height &&
           p.bin_height[k] <= fit_to * p.apex_height;
  };
  double n = 0.0, sr = 0.0, sh = 0.0, srr = 0.0, srh = 0.0;
  for (std::size_t k = 0; k < p.bin_radius.size(); ++k) {
    if (!on_flank(k))
      continue;
    const double r = p.bin_radius[k];
    n += 1.0;
    sr += r;
    sh += p.bin_height[k];
    srr += r * r;
    srh += r * p.bin_height[k];
  }
  p.fitted_bins = static_cast<std::size_t>(n);
  const double det = n * srr - sr * sr;
  if (p.fitted_bins < 2 || !(det > 0.0))
    return p; // no flank to fit: angle 0, R² 0
  const double slope = (n * srh - sr * sh) / det;
  const double intercept = (sh - slope * sr) / n;
  const double mean = sh / n;
  double ss_res = 0.0, ss_tot = 0.0;
  for (std::size_t k = 0; k < p.bin_radius.size(); ++k) {
    if (!on_flank(k))
      continue;
    const double e = p.bin_height[k] - (intercept + slope * p.bin_radius[k]);
    ss_res += e * e;
    ss_tot += (p.bin_height[k] - mean) * (p.bin_height[k] - mean);
  }
  p.slope_angle = std::atan(-slope);
  p.fit_r2 = ss_tot > 0.0 ? 1.0 - ss_res / ss_tot : 0.0;
  return p;
}

AngleOfReposeResult run_angle_of_repose(const AngleOfReposeSetup& rig) {
  const auto start = std::chrono::steady_clock::now();
  Simulation sim(angle_of_repose_setup(rig));
  const double rb = rig.base_radius;
  const double R = rig.particle_radius;
  const auto on_base = [rb](const Vec3& x) { return std::hypot(x.x, x.z) <= rb && x.y >= 0.0; };
  const auto highest_top = [&sim] {
    const ParticleStore& p = sim.particles();
    double h = 0.0;
    for (std::size_t i = 0; i < p.n_local; ++i)
      h = std::max(h, p.position[i].y + p.radius[i]);
    return h;
  };
  const auto at_rest = [&] {
    const ParticleStore& p = sim.particles();
    for (std::size_t i = 0; i < p.n_local; ++i)
      if (on_base(p.position[i]) && norm2(p.velocity[i]) > rig.rest_speed * rig.rest_speed)
        return false;
    return true;
  };
  // Settle in the cylinder, whose foot reaches the base at settle_time; lift until the foot has
  // cleared the settled pack's highest sphere by R.
  sim.run_until(rig.settle_time);
  const double lift_end = rig.settle_time + (highest_top() + R) / rig.lift_speed;
  sim.run_until(lift_end);
  AngleOfReposeResult r;
  const double end = lift_end + rig.rest_time;
  // run_until stops within half a step of its target: compare the same way, or a run that
  // never comes to rest would ask for the end time forever.
  while (!(r.settled = at_rest()) && sim.time() + 0.5 * sim.time_step() < end)
    sim.run_until(std::min(sim.time() + 0.02, end));
  r.rest_time = std::max(sim.time() - lift_end, 0.0);
  const ParticleStore& p = sim.particles();
  const std::span<const Vec3> centres(p.position.data(), p.n_local);
  const std::span<const double> radii(p.radius.data(), p.n_local);
  r.profile = heap_profile(centres, radii, rb, 2.0 * R);
  r.repose_angle = r.profile.slope_angle;
  for (std::size_t i = 0; i < p.n_local; ++i)
    if (on_base(p.position[i])) {
      r.heap_mass += p.mass[i];
      ++r.heap_particles;
    }
  r.mass_inserted = sim.diagnostics().mass_inserted;
  r.time_step = sim.time_step();
  r.warnings = sim.warnings();
  r.steps = sim.steps();
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

} // namespace chute::dem::rigs
