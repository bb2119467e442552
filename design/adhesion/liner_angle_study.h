#pragma once
// The liner-angle study (issues 3 and 20): for every ore x liner x moisture content three
// criteria, each with its angle or a status saying why there is none: sliding with adhesion of the
// stream at its local normal stress [STD/PUB-R], the impact (dynamic) window of a vertical stream
// [DER] and the shut-down (no-flow) criterion [DER]; the governing one with its margin; the bond
// depth at the installed angle with the shared verdict (verdict.h); per ore x liner the threshold
// moisture content at which the liner stops self-cleaning; per ore x moisture the belt carry-back
// and the adhesion-delayed discharge; and calibrations from residual-mass tests, which supersede
// the Jenike tau_wa of the same sample x liner (docs/models.md §2.12).

#include "design/adhesion/belt_cleaning.h"
#include "design/adhesion/calibration.h"
#include "design/adhesion/carry_back.h"
#include "design/adhesion/critical_angle.h"
#include "design/adhesion/verdict.h"
#include "design/material/characterisation.h"
#include "design/stream/discharge.h"

#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace chute::design {

/// Residual-mass (dynamic adhesion) tests of an ore sample on a liner (§2.10).
struct ResidualMassTests {
  double sample_area = 0.0;              ///< A_ws [m^2]
  std::optional<double> impact_velocity; ///< stream speed in the test rig; none = no stream [m/s]
  std::vector<std::pair<double, double>>
      tests; ///< (liner angle beta [rad], residual mass m_1 [kg])
};

/// The belt at the head pulley, for carry-back and adhesion-delayed discharge.
struct BeltSettings {
  std::string belt_liner;           ///< the liner entry that describes the belt cover
  double belt_speed = 0.0;          ///< V_b [m/s]
  double pulley_diameter = 0.0;     ///< 2 R_h [m]
  double belt_thickness = 0.0;      ///< [m]
  double belt_width = 0.0;          ///< B [m]
  double inclination = 0.0;         ///< alpha_b at the head pulley, + inclined up [rad]
  double wrap_end = 0.0;            ///< theta_end from TDC [rad]
  std::optional<double> throughput; ///< mdot [kg/s]; gives the burden for discharge
  /// b_cb; default the burden's wetted belt width (2 s of a CEMA trough with a throughput, §3.4),
  /// else 0.9 B - 0.05 m [m].
  std::optional<double> carry_back_width;
  /// `conveyor.trough`: the CEMA troughed burden (belt_width taken from belt_width); without it
  /// a rectangle of width 0.9 B - 0.05 m.
  std::optional<TroughedBelt> trough;
  BurdenKinematics kinematics = BurdenKinematics::classical;
  BeltCleaning cleaning; ///< the belt cleaners the film meets after the pulley (§2.8a)
};

struct LinerAngleSettings {
  double impact_velocity = 0.0;                ///< v of the stream striking the liners [m/s]
  std::optional<double> stream_density;        ///< rho_s; default the sample's rho_bulk [kg/m^3]
  std::optional<double> stream_friction_angle; ///< atan(mu_int); default phi_t [rad]
  std::optional<double> installed_angle;       ///< beta_wall for every liner (a liner may override)
  std::optional<double> reference_thickness;   ///< t_ref of the static angle; default t_min [m]
  std::optional<double> agglomerate_size;      ///< raises the granular floor t_min [m]
  /// h of the stream sliding on the liners; default mdot / (rho_s v b_w) from the feed [m].
  std::optional<double> stream_thickness;
  std::optional<double> feed_throughput; ///< conveyor.throughput mdot, for h [kg/s]
  std::optional<double> feed_belt_width; ///< conveyor.belt_width B, b_w = 0.9 B - 0.05 m [m]
  std::optional<BeltSettings> belt;
  double g = 9.81;
};

/// One ore's residual-mass tests, per sample index and liner name.
struct ResidualMassData {
  std::size_t sample = 0;
  std::string liner;
  ResidualMassTests tests;
};

struct LinerAngleInput {
  const MaterialInput* material = nullptr;   ///< validated material input
  std::vector<MaterialResult> characterised; ///< one per ore, same order
  LinerAngleSettings settings;
  /// Installed angle per liner name, overriding settings.installed_angle.
  std::vector<std::pair<std::string, double>> installed_angles;
  /// Residual-mass tests per ore (outer index = ore).
  std::vector<std::vector<ResidualMassData>> residual_mass;
};

