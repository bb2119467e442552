#pragma once
// Rock boxes (docs/models.md §5) [DER geometry; the thesis relations for W_s, W_d, gamma_s
// and gamma_d were not found]: a ledge with a horizontal floor of width W_rb (lip to back wall)
// and a lip of height h_s retains a static zone whose free surface rises from the lip crest at
// the static shear angle gamma_s; the stream lands on it and a dynamic layer flows back over the
// lip. Sizing: the impact point of the trajectory on the static surface (bisection), the impact
// with mu_int (§4.4; the facing-plate case when the stream travels toward the back wall), the
// flow down the static surface (straight chute, constant mu, §4.2) with the dynamic layer's depth
// and speed solved to a consistent fixed point, the self-draining, clearance and lip-capacity
// checks, and a recommendation.
//
// Rock-box frame: x horizontal from the lip crest toward the back wall, y up from the floor [m].
// SI units; angles in rad.

#include "core/provenance.h"
#include "design/impact/impact_plate.h"

#include <cstddef>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace chute::design {

// ---- static zone ----

enum class StaticZoneLimit {
  back_wall, ///< W_s = W_rb: the static surface runs to the back wall
  height,    ///< W_s = (H_avail - h_s) / tan gamma_s < W_rb: the zone fills to H_avail
  no_room,   ///< H_avail <= h_s or W_rb = 0: no static zone (W_s = 0)
};
const char* name_of(StaticZoneLimit l);

struct StaticZone {
  double W_rb = 0.0;    ///< W_rb, floor width from the lip to the back wall [m]
  double h_s = 0.0;     ///< h_s, lip height above the floor [m]
  double H_avail = 0.0; ///< H_avail, clear height above the floor the static zone may fill [m]
  double gamma_s = 0.0; ///< gamma_s, static shear angle [rad]
  double W_s = 0.0;     ///< W_s = min(W_rb, (H_avail - h_s) / tan gamma_s), >= 0 [m]
  StaticZoneLimit limit = StaticZoneLimit::no_room;
  /// y_s(x) = h_s + x tan gamma_s: the static surface for 0 <= x <= W_s (the line elsewhere) [m].
  double y(double x) const;
  double y_back() const { return y(W_s); } ///< y_s(W_s), top of the static zone [m]
};

/// Static zone geometry. Throws InputError naming `key + ".W_rb"`, `.h_s`, `.H_avail`,
/// `.gamma_s` (0 < gamma_s < 90 deg: W_s divides by tan gamma_s).
StaticZone static_zone(double W_rb, double h_s, double H_avail, double gamma_s,
                       const std::string& key = "rock_box");

// ---- trajectory and impact point ----

/// A point of the stream's path in the rock-box frame, in flight order, with its speed.
struct TrajectoryPoint {
  double x = 0.0, y = 0.0; ///< [m]
  double v = 0.0;          ///< speed [m/s], interpolated linearly along a segment
};

/// The path as y(x) between x_start and x_end (the stream travels from x_start to x_end), with
/// the speed from energy conservation, v^2 = v_start^2 + 2 g (y(x_start) - y(x)) (no drag).
struct ExplicitTrajectory {
  std::function<double(double x)> y;
  double x_start = 0.0, x_end = 0.0; ///< [m], x_start != x_end
  double v_start = 0.0;              ///< speed at x_start [m/s]
  double g = 9.81;
  int samples = 2000; ///< sign scan of y(x) - y_s(x) before bisection, >= 2
};

enum class ImpactPointStatus {
  on_static_surface, ///< 0 < x_imp <= W_s - margin: the stream lands on retained material
  beyond_margin,     ///< W_s - margin < x_imp <= W_s: too close to the back wall (or at the lip)
  misses,            ///< the path never comes down onto y_s(x) with 0 <= x <= W_s
};
const char* name_of(ImpactPointStatus s);

struct RockBoxImpactPoint {
  ImpactPointStatus status = ImpactPointStatus::misses;
  double x = 0.0, y = 0.0;      ///< impact point x_imp, y_s(x_imp) (0 on a miss) [m]
  double alpha_p = 0.0;         ///< alpha_p, path angle below horizontal at the impact [rad]
  bool toward_back_wall = true; ///< travelling in +x: the static surface faces the stream
  double v = 0.0;               ///< speed at the impact [m/s]
  std::size_t segment = 0;      ///< polyline: index of the segment that crosses the surface
};

/// First crossing from above of the polyline with the static surface, found per segment by
/// bisection on y(u) - y_s(x(u)); crossings of the extended line outside 0 <= x <= W_s do not
/// count. Needs >= 2 points. Keys: `key + ".trajectory[i].x"`, `.y`, `.v`, `key + ".margin"`.
RockBoxImpactPoint find_impact_point(const StaticZone& zone,
                                     std::span<const TrajectoryPoint> polyline, double margin,
                                     const std::string& key = "rock_box");

