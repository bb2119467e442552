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
#include "dem/wall/wall_contacts.h"
#include "dem/wall/wall_set.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <type_traits>
#include <variant>

namespace chute::dem {
namespace {

/// Everything that depends on the contact law's type: its mixed parameters and the two contact
/// lists, whose history records hold Law::history_size doubles.
template <class Law> struct Engine {
  explicit Engine(const ContactProperties& properties)
      : table(properties), pairs(Law::history_size), walls(Law::history_size),
        contact_distance_factor(Law::contact_distance_factor(properties)) {}
  PairTable<Law> table;
  PairList pairs;
  WallContacts walls;
  double contact_distance_factor;
};

template <class Variant> struct EnginesOf;
template <class... Laws> struct EnginesOf<std::variant<Laws...>> {
  using type = std::variant<Engine<Laws>...>;
};
using AnyEngine = EnginesOf<AnyContactLaw>::type;

AnyEngine make_engine(const AnyContactLaw& law, const ContactProperties& properties) {
  return std::visit(
      [&](const auto& l) -> AnyEngine {
        using Law = std::decay_t<decltype(l)>;
        return AnyEngine(std::in_place_type<Engine<Law>>, properties);
      },
      law);
}

void require_finite_vector(const Vec3& v, const std::string& key) {
  if (!(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z)))
    throw InputError(key, "is not finite");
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
  if (!(s.end_time > 0.0) || !std::isfinite(s.end_time))
    throw InputError("dem.end_time",
                     fmt::format("= {} s is out of range (expected > 0 s)", s.end_time));
  if (!(s.skin >= 0.0) || !std::isfinite(s.skin))
    throw InputError("dem.skin", fmt::format("= {} m is out of range (expected >= 0 m)", s.skin));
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
      throw InputError(fmt::format("dem.streams[{}].species", k),
                       "is a wall material; insert a particle species");
}

/// The fastest a particle is expected to move: inserted speeds, belt surfaces and a free fall
/// across the domain.
double expected_max_speed(const SimulationSetup& s) {
  const Vec3 span = s.domain.hi - s.domain.lo;
  double v = std::sqrt(2.0 * norm(s.gravity) * norm(span));
  for (const auto& pk : s.packs)
    v = std::max(v, norm(pk.velocity));
  for (const auto& st : s.streams)
    v = std::max(v, norm(st.velocity) + std::sqrt(2.0 * norm(s.gravity) * norm(span)));
  for (const auto& m : s.meshes)
    if (m.mesh.surface_velocity) {
      const auto& sv = *m.mesh.surface_velocity;
      double reach = 0.0;
      for (const auto& p : m.mesh.vertices)
        reach = std::max(reach, std::hypot(p[0] - sv.axis_point[0], p[1] - sv.axis_point[1],
                                           p[2] - sv.axis_point[2]));
      v = std::max(v, std::hypot(sv.linear[0], sv.linear[1], sv.linear[2]) +
                          std::hypot(sv.angular[0], sv.angular[1], sv.angular[2]) * reach);
    }
  return v;
}

double smallest_radius(const SimulationSetup& s) {
  double r = 1e30;
  for (const auto& pk : s.packs)
    for (const auto& c : pk.sizes)
      r = std::min(r, c.radius);
  for (const auto& st : s.streams)
    for (const auto& c : st.sizes)
      r = std::min(r, c.radius);
  return r;
}

bool inside(const Box& b, const Vec3& x) {
  return x.x >= b.lo.x && x.x <= b.hi.x && x.y >= b.lo.y && x.y <= b.hi.y && x.z >= b.lo.z &&
         x.z <= b.hi.z;
}

} // namespace

/// Below this many particles the store is never re-sorted by cell.
constexpr std::size_t sort_threshold = 1024;

struct Simulation::State {
  SimulationSetup setup;
  AnyContactLaw law;
  AnyEngine engine;
  WallSet walls;
  ParticleStore particles;
  std::vector<StreamInserter> streams;
  std::mt19937_64 rng;
  ParticleId next_id = 0;
  double time = 0.0;
  double dt = 0.0;
  double rayleigh = 0.0;
  double skin = 0.0;
  std::uint64_t step = 0;
  std::uint64_t builds = 0;
  bool changed = true;
  bool walls_move = false; ///< some wall part has a rigid motion
  bool has_liquid = false; ///< the law moves surface liquid (Easo)
  double mass_out = 0.0;
  double mass_inserted = 0.0;
  std::size_t pair_contacts = 0;
  std::size_t wall_contacts = 0;
  std::vector<std::string> warnings;

  State(SimulationSetup s)
      : setup(std::move(s)), law(make_contact_law(setup.model)),
        engine(make_engine(law, setup.properties)), rng(setup.seed) {}