/// Throws InputError for settings out of range or references that do not resolve (belt liner).
void validate(const LinerAngleInput& input);

/// The conveyor's numbers: speeds, sizes and angles in range (keys `conveyor.*`).
void validate(const BeltSettings& belt);

/// Stream thickness from the feed: h = mdot / (rho_s v b_w), b_w = 0.9 B - 0.05 m (the CEMA edge
/// distance the belt rows use). Empty without liner_angle.stream_thickness and the feed.
std::optional<double> stream_thickness(const LinerAngleSettings& settings, double rho_s);

/// The three criteria of a row.
enum class Criterion { sliding, impact, no_flow };
const char* name_of(Criterion c);

/// Which tau_wa the row uses (provenance).
enum class TauWaSource {
  pooled,        ///< the pooled WYL intercept (Jenike)
  consolidation, ///< tau_wa0 + k_wa sigma_1c (Jenike, k_wa significant at 95 %)
  calibrated,    ///< tau_wa,eff from the residual-mass tests of this sample x liner
};
const char* name_of(TauWaSource s);

/// The significance test on k_wa = d tau_wa / d sigma_1c (§2.12): used only when its 95 %
/// confidence interval (Student t, n - 2 dof) excludes zero.
struct KwaTest {
  int points = 0;                     ///< wall tests with a consolidation
  std::optional<double> slope;        ///< k_wa from the regression
  std::optional<double> lower, upper; ///< 95 % interval (needs n >= 3)
  bool used = false;
  std::string reason;
};

/// Decides on k_wa from the fit of tau_wa against sigma_1c (exposed for tests).
KwaTest test_k_wa(const std::optional<LineFit>& fit, double phi_w);

/// One zone of the liner at the installed angle: the impact of the vertical stream, or the stream
/// sliding down the liner below it.
struct ZoneCheck {
  StreamTraction traction;
  double tau_wa = 0.0; ///< tau_wa at the zone's consolidation sigma_1c = p_s [Pa]
  BondDepthResult bond;
  FailureLocationResult failure;
  Classification verdict;
};

struct InstalledCheck {
  double beta = 0.0;       ///< installed angle [rad]
  double phi_imp = 0.0;    ///< impingement of a vertical stream, 90 deg - beta [rad]
  StreamTraction traction; ///< impact tractions at that angle
  double tau_wa = 0.0;     ///< tau_wa at the impact consolidation [Pa]
  BondDepthResult bond;    ///< impact zone
  FailureLocationResult failure;
  ZoneCheck sliding_zone;           ///< the stream of thickness h sliding on the liner at beta
  bool stream_slides = false;       ///< beta >= beta*_sl (the row's sliding criterion)
  ShutDownCheck shut_down;          ///< the layer the sliding stream leaves, at shut-down
  Verdict verdict = Verdict::coats; ///< the worse zone
  std::string detail;               ///< why (verdict.h), with the zone
};

struct LinerAngleRow {
  std::string ore, liner;
  std::size_t sample = 0;
  double moisture_content = 0.0;
  AdhesionProperties props; ///< the properties the row used
  double mu_int = 0.0, rho_s = 0.0, t_ref = 0.0;
  double v = 0.0;             ///< impact velocity of the stream [m/s]
  double h = 0.0;             ///< thickness of the sliding stream [m]
  bool h_given = false;       ///< h from liner_angle.stream_thickness (else from the feed)
  std::optional<double> k_wa; ///< d tau_wa / d sigma_1c, when significant (props.tau_wa = tau_wa0)
  KwaTest k_wa_test;
  TauWaSource tau_wa_source = TauWaSource::pooled;
  double tau_wa_jenike = 0.0; ///< the pooled WYL tau_wa, for comparison [Pa]
  /// sigma_WA measured by the wall adhesion tester, +infinity without one: the cut-off's other
  /// bound when tau_wa changes (calibration, uncertainty) [Pa].
  double sigma_WA = std::numeric_limits<double>::infinity();
  std::optional<double> tau_wa_calibrated; ///< tau_wa,eff of the residual-mass tests [Pa]
  std::optional<double> calibration_cv;    ///< its coefficient of variation
  StaticSheddingAngle static_angle;        ///< beta*_s(t_ref), gravity only (for reference)
  SlidingAngle sliding;                    ///< criterion (a)
  DynamicWindow dynamic;                   ///< criterion (b), vertical stream at v
  NoFlowAngle no_flow;                     ///< criterion (c)
  /// max(beta*_sl, beta*_d) when both exist: the flattest liner the running stream keeps clean.
  std::optional<double> running_critical_angle;
  /// max of the three when all exist; empty otherwise (no_angle_reason says why).
  std::optional<double> critical_angle;
  std::optional<Criterion> governs;       ///< the criterion giving critical (or running) angle
  std::optional<double> margin_over_next; ///< governing angle minus the next one [rad]
  std::string no_angle_reason;            ///< empty when critical_angle exists
  std::optional<InstalledCheck> installed;
};

