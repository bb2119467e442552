#include "design/rock_box/rock_box_design.h"

#include "core/errors.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace chute::design {
namespace {

// Lower is better: suitable boxes first; among equals, the impact nearest the zone's middle.
int preference(RockBoxRecommendation r) {
  switch (r) {
  case RockBoxRecommendation::suitable:
    return 0;
  case RockBoxRecommendation::not_self_draining:
    return 1;
  case RockBoxRecommendation::overfills_clearance:
    return 2;
  case RockBoxRecommendation::wrong_choice_for_wet_sticky:
    return 3;
  case RockBoxRecommendation::trajectory_misses_static_zone:
    return 4;
  }
  return 5;
}

} // namespace

RockBoxDesign design_rock_box(const RockBoxDesignInput& in, const Trajectory& centroid) {
  if (!(in.ceiling_y > in.floor_y + in.lip_height))
    throw InputError("design.rock_box.floor_above_belt",
                     fmt::format("puts the box floor at {:.4g} m, leaving no room for retained "
                                 "material below {:.4g} m (expected the ceiling above floor + lip)",
                                 in.floor_y, in.ceiling_y));
  RockBoxDesign best;
  double best_offset = std::numeric_limits<double>::infinity();
  const int nx = 38, nw = 11;
  for (int i = 0; i <= nx; ++i) {
    const double lip_x = in.x_min + (in.x_max - in.x_min) * i / nx;
    // The trajectory in the box frame: x from the lip toward the back wall, y up from the floor.
    std::vector<TrajectoryPoint> path;
    for (const auto& s : centroid.stations)
      path.push_back({s.x - lip_x, s.y - in.floor_y, s.speed});
    for (int j = 0; j <= nw; ++j) {
      RockBoxInput box;
      box.key = "design.rock_box";
      box.W_rb = in.width_min + (in.width_max - in.width_min) * j / nw;
      box.h_s = in.lip_height;
      box.H_avail = in.ceiling_y - in.floor_y;
      box.H_clear = box.H_avail;
      box.gamma_s = in.static_angle;
      box.margin = in.margin;
      box.mdot = in.mdot;
      box.rho_s = in.rho_s;
      box.b_w = in.b_w;
      box.mu_int = in.mu_int;
      box.tau_a = in.tau_a;
      box.wet_sticky = in.wet_sticky;
      box.g = in.g;
      const RockBoxResult r = rock_box(box, path);
      ++best.candidates;
      const double offset = r.impact_point.status == ImpactPointStatus::on_static_surface
                                ? std::abs(r.impact_point.x - 0.5 * r.zone.W_s)
                                : std::numeric_limits<double>::infinity();
      const bool better =
          preference(r.recommendation) < preference(best.recommendation) ||
          (preference(r.recommendation) == preference(best.recommendation) && offset < best_offset);
      if (best.candidates == 1 || better) {
        best.recommendation = r.recommendation;
        best.lip_x = lip_x;
        best.width = box.W_rb;
        best.result = r;
        best_offset = offset;
      }
    }
  }
  return best;
}

} // namespace chute::design
