#include "dem/rigs/shear_cell.h"

#include "core/errors.h"
#include "dem/contact/normal/eepa.h"
#include "dem/insertion/time_step.h"
#include "dem/simulation.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace chute::dem::rigs {

namespace {

constexpr double pi = std::numbers::pi;
/// The trace's bin [s]: short against the stages, long against the lid's oscillation.
constexpr double bin_time = 0.005;

double sphere_volume(double R) {
  return 4.0 / 3.0 * pi * R * R * R;
}

double cell_area(const ShearCellSetup& rig) {
  return pi * (rig.outer_radius * rig.outer_radius - rig.inner_radius * rig.inner_radius);
}

/// τ = 3 T / (2 π (r_o³ − r_i³)): a uniform shear stress over the annulus gives the torque
/// T = ∫ τ r 2π r dr (Schulze 2008, ring shear tester).
double torque_to_stress(const ShearCellSetup& rig) {
  const double ro = rig.outer_radius;
  const double ri = rig.inner_radius;
  return 3.0 / (2.0 * pi * (ro * ro * ro - ri * ri * ri));
}

double mean_radius(const ShearCellSetup& rig) {
  return 0.5 * (rig.inner_radius + rig.outer_radius);
}

double bed_mass(const ShearCellSetup& rig) {
  return static_cast<double>(rig.particle_count) * rig.materials.particle.density *
         sphere_volume(rig.particle_radius);
}

/// The bed's height at the pour fraction: the fill region's height.
double pour_height(const ShearCellSetup& rig) {
  return static_cast<double>(rig.particle_count) * sphere_volume(rig.particle_radius) /
         (pour_fraction * cell_area(rig));
}

/// A glued layer: rings of spheres 2R apart from r_i + R, each ring as many spheres as fit at
/// 2R spacing along it, a random phase per ring. No free sphere passes through it: the widest
/// opening between four neighbours is about 0.9 R across.
struct RingSite {
  double radius;
  double angle;
};

std::vector<RingSite> ring_layer(const ShearCellSetup& rig, std::mt19937_64& rng) {
  const double R = rig.particle_radius;
  std::uniform_real_distribution<double> phase(0.0, 2.0 * pi);
  std::vector<RingSite> sites;
  for (double r = rig.inner_radius + R; r <= rig.outer_radius - R + 1e-12 * R; r += 2.0 * R) {
    const auto n = static_cast<int>(std::floor(2.0 * pi * r / (2.0 * R)));
    const double a0 = phase(rng);
    for (int k = 0; k < n; ++k)
      sites.push_back({r, a0 + 2.0 * pi * k / n});
  }
  return sites;
}

/// A cylinder r = radius about the y axis from y_lo to y_hi, `n` facets, normal towards the
/// bed: outward (away from the axis) for the inner cylinder, inward for the outer. The vertical
/// edges of the inner (convex) cylinder are active; the outer (concave) one's inner edges are
/// not, since its faces cover them.
geometry::TriMesh cylinder_wall(double radius, double y_lo, double y_hi, int n, bool inner,
                                const std::string& part) {
  geometry::TriMesh m;
  m.part = part;
  m.liner = "wall";
  for (int k = 0; k < n; ++k) {
    const double a = 2.0 * pi * k / n;
    m.vertices.push_back({radius * std::cos(a), y_lo, -radius * std::sin(a)});
    m.vertices.push_back({radius * std::cos(a), y_hi, -radius * std::sin(a)});
  }
  for (int k = 0; k < n; ++k) {
    const auto b0 = static_cast<std::uint32_t>(2 * k);
    const auto t0 = b0 + 1;
    const auto b1 = static_cast<std::uint32_t>(2 * ((k + 1) % n));
    const auto t1 = b1 + 1;
    const double a = 2.0 * pi * (k + 0.5) / n;
    const Vec3 out{std::cos(a), 0.0, -std::sin(a)};
    const Vec3 normal = inner ? out : -1.0 * out;
    // Angle grows from x towards -z; seen from outside, b0 -> b1 -> t1 is counter-clockwise.
    std::array<std::uint32_t, 3> f1{b0, b1, t1};
    std::array<std::uint32_t, 3> f2{b0, t1, t0};
    if (!inner) {
      std::swap(f1[1], f1[2]);
      std::swap(f2[1], f2[2]);
    }
    for (const auto& tri : {f1, f2}) {
      m.triangles.push_back(tri);
      m.normals.push_back({normal.x, normal.y, normal.z});
      geometry::TriangleFlags flags;
      for (std::size_t e = 0; e < 3; ++e) {
        const std::uint32_t va = tri[e];
        const std::uint32_t vb = tri[(e + 1) % 3];
        const bool vertical = va / 2 == vb / 2; // same angle, bottom and top
        const bool rim = (va % 2) == (vb % 2);  // along the bottom or the top rim
        flags.edge[e] = rim || (inner && vertical);
        flags.corner[e] = true;
      }
      m.flags.push_back(flags);
    }
  }
  return m;
}

/// The slice of a sphere at height yc, radius R, between the planes y = lo and y = hi.
double sphere_slice(double yc, double R, double lo, double hi) {
  const double u0 = std::clamp(lo - yc, -R, R);
  const double u1 = std::clamp(hi - yc, -R, R);
  const auto F = [R](double u) { return pi * (R * R * u - u * u * u / 3.0); };
  return F(u1) - F(u0);
}

/// The running cell: which store entries are glued, where they belong, the lid's state, and the
/// sums of one bin.
class Cell {
public:
  Cell(const ShearCellSetup& rig, Simulation& sim) : rig_(rig), sim_(sim) {}

