#pragma once
// One DEM run: particles, walls, contact law, insertion and the velocity-Verlet step. Built from a
// SimulationSetup; knows nothing about files (run.h writes output). Serial by default; with a
// parallel::Communicator it runs domain-decomposed over the ranks (docs/dem/parallel.md §6), all
// communication going through dem/parallel/.

#include "dem/particles.h"
#include "dem/setup.h"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace chute::dem {

namespace parallel {
class Communicator;
}

/// Totals over the owned particles at the current step (SI).
struct Diagnostics {
  double time = 0.0;               ///< [s]
  std::uint64_t step = 0;          ///< steps taken
  std::size_t particles = 0;       ///< in the domain
  double mass_in_domain = 0.0;     ///< [kg]
  double mass_inserted = 0.0;      ///< [kg]
  double mass_out = 0.0;           ///< left the domain [kg]
  double kinetic_energy = 0.0;     ///< translational ½ m v² [J]
  double rotational_energy = 0.0;  ///< ½ I ω² [J]
  double potential_energy = 0.0;   ///< −m g·x [J]
  double liquid_volume = 0.0;      ///< Σ s V over particles [m³]
  std::size_t pair_contacts = 0;   ///< touching particle pairs
  std::size_t wall_contacts = 0;   ///< touching particle-wall contacts
  std::size_t neighbour_pairs = 0; ///< pairs in the Verlet list
  std::uint64_t list_builds = 0;   ///< neighbour-list rebuilds so far
  double max_speed = 0.0;          ///< [m/s]
  double load_imbalance = 1.0;     ///< max / mean owned particles per rank at the last build [-]
  std::uint64_t rebalances = 0;    ///< RCB decompositions so far (parallel runs)
  // Halo traffic at the last build (parallel runs; bench/README.md's weak-scaling model).
  std::size_t ghosts = 0;              ///< ghost copies over all ranks
  std::size_t max_ghosts = 0;          ///< on the rank holding most
  std::size_t max_halo_neighbours = 0; ///< ranks one rank exchanges with (messages per step)
  std::size_t max_halo_bytes = 0;      ///< one rank's bytes sent per step's forward update
  // Wall mesh held per rank (docs/dem/parallel.md §5): the whole mesh when serial.
  std::size_t wall_triangles = 0;     ///< triangles of the whole mesh
  std::size_t max_wall_triangles = 0; ///< triangles on the rank holding most
};

class Simulation {
public:
  /// Validates the setup (InputError naming the key), mixes the contact parameters, chooses the
  /// time step, builds the walls and inserts the packs.
  explicit Simulation(SimulationSetup setup);
  /// As above, domain-decomposed over `comm`'s ranks (collective; every rank passes the same
  /// setup, and `comm` must outlive the Simulation). Input errors are collective: every rank
  /// throws the same InputError. Packs are inserted identically on every rank (same random
  /// stream) and distributed by a weighted RCB at the first step, so the result does not depend
  /// on the rank count beyond round-off. step(), diagnostics() and gather_particles() are then
  /// collective too.
  Simulation(SimulationSetup setup, const parallel::Communicator& comm);
  ~Simulation();
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;

  /// One velocity-Verlet step of Δt.
  void step();
  /// Steps until time() >= t.
  void run_until(double t);

