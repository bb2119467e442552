#pragma once
// Head-chute (hood and spoon) design in the vertical plane of the feed belt [DER procedure on STD
// and PUB-R models]. The stream leaves the head pulley (§3.2), flies (§3.3), meets a circular hood
// at a small impingement angle and runs round its underside, falls freely from the hood's lip,
// meets a circular spoon at a small impingement angle and is turned onto the receiving belt. The
// free parameters (hood entry point and radius, hood exit slope, spoon radius, spoon exit slope)
// are chosen by a documented search (docs/models.md §4.8) under named constraints; every candidate
// is evaluated with closed forms, and the chosen one is verified by the CVODE chute-flow model with
// side walls and adhesion. Frame: x forward, y up, origin at the head-pulley centre; psi is a
// slope below horizontal.

#include "design/buildup/build_up.h"
#include "design/flow/chute_flow.h"
#include "design/head_chute/surface_adhesion.h"
#include "design/stream/discharge.h"
#include "design/stream/stream_width.h"
#include "design/stream/trajectory.h"

#include <optional>
#include <string>
#include <vector>

namespace chute::design {

/// The receiving belt, running forward (+x) in the same vertical plane.
struct ReceivingBelt {
  double speed = 0.0;     ///< V_b of the receiving belt [m/s]
  double surface_y = 0.0; ///< height of its carrying surface below the pulley centre (< 0) [m]
  double x_min = 0.0;     ///< the loading zone: the spoon lip must lie in [x_min, x_max] [m]
  double x_max = 0.0;
  /// The spoon lip's height above the top of the burden the stream lays on this belt [m].
  double clearance = 0.1;
};

/// The ore on the chosen liner, as the chute sees it.
struct ChuteLiner {
  std::string name;
  double mu_w = 0.0;           ///< tan(phi_w) of the ore on the liner
  double tau_wa = 0.0;         ///< wall adhesion, acting as a base drag on the moving stream [Pa]
  double critical_angle = 0.0; ///< the liner's critical angle for this ore (§2.12) [rad]
  double K_v = 0.4;            ///< side-wall to base pressure ratio [PUB-R: Roberts 2003, 0.4-0.6]
};

/// Bounds of the free parameters and the fixed choices; defaults are typical practice.
struct HeadChuteLimits {
  double impingement = 5.0 * 3.141592653589793 / 180.0; ///< hood and spoon impingement angle [rad]
  double hood_entry_min = 0.3; ///< the hood starts at least this far beyond the pulley's face [m]
  /// And at most this far [m]: wide enough that the free-fall limit, not this range, decides how
  /// far out the hood catches the stream.
  double hood_entry_max = 4.0;
  /// [m]; wide: the stream's contact with the hood (v^2/R >= g cos psi), not this range, bounds
  /// the radius.
  double hood_radius_min = 0.8, hood_radius_max = 8.0;
  double hood_exit_min = 60.0 * 3.141592653589793 / 180.0; ///< hood lip slope range [rad]
  double hood_exit_max = 89.0 * 3.141592653589793 / 180.0;
  double spoon_radius_min = 0.8, spoon_radius_max = 5.0; ///< [m]
  /// Above the angle sliding with adhesion needs at the lip (§4.8 constraint (d)); the search's
  /// flattest lip is phi_w plus this [rad].
  double spoon_exit_margin = 2.0 * 3.141592653589793 / 180.0;
  double spoon_exit_max = 60.0 * 3.141592653589793 / 180.0; ///< steepest spoon lip [rad]
  /// Largest vertical drop of the stream's upper boundary from its discharge point to where the
  /// deflector (hood or impact plate) meets it [m] (§4.8 constraint (a); project default,
  /// unpublished: catch the stream near the top of its trajectory, docs/models.md §4.8).
  double max_free_fall_to_hood = 1.0;
  /// Largest speed normal to the receiving belt where the stream lands, including the fall from
  /// the lip to the belt [m/s] (§4.8 constraint (b); project default, unpublished).
  double max_landing_normal_speed = 5.5;
  /// Band of r = v_exit cos(beta_exit) / V_b2, the along-belt speed over the belt speed (§4.8
  /// constraint (c); project default, unpublished, docs/models.md §4.8).
  double speed_ratio_min = 0.9, speed_ratio_max = 1.1;
  int grid = 5; ///< grid points per free parameter in the search
  /// Length of the spoon's straight back plate [m]; empty: half the fall from the hood's lip to
  /// the spoon, the longest that stays clear of the stream under the hood (below an impact plate
  /// plate_lead_in); never more than that half.
  std::optional<double> spoon_lead_in;
  /// Length of the straight plate continuing the hood upstream along its entry tangent [m]: a
  /// real stream is coarser and more spread than the burden envelope the hood is fitted to, and
  /// without it the top of the stream flies over the hood's upstream edge (seen in the DEM).
  double hood_extension = 0.5;
};

/// The spoon's lead-in below an impact plate by default [m]: the stream scatters off the plate,
/// and a longer lead-in reaches up into the scatter (docs/models.md §4.8, "Lead-in").
constexpr double plate_lead_in = 0.5;

/// The flat impact plate that replaces the hood (docs/models.md §4.8a): its free parameters' bounds
/// and fixed choices; defaults are typical practice.
struct ImpactPlateLimits {
  /// Where the stream's upper boundary meets the plate, beyond the pulley's face [m].
  double entry_min = 0.3, entry_max = 2.0;
  /// psi_p, the plate's slope below horizontal [rad].
  double slope_min = 55.0 * 3.141592653589793 / 180.0, slope_max = 85.0 * 3.141592653589793 / 180.0;
  /// Largest impact angle phi_imp accepted: bounds the wear and the speed lost [rad].
  double max_impact_angle = 30.0 * 3.141592653589793 / 180.0;
  /// Plate beyond the lower boundary's impact [m].
  double run_out = 0.3;
};

/// What the build-up check at the spoon impact needs (§4.6): the ore's wall and bulk strengths.
struct BuildUpProperties {
  double tau_wa0 = 0.0;   ///< tau_wa at sigma_1c = 0 [Pa]
  double k_wa = 0.0;      ///< d tau_wa / d sigma_1c
  double phi_w = 0.0;     ///< [rad]
  double C_h = 0.0;       ///< cohesion of deposited ore (IYL intercept b) [Pa]
  double phi_t = 0.0;     ///< [rad]
  double mu_int = 0.0;    ///< stream over deposit
  double t_min = 0.0;     ///< granular floor [m]
  double rho_bulk = 0.0;  ///< [kg/m^3]
  double clearance = 0.3; ///< H_max: build-up height at which the spoon is taken as blocked [m]
};

struct HeadChuteInput {
  BeltLoad load;
  HeadPulley pulley;
  AirDrag drag;
  ChuteLiner liner;
  ReceivingBelt receiving;
  double chute_width = 0.0; ///< b_w between the side walls [m]
  double rho_s = 0.0;       ///< stream density [kg/m^3]
  /// The stream's width on hood and spoon; default the flattened burden, capped at chute_width
  /// (design/stream/stream_width.h) [m].
  std::optional<double> stream_width;
  HeadChuteLimits limits;
  /// A flat impact plate instead of the curved hood (§4.8a); the hood's limits then do not apply.
  std::optional<ImpactPlateLimits> impact_plate;
  std::optional<BuildUpProperties> build_up; ///< enables the build-up check at the spoon impact
  /// Enables the bond depth at every station of the designed surfaces and its constraints (§4.8b).
  std::optional<SurfaceAdhesionInput> adhesion;
  double g = 9.81;
};

/// Throws InputError for impossible geometry: a receiving belt above the discharge, a loading zone
/// behind the pulley, negative widths, bounds out of order.
void validate(const HeadChuteInput& input);

/// One constraint of the design, with its margin (>= 0 satisfied).
struct DesignConstraint {
  std::string name; ///< "stream stays on the hood", ...
  /// Empty when the stage it checks was never reached (a stream that stalls before the spoon has
  /// no lip margin): not met, and shown as "-".
  std::optional<double> margin;
  std::string unit; ///< "deg", "m", "m/s"
  /// Set by the search: the margin is within its tolerance of 0 at the optimum, so this
  /// constraint shapes the design (the regime); a change in the set of active constraints is a
  /// change of regime.
  bool active = false;
  bool satisfied() const { return margin && *margin >= 0.0; }
};

/// A free parameter of the search that ends on a bound of its range.
struct ParameterOnBound {
  std::string parameter; ///< "hood radius", ...
  std::string key;       ///< the case-file key of its range
  double value = 0.0;    ///< [SI]
  bool at_max = false;
  /// The bound is physical (nothing beyond it is a chute): `reason` says why; otherwise the
  /// search widened the range up to its hard limit and the objective still pushes past it.
  bool physical = false;
  std::string reason;
};

/// The normal stress of a stream of thickness h on a concave arc of radius R at slope psi:
/// rho_s h (g cos psi + v^2 / R) [Pa] (§4.3).
double stream_normal_stress(double rho_s, double h, double psi, double v, double R,
                            double g = 9.81);

/// A circular arc of the chute in the x-y plane.
struct ChuteArc {
  double centre_x = 0.0, centre_y = 0.0, radius = 0.0;
  double psi_start = 0.0, psi_end = 0.0; ///< slopes below horizontal at its ends [rad]
  double x_start = 0.0, y_start = 0.0, x_end = 0.0, y_end = 0.0;
  bool underside = false; ///< the stream runs below it (hood)
  /// Points along the arc, every `step` [m] of arc length (and both ends).
  std::vector<Point2> points(double step = 0.02) const;
};

/// The flat impact plate as designed (§4.8a), in the x-y plane.
struct FlatImpactPlate {
  Point2 entry;              ///< where the stream's upper boundary meets it [m]
  Point2 impact;             ///< P: where the centroid path meets it, the design's impact point [m]
  Point2 lip;                ///< its lower end, run_out beyond the lower boundary's impact [m]
  double slope = 0.0;        ///< psi_p below horizontal [rad]
  double stream_slope = 0.0; ///< alpha_p of the centroid path at P [rad]
  double phi_imp = 0.0;      ///< psi_p - alpha_p [rad]
  double v_in = 0.0;         ///< centroid speed at P [m/s]
  double v_out = 0.0;        ///< v_in (cos phi_imp - mu_w sin phi_imp), §4.4 [m/s]
  /// The §4.5 flow-round alternative, gravity-free (v_in^2 >> g h): v_in exp(-mu_w phi_imp), the
  /// higher exit speed of a coherent stream; reported beside v_out, which the design uses [m/s].
  double v_out_flow_round = 0.0;
  double pressure = 0.0; ///< p_imp = rho_s v_in^2 sin^2 phi_imp [Pa]
};

struct HeadChuteDesign {
  enum class Status {
    designed,     ///< every constraint met
    constrained,  ///< the best candidate violates a constraint (named in `constraints`)
    no_discharge, ///< the burden is carried back: no stream to design for
  };
  Status status = Status::no_discharge;
  PulleyDischarge discharge;
  StreamTrajectories envelopes; ///< lower, centroid, upper, flown freely
  StreamWidth stream; ///< the stream's width on hood and spoon (thickness, pressure, side walls)
  /// h_rb: depth of the burden the stream lays on the receiving belt at its speed [m].
  double receiving_burden_depth = 0.0;
  ChuteArc hood, spoon;
  /// A straight back plate leading into the spoon along its entry tangent, so that a stream
  /// falling a little behind the predicted path still lands on the spoon [m, two points].
  Point2 spoon_lead_in_start, spoon_lead_in_end;
  /// Upstream end of the hood's extension plate; its other end is the hood entry (x_start,
  /// y_start). Shortened so the stream's upper envelope stays below it; at the entry when the
  /// limit is 0 [m].
  Point2 hood_extension_start;
  /// Set when the design uses a flat impact plate (§4.8a) instead of the hood; `hood` and
  /// `hood_flow` are then empty.
  std::optional<FlatImpactPlate> impact_plate;
  /// The hood (or the impact plate) as built: the extension plate, then the arc, every `step` [m]
  /// along the arc (or the plate down to its lip).
  std::vector<Point2> hood_outline(double step = 0.02) const;
  /// The surface the stream is designed to meet, without the extension: the hood arc, or the
  /// impact plate from its entry to its lip.
  std::vector<Point2> deflector_surface(double step = 0.02) const;
  /// Where the stream's upper boundary meets the deflector, and the deflector's slope there.
  Point2 deflector_entry() const;
  double deflector_entry_slope() const;
  /// A point on the stream side of the deflector (the hood's centre, or 1 m below the plate's
  /// middle along its normal): its liner faces this way.
  Point2 deflector_stream_side() const;
  /// The mesh part name of the deflector: "hood" or "impact_plate".
  const char* deflector_part() const { return impact_plate ? "impact_plate" : "hood"; }
  /// Its name in reports: "hood" or "impact plate".
  const char* deflector_name() const { return impact_plate ? "impact plate" : "hood"; }
  /// The spoon as built: the lead-in back plate, then the arc.
  std::vector<Point2> spoon_outline(double step = 0.02) const;
  /// The spoon lip's height above the top of the burden on a receiving belt whose surface is at
  /// belt_y (receiving_burden_depth above it) [m]; negative: the lip is buried.
  double lip_over_burden(double belt_y) const {
    return spoon.y_end - belt_y - receiving_burden_depth;
  }
  // Free parameters chosen.
  double hood_entry_x = 0.0; ///< [m]
  // Predictions (closed forms in the search, CVODE in the verification).
  /// Stream speed meeting and leaving the deflector (the hood, or the impact plate) [m/s].
  double hood_entry_speed = 0.0, hood_exit_speed = 0.0;
  double spoon_entry_speed = 0.0, exit_speed = 0.0; ///< [m/s]
  double exit_angle = 0.0;                          ///< spoon lip slope [rad]
  double exit_speed_along_belt = 0.0;               ///< v cos(psi) at the lip [m/s]
  double exit_thickness = 0.0;                      ///< stream thickness at the lip [m]
  /// Sliding with adhesion at the lip (§4.8 constraint (d)): the lip's normal stress
  /// rho_s g h_lip cos beta (the stream's weight) [Pa] and the flattest lip that sheds at it [rad]
  /// (CVODE after the verification, the closed form otherwise); empty without a spoon.
  std::optional<double> lip_normal_stress, lip_required_angle;
  /// The liner study's critical angle (§2.12, a vertical stream at a fixed speed): reported beside
  /// the lip's own requirement as a screening value; it does not govern [rad].
  double liner_study_angle = 0.0;
  /// Vertical drop of the upper boundary from its discharge point to the deflector entry [m].
  std::optional<double> free_fall_to_deflector;
  /// Landing on the receiving belt: the speed normal to it (including the lip-to-belt fall)
  /// [m/s] and the along-belt ratio v_exit cos(beta) / V_b2 [-].
  std::optional<double> landing_normal_speed, landing_speed_ratio;
  /// Free parameters ending on a bound of their range, and whether the bound is physical.
  std::vector<ParameterOnBound> on_bounds;
  /// The search reached a spoon (and the lip values above exist); false for a failed design
  /// whose least-bad candidate never got one.
  bool spoon_built = false;
  /// The search reached a deflector (the entry lies on the flown upper boundary and, for a hood,
  /// its lip is steeper than its entry); false: the hood or plate values do not exist.
  bool deflector_built = false;
  double max_pressure = 0.0; ///< on hood and spoon [Pa]
  double objective = 0.0;
  ChuteFlowResult hood_flow, spoon_flow; ///< CVODE verification
  /// Build-up growth where the stream lands on the spoon (§4.6), with the hood lip as reference.
  std::optional<BuildUpResult> spoon_build_up;
  Trajectory fall; ///< hood lip (or the impact point on the plate) to spoon
  /// Bond depth, sliding and shut-down layer along hood and spoon (§4.8b), with `input.adhesion`.
  std::optional<SurfaceAdhesionResult> adhesion;
  std::vector<DesignConstraint> constraints;
  int candidates = 0; ///< evaluated in the search
};
const char* name_of(HeadChuteDesign::Status s);

HeadChuteDesign design_head_chute(const HeadChuteInput& input);

/// Closed form for a stream on the underside of a circular arc (a hood) with constant friction mu:
/// v^2(psi) = A sin psi + B cos psi + K e^(-2 mu psi), A = 6 g R mu / (1 + 4 mu^2),
/// B = -2 g R (1 - 2 mu^2) / (1 + 4 mu^2), K from v_0 at psi_0 (derived in docs/models.md §4.8).
double hood_v2(double v_0, double psi_0, double psi, double mu, double R, double g = 9.81);

} // namespace chute::design