  std::vector<ParticleId> base_ids, lid_ids;
  std::vector<RingSite> base_sites, lid_sites;
  double base_y = 0.0; ///< the base layer's centres [m]
  double lid_y = 0.0;  ///< the lid layer's centres [m]
  double lid_velocity = 0.0;
  double base_angle = 0.0; ///< the base's rotation so far [rad]
  double omega = 0.0;      ///< the base's rate [rad/s]
  double lid_load = 0.0;   ///< the dead load pressing the lid down [N]
  bool lid_free = false;

  // Sums over the current bin.
  double bin_steps = 0.0, sum_base_normal = 0.0, sum_lid_normal = 0.0, sum_lid_torque = 0.0,
         sum_base_torque = 0.0, sum_lid_y = 0.0;

  void clear_bin() {
    bin_steps = sum_base_normal = sum_lid_normal = sum_lid_torque = sum_base_torque = sum_lid_y =
        0.0;
  }

  /// One step with the glued layers held where their bodies are.
  void step() {
    sim_.step();
    ParticleStore& p = sim_.particles();
    refresh_indices(p);
    const double dt = sim_.time_step();
    double base_fy = 0.0, base_torque = 0.0, lid_fy = 0.0, lid_torque = 0.0;
    for (const std::size_t i : base_index_) {
      base_fy += p.force[i].y;
      base_torque += p.position[i].z * p.force[i].x - p.position[i].x * p.force[i].z;
    }
    for (const std::size_t i : lid_index_) {
      lid_fy += p.force[i].y;
      lid_torque += p.position[i].z * p.force[i].x - p.position[i].x * p.force[i].z;
    }
    if (lid_free) {
      const double M = rig_.lid_mass_ratio * bed_mass(rig_);
      // The weight on its hanger with a dashpot of time constant M / c (semi-implicit Euler).
      const double accel = (lid_fy - lid_load) / M - lid_velocity / rig_.lid_damping_time;
      lid_velocity += accel * dt;
      lid_y += lid_velocity * dt;
    }
    base_angle += omega * dt;
    place(p);
    bin_steps += 1.0;
    sum_base_normal -= base_fy; // the bed presses the base down
    sum_lid_normal += lid_fy;   // and the lid up
    sum_lid_torque += lid_torque;
    sum_base_torque -= base_torque;
    sum_lid_y += lid_y - base_y;
  }