/// The same for y(x): a sign scan on `samples` steps, then bisection on y(x) - y_s(x); the path
/// angle from a central difference of y.
RockBoxImpactPoint find_impact_point(const StaticZone& zone, const ExplicitTrajectory& path,
                                     double margin, const std::string& key = "rock_box");

// ---- sizing ----

struct RockBoxInput {
  std::string key = "rock_box"; ///< prefix of InputError keys (`rock_box.gamma_s`)
  double W_rb = 0.0;            ///< W_rb [m], >= 0
  double h_s = 0.0;             ///< h_s [m], >= 0
  double H_avail = 0.0;         ///< H_avail, height the static zone may fill [m]
  double gamma_s = 0.0;         ///< gamma_s, 0 < gamma_s < 90 deg (measured, or about eps_s)
  /// gamma_d, dynamic angle of the flowing layer's free surface; default atan(mu_int) [DER].
  std::optional<double> gamma_d;
  /// H_clear, clearance above the floor that the top of the dynamic layer over the static zone,
  /// y_s(W_s) + h_d, must stay below [m].
  double H_clear = 0.0;
  double margin = 0.0; ///< impact margin from the end of the static zone: x_imp <= W_s - margin [m]
  double mdot = 0.0;   ///< mass flow rate [kg/s], > 0
  double rho_s = 0.0;  ///< rho_s, stream density [kg/m^3]
  double b_w = 0.0;    ///< b_w, stream width [m]
  double mu_int = 0.0; ///< mu_int, material on material (impact and flow)
  /// Adhesion drag between the dynamic layer and the static zone [Pa]: mu_eff = mu_int + tau_a /
  /// sigma_n with sigma_n = rho_s g h_d cos gamma_s (the adhesion term of §4.1).
  double tau_a = 0.0;
  double C_R = 1.0;          ///< velocity-loss factor of the impact, (0, 1]
  bool wet_sticky = false;   ///< cohesive (wet and sticky) ore: the static zone grows
  std::optional<double> W_d; ///< W_d, measured dynamic-zone width [m]; default x_imp
  double g = 9.81;
};

enum class RockBoxRecommendation {
  suitable,                      ///< lands on the static zone, self-draining, within clearance
  not_self_draining,             ///< the dynamic layer feeds the static zone: run build_up (§4.6)
  overfills_clearance,           ///< y_s(W_s) + h_d > H_clear
  trajectory_misses_static_zone, ///< no impact on the static surface within the margin
  /// Cohesive ore that overfills or does not self-drain: the static zone grows (gamma_s
  /// steepens); prefer a clean impact plate inside the self-cleaning window (§2.7).
  wrong_choice_for_wet_sticky,
  /// The lip cannot pass the throughput: the consistent layer over the lip is deeper than the
  /// room between the lip crest and the incoming stream (or the clearance), h_d > h_lip,max.
  lip_chokes,
};
const char* name_of(RockBoxRecommendation r);

enum class LipFlowStatus {
  reaches_lip, ///< the dynamic layer leaves over the lip at v_lip > 0
  stalls,      ///< it stops on the static surface s_stop from its start
};
const char* name_of(LipFlowStatus s);

/// The dynamic layer's depth and speed, solved together (§5 step 4).
enum class DynamicLayerStatus {
  consistent, ///< h_d = mdot / (rho_s b_w v) and the flow relation hold at one (h_d, v_lip)
  /// No positive speed satisfies both: the layer stops on the static bed (its acceleration down
  /// the bed, g (sin gamma_s - mu_int cos gamma_s) - tau_a / (rho_s h_d), is never positive at the
  /// depth continuity gives), so no lip speed or depth exists.
  no_consistent_solution,
};
const char* name_of(DynamicLayerStatus s);

/// Lumped dynamic layer on the static bed (§5 step 4): one depth h_d for the layer, taken where
/// it is thinnest (fastest), so the adhesion deceleration tau_a / (rho_s h_d) is the largest on
/// the path (conservative for drainage). With k = tau_a b_w / mdot (tau_a / (rho_s h_d) = k v by
/// continuity) and a_f = g (sin gamma_s - mu_int cos gamma_s):
///   accelerating (a_f >= k v_start):  v_lip^2 = v_start^2 + 2 L (a_f - k v_lip),  h_d at v_lip
///                                     (a quadratic in v_lip, solved by TOMS 748 on
///                                     [v_start, sqrt(v_start^2 + 2 L a_f)] to `rel_tol`)
///   decelerating (a_f <  k v_start):  v_lip^2 = v_start^2 + 2 L (a_f - k v_start), h_d at v_start
/// v_lip^2 <= 0: no_consistent_solution, the layer stops s_stop = v_start^2 / (2 (k v_start -
/// a_f)) from its start (0 from rest).
struct DynamicLayer {
  DynamicLayerStatus status = DynamicLayerStatus::no_consistent_solution;
  double v_lip = 0.0;           ///< speed over the lip [m/s] (0 without a solution)
  std::optional<double> h_d;    ///< layer depth normal to the bed, mdot / (rho_s b_w v) [m]
  double v_drag = 0.0;          ///< the speed at which the depth (and the drag) is taken [m/s]
  double a_friction = 0.0;      ///< a_f = g (sin gamma_s - mu_int cos gamma_s) [m/s^2]
  double k_adhesion = 0.0;      ///< k = tau_a b_w / mdot [1/s]
  std::optional<double> s_stop; ///< stall distance from the flow start [m]
  double residual = 0.0; ///< |v^2 - v_start^2 - 2 L (a_f - k v_drag)| at the solution [m^2/s^2]
  int iterations = 0;    ///< TOMS 748 function evaluations (0 when closed form)
};

