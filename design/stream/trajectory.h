#pragma once
// Stream trajectories from the head pulley (docs/models.md §3.3): no drag and linear drag in
// closed form, quadratic drag with a Reynolds-dependent C_D integrated by CVODE; the lower,
// centroid and upper boundaries; the stream thickness L(t) = mdot / (rho_s b_w |v|); and where the
// stream meets a target polyline (CVODE root finding). Frame: x forward, y up, origin at the
// head-pulley centre; t from discharge [s].

#include "core/provenance.h"
#include "design/stream/discharge.h"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace chute::design {

// ---- air drag ----

enum class DragModel {
  none,      ///< projectile motion [STD]; the CEMA default for coarse, dense ore
  linear,    ///< drag per unit mass -k_l v [STD]
  quadratic, ///< -k |v| v, k = 3 rho_air C_D / (4 rho_p d_p), C_D(Re) of a sphere [PUB-R form]
};
const char* name_of(DragModel m);

struct AirDrag {
  std::string key = "drag"; ///< prefix of InputError keys
  DragModel model = DragModel::none;
  double k_l = 0.0;        ///< linear: drag rate [1/s]
  double rho_air = 1.2;    ///< quadratic: air density [kg/m^3]
  double mu_air = 1.81e-5; ///< quadratic: air viscosity [Pa s]
  double rho_p = 0.0;      ///< quadratic: particle density rho_particle [kg/m^3]
  double d_p = 0.0;        ///< quadratic: particle diameter [m]
};
void validate(const AirDrag& drag);

/// Sphere drag coefficient: (24 / Re)(1 + 0.15 Re^0.687) for Re < 1000, 0.44 above (held at 0.44
/// past Re = 2e5: no drag crisis). Re > 0.
double drag_coefficient(double Re);

/// Drag deceleration per unit velocity D(|v|) [1/s], so that dv/dt = -D v: k_l (linear);
/// 3 rho_air (C_D |v|) / (4 rho_p d_p) (quadratic), with C_D |v| evaluated as
/// (24 mu_air / (rho_air d_p))(1 + 0.15 Re^0.687) in the Stokes branch, finite at |v| = 0.
double drag_rate(const AirDrag& drag, double speed);

// ---- closed forms (also the test oracles) ----

struct FlightState {
  double t = 0.0;
  double x = 0.0, y = 0.0; ///< [m]
  double u = 0.0, w = 0.0; ///< [m/s]
};

/// No drag: x = x_0 + u_0 t, y = y_0 + w_0 t - g t^2 / 2 [STD].
FlightState ballistic(const LaunchState& s, double t, double g = 9.81);

/// No drag, y(x) = y_0 + (x - x_0) tan psi_0 - g (x - x_0)^2 / (2 V_d^2 cos^2 psi_0), the CEMA
/// tangent-line construction [STD]. Needs u_0 != 0.
double ballistic_height(const LaunchState& s, double x, double g = 9.81);

/// Linear drag: x = x_0 + (u_0 / k_l)(1 - e^(-k_l t)),
/// y = y_0 + ((w_0 + g / k_l) / k_l)(1 - e^(-k_l t)) - g t / k_l [STD]; for k_l t < 1e-3 the
/// series x_0 + u_0 t (1 - k_l t / 2), y_0 + w_0 t (1 - k_l t / 2) - (g t^2 / 2)(1 - k_l t / 3).
FlightState linear_drag(const LaunchState& s, double k_l, double t, double g = 9.81);

// ---- integrated trajectories ----

struct Point2 {
  double x = 0.0, y = 0.0; ///< [m]
};

/// A surface the stream may meet, as a polyline of >= 2 points in the trajectory frame (a line
/// segment is two points): a chute plate, the receiving belt, a rock-box surface.
struct Target {
  std::string key = "target";
  std::vector<Point2> polyline;
};

/// The stream carried along a trajectory, for L(t) = mdot / (rho_s b_w |v|).
struct StreamCarried {
  double mdot = 0.0;  ///< [kg/s]
  double rho_s = 0.0; ///< stream density [kg/m^3]
  double b_w = 0.0;   ///< stream width (no lateral spreading) [m]
};

struct TrajectoryOptions {
  double g = 9.81;
  double t_max = 10.0;            ///< flight time after which a stream is given up [s]
  double output_interval = 0.005; ///< station spacing in time [s]
  double rtol = 1e-10, atol = 1e-12;
};

enum class TrajectoryStatus {
  hits,          ///< met the target
  misses_target, ///< passed below or beyond the target, or flew t_max without meeting it
  free_flight,   ///< no target given: flown for t_max
};
const char* name_of(TrajectoryStatus s);

struct TrajectoryStation {
  double t = 0.0;
  double x = 0.0, y = 0.0;
  double u = 0.0, w = 0.0;
  double speed = 0.0; ///< |v| [m/s]
  double L = 0.0;     ///< stream thickness mdot / (rho_s b_w |v|) [m]
};

struct TargetHit {
  TrajectoryStation at;     ///< the stream where it meets the target
  std::size_t segment = 0;  ///< polyline segment i (from point i to i + 1)
  double along = 0.0;       ///< distance from point i along the segment [m]
  double impingement = 0.0; ///< angle between the velocity and the segment, 0..90 deg [rad]
};

struct Trajectory {
  TrajectoryStatus status = TrajectoryStatus::free_flight;
  std::vector<TrajectoryStation> stations; ///< every output_interval, and the last point
  std::optional<TargetHit> hit;
  bool reynolds_beyond_range = false; ///< quadratic drag reached Re >= 2e5 (C_D held at 0.44)
  Provenance provenance = Provenance::standard; ///< STD; PUB-R with quadratic drag
};

/// Flies one stream element from `launch` with CVODE (state x, y, u, w; every drag model) until
/// it meets the target (a root of the signed distance to a segment's line, accepted where it lies
/// on the segment), drops below the target's lowest point, passes beyond its far end, or t_max.
Trajectory fly(const LaunchState& launch, const StreamCarried& stream, const AirDrag& drag,
               const std::optional<Target>& target, const TrajectoryOptions& options = {});

/// Where a flown trajectory's station polyline first crosses another polyline (a chute outline):
/// the station after the crossing and the crossing point.
struct PolylineCrossing {
  std::size_t station = 0;
  Point2 at;
};
std::optional<PolylineCrossing> first_crossing(const Trajectory& t,
                                               const std::vector<Point2>& polyline);

/// The layers that leave the pulley (tangent_point or wrap); a carried-back layer has none.
struct StreamTrajectories {
  std::optional<Trajectory> lower, centroid, upper;
};

/// The lower, centroid and upper boundaries from a head-pulley discharge [PUB: Hastie & Wypych],
/// each from its own discharge point; L uses the burden's mdot and b_w, rho_s defaults to
/// rho_bulk. All three are empty when the burden does not leave (no_transport, carried_back).
StreamTrajectories stream_trajectories(const PulleyDischarge& discharge, const AirDrag& drag,
                                       const std::optional<Target>& target,
                                       const TrajectoryOptions& options = {},
                                       std::optional<double> rho_s = std::nullopt);

} // namespace chute::design
