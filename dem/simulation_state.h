#pragma once
// Internal to dem/: the state of one Simulation (simulation.h's pimpl), shared by simulation.cpp
// (the step) and checkpoint.cpp (saving and restoring it). Not an interface; include nowhere else.
//
// The state splits in three (docs/dem/solver.md, "One step"): RunState, what every run holds,
// with the one step loop (advance) and the one stream insertion, both templated on an exchange
// policy; SerialExchange, the serial run's policy (nothing to exchange but the periodic images of
// dem/serial_exchange.h); MpiExchange, the parallel run's (decomposition, halo, migration,
// restored history, the stream gather; dem/mpi_exchange.h). A run picks its policy once, by its
// communicator; the loop calls it a few times per step, never per particle.

#include "core/errors.h"
#include "dem/contact/registry.h"
#include "dem/force_pass.h"
#include "dem/insertion/stream.h"
#include "dem/integrator.h"
#include "dem/neighbour/linked_cells.h"
#include "dem/neighbour/pair_list.h"
#include "dem/parallel/communicator.h"
#include "dem/simulation.h"
#include "dem/wall/wall_contacts.h"
#include "dem/wall/wall_set.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <type_traits>
#include <variant>

namespace chute::dem::simulation_detail {

/// Everything that depends on the contact law's type: its mixed parameters and the two contact
/// lists, whose history records hold Law::history_size doubles.
template <class Law> struct Engine {
  using LawType = Law;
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

inline AnyEngine make_engine(const AnyContactLaw& law, const ContactProperties& properties) {
  return std::visit(
      [&](const auto& l) -> AnyEngine {
        using Law = std::decay_t<decltype(l)>;
        return AnyEngine(std::in_place_type<Engine<Law>>, properties);
      },
      law);
}

inline bool inside(const Box& b, const Vec3& x) {
  return x.x >= b.lo.x && x.x <= b.hi.x && x.y >= b.lo.y && x.y <= b.hi.y && x.z >= b.lo.z &&
         x.z <= b.hi.z;
}

/// Below this many particles the store is never re-sorted by cell.
inline constexpr std::size_t sort_threshold = 1024;

/// What every run holds, serial or parallel, and the step written once over an exchange policy
/// X (SerialExchange or MpiExchange), which supplies:
///   any(s, local)                whether some rank's flag is set (the rebuild trigger)
///   before_removal(s)            owned particles moved to where they belong before the domain
///                                test (the serial run's periodic wrap)
///   distribute(s)                owned particles handed to their ranks with their history
///   make_ghosts(s)               the ghosts the lists need (periodic images, the halo)
///   fit_walls(s, f_c)            the walls this rank holds for its region
///   forward(s)                   ghosts moved with their originals at a step without a build
///   stream_neighbours(s, k, dt)  a store holding every particle near stream k's slab, into
///                                which the stream places its spheres
///   keep_inserted(s, store, i0)  the spheres placed there from index i0 on, kept by this run
struct RunState {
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
  bool walls_move = false;   ///< some wall part has a rigid motion
  bool has_liquid = false;   ///< the law moves surface liquid (Easo)
  bool periodic_any = false; ///< some axis is periodic (serial runs only; docs/dem/periodic.md)
  double mass_out = 0.0;
  double mass_inserted = 0.0;
  std::size_t pair_contacts = 0;
  std::size_t wall_contacts = 0;
  std::vector<std::string> warnings;
  /// The run's communicator; null for a serial run.
  const parallel::Communicator* comm = nullptr;
  // Wall loads, integrated from `wall_loads_since` when tracked (Simulation::track_wall_loads).
  std::optional<WallLoadAccumulator> wall_loads;
  double wall_loads_since = 0.0;

  explicit RunState(SimulationSetup s)
      : setup(std::move(s)), law(make_contact_law(setup.model)),
        engine(make_engine(law, setup.properties)), rng(setup.seed) {}

  /// One velocity-Verlet step (docs/dem/solver.md, "One step"): kick, drift, walls, streams,
  /// the exchange and list rebuild when some rank needs it (the ghosts' update otherwise), the
  /// forces, kick, liquid. The first step first builds the lists and the forces at t = 0.
  template <class X> void advance(X& x) {
    if (step == 0) {
      rebuild(x);
      compute_forces();
    }
    half_kick(particles, dt);
    drift(particles, dt);
    if (walls_move)
      walls.move(dt);
    time += dt;
    ++step;
    insert_streams(x);
    if (x.any(*this, needs_rebuild()))
      rebuild(x);
    else
      x.forward(*this);
    compute_forces();
    half_kick(particles, dt);
    if (has_liquid)
      update_liquid(particles, dt);
  }

  /// Rebuilds both contact lists: ghosts dropped, escaped particles removed, the owned ones
  /// exchanged, re-sorted by cell every tenth build, the ghosts made, the lists built. Small
  /// systems (which fit in cache anyway) keep their insertion order, which tests rely on.
  template <class X> void rebuild(X& x) {
    particles.clear_ghosts();
    x.before_removal(*this);
    remove_escaped();
    x.distribute(*this);
    std::visit(
        [&](auto& e) {
          if (builds % 10 == 0 && particles.ghost_count() == 0 &&
              particles.n_local >= sort_threshold) {
            const double cell = 2.0 * e.contact_distance_factor * largest_radius() + skin;
            particles.permute_local(cell_order(particles, cell));
          }
          x.make_ghosts(*this);
          e.pairs.build(particles, e.contact_distance_factor, skin, periodic_any);
          x.fit_walls(*this, e.contact_distance_factor);
          e.walls.build(particles, walls, e.contact_distance_factor, skin, wall_horizon());
        },
        engine);
    ++builds;
    changed = false;
  }

  /// The streams' spheres due at this step, placed among every particle near each slab that the
  /// policy gathers (this run's store, the store with its periodic images, or every rank's), so
  /// that placement sees what the serial run sees; the policy keeps the ones this run owns.
  template <class X> void insert_streams(X& x) {
    for (std::size_t k = 0; k < streams.size(); ++k) {
      StreamInserter& ins = streams[k];
      const double batch = stream_batch(ins);
      if (batch == 0.0 || !ins.due(time, batch, rng))
        continue; // no sphere due this step (the same on every rank): no gather
      ParticleStore& near = x.stream_neighbours(*this, k, batch);
      const std::size_t first = near.n_local;
      const double before = ins.inserted_mass();
      if (ins.insert(near, time, batch, next_id, rng) > 0) {
        changed = true; // on every rank: the global count changed
        x.keep_inserted(*this, near, first);
      }
      mass_inserted += ins.inserted_mass() - before;
    }
  }

  double largest_radius() const {
    double r = 0.0;
    for (std::size_t i = 0; i < particles.size(); ++i)
      r = std::max(r, particles.radius[i]);
    return r;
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
              add_wall_forces(particles, e.walls, walls, e.table, e.contact_distance_factor, dt,
                              wall_loads ? &*wall_loads : nullptr);
        },
        engine);
  }

