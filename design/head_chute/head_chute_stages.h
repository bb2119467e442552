#pragma once
// Private to design/head_chute (not installed, not included outside it): the stages shared by the
// design's search and verification (head_chute.cpp) and by the judging of a built head chute
// under another input (head_chute_evaluation.cpp, docs/models.md §4.8c): a candidate's margins,
// the plate's impact, the fall onto the spoon and the CVODE flows, the lip and the constraints.

#include "design/head_chute/head_chute.h"

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <optional>
#include <vector>

namespace chute::design::head_chute_stages {

constexpr double pi = std::numbers::pi;
constexpr double deg = pi / 180.0;
constexpr double inf = std::numeric_limits<double>::infinity();

// A point and velocity on a flown trajectory, linearly interpolated at horizontal position x.
struct PathPoint {
  double x = 0, y = 0, u = 0, w = 0;
  double speed() const { return std::hypot(u, w); }
  double slope() const { return std::atan2(-w, u); } // below horizontal
};

// The ore's wall strengths as the lip's sliding check sees them: the build-up strengths of the
// design sample when present (tau_wa0, k_wa, phi_w), else the liner's pooled tau_wa and mu_w.
struct WallStrength {
  double tan_phi_w = 0.0, k_wa = 0.0, tau_wa0 = 0.0;
};

// The margins of a candidate, in the order of `margin_names`, each scaled to order 1 for the
// search (m/s^2 / g, m, m^2/s^2 / 10, rad / 10 deg, m/s, the ratio / 0.1). Empty: the stage it
// checks was not reached.
enum Margin : std::size_t {
  hood_contact,   // min over the hood of v^2/R - g cos psi [m/s^2]
  free_fall,      // max_free_fall_to_hood - the upper boundary's drop to the entry [m]
  spoon_height,   // room for the spoon above the lip height [m]
  zone,           // the lip inside the loading zone [m]
  spoon_flow,     // min v^2 over the spoon's stations [m^2/s^2]
  lip_sliding,    // beta - (sliding angle at the lip's stress + margin) [rad]
  landing_normal, // max_landing_normal_speed - v_n [m/s]
  speed_ratio,    // min(r - r_min, r_max - r) [-]
  coating,        // t_min - the thickest running layer on hood and spoon, closed forms (§4.8b) [m]
  plate,          // impact plate: min of meets, impact angle, no stall, window, sliding [rad]
  n_margins
};

// The local search keeps this much of each scaled margin in hand, so that the verification's
// small departures from the closed forms do not turn an active constraint into a failed one.
constexpr double search_slack = 2e-3;
constexpr std::array<double, n_margins> margin_scale{9.81,       1.0, 1.0, 1.0, 10.0,
                                                     10.0 * deg, 1.0, 0.1, 1.0, 10.0 * deg};
/// Thickest layer the closed-form coating check tells apart: beyond it a deposit is a blockage.
constexpr double coating_cap = 0.5;

// One candidate of the search, evaluated with closed forms.
struct Candidate {
  double entry_x = 0, R1 = 0, psi_b = 0, R2 = 0, beta = 0;
  bool feasible = false;
  double objective = inf;
  PathPoint entry;
  double psi_a = 0, v_hood_in = 0, v_hood_out = 0;
  std::array<std::optional<double>, n_margins> margin;
  double free_fall_drop = 0.0; ///< upper boundary's drop from discharge to the entry [m]
  double t2 = 0, psi_c = 0, v_spoon_in = 0, v_exit = 0;
  double x2 = 0, y2 = 0, x_lip = 0;
  bool spoon_built = false; ///< the spoon was placed (x2, psi_c, x_lip exist)
  // The lip (closed form): its normal stress and the flattest lip that sheds at it; the landing.
  double lip_p = 0.0, lip_required = 0.0, v_normal = 0.0, ratio = 0.0;
  /// Where and how the stream leaves the deflector (hood lip, or the impact point on the plate).
  PathPoint lip;
  // Impact plate only (§4.8a): the impact point and its angle.
  PathPoint impact;
  double phi_imp = 0.0;
  /// Distance of phi_imp inside the dynamic self-cleaning window at the impact (§2.7), -90 deg
  /// when there is no window; unset without the ore's strengths [rad].
  std::optional<double> self_cleaning;
  /// The plate's slope above sliding with adhesion at the impact pressure, less the margin [rad].
  std::optional<double> plate_sliding;
  /// How far the candidate misses: 0 when feasible, else the scaled shortfalls summed, 10 for
  /// each stage never reached.
  double miss(double slack = 0.0) const {
    double m = 0.0;
    for (std::size_t k = 0; k < n_margins; ++k)
      m += margin[k] ? std::max(0.0, slack - *margin[k] / margin_scale[k]) : 10.0;
    return m;
  }
};

struct LipState {
  double p = 0.0, required = 0.0, v_normal = 0.0, ratio = 0.0;
};

/// The ore's wall strengths for the sliding checks (the build-up sample's, else the liner's).
WallStrength wall_strength(const HeadChuteInput& in);

/// The candidate's free fall from the upper boundary's discharge to its entry, and its margin.
void set_free_fall(const HeadChuteInput& in, const Trajectory& upper, Candidate& c);

/// The flat plate's line through `entry` at slope psi, long enough to cross every boundary.
std::vector<Point2> plate_line(const Point2& entry, double psi);

/// Position and velocity where a flown trajectory's stations cross a polyline.
std::optional<PathPoint> crossing(const Trajectory& t, const std::vector<Point2>& line);

/// The impact-plate part of a candidate (§4.8a): the plate at slope psi_p through the upper
/// boundary's point `entry`, struck by the centroid at `impact` (empty: the centroid misses).
Candidate evaluate_plate(const HeadChuteInput& in, const Trajectory& upper,
                         const std::optional<PathPoint>& impact, const PathPoint& entry,
                         double psi_p);

/// The lip's sliding and landing state from the exit speed, lip slope and thickness; `fall`: the
/// lip's height above the top of the burden on the receiving belt [m].
LipState lip_state(const HeadChuteInput& in, double v_exit, double beta, double h, double fall);

/// h_rb = mdot / (rho_b V_b2 b_s): the depth of the burden the stream lays on the receiving belt
/// once it runs at the belt's speed, over the stream's width b_s (§4.8 "Lip height") [m].
double receiving_burden_depth(const HeadChuteInput& in, double b_s);

/// Where the spoon's lip goes: the lip clearance above the top of that burden [m].
double lip_target_y(const HeadChuteInput& in, double b_s);

/// Room for a spoon (R_2, beta) under the stream leaving the deflector at `lip`, above the lip's
/// target height y_lip [m].
double spoon_room(const HeadChuteInput& in, const PathPoint& lip, double R2, double beta,
                  double y_lip);

/// The verification's outputs, cleared.
void clear_verification(HeadChuteDesign& d);

/// The plate's stream values (impact, angle, speeds, pressure) from a candidate.
void set_plate_stream(const HeadChuteInput& in, const Candidate& c, FlatImpactPlate& fp);

/// The integrators' settings of a verification: the flights (the stream's boundaries, the fall)
/// and the CVODE flows on hood and spoon.
struct VerificationOptions {
  TrajectoryOptions flight;
  FlowOptions flow;
};
/// The design's: flights to rtol 1e-9 with a station every 10 ms, flows to rtol 1e-8 with 40
/// stations per segment.
VerificationOptions verification_options(double g);

/// The CVODE hood flow on `hood` from speed v_in; true when the stream runs to the lip.
bool verify_hood(const HeadChuteInput& in, HeadChuteDesign& d, const ChuteProfile& hood,
                 double v_in, const FlowOptions& options);

/// The fall from `leaving` onto the spoon as built, the build-up there and the CVODE spoon flow;
/// true when the stream lands on the spoon and runs off its lip.
bool verify_fall_and_spoon(const HeadChuteInput& in, HeadChuteDesign& d, const LaunchState& leaving,
                           double lead_in, const VerificationOptions& options);

/// The lip as verified (CVODE exit speed and thickness, largest pressure), and its state.
LipState verified_lip(const HeadChuteInput& in, HeadChuteDesign& d);

/// The lip's values into the design where the stream reaches it.
void record_lip(HeadChuteDesign& d, const LipState& lip, bool lip_exists);

/// The design's constraints in their order, from the candidate's margins and the lip.
void put_constraints(const HeadChuteInput& in, const Candidate& c, bool verified,
                     const LipState& lip, const std::array<bool, n_margins>& active,
                     HeadChuteDesign& d);

/// The §4.8b constraints on the verified surfaces, then the status.
void finish_constraints(const HeadChuteInput& in, bool verified, HeadChuteDesign& d);

} // namespace chute::design::head_chute_stages
