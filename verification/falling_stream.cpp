#include "verification/falling_stream.h"

#include "core/errors.h"

#include <cmath>

namespace chute::verification {

FallSums FallTracker::sample(double t, const FallZone& zone, const dem::ParticleStore& p,
                             const std::vector<bool>& clear) {
  CHUTE_REQUIRE(clear.size() == p.n_local, "a clearance flag for every particle");
  CHUTE_REQUIRE(zone.y_top > zone.y_bottom, "a fall zone of positive height");
  FallSums sums;
  std::unordered_map<dem::ParticleId, Seen> seen;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    const dem::Vec3& x = p.position[i];
    const dem::Vec3& v = p.velocity[i];
    if (!clear[i] || !(x.y < zone.y_top && x.y > zone.y_bottom) || !(v.y < 0.0) ||
        dem::norm(v) < zone.rest_speed)
      continue;
    seen.emplace(p.id[i], Seen{t, v.x, v.y});
    const auto before = last_.find(p.id[i]);
    if (before == last_.end() || !(t > before->second.t))
      continue;
    const double m = p.mass[i];
    ++sums.pairs;
    sums.mass_time += m * (t - before->second.t);
    sums.momentum_x += m * (v.x - before->second.vx);
    sums.momentum_y += m * (v.y - before->second.vy);
    sums.mass_speed += m * dem::norm(v);
    sums.mass_down += m * -v.y;
    sums.mass += m;
  }
  last_ = std::move(seen);
  return sums;
}

std::optional<FallAcceleration> fall_acceleration(const std::vector<FallSums>& intervals) {
  FallSums total;
  for (const FallSums& s : intervals) {
    total.pairs += s.pairs;
    total.mass_time += s.mass_time;
    total.momentum_x += s.momentum_x;
    total.momentum_y += s.momentum_y;
    total.mass_speed += s.mass_speed;
    total.mass_down += s.mass_down;
    total.mass += s.mass;
  }
  if (total.pairs == 0 || !(total.mass_time > 0.0))
    return std::nullopt;
  return FallAcceleration{total.pairs, total.momentum_x / total.mass_time,
                          total.momentum_y / total.mass_time, total.mass_speed / total.mass,
                          total.mass_down / total.mass};
}

double tension_limited_loss(double sigma_t, double rho_b, double v) {
  CHUTE_REQUIRE(sigma_t >= 0.0 && rho_b > 0.0 && v > 0.0, "a tension, a density and a speed");
  return sigma_t / (rho_b * v);
}

FallingStream judge_fall(const FallAcceleration& a, const FallZone& zone, double g,
                         std::optional<double> cohesion, std::optional<double> tensile_angle,
                         double rho_b) {
  CHUTE_REQUIRE(g > 0.0, "gravity");
  FallingStream f;
  f.measured = a;
  f.y_top = zone.y_top;
  f.y_bottom = zone.y_bottom;
  f.share_of_g = -a.a_y / g;
  if (a.mean_down > 0.0) {
    f.band_time = (zone.y_top - zone.y_bottom) / a.mean_down;
    f.speed_loss = (g + a.a_y) * f.band_time;
    f.entry_speed = a.mean_speed + 0.5 * a.a_y * f.band_time;
  }
  if (cohesion && tensile_angle && *cohesion >= 0.0 && *tensile_angle > 0.0 && rho_b > 0.0 &&
      f.entry_speed > 0.0) {
    f.tensile_strength = *cohesion / std::tan(*tensile_angle);
    f.loss_at_tensile_bound = tension_limited_loss(*f.tensile_strength, rho_b, f.entry_speed);
  }
  return f;
}

} // namespace chute::verification
