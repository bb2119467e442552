#pragma once
// What every calibration rig shares (docs/calibration.md §1): the two species a rig needs (one
// particle material, one wall material), their two interactions and the contact law, checked with
// keys under the rig's own path; a flat meshed coupon; the plain checks of rig inputs.

#include "dem/contact/properties.h"
#include "dem/setup.h"
#include "geometry/tri_mesh.h"

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace chute::dem::rigs {

/// The materials of a rig: species 0 is the particle material, species 1 the wall (coupon or
/// plate) material. SI throughout: moduli in Pa, density in kg/m³, cohesion energy density J/m³.
struct RigMaterials {
  Material particle;             ///< density, E, ν (is_wall is ignored: set false)
  Material wall;                 ///< E, ν (is_wall is ignored: set true)
  Interaction particle_particle; ///< μ_pp, μ_r,pp, e_pp, CED_pp
  Interaction particle_wall;     ///< μ_pw, μ_r,pw, e_pw, AED (CED of the wall pair)
  ContactModelSpec model;        ///< normal, cohesion and rolling models (both pairs)
  /// The law's global settings, as the case's dem section gives them: the liquid bridge's (a law
  /// that moves liquid), EEPA's exponents and LIGGGHTS' model switches.
  LiquidBridge liquid;
  EepaExponents eepa;
  ContactOptions options;

  /// InputError naming `key` + ".particle.density" etc. for a value out of its range (the
  /// liquid bridge's and the species' liquid values as the Easo law checks them, under
  /// `key` + ".liquid" and ".particle", when the law moves liquid).
  void validate(const std::string& key) const;
  /// The two-species property table the Simulation mixes (species 0 particle, 1 wall).
  ContactProperties properties() const;
};

/// The rigs' materials for species `particle` of a DEM set-up on species `wall`: both species,
/// their interactions, the contact law and its global settings (liquid bridge, EEPA exponents,
/// model switches). A rig with no liner passes the particle as `wall`: its unused wall species
/// is then made of the particle's material.
RigMaterials materials_of(const SimulationSetup& s, std::size_t particle, std::size_t wall);

/// Species indices in a rig's set-up.
inline constexpr std::uint32_t particle_species = 0;
inline constexpr std::uint32_t wall_species = 1;

/// A flat square coupon |x|, |z| <= half in the plane y = 0 with normal +y, n x n squares of two
/// triangles each; only the border edges and corners are active (a flat liner feels no seam).
geometry::TriMesh flat_coupon(double half, int n, const std::string& part);

/// Gravity of magnitude g tilted by `angle` about +z from -y: (g sin a, -g cos a, 0). Tilting
/// gravity about a level coupon is the quasi-static equivalent of tilting the coupon (no
/// centrifugal or Euler forces, which a slow tilt makes negligible anyway).
Vec3 tilted_gravity(double g, double angle);

/// A least-squares line through points, as the rigs fit their measurements.
struct LineFit {
  double slope = 0.0;
  double r2 = 0.0; ///< coefficient of determination
  std::size_t n = 0;
};

/// Least-squares line y(x) through the points; slope 0 for fewer than two distinct x.
LineFit fit_line(std::span<const double> x, std::span<const double> y);

/// Volume fraction of the loose pack a rig pours: well below the 0.3-0.38 at which a random
/// sequential placement jams (dem/insertion/pack.cpp), so the placement always succeeds.
inline constexpr double pour_fraction = 0.2;

/// InputError naming `key` unless 1 <= count <= 100000 (a rig is a small DEM run).
void require_particle_count(std::uint64_t count, const std::string& key);

// Checks that throw InputError(key, "= <value> <unit> is out of range (expected ...)").
void require_positive(double value, const std::string& key, const char* unit);
void require_non_negative(double value, const std::string& key, const char* unit);
void require_in_range(double value, double lo, double hi, const std::string& key, const char* unit);

} // namespace chute::dem::rigs