  double time() const;
  double time_step() const;
  std::uint64_t steps() const;
  const SimulationSetup& setup() const;
  const ParticleStore& particles() const;
  /// Direct access for tests and verification set-ups (place a particle, give it a velocity).
  /// Call `particles_changed()` after adding or removing particles. Runs of 1024 particles or
  /// more re-sort the store by cell now and then; smaller ones keep the insertion order. After a
  /// step of a periodic run the store holds periodic images as ghosts (after n_local): add
  /// particles through add_particle(), which drops them first.
  ParticleStore& particles();
  void particles_changed();
  /// Changes gravity from now on (a tilted liner, a chute test rig).
  void set_gravity(const Vec3& g);
  /// Changes the contact parameters of the species pair (a, b), and of (b, a), from the next
  /// force pass on: a rig's stages (a bed prepared without cohesion, then sheared with it,
  /// docs/calibration.md §2b). The new table is validated as the constructor validates it
  /// (InputError naming the pair's key) and mixed again once, here, not in the pair loop. A
  /// change of the contact distance factor (a liquid bridge's range) would change the lists'
  /// cut-off and is refused (InputError keyed "dem.interactions"). Contacts keep their history.
  /// Parallel runs: call it on every rank with the same arguments.
  void set_interaction(std::uint32_t a, std::uint32_t b, const Interaction& interaction);
  /// Adds an owned particle of `species` with radius R at x (mass from the species' density) and
  /// returns its store index. Parallel runs: call it on every rank with the same arguments; the
  /// rank that owns x keeps it (rank 0 before the first step), the others return `npos`.
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
  std::size_t add_particle(std::uint32_t species, double R, const Vec3& x, const Vec3& v = {},
                           const Vec3& w = {});
  /// Totals over all ranks (collective in a parallel run).
  Diagnostics diagnostics() const;
  /// Particles in the domain over all ranks (not collective: as of the last list build, which
  /// follows every insertion and removal; the owned count in a serial run).
  std::uint64_t particle_count() const;
  /// Collective. Every rank's owned particles, sorted by id, on rank 0 (an empty store on the
  /// other ranks); a copy of particles() in a serial run.
  ParticleStore gather_particles() const;
  /// The communicator of a parallel run, or null.
  const parallel::Communicator* communicator() const;
  /// True on rank 0 of a parallel run and in a serial run: the rank that writes files.
  bool is_root() const;
  /// Messages from set-up (time-step and skin checks) a report should show.
  const std::vector<std::string>& warnings() const;
  /// The law's name, e.g. "hertz + mindlin + sjkr + epsd2".
  std::string contact_law_name() const;
  /// The Rayleigh time of the finest particles [s].
  double rayleigh_time() const;

  // ---- loads on the walls (impact pressure and shear on liners, docs/dem/solver.md) ----

  /// Time integrals of the contact forces on every wall triangle (WallSet order: the meshes'
  /// triangles in input order) over `duration` [s]: normal impulse, positive pressing the liner,
  /// and shear impulse magnitude [N s]. Divided by the duration and the triangle's area they are
  /// the mean pressure and shear stress on it. `sliding_work` is Archard's sum over the contacts
  /// of the pressing normal force times the slip distance [J]; over duration x area it is the
  /// wear indicator p v_slip contact by contact [W/m^2].
  struct WallLoads {
    double duration = 0.0;
    std::vector<double> normal_impulse;
    std::vector<double> shear_impulse;
    std::vector<double> sliding_work;
  };
  /// Starts integrating the wall loads from now (again, if it ran before).
  void track_wall_loads();
  /// Collective: the loads since track_wall_loads(), summed over the ranks; empty if not tracked.
  WallLoads wall_loads() const;

  // ---- checkpoint and restart (docs/dem/checkpoint.md) ----

  /// Collective. Writes what the run needs to go on to `path` (rank 0 writes, whole or not at
  /// all): every rank's particles in store order with their contact history, the insertion
  /// queues, the random stream, moving walls, the decomposition and the counters; `caller_state`
  /// rides along (run_with_output's output cadence). The contact lists are rebuilt at the next
  /// step, as a restarted run rebuilds them, so that a restart on the same rank count continues
  /// bit for bit as this run does.
  void write_checkpoint(const std::filesystem::path& path,
                        std::span<const double> caller_state = {});
  /// A run continued from a checkpoint written by the same case (same contact law, species,
  /// time step, domain, walls and insertions; the end time, output settings and other material
  /// values may differ). Serial restarts accept checkpoints of any rank count. Throws
  /// InputError("--restart", ...) for a missing, truncated, corrupted or foreign file and for a
  /// case that does not match. `caller_state` (if not null) gets what write_checkpoint carried.
  static Simulation restart(SimulationSetup setup, const std::filesystem::path& checkpoint,
                            std::vector<double>* caller_state = nullptr);
  /// As above over `comm`'s ranks (collective; errors are collective). The same rank count as
  /// the checkpoint's continues bit for bit; another count redistributes the particles and their
  /// history by a fresh decomposition, which changes the round-off from then on.
  static Simulation restart(SimulationSetup setup, const parallel::Communicator& comm,
                            const std::filesystem::path& checkpoint,
                            std::vector<double>* caller_state = nullptr);

private:
  Simulation(SimulationSetup setup, const parallel::Communicator* comm, bool insert_packs = true);
  /// `distributed`: the walls start as the moving parts only; each rank's first build adds the
  /// triangles near its brick (docs/dem/parallel.md §5).
  void init(SimulationSetup setup, bool insert_packs, bool distributed);
  void load_checkpoint(const std::filesystem::path& checkpoint, std::vector<double>* caller_state);
  struct State;
  std::unique_ptr<State> state_;
};

} // namespace chute::dem