  /// Puts every glued sphere where its body holds it, with the body's velocity, no force.
  void place(ParticleStore& p) {
    for (std::size_t k = 0; k < base_index_.size(); ++k) {
      const std::size_t i = base_index_[k];
      const double a = base_sites[k].angle + base_angle;
      const double r = base_sites[k].radius;
      p.position[i] = {r * std::cos(a), base_y, -r * std::sin(a)};
      p.velocity[i] = {omega * p.position[i].z, 0.0, -omega * p.position[i].x};
      p.angular_velocity[i] = {0.0, omega, 0.0};
      p.force[i] = {};
      p.torque[i] = {};
    }
    for (std::size_t k = 0; k < lid_index_.size(); ++k) {
      const std::size_t i = lid_index_[k];
      const double a = lid_sites[k].angle;
      const double r = lid_sites[k].radius;
      p.position[i] = {r * std::cos(a), lid_y, -r * std::sin(a)};
      p.velocity[i] = {0.0, lid_free ? lid_velocity : 0.0, 0.0};
      p.angular_velocity[i] = {};
      p.force[i] = {};
      p.torque[i] = {};
    }
  }

  void refresh_indices(const ParticleStore& p) {
    // Every glued index checked, not only the first: a re-sort by cell (runs of 1024 spheres or
    // more) can leave the first glued sphere where it was and move the others, and a stale index
    // then holds a free sphere as glued, or writes past the store after a removal.
    const auto still_at = [&p](const std::vector<std::size_t>& index,
                               const std::vector<ParticleId>& ids) {
      if (index.size() != ids.size())
        return false;
      for (std::size_t k = 0; k < index.size(); ++k)
        if (!(index[k] < p.n_local && p.id[index[k]] == ids[k]))
          return false;
      return true;
    };
    if (!base_index_.empty() && still_at(base_index_, base_ids) && still_at(lid_index_, lid_ids))
      return;
    // The store was reordered or compacted: find the glued spheres by id again.
    base_index_.assign(base_ids.size(), 0);
    lid_index_.assign(lid_ids.size(), 0);
    for (std::size_t i = 0; i < p.n_local; ++i) {
      const auto b = std::lower_bound(base_ids.begin(), base_ids.end(), p.id[i]);
      if (b != base_ids.end() && *b == p.id[i])
        base_index_[static_cast<std::size_t>(b - base_ids.begin())] = i;
      const auto l = std::lower_bound(lid_ids.begin(), lid_ids.end(), p.id[i]);
      if (l != lid_ids.end() && *l == p.id[i])
        lid_index_[static_cast<std::size_t>(l - lid_ids.begin())] = i;
    }
  }

private:
  const ShearCellSetup& rig_;
  Simulation& sim_;
  std::vector<std::size_t> base_index_, lid_index_;
};

} // namespace

