#pragma once
// Chute flow (docs/models.md §4.1-4.3): a stream of thickness h = mdot / (rho_s b_w v)
// sliding on straight, concave and convex constant-radius segments and on a general profile
// (segments chained with a continuous slope, including transitions of linearly varying
// curvature), with Coulomb friction, side-wall friction through mu_E(v) [PUB-R, Roberts 2003] and
// an adhesion drag tau_wa / (rho_s h) [DER], integrated by CVODE in arc length s. Stall,
// separation from a convex surface and the segment ends are CVODE roots or stop points. The
// closed forms of §4.2-4.3 are separate functions: the test oracles.
//
// psi is the local slope below horizontal [rad]; curvature kappa > 0 is concave (centre of
// curvature on the stream side: the stream is pressed on), kappa < 0 convex. Frame: x forward,
// y up [m].

#include "core/provenance.h"
#include "design/stream/discharge.h" // LaunchState

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace chute::design {

// ---- profile ----

struct ChuteSegment {
  enum class Kind {
    straight,   ///< kappa = 0
    concave,    ///< kappa = +1 / R
    convex,     ///< kappa = -1 / R
    transition, ///< kappa varies linearly from kappa_start to kappa_end (a clothoid)
  };
  Kind kind = Kind::straight;
  double length = 0.0;      ///< arc length [m]
  double R = 0.0;           ///< concave, convex: radius [m]
  double kappa_start = 0.0; ///< transition: signed curvature at its start [1/m]
  double kappa_end = 0.0;   ///< transition: signed curvature at its end [1/m]

  static ChuteSegment straight(double length);
  /// An arc of radius R turning the stream by `turn` > 0 [rad]: length R turn.
  static ChuteSegment concave(double R, double turn);
  static ChuteSegment convex(double R, double turn);
  static ChuteSegment transition(double length, double kappa_start, double kappa_end);

  /// Signed curvature at arc length s from the segment start [1/m].
  double curvature(double s) const;
};
const char* name_of(ChuteSegment::Kind k);

/// Segments chained with a continuous tangent from the entry point and slope.
struct ChuteProfile {
  std::string key = "chute"; ///< prefix of InputError keys
  double psi_0 = 0.0;        ///< slope below horizontal at the entry [rad], |psi_0| <= 180 deg
  double x_0 = 0.0, y_0 = 0.0;
  std::vector<ChuteSegment> segments;
  /// The stream runs on the underside of the surface (a hood): gravity pulls it off, so the normal
  /// force per unit mass is kappa v^2 - g cos psi, and a concave segment (the surface on the
  /// outside of the turn, kappa > 0) turns the stream downward (psi grows). On top (the default):
  /// g cos psi + kappa v^2, and a concave segment turns it upward (psi falls).
  bool underside = false;
};

/// A straight chute at inclination theta_c below horizontal, of length `length`.
ChuteProfile straight_chute(double theta_c, double length);
/// A concave curve of radius R from theta_0 to theta_1 > theta_0, theta the tangent's angle from
/// the vertical (psi = 90 deg - theta), as in §4.3.
ChuteProfile concave_chute(double R, double theta_0, double theta_1);
/// A convex curve of radius R from theta_0 to theta_1 > theta_0, theta the radius' angle from the
/// vertical (= the slope below horizontal), as in §4.3.
ChuteProfile convex_chute(double R, double theta_0, double theta_1);

// ---- stream and friction ----

struct ChuteInflow {
  std::string key = "inflow";
  double mdot = 0.0;  ///< [kg/s]; 0 = no stream (no_stream)
  double rho_s = 0.0; ///< stream density, by default rho_bulk [kg/m^3]
  double b_w = 0.0;   ///< stream width = chute width between side walls [m]
  double v_0 = 0.0;   ///< entry speed along the chute [m/s], > 0
};

struct ChuteFriction {
  std::string key = "friction";
  double mu = 0.0;        ///< wall friction coefficient tan phi_w of the ore on the liner
  double K_v = 0.0;       ///< side-wall to base pressure ratio (0: no side-wall friction)
  double lambda_sw = 1.0; ///< 1 hydrostatic side pressure, 2 uniform [PUB-R: Roberts 2003]
  double tau_wa = 0.0;    ///< adhesion drag stress on the base [Pa] [DER]
};

/// mu_E = mu (1 + lambda_sw K_v mdot / (rho_s b_w^2 v)) [PUB-R, Roberts 2003]; v > 0.
double equivalent_friction(const ChuteFriction& f, double mdot, double rho_s, double b_w, double v);

// ---- closed forms (§4.2-4.3), the test oracles ----

/// Straight chute, constant mu_E: v^2 = v_0^2 + 2 g s (sin theta_c - mu_E cos theta_c) (may be
/// negative past the stall point).
double straight_chute_v2(double v_0, double theta_c, double mu_E, double s, double g = 9.81);
/// Stall distance v_0^2 / (2 g (mu_E cos theta_c - sin theta_c)); empty if theta_c >= atan mu_E.
std::optional<double> straight_chute_stall_distance(double v_0, double theta_c, double mu_E,
                                                    double g = 9.81);

/// v dv/ds = a - b / v on a straight chute with side walls: a = g (sin theta_c - mu cos theta_c),
/// b = g mu cos theta_c lambda_sw K_v mdot / (rho_s b_w^2).
struct SideWallCoefficients {
  double a = 0.0; ///< [m/s^2]
  double b = 0.0; ///< [m^2/s^3]
  /// v* = b / a, the unstable equilibrium speed (a > 0 and b > 0) [m/s].
  std::optional<double> v_star() const;
};
SideWallCoefficients side_wall_coefficients(double theta_c, const ChuteFriction& f, double mdot,
                                            double rho_s, double b_w, double g = 9.81);

/// s(v) - s(v_0) for v dv/ds = a - b/v [PUB-R form, closed form derived in the reference]:
/// [(w^2 - w_0^2)/2 + 2b (w - w_0) + b^2 ln(w / w_0)] / a^3, w = a v - b; the series
/// [(v_0^3 - v^3)/3 + a (v_0^4 - v^4)/(4b) + a^2 (v_0^5 - v^5)/(5 b^2)] / b when a = 0 or
/// |a v_0 / b| < 1e-3; (v^2 - v_0^2) / (2a) when b = 0. Empty when v cannot be reached from v_0
/// (the stream decelerates and v > v_0, accelerates and v < v_0, or sits at v* = b/a).
/// v = 0 gives the stall distance.
std::optional<double> side_wall_distance(const SideWallCoefficients& c, double v_0, double v);

/// Concave curve, constant mu (§4.3), theta the tangent from the vertical:
/// v^2 = [2gR/(1+4mu^2)][(1-2mu^2) sin theta + 3mu cos theta] + K e^(-2 mu theta).
double concave_v2(double v_0, double theta_0, double theta, double mu, double R, double g = 9.81);
/// Convex curve, constant mu (§4.3), theta the radius from the vertical:
/// v^2 = [2gR/(1+4mu^2)][(2mu^2-1) cos theta - 3mu sin theta] + K e^(2 mu theta).
double convex_v2(double v_0, double theta_0, double theta, double mu, double R, double g = 9.81);
/// First theta in (theta_0, theta_1] where the closed-form v^2 reaches 0 (scan and bisection).
std::optional<double> concave_stall_angle(double v_0, double theta_0, double theta_1, double mu,
                                          double R, double g = 9.81);
std::optional<double> convex_stall_angle(double v_0, double theta_0, double theta_1, double mu,
                                         double R, double g = 9.81);
/// First theta in [theta_0, theta_1] where v^2 >= g R cos theta: the stream leaves the convex
/// surface (theta_0 itself when it cannot even start on it).
std::optional<double> convex_separation_angle(double v_0, double theta_0, double theta_1, double mu,
                                              double R, double g = 9.81);

// ---- integrated flow ----

struct FlowOptions {
  double g = 9.81;
  double v_stall = 1e-3;         ///< the stream has stalled when v falls to this [m/s]
  int stations_per_segment = 50; ///< output stations per segment (evenly in s), plus the ends
  double rtol = 1e-10, atol = 1e-12;
};

enum class FlowStatus {
  exits,      ///< reached the end of the profile
  stall,      ///< v fell to v_stall: blockage risk
  separation, ///< the normal force g cos psi + kappa v^2 reached 0: the stream leaves (convex)
  no_stream,  ///< mdot = 0: no stream, the model is skipped (the adhesion drag would be infinite)
};
const char* name_of(FlowStatus s);

struct FlowStation {
  double s = 0.0;          ///< arc length from the profile entry [m]
  double x = 0.0, y = 0.0; ///< [m]
  double psi = 0.0;        ///< slope below horizontal [rad]
  double v = 0.0;          ///< [m/s]
  double h = 0.0;          ///< stream thickness mdot / (rho_s b_w v) [m]
  double p = 0.0;          ///< normal pressure on the base rho_s h (g cos psi + kappa v^2) [Pa]
  double mu_E = 0.0;       ///< equivalent friction at v
  std::size_t segment = 0; ///< segment index
  double kappa = 0.0;      ///< curvature of the segment at the station (0 on a straight) [1/m]
};

struct ChuteFlowResult {
  FlowStatus status = FlowStatus::no_stream;
  std::vector<FlowStation> stations;
  FlowStation end;         ///< where the flow ended: exit, stall or separation point
  std::size_t segment = 0; ///< segment where it ended
  /// Stall: the closed-form location of v = 0 in the stalling segment from its entry speed, where
  /// one exists (straight: constant mu_E or the side-wall form; concave or convex without side
  /// walls: bisection on v^2(theta)); tau_wa > 0 has none [m from the profile entry].
  std::optional<double> s_stall_closed_form;
  Provenance provenance = Provenance::standard; ///< STD straight; PUB-R curves or side walls; DER
                                                ///< with tau_wa
  /// Position and velocity at `end`, the start of a §3.3 trajectory after separation or exit.
  LaunchState launch() const;
};

/// Integrates v dv/ds = g sin psi - mu_E(v) (g cos psi + kappa v^2) - tau_wa / (rho_s h) along the
/// profile (state E = v^2 / 2, x, y, psi; one CVODE run per segment). Throws InputError for bad
/// input (b_w <= 0, v_0 <= 0, mu < 0, an empty profile, ...).
ChuteFlowResult chute_flow(const ChuteProfile& profile, const ChuteInflow& inflow,
                           const ChuteFriction& friction, const FlowOptions& options = {});

} // namespace chute::design