  double largest_radius() const {
    double r = 0.0;
    for (std::size_t i = 0; i < particles.size(); ++i)
      r = std::max(r, particles.radius[i]);
    return r;
  }

  /// Rebuilds both contact lists, re-sorting the particles by cell every tenth build. Small
  /// systems (which fit in cache anyway) keep their insertion order, which tests rely on.
  void rebuild() {
    std::visit(
        [&](auto& e) {
          if (builds % 10 == 0 && particles.ghost_count() == 0 &&
              particles.n_local >= sort_threshold) {
            const double cell = 2.0 * e.contact_distance_factor * largest_radius() + skin;
            particles.permute_local(cell_order(particles, cell));
          }
          e.pairs.build(particles, e.contact_distance_factor, skin);
          e.walls.build(particles, walls, e.contact_distance_factor, skin);
        },
        engine);
    ++builds;
    changed = false;
  }

  bool needs_rebuild() const {
    // The pair list's skin/2 trigger is the stricter one for still walls; moving walls add
    // their travel (WallContacts::needs_rebuild).
    return changed || std::visit(
                          [&](const auto& e) {
                            return e.pairs.needs_rebuild(particles) ||
                                   (walls_move && e.walls.needs_rebuild(particles, walls));
                          },
                          engine);
  }

  void compute_forces() {
    reset_forces(particles, setup.gravity);
    std::visit(
        [&](auto& e) {
          pair_contacts =
              add_pair_forces(particles, e.pairs, e.table, e.contact_distance_factor, dt);
          wall_contacts =
              add_wall_forces(particles, e.walls, walls, e.table, e.contact_distance_factor, dt);
        },
        engine);
  }

  void remove_escaped() {
    for (std::size_t i = particles.n_local; i-- > 0;)
      if (!inside(setup.domain, particles.position[i])) {
        mass_out += particles.mass[i];
        particles.remove_local(i);
        changed = true;
      }
  }

  void insert_streams() {
    for (auto& s : streams) {
      const double before = s.inserted_mass();
      const std::size_t first = particles.n_local;
      if (s.insert(particles, time, dt, next_id, rng) > 0) {
        changed = true;
        wet(first);
      }
      mass_inserted += s.inserted_mass() - before;
    }
  }

  /// New particles [first, n_local) start with their species' surface liquid content.
  void wet(std::size_t first) {
    for (std::size_t i = first; i < particles.n_local; ++i)
      particles.liquid[i] = setup.properties.species[particles.species[i]].liquid_content;
  }
};

Simulation::Simulation(SimulationSetup setup) {
  validate(setup.properties, setup.model);
  validate_domain(setup);
  state_ = std::make_unique<State>(std::move(setup));
  State& s = *state_;
  const SimulationSetup& cfg = s.setup;
  s.skin = cfg.skin > 0.0 ? cfg.skin : 0.4 * smallest_radius(cfg);
  if (!(s.skin < 1e29))
    s.skin = 1e-3; // no insertion given: particles come from the caller (tests)
  s.walls = WallSet::build(cfg.meshes, cfg.planes);
  for (std::size_t k = 0; k < cfg.meshes.size(); ++k)
    if (const auto& m = cfg.meshes[k].motion) {
      s.walls.set_motion(k, RigidMotion{m->velocity, m->angular_velocity, m->centre});
      s.walls_move = true;
    }
  s.has_liquid =
      cfg.model.cohesion == CohesionModel::easo || cfg.model.cohesion == CohesionModel::sjkr_easo;
  for (std::size_t k = 0; k < cfg.streams.size(); ++k) {
    const auto& st = cfg.streams[k];
    s.streams.emplace_back(st, cfg.properties.species[st.species].density,
                           fmt::format("dem.streams[{}]", k));
  }
  for (std::size_t k = 0; k < cfg.packs.size(); ++k) {
    const auto& pk = cfg.packs[k];
    const std::size_t before = s.particles.n_local;
    insert_pack(s.particles, pk, cfg.properties.species[pk.species].density, s.next_id, s.rng,
                fmt::format("dem.insert[{}]", k));
    for (std::size_t i = before; i < s.particles.n_local; ++i)
      s.mass_inserted += s.particles.mass[i];
    s.wet(before);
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
}

Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

void Simulation::step() {
  State& s = *state_;
  if (s.step == 0) {
    // Forces at t = 0 for the first half kick.
    s.rebuild();
    s.compute_forces();
  }
  half_kick(s.particles, s.dt);
  drift(s.particles, s.dt);
  if (s.walls_move)
    s.walls.move(s.dt);
  s.time += s.dt;
  ++s.step;
  s.remove_escaped();
  s.insert_streams();
  if (s.needs_rebuild())
    s.rebuild();
  s.compute_forces();
  half_kick(s.particles, s.dt);
  if (s.has_liquid)
    update_liquid(s.particles, s.dt);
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
  return d;
}

} // namespace chute::dem
