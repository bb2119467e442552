#pragma once
// Dynamic adhesion, part 3: belt carry-back t_bc (docs/models.md §2.8) and the
// adhesion-delayed head-pulley discharge (§2.9, §3.2) [DER]. The element of §2.3 rides the belt
// round the head pulley (convex, radius R_s = R_h + belt thickness). Angles from TDC, in rad.

#include "design/adhesion/bond_depth.h"

#include <numbers>
#include <optional>
#include <string>

namespace chute::design {

/// Burden kinematics, one option per run for discharge and carry-back alike (project decision):
/// classical, centroid speed V_c = V_b (default); or rigid rotation with the belt, V_c = omega R.
enum class BurdenKinematics { classical, rigid_rotation };
const char* name_of(BurdenKinematics k);

/// The belt on the head pulley.
struct BeltWrap {
  double R_s = 0.0;                    ///< belt-surface radius R_h + belt thickness [m]
  double V_b = 0.0;                    ///< belt speed [m/s]
  double theta_0 = 0.0;                ///< start of the wrap, -alpha_b (tangent point) [rad]
  double theta_end = std::numbers::pi; ///< end of the wrap, 180 deg for a horizontal return [rad]
  BurdenKinematics kinematics = BurdenKinematics::classical;
};

/// sigma_hold = min(sigma_WA(belt), sigma_IPA, tau_wa / tan phi_w) (project decision; tau_wa /
/// tan 0 = +infinity). sigma_WA and sigma_IPA may be +infinity (not measured), not all three.
double holding_strength(double sigma_WA, double sigma_IPA, double tau_wa, double phi_w);

/// The ore film on the belt.
struct BeltFilm {
  std::string key = "carry_back"; ///< prefix of InputError keys
  double rho = 0.0;               ///< rho_bulk [kg/m^3]
  double phi_w = 0.0;             ///< belt-ore wall friction angle [rad]
  double tau_wa = 0.0;            ///< belt-ore wall adhesion [Pa]
  double sigma_hold = 0.0;        ///< holding (tensile) strength, see holding_strength() [Pa]
};

// ---- carry-back film ----

enum class CarryBackStatus {
  film,          ///< 0 < t_bc < t_max stays on the belt through the wrap
  clean,         ///< t_bc = 0 (e.g. sigma_hold = 0 where the tension demand is positive)
  held_to_t_max, ///< no thickness up to t_max sheds within the wrap (t_bc reported as t_max)
};
const char* name_of(CarryBackStatus s);

struct CarryBackResult {
  CarryBackStatus status = CarryBackStatus::clean;
  double t_bc = 0.0;            ///< [m]
  double theta_governing = 0.0; ///< wrap position where the held thickness is least [rad]
  BondCriterion governs = BondCriterion::none; ///< tension or shear (none when held_to_t_max)
};

/// Exact element (§2.8): at each wrap position theta (every `theta_step` <= 0.25 deg, plus 180 deg
/// and theta_end), the largest t with rho t kappa (a_c - g cos theta) <= sigma_hold and
/// rho t kappa g |sin theta| <= tau_wa + sigma_n tan phi_w, sigma_n = rho t kappa (g cos theta -
/// a_c), by scan and bisection on t in (0, t_max]; t_bc is the least over theta. a_c = V_b^2 /
/// R_t (classical) or (V_b / R_s)^2 R_t (rigid rotation).
CarryBackResult carry_back_exact(const BeltFilm& film, const BeltWrap& wrap, double g, double t_max,
                                 double theta_step = 0.25 * std::numbers::pi / 180.0);

struct ThinLayerCarryBack {
  /// sigma_hold / (rho (V_b^2 / R_s - g cos theta_e)), theta_e = min(theta_end, 180 deg) [m];
  /// empty when the bracket is <= 0 (no tension demand anywhere in the wrap).
  std::optional<double> t_bc;
  double theta_e = 0.0; ///< wrap position used [rad]
};

/// Thin-layer approximation t << R_s of the tension limit (§2.8). Where shear governs (small
/// tau_wa) only carry_back_exact gives t_bc.
ThinLayerCarryBack carry_back_thin_layer(const BeltFilm& film, const BeltWrap& wrap, double g);

/// Carry-back mass rate m_cb = rho t_bc b_cb V_b [kg/s] the cleaners must remove; b_cb is the
/// width of belt carrying the film [m].
double carry_back_rate(double rho, double t_bc, double b_cb, double V_b);

// ---- adhesion-delayed discharge ----

/// The burden on the belt (§3.1).
struct Burden {
  double rho_bulk = 0.0;     ///< [kg/m^3]
  double h_b = 0.0;          ///< rectangular-equivalent burden height A_b / b_w [m]; 0 = no burden
  std::optional<double> y_c; ///< centroid height above the belt [m]; default h_b / 2
};

enum class DischargeStatus {
  tangent_point, ///< X_eff >= cos theta_0: discharge at the tangent point
  wraps,         ///< discharge at theta_d = acos(X_eff) within the wrap
  carried_back,  ///< no discharge within the wrap: the burden is carried back (severe)
  no_burden,     ///< h_b = 0: the discharge model is skipped
};
const char* name_of(DischargeStatus s);

struct DischargeResult {
  DischargeStatus status = DischargeStatus::no_burden;
  double X = 0.0;                ///< V_c^2 / (g R_b) (0 with no burden)
  double X_eff = 0.0;            ///< X - sigma_hold / (rho_bulk g h_b kappa_b), kappa_b = R_b / R_s
  std::optional<double> theta_d; ///< discharge angle from TDC [rad]
  std::optional<double> theta_d_free; ///< the same without adhesion (sigma_hold = 0) [rad]
  bool delayed_by_adhesion = false;   ///< adhesion moves discharge later or prevents it
};

/// Discharge condition with adhesion (§3.2, the §2 element with t = h_b): tangent point if X_eff
/// >= cos theta_0, theta_d = acos(X_eff) if -1 <= X_eff and acos(X_eff) <= theta_end, otherwise
/// carried back. Needs V_b > 0.
DischargeResult adhesion_delayed_discharge(const Burden& burden, double sigma_hold,
                                           const BeltWrap& wrap, double g);

} // namespace chute::design
