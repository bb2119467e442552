#include "verification/stream_section.h"

#include "core/errors.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace chute::verification {

StreamSample measure_stream(const StreamStation& st, const dem::ParticleStore& p) {
  CHUTE_REQUIRE(st.bin_width > 0.0 && st.max_depth > 0.0, "a depth profile");
  StreamSample s;
  const auto bins = static_cast<std::size_t>(std::ceil(st.max_depth / st.bin_width)) + 1;
  s.bin_mass.assign(bins, 0.0);
  s.bin_momentum_x.assign(bins, 0.0);
  s.bin_momentum_y.assign(bins, 0.0);
  s.bin_flux.assign(bins, 0.0);
  double z_lo = std::numeric_limits<double>::infinity(),
         z_hi = -std::numeric_limits<double>::infinity(), radius_sum = 0.0;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    const dem::Vec3& x = p.position[i];
    const dem::Vec3& v = p.velocity[i];
    const double dx = x.x - st.x, dy = x.y - st.y;
    const double along = dx * st.tx + dy * st.ty;
    // Upstream of the end a curved surface's tangent beside the particle is turned against the
    // end's by the angle the particle sits back round the arc's centre: clockwise for a concave
    // arc with the stream running left to right, so the velocity is turned back anticlockwise,
    // into the end's frame.
    const double u = st.half_length - along;
    double normal = dx * st.nx() + dy * st.ny(), turn = 0.0;
    if (st.curvature > 0.0 && u > 0.0 && u <= st.curved_length) {
      const double r_c = 1.0 / st.curvature;
      const double cx = st.x + st.half_length * st.tx + r_c * st.nx();
      const double cy = st.y + st.half_length * st.ty + r_c * st.ny();
      const double ox = x.x - cx, oy = x.y - cy, ex = -r_c * st.nx(), ey = -r_c * st.ny();
      normal = r_c - std::hypot(ox, oy);
      turn = std::abs(std::atan2(ex * oy - ey * ox, ex * ox + ey * oy));
    }
    const double R = p.radius[i];
    if (std::abs(along) > st.half_length || normal < -R || normal > st.max_depth ||
        std::abs(x.z) > st.half_width)
      continue;
    const double c = std::cos(turn), sn = std::sin(turn);
    const double vx = c * v.x - sn * v.y, vy = sn * v.x + c * v.y;
    const double v_along = vx * st.tx + vy * st.ty;
    if (!(v_along > 0.0) || dem::norm(v) < st.rest_speed)
      continue;
    if (st.arriving_only &&
        !(normal > 1.1 * R + st.clear_height && vx * st.nx() + vy * st.ny() < 0.0))
      continue;
    const double m = p.mass[i];
    ++s.count;
    s.mass += m;
    s.momentum_x += m * vx;
    s.momentum_y += m * vy;
    s.mass_flow += m * v_along;
    const auto k =
        std::min(bins - 1, static_cast<std::size_t>(std::max(0.0, normal) / st.bin_width));
    s.bin_mass[k] += m;
    s.bin_momentum_x[k] += m * vx;
    s.bin_momentum_y[k] += m * vy;
    s.bin_flux[k] += m * v_along;
    z_lo = std::min(z_lo, x.z);
    z_hi = std::max(z_hi, x.z);
    radius_sum += R;
  }
  if (s.count == 0)
    return s;
  s.mass_flow /= 2.0 * st.half_length;
  s.width =
      std::min(z_hi - z_lo + 2.0 * radius_sum / static_cast<double>(s.count), 2.0 * st.half_width);
  return s;
}

std::optional<StreamAverage> average_stream(const StreamStation& st,
                                            const std::vector<StreamSample>& samples,
                                            double bulk_density, std::optional<double> width) {
  CHUTE_REQUIRE(bulk_density > 0.0, "a stream bulk density");
  StreamAverage a;
  std::vector<double> mass, px, py, flux;
  double w = 0.0, slab_mass = 0.0;
  for (const StreamSample& s : samples) {
    if (s.count == 0)
      continue;
    ++a.samples;
    w += s.width;
    slab_mass += s.mass;
    if (mass.size() < s.bin_mass.size()) {
      mass.resize(s.bin_mass.size(), 0.0);
      px.resize(s.bin_mass.size(), 0.0);
      py.resize(s.bin_mass.size(), 0.0);
      flux.resize(s.bin_mass.size(), 0.0);
    }
    for (std::size_t k = 0; k < s.bin_mass.size(); ++k) {
      mass[k] += s.bin_mass[k];
      px[k] += s.bin_momentum_x[k];
      py[k] += s.bin_momentum_y[k];
      flux[k] += s.bin_flux[k];
    }
  }
  if (a.samples == 0 || !(slab_mass > 0.0))
    return std::nullopt;
  // The layer: from the surface through the profile's peak to the first bin under half of it.
  const std::size_t peak =
      static_cast<std::size_t>(std::max_element(mass.begin(), mass.end()) - mass.begin());
  std::size_t edge = peak + 1;
  while (edge < mass.size() && mass[edge] >= 0.5 * mass[peak])
    ++edge;
  if (st.arriving_only)
    edge = mass.size();
  double m = 0.0, mx = 0.0, my = 0.0, f = 0.0;
  for (std::size_t k = 0; k < edge; ++k) {
    m += mass[k];
    mx += px[k];
    my += py[k];
    f += flux[k];
  }
  const auto n = static_cast<double>(a.samples);
  const double vx = mx / m, vy = my / m;
  a.speed = std::hypot(vx, vy);
  a.direction = std::atan2(-vy, vx);
  a.along = vx * st.tx + vy * st.ty;
  a.mass_flow = f / (2.0 * st.half_length) / static_cast<double>(samples.size());
  a.width = width ? *width : w / n;
  a.envelope = static_cast<double>(edge) * st.bin_width;
  a.layer_share = m / slab_mass;
  a.flux_thickness =
      a.along > 0.0 && a.width > 0.0 ? a.mass_flow / (bulk_density * a.along * a.width) : 0.0;
  return a;
}

} // namespace chute::verification
