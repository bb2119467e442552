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
  s.bin_s.assign(bins, 0.0);
  s.bin_s2.assign(bins, 0.0);
  s.bin_s_momentum_x.assign(bins, 0.0);
  s.bin_s_momentum_y.assign(bins, 0.0);
  const auto along_bins =
      st.arriving_only
          ? std::max<std::size_t>(
                1, static_cast<std::size_t>(std::ceil(2.0 * st.half_length / st.bin_width - 1e-9)))
          : std::size_t{0};
  s.arrival_bin_flux.assign(along_bins, 0.0);
  s.arrival_bin_flux_along.assign(along_bins, 0.0);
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
    const double v_normal = vx * st.nx() + vy * st.ny();
    if (st.arriving_only && !(normal > 2.0 * R + st.clear_height && v_normal < 0.0))
      continue;
    const double m = p.mass[i];
    if (st.arriving_only) {
      s.arrival_flux += m * -v_normal;
      s.arrival_momentum_x += m * -v_normal * vx;
      s.arrival_momentum_y += m * -v_normal * vy;
      const auto j = std::min(along_bins - 1, static_cast<std::size_t>(std::max(
                                                  0.0, (along + st.half_length) / st.bin_width)));
      s.arrival_bin_flux[j] += m * -v_normal;
      s.arrival_bin_flux_along[j] += m * -v_normal * v_along;
    }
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
    s.bin_s[k] += m * along;
    s.bin_s2[k] += m * along * along;
    s.bin_s_momentum_x[k] += m * along * vx;
    s.bin_s_momentum_y[k] += m * along * vy;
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
  std::vector<double> mass, px, py, flux, ms, ms2, msx, msy;
  double w = 0.0, slab_mass = 0.0, arrival = 0.0, arrival_x = 0.0, arrival_y = 0.0;
  std::vector<double> arrival_bins, arrival_bins_along;
  for (const StreamSample& s : samples) {
    if (s.count == 0)
      continue;
    ++a.samples;
    w += s.width;
    slab_mass += s.mass;
    arrival += s.arrival_flux;
    arrival_x += s.arrival_momentum_x;
    arrival_y += s.arrival_momentum_y;
    if (arrival_bins.size() < s.arrival_bin_flux.size()) {
      arrival_bins.resize(s.arrival_bin_flux.size(), 0.0);
      arrival_bins_along.resize(s.arrival_bin_flux.size(), 0.0);
    }
    for (std::size_t j = 0; j < s.arrival_bin_flux.size(); ++j) {
      arrival_bins[j] += s.arrival_bin_flux[j];
      arrival_bins_along[j] += s.arrival_bin_flux_along[j];
    }
    const std::size_t bins = s.bin_mass.size();
    for (auto* sum : {&mass, &px, &py, &flux, &ms, &ms2, &msx, &msy})
      if (sum->size() < bins)
        sum->resize(bins, 0.0);
    for (std::size_t k = 0; k < bins; ++k) {
      mass[k] += s.bin_mass[k];
      px[k] += s.bin_momentum_x[k];
      py[k] += s.bin_momentum_y[k];
      flux[k] += s.bin_flux[k];
      ms[k] += s.bin_s[k];
      ms2[k] += s.bin_s2[k];
      msx[k] += s.bin_s_momentum_x[k];
      msy[k] += s.bin_s_momentum_y[k];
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
  double m = 0.0, mx = 0.0, my = 0.0, f = 0.0, m_s = 0.0, m_s2 = 0.0, m_sx = 0.0, m_sy = 0.0;
  for (std::size_t k = 0; k < edge; ++k) {
    m += mass[k];
    mx += px[k];
    my += py[k];
    f += flux[k];
    m_s += ms[k];
    m_s2 += ms2[k];
    m_sx += msx[k];
    m_sy += msy[k];
  }
  const auto n = static_cast<double>(a.samples);
  const double vx = mx / m, vy = my / m;
  a.speed = std::hypot(vx, vy);
  a.direction = std::atan2(-vy, vx);
  a.along = vx * st.tx + vy * st.ty;
  // The end state: the slope of V against s from the layer's mass-weighted moments; a layer
  // bunched at one s (no spread to fit on) keeps its mean.
  const double s_mean = m_s / m, var_s = m_s2 / m - s_mean * s_mean;
  double end_x = vx, end_y = vy;
  if (var_s > 1e-6 * st.half_length * st.half_length) {
    end_x += (m_sx / m - s_mean * vx) / var_s * (st.half_length - s_mean);
    end_y += (m_sy / m - s_mean * vy) / var_s * (st.half_length - s_mean);
  }
  a.end_speed = std::hypot(end_x, end_y);
  a.end_direction = std::atan2(-end_y, end_x);
  if (arrival > 0.0) {
    const double ax = arrival_x / arrival, ay = arrival_y / arrival;
    a.arrival_speed = std::hypot(ax, ay);
    a.arrival_direction = std::atan2(-ay, ax);
    a.arrival_along = ax * st.tx + ay * st.ty;
    for (std::size_t j = 0; j < arrival_bins.size(); ++j)
      if (arrival_bins[j] > 0.0)
        a.arrival_profile.push_back(
            {static_cast<double>(j) * st.bin_width,
             std::min(static_cast<double>(j + 1) * st.bin_width, 2.0 * st.half_length),
             arrival_bins[j] / arrival, arrival_bins_along[j] / arrival_bins[j]});
  }
  a.mass_flow = f / (2.0 * st.half_length) / static_cast<double>(samples.size());
  a.width = width ? *width : w / n;
  a.envelope = static_cast<double>(edge) * st.bin_width;
  a.layer_share = m / slab_mass;
  a.flux_thickness =
      a.along > 0.0 && a.width > 0.0 ? a.mass_flow / (bulk_density * a.along * a.width) : 0.0;
  return a;
}

} // namespace chute::verification
