#pragma once
// Small set-ups for the verification suite: one or two particle species, optional wall species,
// no insertion (tests place particles themselves), a fixed time step and no gravity unless given.

#include "dem/rigs/rig_common.h"
#include "dem/setup.h"
#include "dem/simulation.h"

#include <cmath>
#include <numbers>
#include <string>

namespace chute::dem::verification {

struct Elastic {
  double E;   ///< Young's modulus [Pa]
  double nu;  ///< Poisson ratio [-]
  double rho; ///< density [kg/m³]
};

inline Material particle_material(const std::string& name, const Elastic& m) {
  Material mat;
  mat.name = name;
  mat.youngs_modulus = m.E;
  mat.poisson_ratio = m.nu;
  mat.density = m.rho;
  return mat;
}

inline Material wall_material(const std::string& name, double E, double nu) {
  Material mat;
  mat.name = name;
  mat.youngs_modulus = E;
  mat.poisson_ratio = nu;
  mat.is_wall = true;
  return mat;
}

/// A set-up with the given species and one interaction for every pair; a large domain.
inline SimulationSetup make_setup(std::vector<Material> species, const Interaction& every_pair,
                                  double dt, double end_time = 1.0) {
  SimulationSetup s;
  const std::size_t n = species.size();
  s.properties.species = std::move(species);
  s.properties.interactions.assign(n * n, every_pair);
  s.gravity = {0.0, 0.0, 0.0};
  s.domain = {{-10.0, -10.0, -10.0}, {10.0, 10.0, 10.0}};
  s.time_step = dt;
  s.end_time = end_time;
  s.skin = 1e-3;
  return s;
}

/// A horizontal plane wall y = 0 facing +y.
inline PlaneWall floor_plane(std::uint32_t species) {
  return PlaneWall{"floor", species, {0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}};
}

inline double sphere_mass(double rho, double R) {
  return rho * 4.0 / 3.0 * std::numbers::pi * R * R * R;
}

/// Hertz impact of two bodies at approach speed v0 (docs/dem/contact-laws.md §3.1).
struct HertzImpact {
  double delta_max, force_max, contact_time;
};
inline HertzImpact hertz_impact(double m_star, double R_star, double E_star, double v0) {
  const double d = std::pow(15.0 * m_star * v0 * v0 / (16.0 * E_star * std::sqrt(R_star)), 0.4);
  return {d, 4.0 / 3.0 * E_star * std::sqrt(R_star) * std::pow(d, 1.5), 2.943 * d / v0};
}

inline double effective_modulus(double E1, double nu1, double E2, double nu2) {
  return 1.0 / ((1.0 - nu1 * nu1) / E1 + (1.0 - nu2 * nu2) / E2);
}

} // namespace chute::dem::verification

namespace chute::dem::verification {

/// A flat square plate |x|, |z| <= half in the plane y = 0, normal +y, made of n x n squares of two
/// triangles each, with the active flags geometry/ computes for a flat plate: only border edges and
/// the vertices on them are active.
inline geometry::TriMesh meshed_plate(double half, int n) {
  geometry::TriMesh m = rigs::flat_coupon(half, n, "plate");
  m.liner = "liner";
  return m;
}

} // namespace chute::dem::verification