void ShearCellSetup::validate(const std::string& key) const {
  materials.validate(key + ".materials");
  require_in_range(particle_radius, 1e-4, 0.1, key + ".particle_radius", "m");
  if (particle_count < 50 || particle_count > 20000)
    throw InputError(key + ".particle_count",
                     fmt::format("= {} is out of range (expected 50 to 20000)", particle_count));
  require_positive(inner_radius, key + ".inner_radius", "m");
  if (!(outer_radius >= inner_radius + 6.0 * particle_radius))
    throw InputError(key + ".outer_radius",
                     fmt::format("= {:g} m is out of range (expected >= inner_radius + 6 R = {:g} "
                                 "m: three sphere diameters across the annulus)",
                                 outer_radius, inner_radius + 6.0 * particle_radius));
  require_in_range(pre_shear_stress, 10.0, 1.0e6, key + ".pre_shear_stress", "Pa");
  if (shear_stresses.empty())
    throw InputError(key + ".shear_stresses", "is empty (expected at least one shear stress)");
  for (std::size_t i = 0; i < shear_stresses.size(); ++i) {
    const std::string k = fmt::format("{}.shear_stresses[{}]", key, i);
    if (!(std::isfinite(shear_stresses[i]) && shear_stresses[i] > 0.0 &&
          shear_stresses[i] < pre_shear_stress))
      throw InputError(k, fmt::format("= {:g} Pa is out of range (expected 0 < σ_sh < "
                                      "pre_shear_stress = {:g} Pa)",
                                      shear_stresses[i], pre_shear_stress));
  }
  // The bed's contacts stay small against R: under σ each contact carries about σ (2R)², so the
  // Hertz balance (4/3) E* √R δ^1.5 = 4 σ R² gives δ/R = (3 σ / E*)^(2/3), kept under 5 %.
  const double nu = materials.particle.poisson_ratio;
  const double e_star = materials.particle.youngs_modulus / (2.0 * (1.0 - nu * nu));
  const double overlap = std::pow(3.0 * pre_shear_stress / e_star, 2.0 / 3.0);
  if (!(overlap <= 0.05))
    throw InputError(
        key + ".pre_shear_stress",
        fmt::format("= {:g} Pa squeezes the spheres to overlaps of δ/R = (3σ/E*)^(2/3) "
                    "= {:.3g} (expected at most 0.05: σ <= {:g} Pa at E* = {:g} Pa, "
                    "or stiffer spheres)",
                    pre_shear_stress, overlap, 0.05 * std::sqrt(0.05) * e_star / 3.0, e_star));
  require_in_range(shear_speed, 1.0e-4, 1.0, key + ".shear_speed", "m/s");
  require_positive(fill_time, key + ".fill_time", "s");
  require_positive(consolidation_time, key + ".consolidation_time", "s");
  require_positive(first_pre_shear_time, key + ".first_pre_shear_time", "s");
  require_positive(pre_shear_time, key + ".pre_shear_time", "s");
  if (!(pre_shear_window > 0.0 &&
        pre_shear_window <= std::min(pre_shear_time, first_pre_shear_time)))
    throw InputError(key + ".pre_shear_window",
                     fmt::format("= {:g} s is out of range (expected 0 < window <= "
                                 "pre_shear_time = {:g} s)",
                                 pre_shear_window, std::min(pre_shear_time, first_pre_shear_time)));
  require_positive(relax_time, key + ".relax_time", "s");
  require_positive(shear_time, key + ".shear_time", "s");
  if (!(smoothing_time >= bin_time && smoothing_time <= shear_time))
    throw InputError(
        key + ".smoothing_time",
        fmt::format("= {:g} s is out of range (expected {:g} s to shear_time = {:g} s)",
                    smoothing_time, bin_time, shear_time));
  require_in_range(lid_mass_ratio, 0.05, 100.0, key + ".lid_mass_ratio", "");
  require_in_range(lid_damping_time, 1e-4, 1.0, key + ".lid_damping_time", "s");
  require_in_range(rayleigh_fraction, 0.01, 0.3, key + ".rayleigh_fraction", "");
}

SimulationSetup shear_cell_setup(const ShearCellSetup& rig) {
  rig.validate();
  const double R = rig.particle_radius;
  const double top = 4.0 * R + pour_height(rig) + 4.0 * R;
  SimulationSetup s;
  s.properties = rig.materials.properties();
  Material smooth_wall = s.properties.species[0];
  smooth_wall.name = "cell_wall";
  smooth_wall.is_wall = true;
  smooth_wall.density = 0.0;
  s.properties.species.push_back(smooth_wall);
  // 3 x 3 row-major: the cylinders and backing plane are frictionless and adhesion-free.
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
  s.gravity = {0.0, -9.81, 0.0};
  const double ro = rig.outer_radius;
  s.domain = {{-ro - 4.0 * R, -4.0 * R, -ro - 4.0 * R},
              {ro + 4.0 * R, top + 8.0 * R, ro + 4.0 * R}};
  const Material& m = rig.materials.particle;
  s.rayleigh_fraction = rig.rayleigh_fraction;
  s.time_step =
      rig.rayleigh_fraction * rayleigh_time(R, m.density, m.youngs_modulus, m.poisson_ratio);
  // EEPA's dashpot needs a shorter step than the Rayleigh fraction gives (time_step.h): the
  // cell sets its step itself, so it applies choose_time_step's bound here.
  if (s.model.normal == NormalModel::eepa) {
    const double mass = m.density * sphere_volume(R);
    double t_d = Eepa::damping_time(Eepa::mix(s.properties, particle_species, particle_species),
                                    0.5 * mass, 0.5 * R);
    for (const std::uint32_t w : {wall_species, cell_wall_species})
      t_d =
          std::min(t_d, Eepa::damping_time(Eepa::mix(s.properties, particle_species, w), mass, R));
    s.time_step = std::min(s.time_step, max_fraction_of_damping * t_d);
  }
  s.skin = 0.4 * R;
  s.end_time = rig.fill_time + rig.consolidation_time + rig.first_pre_shear_time +
               static_cast<double>(rig.shear_stresses.size()) *
                   (rig.relax_time + rig.shear_time + rig.pre_shear_time);
  s.end_time_key = "shear_cell.shear_time";
  s.seed = rig.seed;
  s.planes = {{"backing", cell_wall_species, {0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}}};
  // Facets about 1.5 R wide on the inner cylinder keep the polygon within 1 % of R of the circle.
  const int n_inner =
      std::max(24, static_cast<int>(std::ceil(2.0 * pi * rig.inner_radius / (1.5 * R))));
  const int n_outer = std::max(24, static_cast<int>(std::ceil(2.0 * pi * ro / (1.5 * R))));
  s.meshes.emplace_back(cylinder_wall(rig.inner_radius, 0.0, top, n_inner, true, "inner_cylinder"),
                        cell_wall_species);
  s.meshes.emplace_back(cylinder_wall(ro, 0.0, top, n_outer, false, "outer_cylinder"),
                        cell_wall_species);
  s.output.progress_interval = 0.0;
  return s;
}

