#include "dem/rigs/slot_discharge.h"

#include "core/errors.h"
#include "dem/insertion/time_step.h"
#include "dem/simulation.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <numbers>

namespace chute::dem::rigs {

namespace {

/// Volume fraction of the loose pack poured into the box: below the 0.3–0.38 a random
/// sequential placement jams at (dem/insertion/pack.cpp), so placement never fails.
constexpr double slot_pour_fraction = 0.25;

/// The pack's region keeps R from the periodic faces (docs/dem/periodic.md, insertion) and
/// from the side walls.
Box pack_region(const SlotDischargeSetup& rig) {
  const double R = rig.particle_radius;
  const double hx = 0.5 * rig.box_width - R;
  const double hz = 0.5 * rig.box_depth - R;
  const double solid =
      static_cast<double>(rig.particle_count) * 4.0 / 3.0 * std::numbers::pi * R * R * R;
  const double y0 = 0.1 * R;
  const double height = std::max(solid / (slot_pour_fraction * 4.0 * hx * hz), 2.0 * R);
  return {{-hx, y0, -hz}, {hx, y0 + height, hz}};
}

/// Spheres leave the domain this far below the base: the catch region.
double catch_depth(const SlotDischargeSetup& rig) {
  return 6.0 * rig.particle_radius;
}

/// What both stages share: materials, gravity, time step, skin, domain, side walls.
SimulationSetup common_setup(const SlotDischargeSetup& rig) {
  rig.validate();
  const double R = rig.particle_radius;
  SimulationSetup s;
  s.properties = rig.materials.properties();
  s.model = rig.materials.model;
  s.gravity = {0.0, -rig.gravity, 0.0};
  s.rayleigh_fraction = rig.rayleigh_fraction;
  // The skin fixed by hand (the open stage inserts nothing to derive it from), Δt derived by the
  // settling stage and given to the open one (slot_discharge_open_setup): both step alike.
  s.skin = 0.4 * R;
  s.seed = rig.seed;
  const double hx = 0.5 * rig.box_width;
  const double hz = 0.5 * rig.box_depth;
  s.domain = {{-hx - 4.0 * R, -catch_depth(rig), -hz},
              {hx + 4.0 * R, pack_region(rig).hi.y + 4.0 * R, hz}};
  s.periodic = {false, false, true};
  s.planes = {{"left_wall", wall_species, {-hx, 0.0, 0.0}, {1.0, 0.0, 0.0}},
              {"right_wall", wall_species, {hx, 0.0, 0.0}, {-1.0, 0.0, 0.0}}};
  s.output.progress_interval = 0.0;
  return s;
}

/// A rectangle x0 <= x <= x1, z0 <= z <= z1 in y = 0, normal +y, two triangles; only its edge
/// at x = x_active (one of x0, x1: the slot's edge) and that edge's corners are active. Its other
/// edges lie beyond the side walls or the periodic faces, where a sphere never meets them.
geometry::TriMesh base_plate(double x0, double x1, double z0, double z1, bool active_at_x1,
                             const std::string& part) {
  geometry::TriMesh m;
  m.part = part;
  m.liner = "wall";
  m.vertices = {{x0, 0.0, z0}, {x0, 0.0, z1}, {x1, 0.0, z0}, {x1, 0.0, z1}};
  // (0, 1, 2) and (2, 1, 3) are counter-clockwise seen from +y. Edge e runs from vertex e to
  // e + 1 of the triangle.
  m.triangles = {{0, 1, 2}, {2, 1, 3}};
  m.normals = {{0.0, 1.0, 0.0}, {0.0, 1.0, 0.0}};
  if (active_at_x1) // the edge (2, 3) at x1: edge 2 of the second triangle is (3, 2)
    m.flags = {{{false, false, false}, {false, false, true}},
               {{false, false, true}, {true, false, true}}};
  else // the edge (0, 1) at x0: edge 0 of the first triangle
    m.flags = {{{true, false, false}, {true, true, false}},
               {{false, false, false}, {false, true, false}}};
  return m;
}

DrainedFlank fit_flank(const SurfaceProfile& p, double slot_width, bool left, double toe_height,
                       double fit_from, double fit_to) {
  DrainedFlank flank;
  const auto on_side = [&](std::size_t k) {
    return left ? p.bin_x[k] < -0.5 * slot_width : p.bin_x[k] > 0.5 * slot_width;
  };
  for (std::size_t k = 0; k < p.bin_x.size(); ++k)
    if (on_side(k))
      flank.top = std::max(flank.top, p.bin_height[k]);
  std::vector<double> distance, height;
  for (std::size_t k = 0; k < p.bin_x.size(); ++k)
    if (on_side(k) && p.bin_height[k] > toe_height && p.bin_height[k] >= fit_from * flank.top &&
        p.bin_height[k] <= fit_to * flank.top) {
      distance.push_back(std::abs(p.bin_x[k]));
      height.push_back(p.bin_height[k]);
    }
  const LineFit f = fit_line(distance, height);
  flank.fitted_bins = f.n;
  if (f.n >= 2) {
    flank.angle = std::atan(f.slope);
    flank.fit_r2 = f.r2;
  } else if (flank.top > toe_height) {
    // No bins between the band's heights: the flank kept its fill up to the slot edge and stands
    // as a cut, steeper than the bins resolve.
    flank.angle = 0.5 * std::numbers::pi;
    flank.stands = true;
  }
  return flank;
}

} // namespace

void SlotDischargeSetup::validate(const std::string& key) const {
  materials.validate(key + ".materials");
  require_positive(particle_radius, key + ".particle_radius", "m");
  const double R = particle_radius;
  require_particle_count(particle_count, key + ".particle_count");
  // Three diameters along the periodic slot: wider than two neighbour cut-offs (2 (2 R + 0.4
  // R)), and a sphere meets neighbours, not its own image, across the face.
  // (A relative slack of 1e-9: 6 x 0.003 is not 0.018 in binary.)
  if (!(std::isfinite(box_depth) && box_depth >= 6.0 * R * (1.0 - 1e-9)))
    throw InputError(key + ".box_depth",
                     fmt::format("= {:g} m is out of range (expected >= 3 diameters = {:g} m)",
                                 box_depth, 6.0 * R));
  // Below two diameters a slot is a sieve that jams at once; the rig is for the Beverloo range.
  if (!(std::isfinite(slot_width) && slot_width >= 4.0 * R))
    throw InputError(key + ".slot_width",
                     fmt::format("= {:g} m is out of range (expected >= 2 diameters = {:g} m)",
                                 slot_width, 4.0 * R));
  if (!(std::isfinite(box_width) && box_width >= slot_width + 8.0 * R))
    throw InputError(key + ".box_width",
                     fmt::format("= {:g} m is out of range (expected >= slot_width + 4 diameters "
                                 "= {:g} m: the stagnant material needs a base either side)",
                                 box_width, slot_width + 8.0 * R));
  require_positive(settle_time, key + ".settle_time", "s");
  require_positive(settle_speed, key + ".settle_speed", "m/s");
  require_positive(discharge_time, key + ".discharge_time", "s");
  require_in_range(flow_start_time, 1e-3, discharge_time, key + ".flow_start_time", "s");
  require_in_range(stop_time, 1e-3, discharge_time, key + ".stop_time", "s");
  require_in_range(sample_interval, 1e-5, 0.25 * stop_time, key + ".sample_interval", "s");
  require_in_range(window_from, 0.0, 0.95, key + ".window_from", "");
  if (!(std::isfinite(window_to) && window_to > window_from + 0.05 && window_to <= 1.0))
    throw InputError(key + ".window_to",
                     fmt::format("= {:g} is out of range (expected window_from + 0.05 = {:g} to 1)",
                                 window_to, window_from + 0.05));
  require_positive(gravity, key + ".gravity", "m/s^2");
  require_in_range(rayleigh_fraction, 0.01, 0.3, key + ".rayleigh_fraction", "");
}

double beverloo_slot_flow(double bulk_density, double gravity, double slot_length,
                          double slot_width, double particle_diameter, double C, double k) {
  const double open = slot_width - k * particle_diameter;
  if (!(open > 0.0))
    return 0.0;
  return C * bulk_density * std::sqrt(gravity) * slot_length * open * std::sqrt(open);
}

SurfaceProfile surface_profile(std::span<const Vec3> centres, std::span<const double> radii,
                               double x_lo, double x_hi, double z_lo, double z_hi, double bin_width,
                               std::size_t sectors) {
  CHUTE_REQUIRE(centres.size() == radii.size(), "one radius per centre");
  CHUTE_REQUIRE(x_hi > x_lo && z_hi > z_lo && bin_width > 0.0 && sectors >= 1,
                "surface_profile arguments");
  const auto bins = static_cast<std::size_t>(std::ceil((x_hi - x_lo) / bin_width));
  std::vector<double> top(bins * sectors, 0.0);
  for (std::size_t i = 0; i < centres.size(); ++i) {
    const Vec3& c = centres[i];
    if (c.x < x_lo || c.x >= x_hi || c.y < 0.0)
      continue;
    const std::size_t k = std::min(static_cast<std::size_t>((c.x - x_lo) / bin_width), bins - 1);
    const double zf = std::clamp((c.z - z_lo) / (z_hi - z_lo), 0.0, 1.0);
    const std::size_t q =
        std::min(static_cast<std::size_t>(zf * static_cast<double>(sectors)), sectors - 1);
    double& t = top[k * sectors + q];
    t = std::max(t, c.y + radii[i]);
  }
  SurfaceProfile p;
  for (std::size_t k = 0; k < bins; ++k) {
    double sum = 0.0;
    for (std::size_t q = 0; q < sectors; ++q)
      sum += top[k * sectors + q];
    p.bin_x.push_back(x_lo + (static_cast<double>(k) + 0.5) * bin_width);
    p.bin_height.push_back(sum / static_cast<double>(sectors));
  }
  return p;
}

DrainedSlope drained_slope(const SurfaceProfile& profile, double slot_width, double toe_height,
                           double fit_from, double fit_to) {
  CHUTE_REQUIRE(profile.bin_x.size() == profile.bin_height.size(), "one height per bin");
  CHUTE_REQUIRE(slot_width > 0.0 && toe_height >= 0.0 && 0.0 <= fit_from && fit_from < fit_to &&
                    fit_to <= 1.0,
                "drained_slope arguments");
  DrainedSlope s;
  s.left = fit_flank(profile, slot_width, true, toe_height, fit_from, fit_to);
  s.right = fit_flank(profile, slot_width, false, toe_height, fit_from, fit_to);
  s.angle = 0.5 * (s.left.angle + s.right.angle);
  return s;
}

SimulationSetup slot_discharge_settle_setup(const SlotDischargeSetup& rig) {
  SimulationSetup s = common_setup(rig);
  s.planes.push_back({"closed_base", wall_species, {0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}});
  s.packs.push_back(
      {particle_species, {{rig.particle_radius, 1.0}}, pack_region(rig), rig.particle_count, {}});
  s.end_time = rig.settle_time;
  s.end_time_key = "slot_discharge.settle_time";
  return s;
}

SimulationSetup slot_discharge_open_setup(const SlotDischargeSetup& rig) {
  SimulationSetup s = common_setup(rig);
  const double R = rig.particle_radius;
  const double hx = 0.5 * rig.box_width + 2.0 * R; // past the side walls
  const double hz = 0.5 * rig.box_depth + 2.0 * R; // past the periodic faces: a sphere beyond
                                                   // a face until the next wrap still has base
  const double hb = 0.5 * rig.slot_width;
  s.meshes.emplace_back(base_plate(-hx, -hb, -hz, hz, true, "base_left"), wall_species);
  s.meshes.emplace_back(base_plate(hb, hx, -hz, hz, false, "base_right"), wall_species);
  s.end_time = rig.discharge_time;
  s.end_time_key = "slot_discharge.discharge_time";
  // The settling stage's Δt: its pack and its domain's free-fall speed, as the Simulation
  // chooses it (docs/dem/insertion-and-time-step.md).
  const SimulationSetup settling = slot_discharge_settle_setup(rig);
  s.time_step = choose_time_step(settling, expected_max_speed(settling)).time_step;
  return s;
}

SlotDischargeResult run_slot_discharge(const SlotDischargeSetup& rig) {
  const auto start = std::chrono::steady_clock::now();
  SlotDischargeResult r;
  const double R = rig.particle_radius;
  const double hx = 0.5 * rig.box_width;
  const double hz = 0.5 * rig.box_depth;
  const std::size_t sectors =
      std::max<std::size_t>(1, static_cast<std::size_t>(rig.box_depth / (2.0 * R)));
  const auto profile_of = [&](const ParticleStore& p) {
    return surface_profile({p.position.data(), p.n_local}, {p.radius.data(), p.n_local}, -hx, hx,
                           -hz, hz, 2.0 * R, sectors);
  };

  // Stage 1: the pack settles on the closed base (checked every 20 ms).
  Simulation settle(slot_discharge_settle_setup(rig));
  const auto at_rest = [&] {
    const ParticleStore& p = settle.particles();
    for (std::size_t i = 0; i < p.n_local; ++i)
      if (norm2(p.velocity[i]) > rig.settle_speed * rig.settle_speed)
        return false;
    return true;
  };
  // run_until stops within half a step of its target: compare the same way.
  while (!(r.settled = settle.time() > 0.0 && at_rest()) &&
         settle.time() + 0.5 * settle.time_step() < rig.settle_time)
    settle.run_until(std::min(settle.time() + 0.02, rig.settle_time));
  r.settle = settle.time();
  const ParticleStore& packed = settle.particles();
  r.fill_particles = packed.n_local;
  for (std::size_t i = 0; i < packed.n_local; ++i)
    r.fill_mass += packed.mass[i];
  const SurfaceProfile fill = profile_of(packed);
  for (const double h : fill.bin_height)
    r.fill_height += h / static_cast<double>(fill.bin_height.size());
  const double slab_lo = 4.0 * R, slab_hi = r.fill_height - 4.0 * R;
  if (slab_hi > slab_lo) {
    double slab_mass = 0.0;
    for (std::size_t i = 0; i < packed.n_local; ++i)
      if (packed.position[i].y >= slab_lo && packed.position[i].y < slab_hi)
        slab_mass += packed.mass[i];
    r.bulk_density = slab_mass / (rig.box_width * rig.box_depth * (slab_hi - slab_lo));
  }

  // Stage 2: the same spheres in the open box. The tangential and rolling springs start afresh
  // (the spheres are at rest, so they carry almost no load); normal overlaps carry over.
  Simulation discharge(slot_discharge_open_setup(rig));
  for (std::size_t i = 0; i < packed.n_local; ++i)
    discharge.add_particle(packed.species[i], packed.radius[i], packed.position[i],
                           packed.velocity[i], packed.angular_velocity[i]);
  discharge.particles_changed();
  r.time_step = discharge.time_step();
  r.warnings = settle.warnings();

  const double sphere_mass =
      r.fill_particles > 0 ? r.fill_mass / static_cast<double>(r.fill_particles) : 0.0;
  const auto discharged = [&] {
    const ParticleStore& p = discharge.particles();
    double below = 0.0;
    for (std::size_t i = 0; i < p.n_local; ++i)
      if (p.position[i].y < 0.0)
        below += p.mass[i];
    return below + discharge.diagnostics().mass_out;
  };
  const auto head_over_slot = [&](const SurfaceProfile& prof) {
    double h = 0.0;
    std::size_t n = 0;
    for (std::size_t k = 0; k < prof.bin_x.size(); ++k)
      if (std::abs(prof.bin_x[k]) < 0.5 * rig.slot_width - R) {
        h += prof.bin_height[k];
        ++n;
      }
    return n > 0 ? h / static_cast<double>(n) : 0.0;
  };
  std::vector<double> head{head_over_slot(fill)};
  const auto samples_per_stop =
      static_cast<std::size_t>(std::llround(rig.stop_time / rig.sample_interval));
  r.sample_time.push_back(0.0);
  r.sample_discharged.push_back(0.0);
  bool checked_start = false;
  while (discharge.time() + 0.5 * discharge.time_step() < rig.discharge_time) {
    discharge.run_until(std::min(discharge.time() + rig.sample_interval, rig.discharge_time));
    r.sample_time.push_back(discharge.time());
    r.sample_discharged.push_back(discharged());
    head.push_back(head_over_slot(profile_of(discharge.particles())));
    const std::size_t n = r.sample_time.size();
    if (!checked_start && discharge.time() + 0.5 * discharge.time_step() >= rig.flow_start_time) {
      checked_start = true;
      r.flowed = r.sample_discharged.back() >= 0.02 * r.fill_mass;
      if (!r.flowed)
        break;
    }
    if (n > samples_per_stop &&
        r.sample_discharged.back() - r.sample_discharged[n - 1 - samples_per_stop] <
            0.5 * sphere_mass) {
      r.stopped = true;
      break;
    }
  }
  if (!checked_start) // discharge_time before flow_start_time is refused; a stop before it:
    r.flowed = r.sample_discharged.back() >= 0.02 * r.fill_mass;
  r.end_time = r.sample_time.back();
  r.discharged_mass = r.sample_discharged.back();
  r.retained_fraction = r.fill_mass > 0.0 ? 1.0 - r.discharged_mass / r.fill_mass : 0.0;
  const ParticleStore& p = discharge.particles();
  r.profile = profile_of(p);
  r.slope = drained_slope(r.profile, rig.slot_width, 2.5 * R);
  r.drained_angle = r.slope.angle;
  r.arched = !r.flowed || (r.stopped && head_over_slot(r.profile) > 0.5 * rig.slot_width);

  // The steady window: between window_from and window_to of the mass out, so that the start-up
  // (the arch forming, the flow accelerating) and the end (the free surface reaching the slot,
  // the stagnant flanks forming) are both outside it.
  if (r.flowed) {
    const auto first_at = [&](double fraction) {
      const double m = fraction * r.discharged_mass;
      std::size_t k = 0;
      while (k + 1 < r.sample_discharged.size() && r.sample_discharged[k] < m)
        ++k;
      return k;
    };
    const std::size_t k0 = first_at(rig.window_from), k1 = first_at(rig.window_to);
    if (k1 >= k0 + 8) {
      const std::span<const double> t(r.sample_time.data() + k0, k1 - k0 + 1);
      const std::span<const double> m(r.sample_discharged.data() + k0, k1 - k0 + 1);
      r.window_start = t.front();
      r.window_end = t.back();
      r.head_at_window_end = head[k1];
      const LineFit whole = fit_line(t, m);
      r.mass_flow = whole.slope;
      r.mass_flow_r2 = whole.r2;
      // The scatter: the slopes of the window's four quarters about their mean.
      std::array<double, 4>& quarter = r.quarter_mass_flow;
      const std::size_t q = t.size() / 4;
      for (std::size_t j = 0; j < 4; ++j)
        quarter[j] = fit_line(t.subspan(j * q, q + 1), m.subspan(j * q, q + 1)).slope;
      double mean = 0.0, var = 0.0;
      for (const double w : quarter)
        mean += w / 4.0;
      for (const double w : quarter)
        var += (w - mean) * (w - mean) / 3.0;
      r.mass_flow_scatter = r.mass_flow > 0.0 ? std::sqrt(var) / r.mass_flow : 0.0;
    }
  }
  r.steps = settle.steps() + discharge.steps();
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

} // namespace chute::dem::rigs
