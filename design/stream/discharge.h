#pragma once
// Head-pulley discharge (docs/models.md §3.1-3.2): the burden cross-section (rectangular, or
// CEMA three-roll troughed with trough and surcharge angles), the discharge condition
// X = V_c^2 / (g R), discharge at the tangent point or after wrapping the pulley, the lower,
// centroid and upper stream layers, and the adhesion-shifted X_eff [DER].
// Angles on the pulley are measured from top dead centre (TDC), positive in the belt direction, in
// rad. The trajectory frame has x forward, y up and its origin at the head-pulley centre.

#include "core/provenance.h"
#include "design/adhesion/carry_back.h" // BurdenKinematics: one option for discharge and carry-back

#include <numbers>
#include <optional>
#include <string>

namespace chute::design {

// ---- burden cross-section (§3.1) ----

enum class BeltSection {
  rectangular,   ///< a rectangle of width b_w: h_b = A_b / b_w, y_c = h_b / 2
  cema_troughed, ///< three equal rolls with trough angle lambda and a surcharge arc (CEMA)
};
const char* name_of(BeltSection s);

/// CEMA three-roll troughed belt. The belt lies flat on the centre roll (width l_c) and rises on
/// the wing rolls at lambda; the free surface is a circular arc meeting the belt at the surcharge
/// angle alpha_s to the horizontal. CEMA loads the belt up to the edge distance c.
struct TroughedBelt {
  double belt_width = 0.0;      ///< B [m]
  double centre_roll = 0.0;     ///< l_c, belt width lying on the centre roll [m], 0 < l_c < B
  double trough_angle = 0.0;    ///< lambda, wing rolls from horizontal [rad], 0 <= lambda < 90 deg
  double surcharge_angle = 0.0; ///< alpha_s [rad], 0 <= alpha_s < 90 deg (not both 0)
  /// c, unloaded belt edge [m]; default CEMA's c = 0.055 B + 0.9 in (0.02286 m).
  std::optional<double> edge_distance;
};

/// The loaded belt approaching the head pulley.
struct BeltLoad {
  std::string key = "belt"; ///< prefix of InputError keys
  double mdot = 0.0;        ///< mass flow [kg/s]; 0 = no burden (no_transport)
  double rho_bulk = 0.0;    ///< bulk density of the burden [kg/m^3]
  double V_b = 0.0;         ///< belt speed [m/s], > 0
  BeltSection section = BeltSection::rectangular;
  double b_w = 0.0;          ///< rectangular: burden width [m]
  TroughedBelt trough;       ///< cema_troughed: the belt
  std::optional<double> y_c; ///< centroid height above the belt, overriding the section's [m]
};

/// The burden cross-section carried by the belt.
struct BurdenSection {
  double A_b = 0.0; ///< mdot / (rho_bulk V_b) [m^2]
  /// Stream width [m]: rectangular b_w; troughed, the chord between the two lines where the free
  /// surface meets the belt.
  double b_w = 0.0;
  double h_b = 0.0;      ///< rectangular-equivalent burden height A_b / b_w [m]
  double y_c = 0.0;      ///< centroid height above the belt (the centre roll when troughed) [m]
  double h_top = 0.0;    ///< depth at the crest (rectangular: h_b); the upper layer rides there [m]
  double capacity = 0.0; ///< troughed: CEMA area, loaded to the edge distance c [m^2]
  double fill = 0.0;     ///< troughed: A_b / capacity
  double contact = 0.0;  ///< troughed: belt length from the centre line to the burden edge [m]
  bool beyond_edge_distance = false; ///< troughed: the burden reaches into CEMA's free edge c
};

/// A troughed section loaded to the belt length `s` either side of the centre line.
struct TroughFill {
  double area = 0.0;       ///< trapezoid under the chord + circular surcharge segment [m^2]
  double centroid = 0.0;   ///< centroid height above the centre roll [m]
  double crest = 0.0;      ///< depth at the centre line [m]
  double half_chord = 0.0; ///< half the width between the contact lines [m]
};

/// CEMA geometry of a troughed belt loaded to the contact length s in [0, B/2] (§3.1) [STD]: the
/// contact point is (s, 0) on the centre roll (s <= l_c/2) or (l_c/2 + w cos lambda, w sin lambda)
/// with w = s - l_c/2 on a wing; chord half-width x_c, height z; surcharge radius
/// r = x_c / sin alpha_s; area (l_c / 2 + x_c) z + r^2 (alpha_s - sin alpha_s cos alpha_s).
TroughFill troughed_fill(const TroughedBelt& belt, double s);

/// The burden section: A_b = mdot / (rho_bulk V_b), then the rectangle or the troughed fill whose
/// area is A_b (bisection on the contact length). Throws InputError when the burden does not fit
/// on the belt (A_b above the fill to the belt edge).
BurdenSection burden_section(const BeltLoad& load);

// ---- discharge (§3.2) ----

/// The head pulley and the belt on it.
struct HeadPulley {
  std::string key = "head_pulley"; ///< prefix of InputError keys
  double R_h = 0.0;                ///< pulley radius, including lagging [m]
  double t_belt = 0.0;             ///< belt thickness; R_s = R_h + t_belt [m]
  /// alpha_b, the belt's inclination approaching the pulley: > 0 inclined up to the pulley, < 0
  /// declined [rad], |alpha_b| < 90 deg. The tangent point is at theta_0 = -alpha_b.
  double alpha_b = 0.0;
  double theta_end = std::numbers::pi; ///< end of the wrap from TDC (180 deg: horizontal return)
  BurdenKinematics kinematics = BurdenKinematics::classical;
  /// sigma_hold, the holding strength of the burden on the belt [Pa] (see holding_strength());
  /// given, it shifts the discharge condition to X_eff [DER].
  std::optional<double> sigma_hold;
  /// Optional slip check [DER, after Korzen's slip angle]: the static friction coefficient mu_st
  /// of the burden on the belt cover and the belt-ore adhesion tau_wa [Pa].
  std::optional<double> belt_mu_static;
  double belt_tau_wa = 0.0;
};

enum class PulleyDischargeStatus {
  tangent_point, ///< X_eff >= cos theta_0: leaves at the tangent point ("high speed")
  wrap,          ///< wraps the pulley first and leaves at theta_d = acos(X_eff) ("low speed")
  carried_back,  ///< no discharge within the wrap (X_eff < -1 or acos X_eff > theta_end): severe
  no_transport,  ///< mdot = 0: no burden, the discharge model is skipped
};
const char* name_of(PulleyDischargeStatus s);

/// Position and velocity of a stream element in the trajectory frame [m, m/s].
struct LaunchState {
  double x = 0.0, y = 0.0; ///< position
  double u = 0.0, w = 0.0; ///< velocity: u forward, w up
};

/// One stream layer leaving the pulley.
struct LayerDischarge {
  PulleyDischargeStatus status = PulleyDischargeStatus::no_transport;
  double R = 0.0;     ///< radius of the layer [m]
  double V_d = 0.0;   ///< its speed, V_b (classical) or V_b R / R_s (rigid rotation) [m/s]
  double X = 0.0;     ///< V_d^2 / (g R)
  double X_eff = 0.0; ///< X - sigma_hold / (rho_bulk g h_b kappa_b); X without sigma_hold
  /// Discharge angle from TDC [rad] (alpha_d when it wraps); carried_back: theta_end, where the
  /// wrap ends (the layer does not leave; psi_0 and launch are then only the state there).
  double theta_d = 0.0;
  double psi_0 = 0.0; ///< launch angle above horizontal, -theta_d [rad]
  LaunchState launch; ///< R (sin, cos) theta_d and V_d (cos, -sin) theta_d
  /// Classical kinematics: the layer leaves with the burden block at the centroid's theta_d (and
  /// status), not where its own X would put it (§3.2); X and X_eff stay its own, for the report.
  bool with_burden = false;
};

struct PulleyDischarge {
  PulleyDischargeStatus status = PulleyDischargeStatus::no_transport; ///< of the centroid
  BurdenSection burden;
  double mdot = 0.0, rho_bulk = 0.0; ///< carried over for the stream thickness [kg/s, kg/m^3]
  double R_s = 0.0;                  ///< belt-surface radius R_h + t_belt [m]
  double R_b = 0.0;                  ///< burden-centroid radius R_s + y_c [m]
  double kappa_b = 0.0;              ///< R_b / R_s
  double theta_0 = 0.0;              ///< tangent point -alpha_b [rad]
  LayerDischarge lower;              ///< the belt surface, R = R_s [PUB: Hastie & Wypych]
  LayerDischarge centroid;           ///< R = R_b, V_d = V_c
  LayerDischarge upper;              ///< the burden crest, R = R_s + h_top
  bool delayed_by_adhesion = false;  ///< sigma_hold moved the centroid's discharge or prevented it
  /// With the slip check: the first wrap position before discharge where the burden slips on the
  /// belt, g sin theta > mu_st (g cos theta - V_c^2 / R_b) + tau_wa / (rho h_b) [rad]; V_d then
  /// falls below V_c (a warning: the trajectories still use V_c).
  std::optional<double> slip_angle;
  Provenance provenance = Provenance::standard; ///< STD; DER when sigma_hold is given
};

/// Tangent point or wrap for one layer: theta_d = theta_0 if X_eff >= cos theta_0, else
/// acos(X_eff) when -1 <= X_eff and acos(X_eff) <= theta_end, else carried back.
PulleyDischargeStatus discharge_condition(double X_eff, double theta_0, double theta_end,
                                          double& theta_d);

/// The discharge of the burden at the head pulley (§3.1-3.2). The lower layer starts at R_s, the
/// upper at R_s + h_top, each at its own speed (V_b classical, V_b R / R_s rigid rotation) with its
/// own X = V_d^2 / (g R); with sigma_hold every layer's X is lowered by the same burden term
/// sigma_hold / (rho_bulk g h_b kappa_b) [DER]. Rigid rotation: each layer leaves by its own
/// condition (X grows with R, so the crest leaves first and no layer outstays the one beneath it).
/// Classical: every layer has the speed V_b, so free flight does not separate them; the burden
/// leaves as a block where the belt-surface normal stress of the whole column vanishes, which is
/// the centroid's condition, and the lower and upper layers leave there too (`with_burden`).
/// Throws InputError for V_b <= 0, |alpha_b| >= 90 deg, non-positive sizes and the like.
PulleyDischarge head_pulley_discharge(const BeltLoad& load, const HeadPulley& pulley,
                                      double g = 9.81);

} // namespace chute::design
