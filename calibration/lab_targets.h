#pragma once
// The laboratory tests of a case as calibration targets, and the rigs set up to match them
// (docs/calibration.md §7): the wall yield locus gives the tilting coupon's target slip angle at
// the coupon's own normal stress; a residual-mass test gives the plate rig its sample area, impact
// speed and plate angles, and one target per angle.

#include "calibration/parameters.h"

#include "dem/rigs/residual_mass.h"
#include "dem/rigs/shear_cell.h"
#include "dem/rigs/tilting_coupon.h"
#include "design/material/characterisation.h"

#include <string>
#include <vector>

namespace chute::calibration {

/// The bed's weight over its footprint before the tilt, N m_p g / (2 b)² [Pa]: the normal stress
/// at which the coupon measures wall friction.
double coupon_normal_stress(const dem::rigs::TiltingCouponSetup& rig);

/// The slip angle the wall yield locus τ_w = τ_wa + σ_w tan φ_w predicts at normal stress σ_n:
/// the secant angle atan(tan φ_w + τ_wa / σ_n) [rad] (φ_w [rad], τ_wa [Pa], σ_n > 0 [Pa]).
double wall_locus_slip_angle(double phi_w, double tau_wa, double sigma_n);

/// One residual-mass test series: retained mass m_1 over sample area A_ws at each plate angle β,
/// with the speed the ore hit the plate at.
struct ResidualMassLab {
  double sample_area = 0.0;     ///< A_ws [m²]
  double impact_velocity = 0.0; ///< [m/s]
  struct Point {
    double plate_angle = 0.0;   ///< β [rad]
    double retained_mass = 0.0; ///< m_1 [kg]
  };
  std::vector<Point> points;
};

/// `base` matched to the test: a square plate of area A_ws, the stream's speed through its plane
/// chosen so that the ore reaches the plate at the test's impact velocity,
/// v_0 = √(v_i² − 2 g h_d) (InputError naming `key`.impact_velocity when the drop alone is
/// faster), and the test's plate angles.
dem::rigs::ResidualMassSetup matched_residual_mass_rig(dem::rigs::ResidualMassSetup base,
                                                       const ResidualMassLab& lab,
                                                       const std::string& key);

/// The start of every residual-mass target's name on `liner`: "retained on <liner> at ", then the
/// plate angle (a materials file's targets show whether the plate rig was among them).
std::string residual_mass_target_prefix(const std::string& liner);

/// One target per test point, on the response residual_mass_rig_set() names for its angle:
/// measured m_1 / A_ws [kg/m²], tolerance max(relative x measured, one sphere's mass over A_ws,
/// the rig's resolution).
std::vector<Target> residual_mass_targets(const ResidualMassLab& lab,
                                          const dem::rigs::ResidualMassSetup& rig,
                                          double relative_tolerance, const std::string& liner);

/// `base` matched to one Jenike consolidation level of the ore sample (`ore.samples[s].
/// shear_tests[t]`): σ_pre = the level's pre-shear normal stress, the shear stresses = its shear
/// points' normal stresses in their order. The rig's own validate() then names
/// `shear_cell.shear_stresses[i]` for a point not below the pre-shear; `key` names the level for
/// one without shear points.
dem::rigs::ShearCellSetup matched_shear_cell_rig(dem::rigs::ShearCellSetup base,
                                                 const design::ShearTest& level,
                                                 const std::string& key);

/// The level's targets on the responses shear_cell_rig_set() names: the pre-shear point's
/// angle atan(τ_P / σ_P) and every shear point's secant angle atan(τ / σ) [deg], tolerance
/// `tolerance_deg` each (2° by default: the rig's single points scatter by about ±60 Pa, 1.7° at
/// 1 kPa and a 25° secant, §2b); and, when `bulk_density` > 0, the sample's ρ_b [kg/m³] within
/// `density_tolerance` of it (a fraction). `name` prefixes the targets' names ("LCID 7.5 %").
std::vector<Target> shear_cell_targets(const design::ShearTest& level, double bulk_density,
                                       const std::string& name, double tolerance_deg = 2.0,
                                       double density_tolerance = 0.05);

} // namespace chute::calibration
