#pragma once
// Wall shear test (docs/calibration.md §2a): the DEM form of the Jenike wall friction test (ASTM
// D6128). A bed of spheres sits in a square frictionless frame on a coupon of the liner; the
// coupon slides under it at a constant speed while the bed's weight presses it on. The normal
// stress is set by gravity (the bed's weight over the frame's area), one value after another on
// the same bed, as a laboratory steps the normal load down a wall yield locus; at each the
// measurement is the coupon's mean normal and shear force over a window of steady sliding, hence
// a point (σ_w, τ_w) of the DEM ore's wall yield locus.

#include "dem/rigs/rig_common.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace chute::dem::rigs {

struct WallShearSetup {
  RigMaterials materials;
  double particle_radius = 0.005;                         ///< R [m], one size
  std::uint64_t particle_count = 300;                     ///< spheres poured into the frame [-]
  double frame_half_length = 0.04;                        ///< the frame |x|, |z| <= b [m]
  std::vector<double> normal_stresses = {1000.0, 4000.0}; ///< σ_w, in the order applied [Pa]
  double shear_speed = 0.01;                              ///< the coupon's speed along +x [m/s]
  double settle_time = 0.3;       ///< pour and settle at the first stress (the coupon sliding) [s]
  double transient_time = 0.2;    ///< after each change of stress, before measuring [s]
  double measure_time = 0.3;      ///< the averaging window at each stress [s]
  double rayleigh_fraction = 0.2; ///< Δt as a fraction of the Rayleigh time [-]
  std::uint64_t seed = 2026;
  /// InputError naming `key` + ".<field>" before any simulation runs.
  void validate(const std::string& key = "wall_shear") const;
};

struct WallShearPoint {
  double target_stress = 0.0; ///< σ_w asked for [Pa]
  double gravity = 0.0;       ///< |g| that gives it: σ_w (2b)² / (N m_p) [m/s²]
  double normal_stress = 0.0; ///< measured: mean normal force on the coupon / (2b)² [Pa]
  double shear_stress = 0.0;  ///< measured: mean shear force on the coupon / (2b)² [Pa]
  double secant_angle = 0.0;  ///< atan(τ_w / σ_w) [rad]
};

struct WallShearResult {
  std::vector<WallShearPoint> points; ///< in normal_stresses order
  double bed_mass = 0.0;              ///< [kg]
  double time_step = 0.0;             ///< [s]
  std::uint64_t steps = 0;
  double wall_seconds = 0.0;
  std::vector<std::string> warnings;
};

/// The species of a wall shear set-up: 0 particle, 1 coupon (the rig's wall), 2 the frame
/// (frictionless, no adhesion, the particle's moduli).
inline constexpr std::uint32_t frame_species = 2;

/// The set-up at the first stress: the frame as four planes, the coupon (wide enough for the
/// whole travel) moving along +x, the pack above it. Validates first.
SimulationSetup wall_shear_setup(const WallShearSetup& rig);

/// Pours, shears and measures at every stress in turn (validates first).
WallShearResult run_wall_shear(const WallShearSetup& rig);

} // namespace chute::dem::rigs
