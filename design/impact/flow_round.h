#pragma once
// The "flow-round" zone (docs/models.md §4.5) [DER, pending confirmation against Korzen 1988
// as reproduced by Hastie & Wypych 2010]: instead of losing its normal momentum in one impulse
// (§4.4), the stream turns smoothly onto the plate through phi_imp on a concave path of mean
// radius R_OZ. In 2-D the concave closed form of §4.3 applies (written here locally); the
// gravity-free limit v_a = v_p exp(-mu_f phi_imp) is used in 3-D. Both models are reported side
// by side: the impact model gives the lower exit speed, the flow-round model the higher one.
//
// theta is the angle of the stream's tangent from the vertical (0 = straight down), increasing
// along the turn: theta = theta_0 + phi_f, phi_f in [0, phi_imp]. SI units; angles in rad.

#include "core/provenance.h"
#include "design/impact/impact_plate.h"

#include <optional>
#include <string>
#include <vector>

namespace chute::design {

/// Concave turn of radius R with constant mu (§4.3), theta the tangent from the vertical:
/// v^2 = [2gR/(1+4mu^2)][(1-2mu^2) sin theta + 3mu cos theta] + K e^(-2 mu theta),
/// K = {v_0^2 - [2gR/(1+4mu^2)][(1-2mu^2) sin theta_0 + 3mu cos theta_0]} e^(2 mu theta_0).
/// Solves v dv/dtheta = gR (cos theta - mu sin theta) - mu v^2 for any theta (also theta < 0:
/// the mirror image of a facing plate that turns the stream down). The value may be negative past
/// a stall. Written as K' e^(-2 mu (theta - theta_0)) so large theta does not overflow.
double concave_turn_v2(double v_0, double theta_0, double theta, double mu, double R, double g);

/// Gravity-free limit (v_p^2 >> g R_OZ), also used in 3-D: v_a = v_p exp(-mu_f phi_imp).
double flow_round_gravity_free_v_a(double v_p, double mu_f, double phi_imp);

struct FlowRoundInput {
  std::string key = "flow_round"; ///< prefix of InputError keys (`flow_round.R_OZ`)
  double mdot = 0.0;              ///< mass flow rate [kg/s]; 0 = no stream (status no_stream)
  double rho_s = 0.0;             ///< stream density rho_s [kg/m^3]
  double b_w = 0.0;               ///< stream width b_w [m]
  double v_p = 0.0;               ///< v_p, entry speed [m/s]
  double mu_f = 0.0;              ///< mu_f: mu_w over a clean plate, mu_int over a dead zone
  std::optional<double> R_OZ;     ///< R_OZ, mean turn radius [m]; default h_p [DER]
  double g = 9.81;                ///< [m/s^2]
  int stations = 33;              ///< points of the pressure profile along the turn, >= 2
};

enum class FlowRoundStatus {
  exits,     ///< the stream leaves the turn at v_a > 0 along the plate
  stalls,    ///< v^2 reached 0 inside the turn (at phi_f_end): build-up risk, v_a = 0
  separates, ///< g sin theta + v^2 / R_OZ < 0 at phi_f_end: gravity pulls the stream off the turn
  misses_plate, ///< the stream does not reach the plate (phi_imp <= 0)
  no_stream,    ///< mdot = 0: nothing to turn, the model is skipped
};
const char* name_of(FlowRoundStatus s);

enum class FlowRoundModel {
  concave_closed_form, ///< 2-D: §4.3 concave solution with gravity
  gravity_free,        ///< 3-D: v = v_p exp(-mu_f phi_f), p = rho_s h v^2 / R_OZ
};
const char* name_of(FlowRoundModel m);

/// One station of the turn.
struct FlowRoundStation {
  double phi_f = 0.0; ///< phi_f, angle turned so far [rad]
  double theta = 0.0; ///< theta_0 + phi_f (gravity-free model: theta_0 = 0) [rad]
  double v = 0.0;     ///< [m/s]
  double h = 0.0;     ///< stream thickness mdot / (rho_s b_w v) [m]
  /// p(phi_f) = rho_s h (g sin theta + v^2 / R_OZ) (gravity-free: rho_s h v^2 / R_OZ) [Pa]
  double p = 0.0;
};

struct FlowRoundResult {
  FlowRoundStatus status = FlowRoundStatus::no_stream;
  FlowRoundModel model = FlowRoundModel::concave_closed_form;
  double phi_imp = 0.0; ///< phi_imp, the turn angle [rad]
  /// 2-D facing plate with alpha_p + beta_p > 90 deg: the stream is turned down through the
  /// vertical, theta_0 = alpha_p - 90 deg < 0 (mirror image).
  bool turned_down = false;
  double theta_0 = 0.0, theta_1 = 0.0; ///< theta at entry and exit (theta_1 = theta_0 + phi_imp)
  double A_p = 0.0;                    ///< A_p = mdot / (rho_s v_p), entry cross-section [m^2]
  double h_p = 0.0;                    ///< h_p = A_p / b_w [m]
  double R_OZ = 0.0;                   ///< R_OZ used [m]
  /// v_a, exit speed: > 0 for exits, 0 for stalls; empty for separates, misses_plate, no_stream.
  std::optional<double> v_a;
  std::optional<double> A_a, h_a;  ///< A_a = mdot / (rho_s v_a), h_a = A_a / b_w; exits only
  double v_a_gravity_free = 0.0;   ///< v_p exp(-mu_f phi_imp), for every status with a stream
  std::optional<double> phi_f_end; ///< where the stream stalled or separated [rad]
  /// Pressure along the turn, evenly in phi_f over [0, phi_imp] (exits) or up to phi_f_end
  /// (a stall point itself is left out: h is unbounded there).
  std::vector<FlowRoundStation> profile;
  /// The §4.4 impact model at the same phi_imp with mu = mu_f and C_R = 1, for comparison.
  ImpactExit impact;
  Provenance provenance = Provenance::derived;
};

/// 2-D flow-round zone with the concave closed form: theta_0 = 90 deg - alpha_p, theta_1 =
/// theta_0 + phi_imp (plate sloping away, or facing with alpha_p + beta_p <= 90 deg); mirror image
/// theta_0 = alpha_p - 90 deg, theta_1 = 90 deg - beta_p for a facing plate with alpha_p + beta_p >
/// 90 deg. Throws InputError naming `input.key + ".field"` (R_OZ <= 0, b_w <= 0, ...).
FlowRoundResult flow_round(const FlowRoundInput& input, double alpha_p, double beta_p,
                           PlateFacing facing);

/// 3-D flow-round zone, gravity-free: phi_imp from impact_geometry(), v(phi_f) = v_p
/// exp(-mu_f phi_f). Never stalls or separates (v > 0 for finite mu_f).
FlowRoundResult flow_round(const FlowRoundInput& input, const StreamDirection& stream,
                           const PlateOrientation& plate);

} // namespace chute::design
