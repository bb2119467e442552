#pragma once
// The time step (docs/dem/insertion-and-time-step.md §4, project decision: the exact Rayleigh
// expression with a safety fraction, and walls checked): Δt from the Rayleigh time of the smallest
// particle, checked against the shortest Hertz contact time of every particle-particle and
// particle-wall pairing in the run.

#include "dem/setup.h"

#include <string>
#include <vector>

namespace chute::dem {

/// Rayleigh-wave time of a sphere [s]: t_R = π R √(ρ/G) / (0.1631 ν + 0.8766), G = E/(2(1+ν)).
double rayleigh_time(double R, double density, double E, double nu);

/// Duration of an elastic Hertz impact at normal approach speed v [s]:
/// t_c = 2.8683 [m*² / (R* E*² v)]^{1/5} (2.8683 = (15/16)^{2/5} · 2√π Γ(7/5)/Γ(9/10)).
double hertz_contact_time(double m_star, double R_star, double E_star, double v);

/// The largest Δt allowed, as fractions of the Rayleigh and Hertz times.
inline constexpr double max_fraction_of_rayleigh = 0.3;
inline constexpr double max_fraction_of_hertz = 0.1;
/// EEPA's dashpot, m*/γ_n with its constant k_1: a single explicit contact is stable below
/// 2 m*/γ_n; a tenth of that (0.2 m*/γ_n) leaves room for about ten contacts on one sphere.
inline constexpr double max_fraction_of_damping = 0.2;
/// Fewer steps than this for a particle at the expected speed to cross the skin -> a warning.
inline constexpr double min_skin_steps = 5.0;

struct TimeStepReport {
  double time_step = 0.0;     ///< Δt [s]
  double rayleigh_time = 0.0; ///< shortest t_R over the inserted species and sizes [s]
  double hertz_time = 0.0;    ///< shortest t_c over all pairings at the expected speed [s]
  /// EEPA: shortest m*/γ_n over the pairings (Eepa::damping_time); infinite for Hertz [s].
  double damping_time = 0.0;
  double fraction_of_rayleigh = 0.0; ///< Δt / t_R
  double skin_steps = 0.0;           ///< skin / (v_max Δt)
  std::vector<std::string> warnings;
};

/// The fastest a particle of the run is expected to move (docs/dem/insertion-and-time-step.md
/// §4): sqrt(v_s² + 2 g h), v_s the fastest insertion speed or wall surface speed (belts, moving
/// meshes at their farthest vertex), h the domain's extent along gravity.
double expected_max_speed(const SimulationSetup& setup);

/// Chooses and checks Δt for a run.
/// - t_R: minimum over the particle species used by packs and streams at the smallest radius of
///   each.
/// - t_H: minimum of hertz_contact_time over every pair of inserted (species, radius) classes
///   (m* = m_i m_j/(m_i + m_j), R* = R_i R_j/(R_i + R_j)) and every such class against every wall
///   species used by a plane or mesh (m* = m, R* = R), with 1/E* = Σ (1 − ν²)/E, all at
///   `expected_max_speed` (the largest normal approach speed expected in any contact; also the
///   particle speed for the skin check).
/// - t_D (EEPA only): minimum of m*/γ_n over the same pairings, with that pairing's restitution.
/// - Δt = setup.time_step if > 0, else min(rayleigh_fraction · t_R, t_H / 10, 0.2 t_D) (a warning
///   says when the Hertz or the dashpot bound decides). A given Δt above 0.3 t_R, t_H / 10 or
///   0.2 t_D is an InputError under "dem.time_step".
/// - skin = setup.skin, or 0.2 of the smallest diameter if 0; a warning if skin_steps < 5.
/// Other InputErrors: dem.rayleigh_fraction outside (0, 0.3], a negative dem.time_step or
/// dem.skin, a pack/stream/wall species out of range, a pack or stream of a wall material, bad
/// material values (dem.species[NAME].youngs_modulus / .poisson_ratio / .density), no packs
/// and no streams.
TimeStepReport choose_time_step(const SimulationSetup& setup, double expected_max_speed);

} // namespace chute::dem
