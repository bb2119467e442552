#include "dem/simulation.h"

#include "core/errors.h"
#include "dem/contact/registry.h"
#include "dem/force_pass.h"
#include "dem/insertion/pack.h"
#include "dem/insertion/stream.h"
#include "dem/insertion/time_step.h"
#include "dem/integrator.h"
#include "dem/neighbour/linked_cells.h"
#include "dem/neighbour/pair_list.h"
#include "dem/parallel/buffer.h"
#include "dem/parallel/communicator.h"
#include "dem/parallel/decomposition.h"
#include "dem/parallel/gather.h"
#include "dem/parallel/halo.h"
#include "dem/parallel/migration.h"
#include "dem/physical_ranges.h"
#include "dem/simulation_state.h"
#include "dem/step_count.h"
#include "dem/wall/wall_contacts.h"
#include "dem/wall/wall_set.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <span>
#include <type_traits>
#include <variant>

namespace chute::dem {
namespace {
using namespace simulation_detail;

void require_finite_vector(const Vec3& v, const std::string& key) {
  if (!(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z)))
    throw InputError(key, "is not finite");
}

// The key a stream's errors name.
std::string stream_key(const SimulationSetup& s, std::size_t k) {
  return s.streams[k].key.empty() ? fmt::format("dem.streams[{}]", k) : s.streams[k].key;
}

void validate_domain(const SimulationSetup& s) {
  const Box& b = s.domain;
  require_finite_vector(b.lo, "dem.domain.min");
  require_finite_vector(b.hi, "dem.domain.max");
  if (!(b.hi.x > b.lo.x && b.hi.y > b.lo.y && b.hi.z > b.lo.z))
    throw InputError("dem.domain", fmt::format("max ({}, {}, {}) m must exceed min ({}, {}, {}) m "
                                               "along every axis",
                                               b.hi.x, b.hi.y, b.hi.z, b.lo.x, b.lo.y, b.lo.z));
  require_finite_vector(s.gravity, "dem.gravity");
  if (!(norm(s.gravity) <= ranges::max_gravity))
    throw InputError("dem.gravity",
                     fmt::format("= ({:.6g}, {:.6g}, {:.6g}) m/s^2 is out of range "
                                 "(expected |g| <= {:.3g} m/s^2)",
                                 s.gravity.x, s.gravity.y, s.gravity.z, ranges::max_gravity));
  for (const double extent : {b.hi.x - b.lo.x, b.hi.y - b.lo.y, b.hi.z - b.lo.z})
    if (!(extent <= ranges::max_domain_extent))
      throw InputError("dem.domain",
                       fmt::format("spans {:.6g} m along an axis; the largest allowed is {:.3g} m",
                                   extent, ranges::max_domain_extent));
  for (std::size_t k = 0; k < s.packs.size(); ++k)
    if (!(norm(s.packs[k].velocity) <= ranges::max_speed))
      throw InputError(fmt::format("dem.insert[{}].velocity", k),
                       fmt::format("has a speed of {:.6g} m/s (expected <= {:.3g} m/s)",
                                   norm(s.packs[k].velocity), ranges::max_speed));
  for (std::size_t k = 0; k < s.streams.size(); ++k)
    if (!(norm(s.streams[k].velocity) <= ranges::max_speed))
      throw InputError(stream_key(s, k) + ".velocity",
                       fmt::format("has a speed of {:.6g} m/s (expected <= {:.3g} m/s)",
                                   norm(s.streams[k].velocity), ranges::max_speed));
  if (!(s.end_time > 0.0) || !std::isfinite(s.end_time))
    throw InputError(s.end_time_key,
                     fmt::format("= {} s is out of range (expected > 0 s)", s.end_time));
  if (!(s.skin >= 0.0 && s.skin <= ranges::max_skin))
    throw InputError("dem.skin", fmt::format("= {} m is out of range (expected 0 m to {:.3g} m)",
                                             s.skin, ranges::max_skin));
  if (!(s.rayleigh_fraction > 0.0 && s.rayleigh_fraction <= 0.3))
    throw InputError(
        "dem.rayleigh_fraction",
        fmt::format("= {} is out of range (expected 0 < f <= 0.3)", s.rayleigh_fraction));
  for (std::size_t k = 0; k < s.packs.size(); ++k)
    if (s.properties.species.at(s.packs[k].species).is_wall)
      throw InputError(fmt::format("dem.insert[{}].species", k),
                       "is a wall material; insert a particle species");
  for (std::size_t k = 0; k < s.streams.size(); ++k)
    if (s.properties.species.at(s.streams[k].species).is_wall)
      throw InputError(stream_key(s, k) + ".species",
                       "is a wall material; insert a particle species");
}

double smallest_radius(const SimulationSetup& s) {
  double r = std::numeric_limits<double>::infinity(); // no sphere inserted: no limit
  for (const auto& pk : s.packs)
    for (const auto& c : pk.sizes)
      r = std::min(r, c.radius);
  for (const auto& st : s.streams)
    for (const auto& c : st.sizes)
      r = std::min(r, c.radius);
  return r;
}

/// The spheres the run inserts, estimated before any is made: each pack's count, and each
/// stream's mass flow rate over its active time divided by its mean sphere mass
/// ρ (4/3) π / Σ_k (w_k / R_k³). More than max_inserted_particles is an InputError naming the
/// pack or stream with the estimate (docs/dem/insertion-and-time-step.md "Particle count").
void check_inserted_count(const SimulationSetup& s, double dt, double derived_dt) {
  double total = 0.0;
  for (const auto& pk : s.packs)
    total += static_cast<double>(pk.count);
  if (total > max_inserted_particles)
    throw InputError("dem.insert", fmt::format("packs of {:.3g} spheres in all; allowed: at most "
                                               "{:.0e} inserted spheres per run",
                                               total, max_inserted_particles));
  for (std::size_t k = 0; k < s.streams.size(); ++k) {
    const auto& st = s.streams[k];
    if (st.species >= s.properties.species.size())
      continue;                  // named by the time-step checks
    double inverse_volume = 0.0; // Σ w_k / ((4/3) π R_k³)
    for (const auto& c : st.sizes)
      if (c.radius > 0.0 && c.mass_fraction > 0.0)
        inverse_volume +=
            c.mass_fraction / (4.0 / 3.0 * std::numbers::pi * c.radius * c.radius * c.radius);
    const double density = s.properties.species[st.species].density;
    const double active = std::min(st.end_time, s.end_time) - std::max(st.start_time, 0.0);
    if (!(inverse_volume > 0.0 && density > 0.0 && active > 0.0 && st.mass_flow_rate > 0.0))
      continue; // nothing inserted, or a bad value the stream's own checks name
    const double spheres = st.mass_flow_rate * active * inverse_volume / density;
    total += spheres;
    if (!(total <= max_inserted_particles)) {
      // A run beyond the step limit is the fault before the stream is (an end time of 1e300 s).
      (void)run_step_count(s.end_time, dt, s.end_time_key, s.time_step > 0.0, derived_dt);
      throw InputError(
          stream_key(s, k) + ".sizes",
          fmt::format("make the stream insert about {:.3g} spheres ({:.6g} kg/s for {:.6g} s, a "
                      "mean sphere of {:.3g} kg); allowed: at most {:.0e} inserted spheres per "
                      "run (coarser sizes, a lower rate or a shorter run)",
                      spheres, st.mass_flow_rate, active, density / inverse_volume,
                      max_inserted_particles));
    }
  }
}

/// The largest sphere the packs and streams insert [m] (0 without insertion).
double largest_inserted_radius(const SimulationSetup& s) {
  double r = 0.0;
  for (const auto& pk : s.packs)
    for (const auto& c : pk.sizes)
      r = std::max(r, c.radius);
  for (const auto& st : s.streams)
    for (const auto& c : st.sizes)
      r = std::max(r, c.radius);
  return r;
}

bool is_periodic(const SimulationSetup& s) {
  return s.periodic[0] || s.periodic[1] || s.periodic[2];
}

/// A periodic axis must be at least two ghost cut-offs f_c 2 R_max + skin wide for the largest
/// sphere inserted, so that no pair is in range both directly and across the face, nor a particle
/// of its own image (docs/dem/periodic.md). Particles placed by the caller are checked at each
/// list build.
void check_periodic_width(const SimulationSetup& s, double f_c, double skin) {
  const double cutoff = 2.0 * f_c * largest_inserted_radius(s) + skin;
  const Vec3 extent = s.domain.hi - s.domain.lo;
  const std::array<double, 3> width{extent.x, extent.y, extent.z};
  for (std::size_t a = 0; a < 3; ++a)
    if (s.periodic[a] && !(width[a] >= 2.0 * cutoff))
      throw InputError(
          "dem.domain.periodic",
          fmt::format("= {}: the domain is {:.6g} m wide along {}, less than two neighbour "
                      "cut-offs (2 x {:.6g} m, the cut-off f_c 2 R_max + skin with R_max = {:.6g} "
                      "m); allowed: a width of at least {:.6g} m (a wider domain or smaller "
                      "spheres)",
                      "xyz"[a], width[a], "xyz"[a], cutoff, largest_inserted_radius(s),
                      2.0 * cutoff));
}

/// The wall search grids, estimated before the run for every reach f_c R + skin its spheres can
/// have (the grid re-bins with 10 % margin as larger spheres arrive, WallContacts::refresh_grids)
/// and refused with the estimate past max_grid_entries (docs/dem/mesh-walls.md, cost limit): the
/// first list build would otherwise exhaust memory after the output files were opened. A
/// parallel run bins a rank's region only; the whole mesh bounds it.
void check_wall_grid_cost(const SimulationSetup& cfg, const WallSet& walls, double f_c, double skin,
                          bool distributed) {
  const double r_hi = largest_inserted_radius(cfg);
  if (cfg.meshes.empty() || !(r_hi > 0.0))
    return; // no mesh, or particles the caller places (tests): TriangleGrid::build checks
  const double reach_lo = f_c * smallest_radius(cfg) + skin;
  const double reach_hi = 1.1 * (f_c * r_hi + skin);
  if (!distributed) {
    WallContacts::check_grid_cost(walls, reach_lo, reach_hi);
    return;
  }
  WallSet whole = WallSet::build(cfg.meshes, cfg.planes);
  for (std::size_t k = 0; k < cfg.meshes.size(); ++k)
    if (const auto& m = cfg.meshes[k].motion)
      whole.set_motion(k, RigidMotion{m->velocity, m->angular_velocity, m->centre});
  WallContacts::check_grid_cost(whole, reach_lo, reach_hi);
}

} // namespace

