#pragma once
// One DEM run: particles, walls, contact law, insertion and the velocity-Verlet step. Built from a
// SimulationSetup; knows nothing about files or MPI (run.h writes output; issue 7 adds ranks).

#include "dem/particles.h"
#include "dem/setup.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace chute::dem {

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
};

class Simulation {
public:
  /// Validates the setup (InputError naming the key), mixes the contact parameters, chooses the
  /// time step, builds the walls and inserts the packs.
  explicit Simulation(SimulationSetup setup);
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
  /// more re-sort the store by cell now and then; smaller ones keep the insertion order.
  ParticleStore& particles();
  void particles_changed();
  /// Adds an owned particle of `species` with radius R at x (mass from the species' density).
  /// Changes gravity from now on (a tilted liner, a chute test rig).
  void set_gravity(const Vec3& g);
  std::size_t add_particle(std::uint32_t species, double R, const Vec3& x, const Vec3& v = {},
                           const Vec3& w = {});
  Diagnostics diagnostics() const;
  /// Messages from set-up (time-step and skin checks) a report should show.
  const std::vector<std::string>& warnings() const;
  /// The law's name, e.g. "hertz + mindlin + sjkr + epsd2".
  std::string contact_law_name() const;
  /// The Rayleigh time of the finest particles [s].
  double rayleigh_time() const;

private:
  struct State;
  std::unique_ptr<State> state_;
};

} // namespace chute::dem
