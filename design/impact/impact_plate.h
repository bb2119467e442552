#pragma once
// Impact plate (docs/models.md §4.4) [PUB-R: Roberts; the zero condition v_out = 0 at
// phi_imp + atan(mu) = 90 deg is PUB, Processing Magazine 2024]: the 3-D stream/plate geometry
// [STD] with the 2-D special cases (plate sloping away, plate facing the stream, facing plate with
// alpha_p + beta_p > 90 deg turning the stream down the plate), and the exit speed
// v_out = v_in (cos phi_imp - mu sin phi_imp), clipped at 0 (the stream stalls: build-up).
//
// Frame: x, y horizontal, z up. Stream: alpha_p = elevation of its velocity below horizontal,
// theta_a = plan azimuth of its velocity. Plate: beta_p = inclination from horizontal, alpha_i =
// plan azimuth of its down-slope direction (an interpretation of the seed names, §4.4). SI units;
// angles in rad.

#include "core/provenance.h"

#include <string>

namespace chute::design {

/// A 3-vector in the impact frame (x, y horizontal, z up).
struct Vec3 {
  double x = 0.0, y = 0.0, z = 0.0;
};
double dot(const Vec3& a, const Vec3& b);
double norm(const Vec3& a);

/// Direction of the incoming stream.
struct StreamDirection {
  double alpha_p = 0.0; ///< alpha_p, elevation below horizontal, -90 deg ... 90 deg [rad]
  double theta_a = 0.0; ///< theta_a, plan azimuth of the velocity, |theta_a| <= 360 deg [rad]
};

/// Orientation of the plate.
struct PlateOrientation {
  double beta_p = 0.0;  ///< beta_p, inclination from horizontal, 0 ... 90 deg [rad]
  double alpha_i = 0.0; ///< alpha_i, plan azimuth of the down-slope direction, |alpha_i| <= 360 deg
};

/// d = (cos alpha_p cos theta_a, cos alpha_p sin theta_a, -sin alpha_p).
Vec3 stream_unit_vector(const StreamDirection& s);
/// n = (sin beta_p cos alpha_i, sin beta_p sin alpha_i, cos beta_p), the upward plate normal.
Vec3 plate_normal(const PlateOrientation& p);
/// (cos beta_p cos alpha_i, cos beta_p sin alpha_i, -sin beta_p), the down-slope unit vector.
Vec3 plate_down_slope(const PlateOrientation& p);

enum class ImpactGeometryStatus {
  hits,          ///< d.n < 0 and the stream has a tangential component: 0 < phi_imp < 90 deg
  normal_impact, ///< phi_imp = 90 deg: no tangential direction, t-hat = down-slope for the record
  misses_plate,  ///< d.n >= 0: the stream moves parallel to or away from the plate
};
const char* name_of(ImpactGeometryStatus s);

/// Which way the plate turns the stream (sign of t-hat along the down-slope direction).
enum class TurnDirection {
  down_slope, ///< t-hat has a down-slope component
  up_slope,   ///< t-hat has an up-slope component (facing plate, alpha_p + beta_p < 90 deg)
  across,     ///< t-hat is horizontal along the plate's level line (3-D only)
  none,       ///< normal impact or the stream misses the plate
};
const char* name_of(TurnDirection t);

struct ImpactGeometry {
  ImpactGeometryStatus status = ImpactGeometryStatus::misses_plate;
  Vec3 d;             ///< stream unit vector
  Vec3 n;             ///< upward plate normal
  double d_dot_n = 0; ///< d.n (< 0 when the stream hits)
  /// phi_imp = atan2(-d.n, |d - (d.n) n|), in (0, 90 deg] when the stream hits; 0 when it misses.
  double phi_imp = 0.0;
  /// t-hat = (d - (d.n) n) / |d - (d.n) n|; the down-slope direction at normal impact; d itself
  /// when the stream misses (it carries on).
  Vec3 t_hat;
  TurnDirection turn = TurnDirection::none;
};

/// The 3-D construction of §4.4 [STD]. Throws InputError (keys `alpha_p`, `theta_a`, `beta_p`,
/// `alpha_i`) for angles outside their ranges.
ImpactGeometry impact_geometry(const StreamDirection& stream, const PlateOrientation& plate);

/// The 2-D special cases of §4.4 (stream and plate in one vertical plane).
enum class PlateFacing {
  sloping_away, ///< theta_a = alpha_i: the plate descends in the stream's direction of travel
  facing,       ///< theta_a = alpha_i + 180 deg: the plate faces the oncoming stream
};
const char* name_of(PlateFacing f);

struct PlanarImpact {
  ImpactGeometryStatus status = ImpactGeometryStatus::misses_plate;
  /// sloping away: alpha_p - beta_p (misses if beta_p >= alpha_p); facing: alpha_p + beta_p,
  /// or 180 deg - alpha_p - beta_p when alpha_p + beta_p > 90 deg. 0 when it misses [rad].
  double phi_imp = 0.0;
  /// sloping away: down_slope; facing: up_slope for alpha_p + beta_p < 90 deg, down_slope (back
  /// under its own path) for alpha_p + beta_p > 90 deg; none at 90 deg or on a miss.
  TurnDirection turn = TurnDirection::none;
};

/// 2-D impact angle in closed form (equal to impact_geometry() with theta_a = alpha_i or
/// alpha_i + 180 deg). alpha_p in [-90, 90 deg], beta_p in [0, 90 deg].
PlanarImpact planar_impact(double alpha_p, double beta_p, PlateFacing facing);

// ---- exit speed ----

enum class ImpactExitStatus {
  slides, ///< v_out > 0: continue along the plate with §4.2 / §4.3 from v_out
  stalls, ///< cos phi_imp - mu sin phi_imp <= 0 (phi_imp + atan mu >= 90 deg): v_out = 0
};
const char* name_of(ImpactExitStatus s);

struct ImpactExit {
  ImpactExitStatus status = ImpactExitStatus::stalls;
  /// v_out = C_R v_in (cos phi_imp - mu sin phi_imp) = C_R v_in cos(phi_imp + phi') / cos phi',
  /// tan phi' = mu; 0 on a stall [m/s].
  double v_out = 0.0;
  /// phi' = atan(mu): the stream stalls for phi_imp >= 90 deg - phi' [rad].
  double phi_prime = 0.0;
  double mdot_out = 0.0;         ///< mdot_out = max(0, mdot_in - mdot_dep) [kg/s]
  bool mdot_out_clipped = false; ///< mdot_dep > mdot_in: mdot_out was clipped at 0 (flag)
  Provenance provenance = Provenance::published_rederived;
};

/// Exit speed after an impact at phi_imp in [0, 90 deg] (§4.4). mu = mu_w on a clean liner,
/// mu_int on build-up or in a rock box. C_R in (0, 1] is the optional velocity-loss factor [DER
/// option; 1 = none]. The stall test carries a rounding tolerance of 8 ulp of
/// (cos phi_imp + mu sin phi_imp), so phi_imp = 90 deg - atan(mu) gives v_out = 0 exactly.
/// Keys: `v_in`, `phi_imp`, `mu`, `C_R`, `mdot_in`, `mdot_dep`.
ImpactExit impact_exit(double v_in, double phi_imp, double mu, double C_R = 1.0,
                       double mdot_in = 0.0, double mdot_dep = 0.0);

// ---- the whole plate ----

struct ImpactPlateInput {
  std::string key = "impact"; ///< prefix of InputError keys (`impact.mu`)
  StreamDirection stream;
  PlateOrientation plate;
  double v_in = 0.0;     ///< speed of the incoming stream [m/s]
  double mdot_in = 0.0;  ///< mass flow rate in [kg/s]
  double mu = 0.0;       ///< mu_w (clean liner) or mu_int (build-up, rock box)
  double C_R = 1.0;      ///< velocity-loss factor C_R in (0, 1] [DER option]
  double mdot_dep = 0.0; ///< deposition rate mdot_dep (0 at steady state) [kg/s]
};

enum class ImpactPlateStatus {
  slides,       ///< the stream leaves along t-hat at v_out > 0
  stalls,       ///< v_out = 0: build-up (§4.6)
  misses_plate, ///< d.n >= 0: v_out = v_in along d, mdot_out = mdot_in
};
const char* name_of(ImpactPlateStatus s);

struct ImpactPlateResult {
  ImpactPlateStatus status = ImpactPlateStatus::misses_plate;
  ImpactGeometry geometry;
  ImpactExit exit;   ///< v_out, mdot_out (a miss copies v_in and mdot_in)
  Vec3 velocity_out; ///< v_out t-hat [m/s]
  Provenance provenance = Provenance::published_rederived;
};

/// 3-D geometry + exit speed. Throws InputError naming `input.key + ".field"`.
ImpactPlateResult impact_plate(const ImpactPlateInput& input);

} // namespace chute::design
