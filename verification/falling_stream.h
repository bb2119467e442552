#pragma once
// The falling stream's acceleration between the deflector and the spoon (docs/verification.md
// "The falling stream"): the same particles seen at two samples, clear of every surface at both,
// give the mass-weighted change of velocity over the elapsed time. A ballistic stream gains g; a
// stream held back in tension by ore above it gains less, and its tensile strength bounds how
// much speed that can take from it.

#include "dem/particles.h"

#include <cstddef>
#include <optional>
#include <unordered_map>
#include <vector>

namespace chute::verification {

/// The band of heights the falling stream is tracked in (below the deflector's lip, above the
/// spoon's lead-in), and the speed under which a particle is not the stream.
struct FallZone {
  double y_top = 0.0, y_bottom = 0.0; ///< y_bottom < y < y_top [m]
  double rest_speed = 0.1;            ///< [m/s]
};

/// One interval between two samples: sums over the particles tracked across it.
struct FallSums {
  std::size_t pairs = 0;
  double mass_time = 0.0;  ///< sum m dt [kg s]
  double momentum_x = 0.0; ///< sum m dv_x [kg m/s]
  double momentum_y = 0.0; ///< sum m dv_y [kg m/s]
  double mass_speed = 0.0; ///< sum m |v| at the later sample [kg m/s]
  double mass_down = 0.0;  ///< sum m (-v_y) at the later sample [kg m/s]
  double mass = 0.0;       ///< sum m [kg]
};

/// Remembers the zone's particles from one sample to the next.
class FallTracker {
public:
  /// The particles of `p` (owned ones, 0..n_local) in the zone at time t, moving down and clear
  /// of every surface (`clear[i]`), paired with those of the previous call that were too.
  FallSums sample(double t, const FallZone& zone, const dem::ParticleStore& p,
                  const std::vector<bool>& clear);

private:
  struct Seen {
    double t = 0.0, vx = 0.0, vy = 0.0;
  };
  std::unordered_map<dem::ParticleId, Seen> last_;
};

/// The window's mean acceleration: sum m dv / sum m dt, and the tracked ore's mean speed and
/// mean downward speed.
struct FallAcceleration {
  std::size_t pairs = 0;
  double a_x = 0.0, a_y = 0.0; ///< [m/s^2]
  double mean_speed = 0.0;     ///< [m/s]
  double mean_down = 0.0;      ///< mean -v_y [m/s]
};

/// Nothing when no particle was tracked across an interval.
std::optional<FallAcceleration> fall_acceleration(const std::vector<FallSums>& intervals);

/// The most speed a stream can lose below a section to tension, when only its tensile strength
/// sigma_t holds it there: the tension at the section is at most sigma_t h, h = q / (rho_b v),
/// and it takes (T_top - T_bottom) / q <= sigma_t / (rho_b v) from the stream's speed against a
/// ballistic fall, whatever the tension's distribution below (docs/verification.md "The falling
/// stream"). sigma_t >= 0 [Pa], rho_b > 0 [kg/m^3], v > 0 the speed at the section [m/s].
double tension_limited_loss(double sigma_t, double rho_b, double v);

/// The falling stream as the report gives it: the measured acceleration as a share of g, the
/// speed it falls short of a ballistic fall by over the band, and the most the ore's tensile
/// strength could take.
struct FallingStream {
  FallAcceleration measured;
  double y_top = 0.0, y_bottom = 0.0; ///< the tracked band [m]
  double share_of_g = 0.0;            ///< -a_y / g [-]
  /// The band's fall time, (y_top - y_bottom) / mean -v_y, and the speed lost against free fall
  /// over it, (g + a_y) t_band [s, m/s].
  double band_time = 0.0, speed_loss = 0.0;
  double entry_speed = 0.0; ///< at the band's top: mean speed - (-a_y) t_band / 2 [m/s]
  /// The ore's tensile strength bound (the deposit locus' C / tan phi_t) and the speed loss it
  /// allows from the band's top (tension_limited_loss); nothing when the case gives no locus.
  std::optional<double> tensile_strength;      ///< [Pa]
  std::optional<double> loss_at_tensile_bound; ///< [m/s]
  /// The DEM's stream loses more speed than the ore's strength allows, by more than `tolerance`.
  bool held_beyond_strength(double tolerance = 0.02) const {
    return loss_at_tensile_bound && speed_loss > *loss_at_tensile_bound + tolerance;
  }
};

/// `cohesion` C and `tensile_angle` phi_t of the ore's linear yield locus (tau = C + sigma tan
/// phi_t), whose sigma-axis intercept C / tan phi_t bounds its tensile strength; nothing for
/// either when the case has none. rho_b: the stream's bulk density [kg/m^3].
FallingStream judge_fall(const FallAcceleration& a, const FallZone& zone, double g,
                         std::optional<double> cohesion, std::optional<double> tensile_angle,
                         double rho_b);

} // namespace chute::verification