Simulation::Simulation(SimulationSetup setup) : Simulation(std::move(setup), nullptr) {}

Simulation::Simulation(SimulationSetup setup, const parallel::Communicator& comm)
    : Simulation(std::move(setup), &comm) {}

Simulation::Simulation(SimulationSetup setup, const parallel::Communicator* comm,
                       bool insert_packs) {
  // One rank runs the serial step, so that a periodic case runs with `--np 1` under MPI too.
  if (comm != nullptr && comm->size() == 1 && is_periodic(setup))
    comm = nullptr;
  if (comm == nullptr) {
    init(std::move(setup), insert_packs, false);
    return;
  }
  // Set-up is local work on every rank (the same on all): its input errors are collective.
  comm->collective([&] { init(std::move(setup), insert_packs, true); });
  State& s = *state_;
  s.comm = comm;
  if (comm->rank() != 0)
    s.particles = ParticleStore{}; // rank 0 holds the packs until the first step distributes them
  s.mpi.global_count = comm->sum(static_cast<std::uint64_t>(s.particles.n_local));
}

void Simulation::init(SimulationSetup setup, bool insert_packs, bool distributed) {
  validate(setup.properties, setup.model);
  validate_domain(setup);
  if (distributed && is_periodic(setup))
    throw InputError("dem.domain.periodic",
                     "runs on one rank only: the parallel halo and migration do not image "
                     "particles across a periodic face (run with --np 1)");
  state_ = std::make_unique<State>(std::move(setup));
  State& s = *state_;
  const SimulationSetup& cfg = s.setup;
  s.periodic_any = is_periodic(cfg);
  s.skin = cfg.skin > 0.0 ? cfg.skin : 0.4 * smallest_radius(cfg);
  if (!std::isfinite(s.skin))
    s.skin = 1e-3; // no insertion given: particles come from the caller (tests)
  // A parallel run never holds the whole mesh: until the first build knows the bricks, only the
  // moving parts (an empty region keeps no still triangle).
  constexpr double inf = std::numeric_limits<double>::infinity();
  s.walls = WallSet::build(
      cfg.meshes, cfg.planes,
      distributed ? std::optional<Box>(Box{{inf, inf, inf}, {-inf, -inf, -inf}}) : std::nullopt);
  for (std::size_t k = 0; k < cfg.meshes.size(); ++k)
    if (const auto& m = cfg.meshes[k].motion) {
      s.walls.set_motion(k, RigidMotion{m->velocity, m->angular_velocity, m->centre});
      s.walls_move = true;
    }
  s.has_liquid = moves_liquid(cfg.model);
  for (std::size_t k = 0; k < cfg.streams.size(); ++k) {
    const auto& st = cfg.streams[k];
    s.streams.emplace_back(st, cfg.properties.species[st.species].density, stream_key(cfg, k));
  }
  if (!cfg.packs.empty() || !cfg.streams.empty()) {
    const double v_max = expected_max_speed(cfg);
    const TimeStepReport ts = choose_time_step(cfg, v_max);
    s.dt = ts.time_step;
    s.rayleigh = ts.rayleigh_time;
    s.warnings = ts.warnings;
    if (!(cfg.skin > 0.0)) {
      // Default skin: at least 0.4 R_min, and wide enough that the fastest particle needs ten
      // steps to cross it (fast dilute streams would otherwise rebuild every step), at most R_min.
      const double r_min = smallest_radius(cfg);
      s.skin = std::clamp(10.0 * v_max * s.dt, 0.4 * r_min, r_min);
      if (10.0 * v_max * s.dt <= r_min)
        std::erase_if(s.warnings, [](const std::string& w) {
          return w.find("Verlet skin") != std::string::npos;
        });
    }
  } else {
    s.dt = cfg.time_step;
  }
  if (!(s.dt > 0.0))
    throw InputError("dem.time_step", "is needed when the case inserts no particles (no "
                                      "rayleigh time to derive it from)");
  check_periodic_width(
      cfg, std::visit([](const auto& e) { return e.contact_distance_factor; }, s.engine), s.skin);
  // The spheres are counted before any is made (the packs come after the time step, which does
  // not depend on them, so that the count can tell an endless run from too fine a stream).
  check_inserted_count(cfg, s.dt, s.rayleigh > 0.0 ? cfg.rayleigh_fraction * s.rayleigh : 0.0);
  check_wall_grid_cost(
      cfg, s.walls, std::visit([](const auto& e) { return e.contact_distance_factor; }, s.engine),
      s.skin, distributed);
  // A restart takes its particles from the checkpoint instead.
  for (std::size_t k = 0; insert_packs && k < cfg.packs.size(); ++k) {
    const auto& pk = cfg.packs[k];
    const std::size_t before = s.particles.n_local;
    insert_pack(s.particles, pk, cfg.properties.species[pk.species].density, s.next_id, s.rng,
                fmt::format("dem.insert[{}]", k));
    for (std::size_t i = before; i < s.particles.n_local; ++i)
      s.mass_inserted += s.particles.mass[i];
    s.wet(before);
  }
}

Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

