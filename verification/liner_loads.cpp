#include "verification/liner_loads.h"

#include "core/errors.h"

#include <algorithm>
#include <array>
#include <limits>
#include <numeric>

namespace chute::verification {

TriangleLoads triangle_loads(const std::vector<dem::MeshWall>& walls,
                             const dem::Simulation::WallLoads& loads,
                             const std::vector<double>& slip_speed) {
  TriangleLoads out;
  std::size_t t = 0;
  for (const dem::MeshWall& w : walls)
    for (const auto& tri : w.mesh.triangles) {
      const auto& a = w.mesh.vertices[tri[0]];
      const auto& b = w.mesh.vertices[tri[1]];
      const auto& c = w.mesh.vertices[tri[2]];
      const dem::Vec3 ab{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
      const dem::Vec3 ac{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
      const double area = 0.5 * dem::norm(dem::cross(ab, ac));
      const double per = loads.duration > 0.0 && area > 0.0 ? 1.0 / (loads.duration * area) : 0.0;
      out.area.push_back(area);
      // Not tracked (no loads window reached): no loads to show.
      const double p = t < loads.normal_impulse.size() ? loads.normal_impulse[t] * per : 0.0;
      out.pressure.push_back(p);
      out.shear.push_back(t < loads.shear_impulse.size() ? loads.shear_impulse[t] * per : 0.0);
      const double v = t < slip_speed.size() ? slip_speed[t] : 0.0;
      out.slip_speed.push_back(v);
      out.archard_mean_field.push_back(p * v);
      out.archard.push_back(t < loads.sliding_work.size() ? loads.sliding_work[t] * per : p * v);
      ++t;
    }
  CHUTE_REQUIRE(slip_speed.empty() || slip_speed.size() == t,
                "a slip speed for every wall triangle, in the walls' order");
  return out;
}

double weighted_quantile(std::vector<double> values, std::vector<double> weights, double q) {
  CHUTE_REQUIRE(values.size() == weights.size(), "a weight for every value");
  if (values.empty())
    return 0.0;
  std::vector<std::size_t> order(values.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
  const double total = std::accumulate(weights.begin(), weights.end(), 0.0);
  double cumulative = 0.0;
  for (const std::size_t k : order) {
    cumulative += weights[k];
    if (cumulative >= q * total * (1.0 - 1e-12))
      return values[k];
  }
  return values[order.back()];
}

std::vector<PartLoads> part_loads(const std::vector<dem::MeshWall>& walls,
                                  const TriangleLoads& loads) {
  std::vector<PartLoads> out;
  std::size_t t = 0;
  for (const dem::MeshWall& w : walls) {
    PartLoads pl;
    pl.part = w.mesh.part;
    std::vector<double> area, pressure, shear, archard;
    double force = 0.0;
    for (std::size_t k = 0; k < w.mesh.triangles.size(); ++k, ++t) {
      pl.max_pressure = std::max(pl.max_pressure, loads.pressure[t]);
      pl.max_shear = std::max(pl.max_shear, loads.shear[t]);
      pl.archard_max = std::max(pl.archard_max, loads.archard[t]);
      if (!(loads.pressure[t] > 0.0))
        continue;
      area.push_back(loads.area[t]);
      pressure.push_back(loads.pressure[t]);
      shear.push_back(loads.shear[t]);
      archard.push_back(loads.archard[t]);
      pl.loaded_area += loads.area[t];
      force += loads.pressure[t] * loads.area[t];
    }
    pl.mean_pressure = pl.loaded_area > 0.0 ? force / pl.loaded_area : 0.0;
    pl.pressure_p50 = weighted_quantile(pressure, area, 0.50);
    pl.pressure_p95 = weighted_quantile(pressure, area, 0.95);
    pl.pressure_p99 = weighted_quantile(pressure, area, 0.99);
    pl.shear_p50 = weighted_quantile(shear, area, 0.50);
    pl.shear_p95 = weighted_quantile(shear, area, 0.95);
    pl.shear_p99 = weighted_quantile(shear, area, 0.99);
    pl.archard_p99 = weighted_quantile(archard, area, 0.99);
    out.push_back(pl);
  }
  return out;
}

const std::vector<double>& wall_friction_band_edges() {
  static const std::vector<double> edges{0.0, 2e3, 5e3, 10e3, 20e3};
  return edges;
}

std::optional<PartWallFriction> wall_friction(const std::vector<dem::MeshWall>& walls,
                                              const TriangleLoads& loads, const std::string& part,
                                              const WallLocus& locus) {
  const std::vector<double>& edges = wall_friction_band_edges();
  std::size_t t = 0;
  for (const dem::MeshWall& w : walls) {
    const std::size_t n = w.mesh.triangles.size();
    if (w.mesh.part != part) {
      t += n;
      continue;
    }
    // Per band: Σ A, Σ p A, Σ τ A, Σ τ_w(p) A.
    std::vector<std::array<double, 4>> sums(edges.size(), {0.0, 0.0, 0.0, 0.0});
    for (std::size_t k = t; k < t + n; ++k) {
      const double p = loads.pressure[k];
      if (!(p > 0.0))
        continue;
      const auto band = static_cast<std::size_t>(std::upper_bound(edges.begin(), edges.end(), p) -
                                                 edges.begin() - 1);
      std::array<double, 4>& s = sums[band];
      const double a = loads.area[k];
      s[0] += a;
      s[1] += p * a;
      s[2] += loads.shear[k] * a;
      s[3] += (locus.tau_wa + p * locus.tan_phi_w) * a;
    }
    PartWallFriction out;
    out.part = part;
    double shear = 0.0, locus_shear = 0.0;
    for (std::size_t b = 0; b < edges.size(); ++b) {
      const std::array<double, 4>& s = sums[b];
      if (!(s[0] > 0.0))
        continue;
      WallFrictionBand band;
      band.p_low = edges[b];
      band.p_high = b + 1 < edges.size() ? edges[b + 1] : std::numeric_limits<double>::infinity();
      band.area = s[0];
      band.mean_pressure = s[1] / s[0];
      band.dem_ratio = s[2] / s[1];
      band.locus_ratio = s[3] / s[1];
      out.bands.push_back(band);
      out.loaded_area += s[0];
      shear += s[2];
      locus_shear += s[3];
    }
    if (out.bands.empty() || !(locus_shear > 0.0))
      return std::nullopt;
    out.excess = shear / locus_shear - 1.0;
    return out;
  }
  return std::nullopt;
}

} // namespace chute::verification