ShearCellResult run_shear_cell(const ShearCellSetup& rig) {
  const auto start = std::chrono::steady_clock::now();
  Simulation sim(shear_cell_setup(rig));
  ShearCellResult r;
  r.time_step = sim.time_step();
  r.warnings = sim.warnings();
  r.cell_area = cell_area(rig);
  r.bed_mass = bed_mass(rig);
  const double R = rig.particle_radius;
  const double A = r.cell_area;
  const double to_stress = torque_to_stress(rig);
  std::mt19937_64 rng(rig.seed);

  Cell cell(rig, sim);
  // The glued base, its centres just clear of the backing plane.
  cell.base_y = 1.01 * R;
  cell.base_sites = ring_layer(rig, rng);
  for (const RingSite& site : cell.base_sites) {
    const std::size_t i = sim.add_particle(
        particle_species, R,
        {site.radius * std::cos(site.angle), cell.base_y, -site.radius * std::sin(site.angle)});
    cell.base_ids.push_back(sim.particles().id[i]);
  }
  // The free bed, poured at random without overlap in the annulus above the base.
  const double y_lo = cell.base_y + 2.05 * R;
  const double y_hi = y_lo + pour_height(rig);
  {
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    const double ra = rig.inner_radius + 1.001 * R;
    const double rb = rig.outer_radius - 1.001 * R;
    std::vector<Vec3> placed;
    std::uint64_t tries = 0;
    while (placed.size() < rig.particle_count) {
      if (++tries > 1000 * rig.particle_count)
        throw InputError("shear_cell.particle_count",
                         fmt::format("= {}: only {} spheres could be placed in the cell",
                                     rig.particle_count, placed.size()));
      const double rr = std::sqrt(ra * ra + uniform(rng) * (rb * rb - ra * ra));
      const double a = 2.0 * pi * uniform(rng);
      const Vec3 x{rr * std::cos(a), y_lo + uniform(rng) * (y_hi - y_lo), -rr * std::sin(a)};
      const bool clear = std::none_of(placed.begin(), placed.end(), [&](const Vec3& q) {
        return norm2(q - x) < 4.0 * R * R * 1.0001;
      });
      if (clear)
        placed.push_back(x);
    }
    for (const Vec3& x : placed)
      sim.add_particle(particle_species, R, x);
  }
  // The lid waits above the pour until the bed has settled.
  cell.lid_sites = ring_layer(rig, rng);
  cell.lid_y = y_hi + 3.0 * R;
  for (const RingSite& site : cell.lid_sites) {
    const std::size_t i = sim.add_particle(
        particle_species, R,
        {site.radius * std::cos(site.angle), cell.lid_y, -site.radius * std::sin(site.angle)});
    cell.lid_ids.push_back(sim.particles().id[i]);
  }
  r.glued_base = cell.base_ids.size();
  r.glued_lid = cell.lid_ids.size();
  std::sort(cell.base_ids.begin(), cell.base_ids.end());
  std::sort(cell.lid_ids.begin(), cell.lid_ids.end());
  sim.particles_changed();
  // Sorting the ids broke the site order only if add_particle gave them out of order; it hands
  // them out increasing, so the k-th id is the k-th site.
  cell.refresh_indices(sim.particles());
  cell.place(sim.particles());

  const auto run_for = [&](double duration, auto&& on_bin) {
    const double end = sim.time() + duration;
    const auto bin_steps = std::max<std::uint64_t>(
        1, static_cast<std::uint64_t>(std::llround(bin_time / sim.time_step())));
    cell.clear_bin();
    while (sim.time() + 0.5 * sim.time_step() < end) {
      cell.step();
      if (static_cast<std::uint64_t>(cell.bin_steps) == bin_steps) {
        on_bin();
        cell.clear_bin();
      }
    }
  };
  const auto no_bins = [] {};
  const auto bin_point = [&](double target) {
    ShearCellPoint p;
    p.target_stress = target;
    p.normal_stress = cell.sum_base_normal / cell.bin_steps / A;
    p.lid_stress = cell.sum_lid_normal / cell.bin_steps / A;
    p.shear_stress = cell.sum_lid_torque / cell.bin_steps * to_stress;
    p.base_shear_stress = cell.sum_base_torque / cell.bin_steps * to_stress;
    p.time = sim.time();
    return p;
  };
  const auto mean_of = [](const std::vector<ShearCellPoint>& points) {
    ShearCellPoint m;
    if (points.empty())
      return m;
    for (const ShearCellPoint& p : points) {
      m.normal_stress += p.normal_stress;
      m.lid_stress += p.lid_stress;
      m.shear_stress += p.shear_stress;
      m.base_shear_stress += p.base_shear_stress;
    }
    const auto n = static_cast<double>(points.size());
    m.target_stress = points.front().target_stress;
    m.normal_stress /= n;
    m.lid_stress /= n;
    m.shear_stress /= n;
    m.base_shear_stress /= n;
    m.time = points.back().time;
    return m;
  };

  // The cohesionless preparation: the pair's table mixed again without the CED (even at CED 0,
  // so that the switch itself is what the bit-identity test covers), restored after consolidation.
  const Interaction& cohesive_pair = rig.materials.particle_particle;
  if (rig.cohesionless_preparation) {
    Interaction cohesionless = cohesive_pair;
    cohesionless.cohesion_energy_density = 0.0;
    sim.set_interaction(particle_species, particle_species, cohesionless);
  }
  // Fill: the bed falls onto the base; then gravity goes and the lid comes down on it.
  run_for(rig.fill_time, no_bins);
  sim.set_gravity({0.0, 0.0, 0.0});
  double bed_top = cell.base_y;
  {
    const ParticleStore& p = sim.particles();
    for (std::size_t i = 0; i < p.n_local; ++i)
      if (!std::binary_search(cell.lid_ids.begin(), cell.lid_ids.end(), p.id[i]))
        bed_top = std::max(bed_top, p.position[i].y);
  }
  cell.lid_y = bed_top + 2.02 * R;
  cell.lid_velocity = 0.0;
  cell.lid_free = true;
  cell.lid_load = rig.pre_shear_stress * A;
  cell.place(sim.particles());
  run_for(rig.consolidation_time, no_bins);
  // Mass over volume between the two glued layers' centre planes: the free spheres lie wholly
  // between them and every glued sphere has half its volume on the bed's side.
  const auto layer_fraction = [&] {
    const double solid =
        (static_cast<double>(rig.particle_count) + 0.5 * static_cast<double>(r.glued_base) +
         0.5 * static_cast<double>(r.glued_lid)) *
        sphere_volume(R);
    return solid / (A * (cell.lid_y - cell.base_y));
  };
  r.consolidated_solid_fraction = layer_fraction();
  r.consolidated_bed_height = cell.lid_y - cell.base_y;
  if (rig.cohesionless_preparation)
    sim.set_interaction(particle_species, particle_species, cohesive_pair);

  const double omega = rig.shear_speed / mean_radius(rig);
  // A pre-shear: steady flow at σ_pre, the mean over the window's bins.
  const auto pre_shear = [&](double duration, bool measure_density) {
    cell.lid_load = rig.pre_shear_stress * A;
    cell.omega = omega;
    run_for(duration - rig.pre_shear_window, no_bins);
    std::vector<ShearCellPoint> bins;
    double fraction = 0.0;
    run_for(rig.pre_shear_window, [&] {
      bins.push_back(bin_point(rig.pre_shear_stress));
      if (!measure_density)
        return;
      const ParticleStore& p = sim.particles();
      const double lo = cell.base_y + 2.0 * R;
      const double hi = cell.lid_y - 2.0 * R;
      double solid = 0.0;
      for (std::size_t i = 0; i < p.n_local; ++i)
        solid += sphere_slice(p.position[i].y, p.radius[i], lo, hi);
      fraction += hi > lo ? solid / (A * (hi - lo)) : 0.0;
    });
    if (measure_density) {
      r.core_solid_fraction = fraction / static_cast<double>(bins.size());
      r.solid_fraction = layer_fraction();
      r.bulk_density = r.solid_fraction * rig.materials.particle.density;
      r.bed_height = cell.lid_y - cell.base_y;
    }
    r.pre_shears.push_back(mean_of(bins));
  };
  pre_shear(rig.first_pre_shear_time, true);

  for (std::size_t point = 0; point < rig.shear_stresses.size(); ++point) {
    const double sigma = rig.shear_stresses[point];
    // Jenike's order: take the shear off (turn the base back until the lid's torque vanishes),
    // lower the load, let the lid settle, then shear to failure.
    cell.omega = -omega;
    const double back_limit = sim.time() + rig.relax_time;
    while (sim.time() < back_limit) {
      cell.clear_bin();
      cell.step();
      if (cell.sum_lid_torque <= 0.0)
        break;
    }
    cell.omega = 0.0;
    cell.lid_load = sigma * A;
    run_for(rig.relax_time, no_bins);
    cell.omega = omega;
    std::vector<ShearCellPoint> bins;
    ShearCellTrace trace;
    run_for(rig.shear_time, [&] {
      bins.push_back(bin_point(sigma));
      trace.time.push_back(sim.time());
      trace.shear_stress.push_back(bins.back().shear_stress);
      trace.lid_height.push_back(cell.sum_lid_y / cell.bin_steps);
    });
    // The peak of the moving mean over smoothing_time: the IYL point.
    const auto window = std::max<std::size_t>(
        1, static_cast<std::size_t>(std::llround(rig.smoothing_time / bin_time)));
    ShearCellPoint peak;
    peak.shear_stress = -std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k + window <= bins.size(); ++k) {
      const auto first = bins.begin() + static_cast<std::ptrdiff_t>(k);
      ShearCellPoint m;
      for (auto it = first; it != first + static_cast<std::ptrdiff_t>(window); ++it) {
        m.normal_stress += it->normal_stress;
        m.lid_stress += it->lid_stress;
        m.shear_stress += it->shear_stress;
        m.base_shear_stress += it->base_shear_stress;
      }
      const auto n = static_cast<double>(window);
      m.target_stress = sigma;
      m.normal_stress /= n;
      m.lid_stress /= n;
      m.shear_stress /= n;
      m.base_shear_stress /= n;
      m.time = (first + static_cast<std::ptrdiff_t>(window) - 1)->time;
      if (m.shear_stress > peak.shear_stress)
        peak = m;
    }
    r.shear_points.push_back(peak);
    r.shear_traces.push_back(std::move(trace));
    if (point + 1 < rig.shear_stresses.size())
      pre_shear(rig.pre_shear_time, false);
  }
  r.pre_shear = mean_of(r.pre_shears);
  r.steps = sim.steps();
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (const std::string why = shear_cell_failure(r, rig); !why.empty())
    throw NoSolution("shear cell: " + why +
                     " (a time step too long for the contact law, or spheres escaping the cell; "
                     "seed " +
                     std::to_string(rig.seed) + ")");
  return r;
}

std::string shear_cell_failure(const ShearCellResult& r, const ShearCellSetup& rig) {
  const double sigma = r.pre_shears.empty() ? 0.0 : r.pre_shears.front().normal_stress;
  if (!(sigma >= 0.5 * rig.pre_shear_stress))
    return fmt::format("the bed does not carry the lid: the first pre-shear's normal stress is "
                       "{:.4g} kPa against {:.4g} kPa asked",
                       sigma / 1e3, rig.pre_shear_stress / 1e3);
  if (!(r.solid_fraction > 0.0 && r.solid_fraction < 0.75))
    return fmt::format("the bed's solid fraction is {:.4g} (expected above 0 and below 0.75)",
                       r.solid_fraction);
  return {};
}

} // namespace chute::dem::rigs