void Simulation::step() {
  state_->advance();
}

void Simulation::run_until(double t) {
  while (state_->time + 0.5 * state_->dt < t)
    step();
}

double Simulation::time() const {
  return state_->time;
}
double Simulation::time_step() const {
  return state_->dt;
}
std::uint64_t Simulation::steps() const {
  return state_->step;
}
const SimulationSetup& Simulation::setup() const {
  return state_->setup;
}
const ParticleStore& Simulation::particles() const {
  return state_->particles;
}
ParticleStore& Simulation::particles() {
  return state_->particles;
}
void Simulation::particles_changed() {
  state_->changed = true;
}
void Simulation::set_gravity(const Vec3& g) {
  state_->setup.gravity = g;
}
void Simulation::set_interaction(std::uint32_t a, std::uint32_t b, const Interaction& interaction) {
  RunState& s = *state_;
  const std::size_t n = s.setup.properties.species_count();
  if (a >= n || b >= n)
    throw InputError(
        "dem.interactions",
        fmt::format("[{}, {}] names no species pair (expected indices below {})", a, b, n));
  ContactProperties changed = s.setup.properties;
  changed.interaction(a, b) = interaction;
  changed.interaction(b, a) = interaction;
  validate(changed, s.setup.model);
  std::visit(
      [&](auto& engine) {
        using Law = typename std::decay_t<decltype(engine)>::LawType;
        if (!(Law::contact_distance_factor(changed) == engine.contact_distance_factor))
          throw InputError(
              "dem.interactions",
              fmt::format("[{}, {}]: the change moves the contact distance factor from {:g} to "
                          "{:g} (expected the same: the contact lists' cut-off is fixed)",
                          a, b, engine.contact_distance_factor,
                          Law::contact_distance_factor(changed)));
        engine.table = PairTable<Law>(changed);
      },
      s.engine);
  s.setup.properties = std::move(changed);
}
const std::vector<std::string>& Simulation::warnings() const {
  return state_->warnings;
}
double Simulation::rayleigh_time() const {
  return state_->rayleigh;
}

