#pragma once
// Dynamic adhesion, part 4: calibration against residual-mass tests (docs/models.md §2.10)
// [DER]. Back-calculates an effective wall adhesion tau_wa,eff from the mass m_1 left on a wall
// sample after a dynamic-adhesion test at liner angle beta, checks it for consistency across
// angles, and interpolates the effective angle where the residue falls below one particle layer.

#include "design/adhesion/bond_depth.h"

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace chute::design {

/// One dynamic-adhesion (residual-mass) test.
struct ResidualMassTest {
  double beta = 0.0; ///< liner angle of the test, theta_n = beta [rad]
  double m_1 = 0.0;  ///< residual mass on the wall sample [kg]
  double A_ws = 0.0; ///< wall sample area [m^2]
  /// p and tau_s of the test's impact (impact_traction(), §2.2b); zero for a test without a stream.
  StreamTraction traction;
};

/// What a test says about tau_wa.
enum class TauWaBound {
  estimate,    ///< m_1 > 0 on a liner steeper than phi_w: the residue is at its bond depth
  lower_bound, ///< m_1 > 0 with beta <= phi_w: the residue held, thicker would too
  upper_bound, ///< m_1 = 0: the stream stripped the liner, tau_wa <= the value
};
const char* name_of(TauWaBound b);

struct TauWaBackCalculation {
  double beta = 0.0;       ///< [rad]
  double t_meas = 0.0;     ///< m_1 / (rho_bulk A_ws) [m]
  double areal_mass = 0.0; ///< m_1 / A_ws [kg/m^2]
  /// rho g t_meas (sin beta - cos beta tan phi_w) - p tan phi_w + tau_s [Pa]; may be negative
  /// (an inconsistent test), reported as is.
  double tau_wa_eff = 0.0;
  TauWaBound bound = TauWaBound::estimate;
};

struct TauWaCalibration {
  std::vector<TauWaBackCalculation> tests; ///< in input order
  std::size_t n_estimates = 0;             ///< tests with bound == estimate
  std::optional<double> mean;              ///< mean tau_wa,eff over the estimates [Pa]
  std::optional<double> std_dev;           ///< sample standard deviation (>= 2 estimates) [Pa]
  /// Coefficient of variation std_dev / |mean|: the consistency across beta (>= 2 estimates and
  /// mean != 0).
  std::optional<double> cv;
};

/// Back-calculation per test and its spread (§2.10). Throws InputError naming `key[i].field`.
TauWaCalibration back_calculate_tau_wa(std::span<const ResidualMassTest> tests, double rho_bulk,
                                       double phi_w, double g,
                                       const std::string& key = "residual_mass_tests");

enum class EffectiveAngleStatus {
  interpolated,         ///< m_1/A_ws crosses rho_bulk d50 between two test angles
  below_at_every_angle, ///< already below at the flattest test: beta_eff <= that angle
  above_at_every_angle, ///< never falls below: beta_eff > the steepest test angle
};
const char* name_of(EffectiveAngleStatus s);

struct EffectiveAngleFromTests {
  EffectiveAngleStatus status = EffectiveAngleStatus::above_at_every_angle;
  /// interpolated: the crossing [rad]; otherwise the bounding test angle (flattest or steepest).
  double beta = 0.0;
  double threshold = 0.0; ///< rho_bulk d50 [kg/m^2]
  /// The residue rises above the threshold again at a steeper angle (scattered data).
  bool non_monotonic = false;
};

/// The liner angle at which m_1/A_ws falls below rho_bulk d50 (one particle layer), linearly
/// interpolated between test angles (§2.10). Repeats at one angle are averaged.
EffectiveAngleFromTests effective_angle_from_tests(std::span<const ResidualMassTest> tests,
                                                   double rho_bulk, double d50,
                                                   const std::string& key = "residual_mass_tests");

} // namespace chute::design
