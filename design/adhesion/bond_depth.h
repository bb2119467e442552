#pragma once
// Dynamic adhesion, part 1: the bond depth t_b of a deposit on a liner under a sliding or
// impacting stream, and where a shedding deposit parts (docs/models.md §2.2-2.5).
// [DER] Mohr-Coulomb element model built on the wall yield locus with a tension cut-off; only the
// sliding criterion rho g t sin(beta) > tau_wa + rho g t cos(beta) tan(phi_w) is [PUB-R].
// SI units; angles in rad; stresses compression positive; shear positive down-slope.

#include "design/material/yield_locus.h"

#include <limits>
#include <string>

namespace chute::design {

// ---- inputs ----

/// The deposit on one liner: the wall yield locus with its tension cut-off, the bulk locus for the
/// failure-location check, and the granular floor.
struct AdhesionProperties {
  std::string key = "adhesion"; ///< prefix of InputError keys (`adhesion.phi_w`)
  double rho = 0.0;             ///< rho (= rho_bulk), density of the deposit [kg/m^3]
  double phi_w = 0.0;           ///< wall friction angle phi_w, 0 <= phi_w < 90 deg [rad]
  double tau_wa = 0.0;          ///< wall adhesion tau_wa (WYL intercept) [Pa]
  /// sigma_cut,w = min(sigma_WA, tau_wa / tan phi_w) [Pa], +infinity for none; see
  /// wall_tension_cutoff(). Pull-off where sigma_n < -sigma_cut,w.
  double sigma_cut_w = std::numeric_limits<double>::infinity();
  YieldLocus bulk; ///< instantaneous yield locus f_IYL of the deposit (failure_location only)
  /// sigma_cut,b = min(sigma_IPA, sigma_a) [Pa], +infinity for none.
  double sigma_cut_b = std::numeric_limits<double>::infinity();
  /// t_min, granular floor [m]: a bond depth in (0, t_min) is a film below one particle. Set it
  /// to the d50 of the particles or agglomerates by default; 0 disables the floor.
  double t_min = 0.0;
};

/// Checks every field; throws InputError naming `props.key + ".field"`.
void validate(const AdhesionProperties& props);

/// sigma_cut,w = min(sigma_WA, tau_wa / tan phi_w), with tau_wa / tan 0 = +infinity (§2.1).
/// `sigma_WA` may be +infinity (not measured).
double wall_tension_cutoff(double sigma_WA, double tau_wa, double phi_w);

/// Tractions a stream puts on the free face of the deposit, per unit free-face area (§2.2).
struct StreamTraction {
  double p_s = 0.0;   ///< normal pressure p_s >= 0 [Pa]
  double tau_s = 0.0; ///< shear tau_s, positive down-slope (direction of g sin theta_n) [Pa]
};

/// Sliding stream (§2.2a): p_s = rho_s h (g cos theta_n + v^2/R), tau_s = sign(v) (C_s +
/// mu_int p_s). `R` is signed: > 0 concave, < 0 convex, +-infinity planar. `v` is signed,
/// > 0 down-slope; v = 0 gives tau_s = 0. p_s <= 0 means the stream has left the surface: both
/// tractions are then 0 (§2.2).
StreamTraction sliding_stream_traction(double rho_s, double h, double v, double R, double theta_n,
                                       double mu_int, double C_s, double g);

/// Impacting stream (§2.2b): p_imp = rho_s v^2 sin^2(phi_imp), tau_imp = rho_s v^2 sin(phi_imp)
/// min(mu_int sin(phi_imp), cos(phi_imp)); phi_imp in [0, 90 deg] between velocity and surface.
/// The impact consolidation is sigma_1c ~ p_imp. tau_imp is positive down-slope.
StreamTraction impact_traction(double rho_s, double v, double phi_imp, double mu_int);

/// The surface under the element (§2.3). `omega` is the angular speed of a surface the element
/// moves with (belt on a pulley: V_b / R_s); 0 for a stationary chute. Both are ignored for
/// planar surfaces.
struct Surface {
  enum class Kind { planar, convex, concave };
  Kind kind = Kind::planar;
  double R_s = std::numeric_limits<double>::infinity(); ///< radius of the wall surface [m]
  double omega = 0.0;                                   ///< [rad/s]
};

/// Element geometry at thickness t (§2.3 table).
struct ElementGeometry {
  double kappa = 1.0;      ///< Delta m / (rho t Delta A_WA)
  double area_ratio = 1.0; ///< Delta A_IPA / Delta A_WA
  /// Centroid radius R_t [m]; +infinity on a planar surface (no curvature).
  double R_t = std::numeric_limits<double>::infinity();
};
ElementGeometry element_geometry(const Surface& surface, double t);

/// Interface stresses of §2.3 per unit wall area.
struct ElementStress {
  double sigma_n = 0.0; ///< compression positive [Pa]
  double tau = 0.0;     ///< positive down-slope [Pa]
};
/// sigma_n = rho t kappa (g cos theta_n -+ omega^2 R_t) + p_s A_IPA/A_WA (minus on convex, plus on
/// concave surfaces), tau = rho t kappa g sin theta_n + tau_s A_IPA/A_WA.
ElementStress element_stress(double rho, const Surface& surface, double theta_n,
                             const StreamTraction& traction, double g, double t);

// ---- bond depth ----

enum class BondDepthStatus {
  zero_bond_depth,         ///< the stream alone strips the interface (t_b = 0)
  film_below_one_particle, ///< 0 < t_b < t_min: reported as a zero bond depth
  bonded,                  ///< finite t_b >= t_min
  accumulates,             ///< t_b = +infinity: gravity does not shed the layer (build-up check)
  strips_thin_holds_thick, ///< thin films are stripped, layers thicker than t_holds_above hold
};
const char* name_of(BondDepthStatus s);

/// The criterion that limits t_b (the first to fail just above it, or at t -> 0).
enum class BondCriterion {
  none,     ///< nothing limits it (accumulates)
  shear,    ///< sliding down-slope, tau > tau_wa + sigma_n tan phi_w
  up_slope, ///< sliding up-slope under an up-slope stream, -tau > tau_wa + sigma_n tan phi_w
  tension,  ///< pull-off, sigma_n < -sigma_cut,w
};
const char* name_of(BondCriterion c);

struct BondDepthResult {
  BondDepthStatus status = BondDepthStatus::zero_bond_depth;
  /// Largest t such that every thickness in (0, t] holds [m]. 0 for zero_bond_depth and
  /// strips_thin_holds_thick; the computed value (< t_min) for film_below_one_particle; +infinity
  /// only for accumulates.
  double t_b = 0.0;
  BondCriterion governs = BondCriterion::none;
  /// strips_thin_holds_thick: every layer from this thickness (up to the next limit, if any) holds,
  /// e.g. N/D on a surface flatter than phi_w [m]. 0 otherwise.
  double t_holds_above = 0.0;
  /// The bond depth to design with: t_b for bonded and accumulates, 0 otherwise.
  double effective_t_b() const {
    return status == BondDepthStatus::bonded || status == BondDepthStatus::accumulates ? t_b : 0.0;
  }
};

/// Planar closed form (§2.4) with kappa = 1, omega = 0, theta_n in [0, 180 deg]:
/// N = tau_wa + p_s tan phi_w - tau_s, D = rho g sin(theta_n - phi_w) / cos phi_w,
/// t_b,shear = N/D; the up-slope branch (tau_s < 0) N_up/(-D_up); the overhang tension branch
/// (cos theta_n < 0) (sigma_cut,w + p_s)/(rho g |cos theta_n|); t_b = the least, then the floor.
BondDepthResult bond_depth_planar(const AdhesionProperties& props, double theta_n,
                                  const StreamTraction& traction, double g);
/// bond_depth_planar without its input checks, for inner loops whose inputs were checked once
/// (the head-chute search): the same result for valid input, no allocation.
BondDepthResult bond_depth_planar_trusted(const AdhesionProperties& props, double theta_n,
                                          const StreamTraction& traction, double g);

/// Any surface of §2.3 (planar, convex, concave, moving with omega): scan of t over (0, t_max]
/// plus bisection on the "holds" predicate (|tau| <= tau_wa + sigma_n tan phi_w and sigma_n >=
/// -sigma_cut,w with kappa, R_t and the area ratio at each t). On a concave surface t is capped
/// at R_s. "accumulates" here means no failure up to t_max. theta_n in [-180, 360 deg] (pulley
/// positions from TDC may be negative or beyond 180 deg).
BondDepthResult bond_depth_general(const AdhesionProperties& props, const Surface& surface,
                                   double theta_n, const StreamTraction& traction, double g,
                                   double t_max);

// ---- failure location ----

enum class FailureLocation {
  adhesive, ///< parts at the wall: the liner is left clean
  cohesive, ///< parts inside the bulk: a film of about t_min stays (coated liner)
};
const char* name_of(FailureLocation f);

struct FailureLocationResult {
  FailureLocation location = FailureLocation::cohesive;
  double tau_cap_w = 0.0; ///< wall capacity tau_wa + sigma_n tan phi_w (0 beyond the cut-off) [Pa]
  double tau_cap_b = 0.0; ///< bulk capacity f_IYL(sigma_n) (0 beyond the cut-off) [Pa]
};

/// Compares wall and bulk capacities at the wall-level normal stress sigma_n (§2.5): adhesive if
/// tau_cap,w < tau_cap,b, else cohesive. Under tension beyond a cut-off the plane with the lower
/// cut-off parts first.
FailureLocationResult failure_location(const AdhesionProperties& props, double sigma_n);

} // namespace chute::design