std::string Simulation::contact_law_name() const {
  return std::visit([](const auto& l) { return std::string(std::decay_t<decltype(l)>::name); },
                    state_->law);
}

std::size_t Simulation::add_particle(std::uint32_t species, double R, const Vec3& x, const Vec3& v,
                                     const Vec3& w) {
  State& s = *state_;
  const double rho = s.setup.properties.species.at(species).density;
  const double m = rho * (4.0 / 3.0) * std::numbers::pi * R * R * R;
  s.mass_inserted += m;
  s.changed = true;
  if (s.comm != nullptr) {
    const ParticleId pid = s.next_id++;
    if (!s.owns(x))
      return npos;
    s.particles.clear_ghosts(); // a rebuild follows (changed)
    return s.particles.add_local(pid, species, R, m, x, v, w,
                                 s.setup.properties.species[species].liquid_content);
  }
  s.particles.clear_ghosts(); // periodic images: a rebuild follows (changed)
  return s.particles.add_local(s.next_id++, species, R, m, x, v, w,
                               s.setup.properties.species[species].liquid_content);
}

Diagnostics Simulation::diagnostics() const {
  const State& s = *state_;
  const ParticleStore& p = s.particles;
  Diagnostics d;
  d.time = s.time;
  d.step = s.step;
  d.particles = p.n_local;
  d.mass_inserted = s.mass_inserted;
  d.mass_out = s.mass_out;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    const double m = p.mass[i];
    const double R = p.radius[i];
    d.mass_in_domain += m;
    d.kinetic_energy += 0.5 * m * norm2(p.velocity[i]);
    d.rotational_energy += 0.5 * 0.4 * m * R * R * norm2(p.angular_velocity[i]);
    d.potential_energy -= m * dot(s.setup.gravity, p.position[i]);
    d.liquid_volume += p.liquid[i] * (4.0 / 3.0) * std::numbers::pi * R * R * R;
    d.max_speed = std::max(d.max_speed, norm(p.velocity[i]));
  }
  d.pair_contacts = s.pair_contacts;
  d.wall_contacts = s.wall_contacts;
  d.neighbour_pairs = std::visit([](const auto& e) { return e.pairs.size(); }, s.engine);
  d.list_builds = s.builds;
  d.wall_triangles = s.walls.global_triangle_count();
  d.max_wall_triangles = s.walls.triangle_count();
  if (s.comm == nullptr && !s.periodic_any)
    return d;

  // Parallel: a pair with a ghost is listed on both ranks; count it where its smaller-id side
  // (first) is owned. A pair across a periodic face is listed twice, once with each side's
  // image; the same rule counts it once. The force pass left the flags, and positions have not
  // moved since.
  std::visit(
      [&](const auto& e) {
        std::size_t touching = 0, listed = 0;
        for (std::size_t k = 0; k < e.pairs.size(); ++k) {
          const std::size_t i = e.pairs.first(k), j = e.pairs.second(k);
          if (i >= p.n_local)
            continue;
          ++listed;
          const double reach = p.radius[i] + p.radius[j];
          touching += e.pairs.is_active(k) && norm2(p.position[i] - p.position[j]) < reach * reach
                          ? 1U
                          : 0U;
        }
        d.pair_contacts = touching;
        d.neighbour_pairs = listed;
      },
      s.engine);
  if (s.comm == nullptr)
    return d;
  std::array<double, 6> sums{d.mass_in_domain,    d.mass_out,         d.kinetic_energy,
                             d.rotational_energy, d.potential_energy, d.liquid_volume};
  s.comm->sum(std::span<double>(sums));
  d.mass_in_domain = sums[0];
  d.mass_out = sums[1];
  d.kinetic_energy = sums[2];
  d.rotational_energy = sums[3];
  d.potential_energy = sums[4];
  d.liquid_volume = sums[5];
  std::array<std::uint64_t, 4> counts{d.particles, d.pair_contacts, d.wall_contacts,
                                      d.neighbour_pairs};
  s.comm->sum(std::span<std::uint64_t>(counts));
  d.particles = static_cast<std::size_t>(counts[0]);
  d.pair_contacts = static_cast<std::size_t>(counts[1]);
  d.wall_contacts = static_cast<std::size_t>(counts[2]);
  d.neighbour_pairs = static_cast<std::size_t>(counts[3]);
  d.max_speed = s.comm->max(d.max_speed);
  d.load_imbalance = s.mpi.imbalance;
  d.rebalances = s.mpi.rebalances;
  const parallel::HaloStats h = s.mpi.halo.stats();
  d.ghosts = static_cast<std::size_t>(s.comm->sum(static_cast<std::uint64_t>(h.ghosts_received)));
  d.max_ghosts =
      static_cast<std::size_t>(s.comm->max(static_cast<std::uint64_t>(h.ghosts_received)));
  d.max_halo_neighbours =
      static_cast<std::size_t>(s.comm->max(static_cast<std::uint64_t>(h.neighbours)));
  d.max_halo_bytes =
      static_cast<std::size_t>(s.comm->max(static_cast<std::uint64_t>(h.bytes_per_forward)));
  d.max_wall_triangles =
      static_cast<std::size_t>(s.comm->max(static_cast<std::uint64_t>(d.max_wall_triangles)));
  return d;
}

