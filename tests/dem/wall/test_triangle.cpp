#include "tests/dem/wall/wall_test_meshes.h"

#include "dem/wall/triangle.h"
#include "dem/wall/wall_set.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>

using namespace chute::dem;
using namespace chute::dem::testing;
namespace geometry = chute::geometry;

namespace {

Vec3 random_vec(std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return {u(rng), u(rng), u(rng)};
}

/// The smallest distance from p to points sampled on a barycentric grid of n x n over the
/// triangle (the triangle itself, no interpolation), and the sampled point.
std::pair<double, Vec3> sampled_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c,
                                         int n) {
  double best = std::numeric_limits<double>::infinity();
  Vec3 at;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; i + j <= n; ++j) {
      const double u = static_cast<double>(i) / n, v = static_cast<double>(j) / n;
      const Vec3 q = a + u * (b - a) + v * (c - a);
      const double d = norm(p - q);
      if (d < best) {
        best = d;
        at = q;
      }
    }
  return {best, at};
}

TriangleRegion edge_region(std::size_t k) {
  return static_cast<TriangleRegion>(static_cast<int>(TriangleRegion::edge0) + static_cast<int>(k));
}
TriangleRegion corner_region(std::size_t k) {
  return static_cast<TriangleRegion>(static_cast<int>(TriangleRegion::corner0) +
                                     static_cast<int>(k));
}

} // namespace

TEST_SUITE("dem.wall.triangle") {
  TEST_CASE("closest point on a triangle agrees with brute-force sampling") {
    std::mt19937_64 rng(42);
    constexpr int n = 240; // grid step L/240: the sampled minimum is within L/240 of the true one
    for (int trial = 0; trial < 60; ++trial) {
      const Vec3 a = random_vec(rng, 1.0), b = random_vec(rng, 1.0), c = random_vec(rng, 1.0);
      const double L = std::max({norm(b - a), norm(c - b), norm(a - c)});
      if (norm(cross(b - a, c - a)) < 0.05 * L * L)
        continue; // skip slivers: the grid would not resolve them
      for (int k = 0; k < 4; ++k) {
        const Vec3 p = random_vec(rng, 2.0);
        CAPTURE(trial);
        CAPTURE(k);
        const ClosestPoint cp = closest_point_on_triangle(p, a, b, c);
        const auto [d_sampled, q_sampled] = sampled_distance(p, a, b, c, n);
        const double d = norm(p - cp.point);
        // The exact minimum is never above a sampled distance, and no further below the sampled
        // minimum than one grid step (Lipschitz bound of the distance).
        CHECK(d <= d_sampled + 1e-12);
        CHECK(d >= d_sampled - L / n);
        // The point lies on the triangle: in its plane, with barycentric coordinates in [0, 1].
        const Vec3 nn = cross(b - a, c - a);
        CHECK(std::abs(dot(cp.point - a, nn)) <= 1e-12 * norm(nn));
        const double area = norm2(nn);
        const double u = dot(cross(c - b, cp.point - b), nn) / area;
        const double v = dot(cross(a - c, cp.point - c), nn) / area;
        CHECK(u >= -1e-12);
        CHECK(v >= -1e-12);
        CHECK(1.0 - u - v >= -1e-12);
        (void)q_sampled;
      }
    }
  }

  TEST_CASE("closest point on a triangle: every region is recognised with the exact point") {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u01(0.05, 0.95);
    for (int trial = 0; trial < 40; ++trial) {
      const std::array<Vec3, 3> P{random_vec(rng, 1.0), random_vec(rng, 1.0), random_vec(rng, 1.0)};
      const Vec3 nn = cross(P[1] - P[0], P[2] - P[0]);
      if (norm(nn) < 0.1)
        continue;
      const Vec3 n = nn / norm(nn);
      const double h = 0.5 * (u01(rng) - 0.5); // above or below the plane
      CAPTURE(trial);
      SUBCASE("face") {
        double s = u01(rng), t = u01(rng);
        if (s + t > 1.0) {
          s = 1.0 - s;
          t = 1.0 - t;
        }
        const Vec3 q = P[0] + s * (P[1] - P[0]) + t * (P[2] - P[0]);
        const ClosestPoint cp = closest_point_on_triangle(q + h * n, P[0], P[1], P[2]);
        CHECK(cp.region == TriangleRegion::face);
        CHECK(norm(cp.point - q) < 1e-12);
      }
      SUBCASE("edges") {
        for (std::size_t k = 0; k < 3; ++k) {
          const Vec3 e = P[(k + 1) % 3] - P[k];
          const Vec3 m = cross(e, n) / norm(e); // outward in the plane
          const Vec3 q = P[k] + u01(rng) * e;
          const ClosestPoint cp =
              closest_point_on_triangle(q + 0.3 * u01(rng) * m + h * n, P[0], P[1], P[2]);
          CHECK(cp.region == edge_region(k));
          CHECK(norm(cp.point - q) < 1e-12);
        }
      }
      SUBCASE("corners") {
        for (std::size_t k = 0; k < 3; ++k) {
          const Vec3 u1 = (P[(k + 1) % 3] - P[k]) / norm(P[(k + 1) % 3] - P[k]);
          const Vec3 u2 = (P[(k + 2) % 3] - P[k]) / norm(P[(k + 2) % 3] - P[k]);
          // -(u1 + u2) lies in the corner's normal cone: its dot with either edge is <= 0.
          const Vec3 out = -(u1 + u2);
          const ClosestPoint cp =
              closest_point_on_triangle(P[k] + 0.4 * u01(rng) * out + h * n, P[0], P[1], P[2]);
          CHECK(cp.region == corner_region(k));
          CHECK(norm(cp.point - P[k]) < 1e-15);
        }
      }
    }
  }

  TEST_CASE("the flag-aware wall test equals the plain closest point on a lone triangle") {
    // A single triangle has only border features, all active, and owns them: WallSet::classify
    // must reproduce the plain Voronoi regions and points, and accept every feature.
    std::mt19937_64 rng(3);
    for (int trial = 0; trial < 20; ++trial) {
      geometry::TriMesh m;
      for (int k = 0; k < 3; ++k) {
        const Vec3 v = random_vec(rng, 1.0);
        m.vertices.push_back({v.x, v.y, v.z});
      }
      m.triangles.push_back({0, 1, 2});
      set_flags(m);
      const WallSet w = WallSet::build({wall_of(m)}, {});
      const auto& P = w.tri_corner[0];
      for (int k = 0; k < 50; ++k) {
        const Vec3 x = random_vec(rng, 2.0);
        CAPTURE(trial);
        CAPTURE(k);
        const ClosestPoint cp = closest_point_on_triangle(x, P[0], P[1], P[2]);
        const TriangleHit h = w.classify(0, x);
        CHECK(w.accepts(0, h, x));
        CHECK(norm(h.point - cp.point) < 1e-12);
        CHECK(h.distance2 == doctest::Approx(norm2(x - cp.point)).epsilon(1e-12));
        switch (cp.region) {
        case TriangleRegion::face:
          CHECK(h.feature == WallFeature::face);
          break;
        case TriangleRegion::edge0:
        case TriangleRegion::edge1:
        case TriangleRegion::edge2:
          CHECK(h.feature == WallFeature::edge);
          CHECK(h.k == static_cast<int>(cp.region) - static_cast<int>(TriangleRegion::edge0));
          break;
        default:
          CHECK(h.feature == WallFeature::corner);
          CHECK(h.k == static_cast<int>(cp.region) - static_cast<int>(TriangleRegion::corner0));
        }
      }
    }
  }
}
