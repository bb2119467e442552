#pragma once
// Build-up at an impact point (docs/models.md §4.6) [DER]: material deposits in increments
// dh_i; each raises the impact surface (H_b), shortens the drop height h = h_o - H_b, lowers the
// impact speed and so the impact consolidation sigma_1c ~ p_imp and the strength of the fresh
// deposit. Build-up stops at h_crit, where the bond depth of a new layer falls to t_min, or runs on
// to a blockage. The bond depth of each layer is the planar closed form of §2.4
// (bond_depth_planar) with the impact tractions of §2.2b (impact_traction); interface i = 0 is the
// liner (tau_wa(sigma_1c), phi_w), i >= 1 material on material (C_h(sigma_1c), phi_t).
// SI units; angles in rad.

#include "core/provenance.h"
#include "design/adhesion/bond_depth.h"
#include "design/impact/impact_plate.h"

#include <cstddef>
#include <functional>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

namespace chute::design {

/// A strength as a function of the impact consolidation sigma_1c [Pa -> Pa].
using StrengthLaw = std::function<double(double sigma_1c)>;

/// value0 + slope sigma_1c: tau_wa = tau_wa0 + k_wa sigma_1c, C_h = C_h0 + k_h sigma_1c.
struct LinearStrength {
  double value0 = 0.0; ///< at sigma_1c = 0 [Pa]
  double slope = 0.0;  ///< d(strength) / d(sigma_1c) [-]
  double operator()(double sigma_1c) const { return value0 + slope * sigma_1c; }
};

struct BuildUpInput {
  std::string key = "build_up"; ///< prefix of InputError keys (`build_up.beta_p`)
  double mdot = 0.0;            ///< mass flow rate [kg/s] (only carried to mdot_out)
  double v_0 = 0.0;             ///< v_0, stream speed at the reference level [m/s]
  double h_o = 0.0;    ///< h_o, drop height from the reference level to the clean plate [m]
  double beta_p = 0.0; ///< beta_p, plate inclination from horizontal [rad]
  double beta_o = 0.0; ///< beta_o, ore surface relative to the plate (theta = beta_p + beta_o)
  /// Stream direction in the plate's vertical plane: alpha_p below horizontal (default vertical)
  /// and whether the plate slopes away from or faces the stream (§4.4). Held fixed as H_b grows.
  double alpha_p = std::numbers::pi / 2;
  PlateFacing facing = PlateFacing::sloping_away;
  double rho_s = 0.0;    ///< rho_s, stream density [kg/m^3]
  double rho_bulk = 0.0; ///< rho_bulk, deposit density [kg/m^3]
  StrengthLaw tau_wa;    ///< tau_wa(sigma_1c), wall adhesion on the liner (interface i = 0) [Pa]
  double phi_w = 0.0;    ///< phi_w, wall friction angle [rad]
  StrengthLaw C_h;       ///< C_h(sigma_1c), cohesion of the deposit (i >= 1) [Pa]
  double phi_t = 0.0;    ///< phi_t, internal friction angle of the deposit [rad]
  double mu_w = 0.0;     ///< exit-speed friction on the clean liner (i = 0)
  double mu_int = 0.0;   ///< mu_int: impact traction (all i) and exit-speed friction (i >= 1)
  double t_min = 0.0;    ///< t_min, granular floor [m] (d50 or agglomerate size)
  double dt_max = 0.0;   ///< dt_max, largest normal thickness per increment [m], > 0
  double H_max = 0.0;    ///< H_max, clearance above the clean plate before blockage [m], > 0
  double g = 9.81;
  std::size_t max_increments = 100000; ///< guard against an endless creep (t_min = 0)
};

enum class BuildUpStatus {
  stops_at_h_crit,          ///< a new layer's bond depth t_b <= t_min: h_crit = H_b
  blocked_by_clearance,     ///< H_b >= H_max with finite bond depths
  blocked_drop_height_zero, ///< h = h_o - H_b <= 0: the deposit reaches the reference level
  /// t_b = infinity (a surface flatter than the friction angle): the layers are limited only by
  /// dt_max and the geometry, and grew to H_max.
  unlimited,
  misses_surface,  ///< the stream does not reach the surface (sloping away with theta >= alpha_p)
  increment_limit, ///< max_increments reached while still bonding (t_min = 0 creeps to h_crit)
};
const char* name_of(BuildUpStatus s);

/// One evaluation of the loop: a layer that bonded (an increment) or the final one.
struct BuildUpIncrement {
  std::size_t i = 0;     ///< increment index; 0 = on the liner
  double h = 0.0;        ///< drop height h = h_o - H_b before the layer [m]
  double v = 0.0;        ///< v_i, impact speed sqrt(v_0^2 + 2 g h) [m/s]
  double phi_imp = 0.0;  ///< phi_imp [rad]
  double p = 0.0;        ///< p_i = rho_s v^2 sin^2 phi_imp = sigma_1c [Pa]
  double tau_s = 0.0;    ///< impact shear, positive down-slope [Pa]
  double strength = 0.0; ///< tau_wa(sigma_1c) (i = 0) or C_h(sigma_1c) (i >= 1) [Pa]
  BondDepthResult bond;  ///< planar bond depth at theta_n = theta
  double t_b = 0.0;      ///< t_b,i = bond.effective_t_b() (+infinity when it accumulates) [m]
  double v_out = 0.0;    ///< v_out after the impact on this surface [m/s]
  double dh = 0.0;       ///< dh_i = min(t_b, dt_max) / cos theta; 0 for the final evaluation
  double h_i = 0.0;      ///< h_i = H_b after the layer [m]
};

struct BuildUpResult {
  BuildUpStatus status = BuildUpStatus::misses_surface;
  double theta = 0.0;           ///< theta = beta_p + beta_o [rad]
  double H_b = 0.0;             ///< final build-up height (the reference's h_crit = final H_b) [m]
  std::optional<double> h_crit; ///< h_crit, present only for stops_at_h_crit [m]
  std::vector<BuildUpIncrement> history; ///< the increments that bonded, in order
  /// The evaluation that ended the loop (stops_at_h_crit: the layer that did not bond), absent
  /// for blocked_drop_height_zero and misses_surface.
  std::optional<BuildUpIncrement> final_layer;
  /// v_out on the final surface (the last evaluation; 0 when the stream misses the surface) [m/s]
  double v_out = 0.0;
  double mdot_out = 0.0; ///< mdot_out = mdot (steady state)
  Provenance provenance = Provenance::derived;
};

/// The §4.6 loop. Throws InputError naming `input.key + ".field"`: theta = beta_p + beta_o must
/// lie in [0, 90 deg) (a vertical stream cannot reach a vertical surface and dh = t / cos theta
/// would be infinite or negative); a strength law returning a negative or non-finite value.
BuildUpResult build_up(const BuildUpInput& input);

} // namespace chute::design