void Simulation::track_wall_loads() {
  State& s = *state_;
  s.wall_loads.emplace();
  s.wall_loads->normal.assign(s.walls.global_triangle_count(), 0.0);
  s.wall_loads->shear.assign(s.walls.global_triangle_count(), 0.0);
  s.wall_loads->sliding_work.assign(s.walls.global_triangle_count(), 0.0);
  s.wall_loads_since = s.time;
}

Simulation::WallLoads Simulation::wall_loads() const {
  const State& s = *state_;
  WallLoads out;
  if (!s.wall_loads)
    return out;
  out.duration = s.time - s.wall_loads_since;
  out.normal_impulse = s.wall_loads->normal;
  out.shear_impulse = s.wall_loads->shear;
  out.sliding_work = s.wall_loads->sliding_work;
  if (s.comm != nullptr) {
    s.comm->sum(std::span<double>(out.normal_impulse));
    s.comm->sum(std::span<double>(out.shear_impulse));
    s.comm->sum(std::span<double>(out.sliding_work));
  }
  return out;
}

std::uint64_t Simulation::particle_count() const {
  return state_->comm == nullptr ? state_->particles.n_local : state_->mpi.global_count;
}

const parallel::Communicator* Simulation::communicator() const {
  return state_->comm;
}

bool Simulation::is_root() const {
  return state_->comm == nullptr || state_->comm->rank() == 0;
}

ParticleStore Simulation::gather_particles() const {
  const State& s = *state_;
  const ParticleStore& p = s.particles;
  if (s.comm == nullptr) {
    ParticleStore copy = p;
    copy.clear_ghosts();
    return copy;
  }
  // Rank 0 writes the particles in id order, whatever the decomposition.
  struct Record {
    ParticleId id;
    std::uint32_t species;
    double radius, mass, liquid;
    Vec3 x, v, w, f;
  };
  std::vector<Record> mine;
  mine.reserve(p.n_local);
  for (std::size_t i = 0; i < p.n_local; ++i)
    mine.push_back(Record{p.id[i], p.species[i], p.radius[i], p.mass[i], p.liquid[i], p.position[i],
                          p.velocity[i], p.angular_velocity[i], p.force[i]});
  const std::vector<Record> records =
      parallel::gather_by_id(*s.comm, std::span<const Record>(mine), parallel::GatherTo::root);
  ParticleStore all;
  all.reserve(records.size());
  for (const Record& r : records) {
    const std::size_t i = all.add_local(r.id, r.species, r.radius, r.mass, r.x, r.v, r.w, r.liquid);
    all.force[i] = r.f;
  }
  return all;
}

} // namespace chute::dem
