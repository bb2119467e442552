#pragma once
// Sliding layer (docs/calibration.md §2c): the wall pair's friction in flow. A layer of spheres,
// periodic along the slope (x) and across it (z), rests on a plane of the liner under gravity
// normal to it, then gravity tilts to the slope angle θ at once and the layer slides down the
// plane, gaining speed. The layer's momentum balance along the slope is exact for a periodic
// layer: M dV/dt = M g sin θ − τ A, and its weight presses the plane at p = M g cos θ / A, so
// over a window of its mean velocity V(t)
//
//     τ / p = tan θ − (dV/dt) / (g cos θ),
//
// the wall's shear over its pressure at that pressure and at the layer's speed: the wall yield
// locus's secant, read in a flowing layer at increasing speed rather than under a slowly sliding
// coupon (the wall shear test, wall_shear.h).

#include "dem/rigs/rig_common.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace chute::dem::rigs {

struct SlidingLayerSetup {
  RigMaterials materials;
  double particle_radius = 0.005;     ///< R [m], one size
  std::uint64_t particle_count = 600; ///< spheres in the layer [-]
  double box_length = 0.1;            ///< period along the slope, x [m], at least 5 diameters
  double box_width = 0.05;            ///< period across it, z [m], at least 5 diameters
  double slope = 1.1345;              ///< θ, the plane's slope once tilted [rad] (65 deg)
  double normal_stress = 1000.0;      ///< p = M g cos θ / A while sliding [Pa]
  double settle_time = 0.3;           ///< under gravity normal to the plane [s]
  double run_time = 0.6;              ///< sliding, from the tilt [s]
  double sample_interval = 0.005;     ///< the layer's velocity sampled [s]
  std::size_t window = 12;            ///< samples per fitted window (dV/dt by least squares)
  double rayleigh_fraction = 0.2;     ///< Δt as a fraction of the Rayleigh time [-]
  std::uint64_t seed = 2026;
  /// InputError naming `key` + ".<field>" before any simulation runs.
  void validate(const std::string& key = "sliding_layer") const;
};

/// One fitted window of the slide.
struct SlidingLayerPoint {
  double time = 0.0;                ///< window centre, from the tilt [s]
  double speed = 0.0;               ///< the layer's mean velocity along the slope [m/s]
  double wall_speed = 0.0;          ///< the wall layer's (spheres within 1.05 R of the plane) [m/s]
  double acceleration = 0.0;        ///< dV/dt [m/s²]
  double shear_over_pressure = 0.0; ///< τ / p = tan θ − (dV/dt) / (g cos θ) [-]
};

struct SlidingLayerResult {
  std::vector<SlidingLayerPoint> points; ///< consecutive windows from the tilt
  double layer_mass = 0.0;               ///< M [kg]
  double gravity = 0.0;                  ///< |g| that gives the normal stress [m/s²]
  double normal_stress = 0.0;            ///< M |g| cos θ / A [Pa]
  double layer_height = 0.0;             ///< the settled layer's top [m]
  /// Whether the layer slid: the wall layer faster than 0.05 m/s at the end. A layer that does
  /// not slide has τ/p ≥ tan θ (a steeper slope, or a lower stress, is needed to read it).
  bool slid = false;
  double time_step = 0.0; ///< [s]
  std::uint64_t steps = 0;
  double wall_seconds = 0.0;
  std::vector<std::string> warnings;
};

/// The set-up while settling: the plane y = 0 of the liner, the domain periodic along x and z,
/// gravity normal to the plane at the magnitude the sliding stress needs, the pack above the
/// plane. Validates first.
SimulationSetup sliding_layer_setup(const SlidingLayerSetup& rig);

/// Settles, tilts, slides and fits (validates first).
SlidingLayerResult run_sliding_layer(const SlidingLayerSetup& rig);

/// τ/p from a window's fitted acceleration a on slope θ under |g|: tan θ − a / (g cos θ).
double sliding_shear_over_pressure(double slope, double gravity, double acceleration);

/// The wall's τ/p of a run: the mean over the windows where the wall layer slides with the layer
/// (its speed at least 0.9 of the layer's), where the momentum balance reads the wall's friction
/// rather than the layer's internal shear; tan θ, a lower bound, when the layer did not slide or
/// never slid as a block.
double sliding_wall_friction(const SlidingLayerResult& r, double slope);

} // namespace chute::dem::rigs
