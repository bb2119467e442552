#pragma once
// The physical ranges of the DEM inputs (docs/case-file.md, "Physical ranges"): beyond them a value
// is a slip, and it would reach the solver's set-up as an overflowing time step or contact time
// (an internal assertion) instead of a message naming the field. Generous on purpose.

namespace chute::dem::ranges {

/// Young's modulus [Pa]: DEM-softened ores (~1 kPa) to a "rigid" wall modelled a thousand times
/// stiffer than diamond (1.2 TPa), as the Chung & Ooi benchmarks do.
constexpr double min_youngs_modulus = 1e3, max_youngs_modulus = 1e15;
/// Sliding and rolling friction coefficients [-]: calibrated DEM values stay below about 2.
constexpr double max_friction = 10.0;
/// Cohesion energy density [J/m^3].
constexpr double max_cohesion_energy_density = 1e9;
/// Sphere radii [m]: 1 um to 1 m (coarse-grained ore).
constexpr double min_radius = 1e-6, max_radius = 1.0;
/// Gravity's magnitude [m/s^2].
constexpr double max_gravity = 1000.0;
/// The domain's extent along each axis [m].
constexpr double max_domain_extent = 1000.0;
/// Inserted speeds (packs, streams) [m/s].
constexpr double max_speed = 100.0;
/// The neighbour skin [m].
constexpr double max_skin = 1.0;
/// Any coordinate of the DEM set-up (domain, walls, insertion, axes) [m]: the mesh importer's
/// limit (docs/geometry.md); beyond it a chute-sized extent is lost in rounding.
constexpr double max_coordinate = 1e6;
/// A wall's speed (a belt surface, a moving mesh) [m/s], as inserted speeds.
constexpr double max_wall_speed = max_speed;
/// A wall's rotation rate (a pulley surface, a turning mesh) [rad/s]: a 1 m pulley at 100 m/s
/// turns at 200 rad/s.
constexpr double max_angular_velocity = 1000.0;
/// Densities of DEM particle species [kg/m^3]: wider than the design's bulk-solid range, for
/// density scaling and for the heavy bodies that stand in for a fixed wall (1e6 kg/m^3 in
/// Chung & Ooi's test 8).
constexpr double min_density = 10.0, max_density = 1e8;

} // namespace chute::dem::ranges
