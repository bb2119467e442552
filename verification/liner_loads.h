#pragma once
// Liner loads over a window (docs/verification.md "Liner loads and wear"): per wall triangle the
// mean pressure and shear stress from the contact impulses it took, the mean slip speed of the
// particles touching it, and Archard's abrasive wear indicator p v_slip summed contact by contact
// (the DEM's sliding work); per part the area-weighted percentiles p50, p95, p99 over the loaded
// triangles.

#include "dem/setup.h"
#include "dem/simulation.h"

#include <optional>
#include <string>
#include <vector>

namespace chute::verification {

/// Per triangle of the walls, in the walls' order (the order of Simulation::WallLoads).
struct TriangleLoads {
  std::vector<double> area;       ///< [m^2]
  std::vector<double> pressure;   ///< normal impulse / (duration x area) [Pa]
  std::vector<double> shear;      ///< tangential impulse / (duration x area) [Pa]
  std::vector<double> slip_speed; ///< mean contact slip speed of the particles on it [m/s]
  /// Archard indicator p v_slip [W/m^2 = Pa m/s], contact by contact: the sliding work
  /// sum max(F_n, 0) |v_t| dt over duration x area. Times k / H (wear coefficient over the
  /// liner's hardness [1/Pa]) it is the wear depth rate [m/s]. Loads without the sliding work
  /// fall back to the mean-field product below.
  std::vector<double> archard;
  /// The mean-field estimate p x (mean slip speed): equal to `archard` for a steady contact
  /// population whose load and slip are uncorrelated [W/m^2].
  std::vector<double> archard_mean_field;
};

/// `slip_speed`: per triangle (VerificationProbes::slip_speeds), or empty for none.
TriangleLoads triangle_loads(const std::vector<dem::MeshWall>& walls,
                             const dem::Simulation::WallLoads& loads,
                             const std::vector<double>& slip_speed);

struct PartLoads {
  std::string part;
  double loaded_area = 0.0;   ///< of the triangles with pressure > 0 [m^2]
  double mean_pressure = 0.0; ///< area-weighted over the loaded triangles [Pa]
  double pressure_p50 = 0.0, pressure_p95 = 0.0, pressure_p99 = 0.0; ///< [Pa]
  double shear_p50 = 0.0, shear_p95 = 0.0, shear_p99 = 0.0;          ///< [Pa]
  double max_pressure = 0.0, max_shear = 0.0;                        ///< [Pa]
  double archard_p99 = 0.0, archard_max = 0.0;                       ///< [W/m^2]
};

/// The percentiles of each wall's loaded triangles, area-weighted.
std::vector<PartLoads> part_loads(const std::vector<dem::MeshWall>& walls,
                                  const TriangleLoads& loads);

/// The wall yield locus the design slides its stream on: τ_w = τ_wa + p tan φ_w.
struct WallLocus {
  double tan_phi_w = 0.0;
  double tau_wa = 0.0; ///< [Pa]
};

/// The loaded triangles of one part whose time-averaged pressure lies in [p_low, p_high).
struct WallFrictionBand {
  double p_low = 0.0, p_high = 0.0; ///< [Pa]
  double area = 0.0;                ///< [m^2]
  double mean_pressure = 0.0;       ///< area-weighted [Pa]
  double dem_ratio = 0.0;           ///< Σ τ A / Σ p A: the DEM wall's shear over its pressure
  double locus_ratio = 0.0;         ///< Σ τ_w(p) A / Σ p A: the locus's at the same pressures
};

/// One part's wall friction in the run against the locus (docs/verification.md "Wall friction
/// in the run"): `excess` = Σ τ A / Σ τ_w(p) A − 1 over every loaded triangle, the share by which
/// the DEM's wall drags the stream more (> 0) or less than the design's locus at the pressures
/// the run put on it; the bands say where.
struct PartWallFriction {
  std::string part;
  double loaded_area = 0.0; ///< [m^2]
  double excess = 0.0;
  std::vector<WallFrictionBand> bands; ///< the non-empty ones, by pressure
};

/// Band edges [Pa]: 0, 2, 5, 10, 20 kPa and above.
const std::vector<double>& wall_friction_band_edges();

/// The wall friction of `part` (a part of `walls`, whose triangles `loads` holds in the walls'
/// order) against `locus`; nullopt when the part is not among the walls or carries no load.
std::optional<PartWallFriction> wall_friction(const std::vector<dem::MeshWall>& walls,
                                              const TriangleLoads& loads, const std::string& part,
                                              const WallLocus& locus);

/// The q-quantile (0..1) of `values` weighted by `weights`: the smallest value below which at
/// least a fraction q of the total weight lies; 0 for an empty sample.
double weighted_quantile(std::vector<double> values, std::vector<double> weights, double q);

} // namespace chute::verification
