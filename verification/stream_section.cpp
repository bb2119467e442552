#include "verification/stream_section.h"

#include "core/errors.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace chute::verification {

StreamSample measure_stream(const StreamStation& st, const dem::ParticleStore& p) {
  StreamSample s;
  std::vector<std::pair<double, double>> depth_mass; // (n + R, m) of the slab's particles
  double z_lo = 1e300, z_hi = -1e300, radius_sum = 0.0;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    const dem::Vec3& x = p.position[i];
    const dem::Vec3& v = p.velocity[i];
    const double dx = x.x - st.x, dy = x.y - st.y;
    const double along = dx * st.tx + dy * st.ty;
    const double normal = dx * st.nx() + dy * st.ny();
    const double R = p.radius[i];
    if (std::abs(along) > st.half_length || normal < -R || normal > st.max_depth ||
        std::abs(x.z) > st.half_width)
      continue;
    const double v_along = v.x * st.tx + v.y * st.ty;
    if (!(v_along > 0.0) || dem::norm(v) < st.rest_speed)
      continue;
    const double m = p.mass[i];
    ++s.count;
    s.mass += m;
    s.momentum_x += m * v.x;
    s.momentum_y += m * v.y;
    s.mass_flow += m * v_along;
    depth_mass.emplace_back(normal + R, m);
    z_lo = std::min(z_lo, x.z);
    z_hi = std::max(z_hi, x.z);
    radius_sum += R;
  }
  if (s.count == 0)
    return s;
  s.mass_flow /= 2.0 * st.half_length;
  s.width =
      std::min(z_hi - z_lo + 2.0 * radius_sum / static_cast<double>(s.count), 2.0 * st.half_width);
  // Mass-weighted 95 % quantile: the depth below which 95 % of the slab's mass lies.
  std::sort(depth_mass.begin(), depth_mass.end());
  double cumulative = 0.0;
  s.envelope = depth_mass.back().first;
  for (const auto& [depth, m] : depth_mass) {
    cumulative += m;
    if (cumulative >= 0.95 * s.mass) {
      s.envelope = depth;
      break;
    }
  }
  return s;
}

std::optional<StreamAverage> average_stream(const StreamStation& st,
                                            const std::vector<StreamSample>& samples,
                                            double bulk_density, std::optional<double> width) {
  CHUTE_REQUIRE(bulk_density > 0.0, "a stream bulk density");
  StreamAverage a;
  double mass = 0.0, px = 0.0, py = 0.0, flow = 0.0, w = 0.0, env = 0.0;
  for (const StreamSample& s : samples) {
    flow += s.mass_flow;
    if (s.count == 0)
      continue;
    ++a.samples;
    mass += s.mass;
    px += s.momentum_x;
    py += s.momentum_y;
    w += s.width;
    env += s.envelope;
  }
  if (a.samples == 0 || !(mass > 0.0))
    return std::nullopt;
  const double n = static_cast<double>(a.samples);
  const double vx = px / mass, vy = py / mass;
  a.speed = std::hypot(vx, vy);
  a.direction = std::atan2(-vy, vx);
  a.along = vx * st.tx + vy * st.ty;
  a.mass_flow = flow / static_cast<double>(samples.size());
  a.width = width ? *width : w / n;
  a.envelope = env / n;
  a.flux_thickness =
      a.along > 0.0 && a.width > 0.0 ? a.mass_flow / (bulk_density * a.along * a.width) : 0.0;
  return a;
}

} // namespace chute::verification
