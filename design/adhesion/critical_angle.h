#pragma once
// Dynamic adhesion, part 2: critical (effective) liner angles (docs/models.md §2.6, §2.6a,
// §2.7). The static shedding angle of a deposit under gravity alone [DER], the
// dynamic self-cleaning window of an impacting stream with the effective liner angle beta*_d
// [DER], sliding with adhesion of a stream at its local normal stress [STD/PUB-R], and the
// shut-down (no-flow) check of the layer a running stream leaves [DER]. Angles in rad.

#include "design/adhesion/bond_depth.h"

#include <optional>

namespace chute::design {

// ---- (A) static shedding angle ----

enum class StaticSheddingStatus {
  sheds,                ///< beta*_s <= 90 deg: a liner at least this steep sheds the layer
  needs_overhang,       ///< 90 deg < beta*_s <= 180 deg: sheds only on an overhang
  never_sheds_by_shear, ///< tau_wa cos phi_w / (rho g t_ref) > 1: no orientation sheds it by shear
};
const char* name_of(StaticSheddingStatus s);

struct StaticSheddingAngle {
  StaticSheddingStatus status = StaticSheddingStatus::never_sheds_by_shear;
  /// beta*_s = phi_w + asin(tau_wa cos phi_w / (rho g t_ref)) [rad]; empty for
  /// never_sheds_by_shear.
  std::optional<double> beta;
  /// Upper end of the shear-shedding range, min(180 deg, 180 deg + phi_w - asin(...)): steeper
  /// overhangs hold the layer by shear (check tension with bond_depth_planar) [rad].
  std::optional<double> beta_upper;
};

/// Static shedding angle of a layer of thickness t_ref with no stream (§2.6). With t_ref =
/// t_min it is the angle above which no layer thicker than one particle survives gravity alone.
StaticSheddingAngle static_shedding_angle(const AdhesionProperties& props, double t_ref, double g);

// ---- (B) dynamic self-cleaning window ----

enum class DynamicWindowStatus {
  window,              ///< Psi(phi_imp) >= Q on [phi_lo, phi_hi]: impact self-cleans there
  empty,               ///< max Psi < Q: the stream is too weak to strip the liner at any angle
  never_self_cleaning, ///< mu_int <= tan phi_w': the stream's friction never beats the liner's
};
const char* name_of(DynamicWindowStatus s);

/// How an edge of the window was found.
enum class EdgeMethod {
  glancing_closed_form, ///< phi_lo = asin(sqrt(Q / (mu_int - tan phi_w)))
  stall_closed_form,    ///< from sin(2 phi + phi_w) = sin phi_w + 2 Q cos phi_w
  numerical,            ///< bisection on Psi(phi) - Q (closed form not valid)
};
const char* name_of(EdgeMethod m);

struct ImpingementWindow {
  double phi_lo = 0.0, phi_hi = 0.0; ///< impingement-angle edges (between velocity and surface)
  EdgeMethod lo_method = EdgeMethod::numerical, hi_method = EdgeMethod::numerical;
  /// For a vertical stream onto a liner at beta (phi_imp = 90 deg - beta): self-cleaning liner
  /// angles [beta_lo, beta_hi] = [90 deg - phi_hi, 90 deg - phi_lo].
  double beta_lo = 0.0, beta_hi = 0.0;
  /// Effective liner angle beta*_d = 90 deg - phi_hi = (phi_w' + asin(sin phi_w' + 2 Q cos
  /// phi_w')) / 2; -> phi_w as tau_wa -> 0.
  double beta_star_d = 0.0;
};

struct DynamicWindow {
  DynamicWindowStatus status = DynamicWindowStatus::never_self_cleaning;
  double Q = 0.0;         ///< tau_wa0 / (rho_s v^2)
  double phi_w_eff = 0.0; ///< phi_w' = atan(tan phi_w + k_wa) (= phi_w without k_wa) [rad]
  double psi_max = 0.0;   ///< max of Psi over [0, 90 deg] (0 when never self-cleaning)
  std::optional<ImpingementWindow> edges; ///< present only for status window
  /// Momentum-absorption liner angle 90 deg - atan(1/mu_int) (= atan mu_int): below it a vertical
  /// stream on a deposit stalls (all tangential momentum absorbed). Always >= beta*_d.
  double momentum_absorption_angle = 0.0;
};

/// Psi(phi) = sin phi [min(mu_int sin phi, cos phi) - tan(phi_w) sin phi] (§2.7).
double psi(double phi_imp, double mu_int, double phi_w);

/// Dynamic self-cleaning window for a stream of density rho_s and speed v (§2.7): bond depth 0
/// where Psi(phi_imp) >= Q = tau_wa / (rho_s v^2). With k_wa (tau_wa = tau_wa0 + k_wa sigma_1c,
/// sigma_1c = p_imp) `tau_wa` is tau_wa0 and phi_w is replaced by phi_w' = atan(tan phi_w +
/// k_wa) throughout. Closed-form edges where valid, bisection otherwise.
DynamicWindow dynamic_window(double rho_s, double v, double phi_w, double tau_wa, double mu_int,
                             std::optional<double> k_wa = std::nullopt);

// ---- (C) sliding with adhesion at the local normal stress [STD/PUB-R] ----

enum class SlidingStatus {
  slides,         ///< beta*_sl <= 90 deg: a liner at least this steep lets the stream slide
  needs_overhang, ///< 90 deg < beta*_sl <= 180 deg: only a face steeper than vertical
  never_slides,   ///< tau_wa0 cos phi_w' / (rho_s g h) > 1: no plane orientation
  not_pressed,    ///< sigma_n <= 0: the stream is not pressed on the liner (lifted off)
};
const char* name_of(SlidingStatus s);

struct SlidingAngle {
  SlidingStatus status = SlidingStatus::never_slides;
  /// The least slope at which the stream slides [rad]; empty for never_slides / not_pressed.
  std::optional<double> beta;
  double phi_w_eff = 0.0; ///< phi_w' = atan(tan phi_w + k_wa) [rad]
};

/// A stream of density rho_s and thickness h on a plane at beta: sigma_n = rho_s g h cos beta and
/// it slides if tan beta >= tan phi_w + tau_wa(sigma_n) / sigma_n with tau_wa = tau_wa0 + k_wa
/// sigma_n. Closed form beta*_sl = phi_w' + asin(tau_wa0 cos phi_w' / (rho_s g h)).
SlidingAngle sliding_angle(double rho_s, double h, double phi_w, double tau_wa0, double g,
                           std::optional<double> k_wa = std::nullopt);

/// The slope a stream needs to slide at a known normal stress sigma_n (a station of a designed
/// chute, curvature included): atan(tan phi_w + k_wa + tau_wa0 / sigma_n); status not_pressed for
/// sigma_n <= 0, otherwise slides (the angle is below 90 deg for any sigma_n > 0).
SlidingAngle sliding_slope_at(double sigma_n, double phi_w, double tau_wa0,
                              std::optional<double> k_wa = std::nullopt);

// ---- (D) shut-down (no-flow) check [DER] ----

/// When the belt stops, the layer the running stream left, t_ref = max(t_b under flow, t_min),
/// must shed under its own weight (planar element, gravity only).
struct ShutDownCheck {
  double beta = 0.0;      ///< surface slope theta_n [rad]
  double t_running = 0.0; ///< effective t_b under the running stream (0 when stripped) [m]
  double t_ref = 0.0;     ///< max(t_running, t_min): the layer left at shut-down [m]
  /// Gravity-only bond depth at beta: thinner layers stay (+infinity at or below phi_w) [m].
  double t_holds = 0.0;
  bool sheds = false; ///< t_ref > t_holds: the whole layer slides off
  /// Where the shedding layer parts, at sigma_n = rho g t_ref cos beta: cohesive leaves a film.
  FailureLocationResult failure;
};

/// The shut-down check at slope beta (0 <= beta <= 180 deg) for a deposit with props (tau_wa at
/// the consolidation the running stream gave it) and the bond depth under the running stream.
ShutDownCheck shut_down_check(const AdhesionProperties& props, double beta,
                              const BondDepthResult& running, double g);

/// The running stream of the no-flow criterion: a layer of thickness h, density rho_s, sliding
/// down a plane (tau_s = mu_int p_s, no stream cohesion).
struct SlidingStream {
  double rho_s = 0.0, h = 0.0, mu_int = 0.0;
};

struct NoFlowAngle {
  StaticSheddingStatus status = StaticSheddingStatus::never_sheds_by_shear;
  /// The least slope at which the shut-down layer sheds, for every steeper slope up to 90 deg
  /// (for needs_overhang: the first shedding slope beyond 90 deg) [rad].
  std::optional<double> beta;
  double t_ref = 0.0; ///< the shut-down layer at beta (or at 90 deg when there is no angle) [m]
  /// tau_wa / (rho g) with tau_wa at the consolidation of a vertical face: the layer that stays on
  /// a vertical liner after shut-down [m].
  double t_holds_vertical = 0.0;
  bool closed_form = false; ///< beta = beta*_s(t_min) exactly (see shut-down criterion docs)
};

/// No-flow critical angle: the least beta such that shut_down_check() sheds at beta and at every
/// steeper slope up to 90 deg, with the running bond depth under `stream` at each slope and
/// tau_wa = tau_wa0 + k_wa sigma_1c (sigma_1c = the stream's p_s at that slope) when k_wa is given.
/// props.tau_wa holds tau_wa0.
NoFlowAngle no_flow_angle(const AdhesionProperties& props, const SlidingStream& stream, double g,
                          std::optional<double> k_wa = std::nullopt);

} // namespace chute::design