  /// Particles outside the domain leave the run (and count as mass out) at the list build that
  /// follows their exit, as LIGGGHTS loses them at its next re-neighbouring: removal renumbers
  /// the store, so removing at the exit step would force a build of its own (on a chute's
  /// receiving belt, a third of all builds). Until then a particle is outside by less than
  /// skin/2 and interacts as any other.
  void remove_escaped() {
    for (std::size_t i = particles.n_local; i-- > 0;)
      if (!inside(setup.domain, particles.position[i])) {
        mass_out += particles.mass[i];
        particles.remove_local(i);
      }
  }

  /// The time a stream's call to insert() covers at this step: its batch of k steps at every
  /// k-th step, nothing otherwise (StreamInserter::steps_per_batch; every new sphere forces a
  /// list rebuild, so a stream inserting a few spheres at most steps would rebuild at most steps).
  double stream_batch(const StreamInserter& s) const {
    const std::uint64_t k = s.steps_per_batch(dt);
    return step % k == 0 ? static_cast<double>(k) * dt : 0.0;
  }

  /// The box around stream k's insertion slab (the rectangle and the depth one batch fills)
  /// grown by the largest sphere pair: every particle that can touch a sphere placed there.
  Box stream_neighbourhood(std::size_t k, double batch, double r_others) const {
    const StreamInsertion& st = setup.streams[k];
    double r_s = 0.0;
    for (const auto& sc : st.sizes)
      r_s = std::max(r_s, sc.radius);
    const Vec3 n = streams[k].flow_normal();
    const double depth = std::max(std::abs(dot(st.velocity, n)) * batch, 4.0 * r_s) + 2.0 * r_s;
    const double margin = r_s + std::max(r_others, r_s) + 1e-9;
    Box near{st.centre, st.centre};
    for (int a = -1; a <= 1; a += 2)
      for (int b = -1; b <= 1; b += 2)
        for (int behind = 0; behind <= 1; ++behind) {
          const Vec3 q = st.centre + static_cast<double>(a) * st.half_u +
                         static_cast<double>(b) * st.half_v -
                         static_cast<double>(behind) * depth * n;
          near.lo = {std::min(near.lo.x, q.x), std::min(near.lo.y, q.y), std::min(near.lo.z, q.z)};
          near.hi = {std::max(near.hi.x, q.x), std::max(near.hi.y, q.y), std::max(near.hi.z, q.z)};
        }
    return grown(near, margin);
  }

  /// New particles [first, n_local) start with their species' surface liquid content.
  void wet(std::size_t first) {
    for (std::size_t i = first; i < particles.n_local; ++i)
      particles.liquid[i] = setup.properties.species[particles.species[i]].liquid_content;
  }

  /// The ghost reach for particles up to radius r_max: f_c 2 r_max + skin (parallel.md §3).
  double halo_cutoff(double r_max) const {
    return std::visit([&](const auto& e) { return 2.0 * e.contact_distance_factor * r_max + skin; },
                      engine);
  }

  /// The relative motion the wall lists must cover after a build: the pair list's trigger
  /// (skin/2 of displacement) bounds it, and needs_rebuild adds the walls' travel; a particle
  /// whose last wall search lies within the other skin/2 keeps its list (mesh-walls.md §5).
  double wall_horizon() const { return 0.5 * skin; }
};

} // namespace chute::dem::simulation_detail

#include "dem/mpi_exchange.h"
#include "dem/serial_exchange.h"

namespace chute::dem {

/// A run's state and its two exchange policies. A serial run uses `serial` and leaves `mpi` idle:
/// the decomposition's counters are part of the checkpoint, which every run writes, and a serial
/// restart of a parallel checkpoint carries them on.
struct Simulation::State : simulation_detail::RunState {
  using RunState::RunState;
  simulation_detail::SerialExchange serial;
  simulation_detail::MpiExchange mpi;

  /// One step with the run's policy.
  void advance() {
    if (comm != nullptr)
      RunState::advance(mpi);
    else
      RunState::advance(serial);
  }
  /// Whether this rank owns a particle at x (every particle, in a serial run).
  bool owns(const Vec3& x) const { return comm == nullptr || mpi.owns(*this, x); }
};

} // namespace chute::dem