struct MoistureThreshold {
  enum class Status {
    found,                ///< self-cleaning below mc, not above
    self_cleaning_at_all, ///< self-cleaning at every tested moisture content
    never_self_cleaning,  ///< not self-cleaning at any tested moisture content
    single_sample,        ///< one moisture content: no threshold to find
  };
  std::string ore, liner;
  Status status = Status::single_sample;
  std::optional<double> moisture_content; ///< with found
  /// What "self-cleaning" means here: the verdict at the installed angle, or, without one, that a
  /// self-cleaning window exists at all.
  bool at_installed_angle = false;
};
/// The threshold search interpolates every property linearly in MC between the two adjacent
/// samples that bracket the transition only (never a line through all samples).
const char* name_of(MoistureThreshold::Status s);

struct BeltRow {
  std::string ore;
  double moisture_content = 0.0;
  double sigma_hold = 0.0;
  CarryBackResult carry_back;
  ThinLayerCarryBack thin_layer;
  /// The uncleaned film's rate rho t_bc b_cb V_b [kg/s] (what a DEM without cleaners sees).
  double carry_back_rate = 0.0;
  double carry_back_width = 0.0; ///< b_cb used [m]
  /// The film through the belt cleaners: g/m^2, rates, levels, failure mode, warnings (§2.8a).
  CleanedCarryBack cleaning;
  std::optional<DischargeResult> discharge; ///< with a throughput
};

/// A calibrated tau_wa,eff whose coefficient of variation across the test angles exceeds this is
/// used with a warning: a CV above 0.3 means the residue at different angles disagrees with the
/// planar bond-depth model by more than the usual scatter of wall-adhesion tests (project choice).
constexpr double calibration_cv_limit = 0.3;

struct CalibrationRow {
  std::string ore, liner;
  double moisture_content = 0.0;
  TauWaCalibration tau_wa;
  std::optional<EffectiveAngleFromTests> effective_angle; ///< needs the ore's d50
  double tau_wa_jenike = 0.0;                             ///< the WYL value, for comparison [Pa]
};

struct LinerAngleStudy {
  std::vector<LinerAngleRow> rows;
  std::vector<MoistureThreshold> thresholds;
  std::vector<BeltRow> belt;
  std::vector<CalibrationRow> calibrations;
  std::vector<std::string> warnings;
};

LinerAngleStudy liner_angle_study(const LinerAngleInput& input);

/// The adhesion properties of sample `s` of `ore` on `liner` (with the granular floor), from the
/// characterisation. Exposed for tests and the bond-depth plot.
AdhesionProperties adhesion_properties(const Ore& ore, const SampleResult& sample,
                                       const WallResult& wall, const LinerAngleSettings& settings);

/// The consolidation level nearest the reference consolidation: its locus stands for the bulk.
const LevelResult& reference_level(const SampleResult& s, double sigma_ref);

/// The criteria of a row from its properties (props.tau_wa holds tau_wa0 when k_wa is set): the
/// three angles, the running and full critical angles, the governing criterion and its margin.
void evaluate_criteria(LinerAngleRow& row, const LinerAngleSettings& settings);

/// The row at moisture content mc between rows a and b of one ore x liner, every property linear
/// in mc (never a line through all samples), its criteria evaluated.
LinerAngleRow interpolate_row(const LinerAngleRow& a, const LinerAngleRow& b, double mc,
                              const LinerAngleSettings& settings);

/// Bond depth at liner angle beta for a vertical stream (phi_imp = 90 deg - beta).
InstalledCheck check_liner_angle(const LinerAngleRow& row, double beta, double g);

} // namespace chute::design