/// Relative tolerance of the fixed point on v_lip.
inline constexpr double dynamic_layer_rel_tol = 1e-12;

/// The fixed point above for a layer that starts at v_start >= 0 and flows L >= 0 down a bed at
/// gamma_s (inputs already validated by rock_box()).
DynamicLayer dynamic_layer(double v_start, double L, double gamma_s, double mu_int, double tau_a,
                           double mdot, double rho_s, double b_w, double g);

struct RockBoxResult {
  RockBoxRecommendation recommendation = RockBoxRecommendation::trajectory_misses_static_zone;
  StaticZone zone;
  RockBoxImpactPoint impact_point;
  // The rest is filled only when the stream lands on the static surface (status
  // on_static_surface or beyond_margin).
  PlanarImpact impact;  ///< impact on the static surface (alpha_p against gamma_s)
  ImpactExit exit;      ///< v_out with mu = mu_int and C_R
  double gamma_d = 0.0; ///< gamma_d used [rad]
  double W_d = 0.0;     ///< W_d: the input, else x_imp [m]
  /// The dynamic layer solved to a consistent (h_d, v_lip) (see DynamicLayer).
  DynamicLayer layer;
  /// h_d = layer.h_d: the consistent depth of the dynamic layer normal to the bed; empty when
  /// it has no consistent solution (it stalls on the static surface) [m].
  std::optional<double> h_d;
  double shear_band_length = 0.0; ///< interface of the zones from the impact to the lip crest [m]
  double mu_eff = 0.0; ///< mu_int + tau_a / (rho_s g h_d cos gamma_s) (mu_int when h_d is empty)
  double drain_angle = 0.0; ///< atan(mu_eff) [rad]
  /// gamma_s > atan(mu_eff) and the layer reaches the lip (from a stalled impact, from rest).
  bool self_draining = false;
  /// A stream turned up the static surface climbs s_up = v_out^2 / (2 g (sin gamma_s + mu_eff cos
  /// gamma_s)) and returns from rest; true when the climb reaches the end of the static zone.
  bool climbs_to_back_wall = false;
  double flow_start_x = 0.0; ///< where the flow toward the lip starts (x_imp, or the climb's top)
  double flow_length = 0.0;  ///< flow_start_x / cos gamma_s, along the static surface [m]
  LipFlowStatus lip_status = LipFlowStatus::stalls;
  double v_lip = 0.0;            ///< speed over the lip (0 when it stalls) [m/s]
  std::optional<double> s_stop;  ///< stall distance from the flow start [m]
  std::optional<double> h_d_lip; ///< mdot / (rho_s b_w v_lip) when it reaches the lip [m]
  /// Highest point of the dynamic layer's free surface: y_s(flow_start_x) + h_d / cos gamma_s,
  /// the consistent depth measured vertically over the static bed where the layer starts [m].
  std::optional<double> top_of_dynamic_layer;
  bool overfills = false; ///< top_of_dynamic_layer > H_clear
  /// Room over the lip crest: min(H_clear, y of the incoming path at x = 0) - h_s, vertical [m].
  double lip_room = 0.0;
  /// h_lip,max = lip_room cos gamma_s, the deepest layer the lip passes (normal to the bed) [m].
  double lip_depth_max = 0.0;
  /// The lip's discharge capacity: mdot_cap = rho_s b_w h_lip,max v(h_lip,max), v^2 = v_start^2 +
  /// 2 L (a_f - tau_a / (rho_s h_lip,max)) (0 when that is <= 0) [kg/s].
  double lip_capacity = 0.0;
  bool lip_chokes = false; ///< mdot > lip_capacity
  Provenance provenance = Provenance::derived;
};

/// Sizing of §5 for a polyline trajectory. Throws InputError naming `input.key + ".field"`
/// (gamma_s <= 0 or >= 90 deg, negative widths, b_w <= 0, ...).
RockBoxResult rock_box(const RockBoxInput& input, std::span<const TrajectoryPoint> trajectory);
/// The same for y(x).
RockBoxResult rock_box(const RockBoxInput& input, const ExplicitTrajectory& trajectory);

} // namespace chute::design
