// A rank's part of the wall mesh (WallSet::build with a region, docs/dem/parallel.md §5): it
// must give every contact a particle near the region can have exactly as the whole mesh does,
// name features by their whole-mesh numbers, keep moving parts whole, and still validate every
// triangle.

#include "tests/dem/wall/wall_test_meshes.h"

#include "dem/wall/wall_contacts.h"
#include "dem/wall/wall_set.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <tuple>
#include <vector>

using namespace chute::dem;
using namespace chute::dem::testing;
namespace geometry = chute::geometry;

namespace {

constexpr double R = 0.01;
constexpr double skin = 0.4 * R;
constexpr double reach = R + skin; // f_c = 1

const std::vector<PlaneWall> floor_only{{"floor", 1, {0.0, -0.5, 0.0}, {0.0, 1.0, 0.0}}};

bool inside(const Box& b, const Vec3& x) {
  return x.x >= b.lo.x && x.x <= b.hi.x && x.y >= b.lo.y && x.y <= b.hi.y && x.z >= b.lo.z &&
         x.z <= b.hi.z;
}

/// Spheres near the surface of every still triangle, a third of them over an edge or a vertex
/// (where the order-dependent rules decide), within `inner`.
ParticleStore spheres_near(const WallSet& whole, const Box& inner, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  ParticleStore p;
  ParticleId id = 0;
  const std::size_t n_still = whole.part_triangle_begin[2];
  for (std::size_t t = 0; t < n_still; ++t)
    for (int k = 0; k < 6; ++k) {
      std::array<double, 3> b = {u(rng), u(rng), u(rng)};
      const int snap = k % 3; // 0: face, 1: edge, 2: vertex
      if (snap >= 1)
        b[k % 3 == 1 ? 2U : 1U] = 0.0;
      if (snap == 2)
        b[0] = 0.0;
      const double sum = b[0] + b[1] + b[2] > 0.0 ? b[0] + b[1] + b[2] : 1.0;
      const auto& P = whole.tri_corner[t];
      const Vec3 q = (b[0] / sum) * P[0] + (b[1] / sum) * P[1] + (b[2] / sum) * P[2];
      const Vec3 lateral{u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5};
      const Vec3 x = q + (R * (1.2 * u(rng) - 0.3)) * whole.tri_normal[t] + (0.6 * R) * lateral;
      if (inside(inner, x))
        p.add_local(id++, 0, R, 1.0, x);
    }
  return p;
}

/// Every contact of one pass: (particle id, whole-mesh feature, kind, point, distance, normal).
using Contact = std::tuple<ParticleId, std::uint32_t, int, double, double, double, double, double,
                           double, double>;

std::vector<Contact> contacts(const ParticleStore& p, const WallSet& walls) {
  WallContacts c(2);
  c.build(p, walls, 1.0, skin);
  std::vector<Contact> out;
  c.for_each_hit(
      p, walls, 1e-5, 1.0,
      [&](std::size_t i, const ContactGeometry& g, std::uint32_t, double*, const WallHit& h) {
        const std::uint32_t local =
            h.feature == WallFeature::plane
                ? static_cast<std::uint32_t>(walls.triangle_count() + h.index)
                : h.index;
        out.emplace_back(p.id[i], walls.global_feature(local), static_cast<int>(h.feature),
                         h.point.x, h.point.y, h.point.z, g.r, g.n.x, g.n.y, g.n.z);
        return true;
      });
  std::sort(out.begin(), out.end());
  return out;
}

} // namespace

TEST_SUITE("dem.wall.subset") {
  TEST_CASE("a region's subset gives the whole mesh's contacts bit for bit, by whole numbers") {
    const std::vector<MeshWall> meshes = three_parts();
    const WallSet whole = WallSet::build(meshes, floor_only);
    REQUIRE(whole.triangle_count() == whole.global_triangle_count());
    const std::size_t n_whole = whole.triangle_count();
    // Cuts through the plate, the trough and both: bricks of a 2-, 3- and 4-rank decomposition.
    const std::vector<Box> bricks{{{-1.0, -1.0, -1.0}, {0.5, 2.0, 2.0}},
                                  {{0.5, -1.0, -1.0}, {3.0, 2.0, 2.0}},
                                  {{0.3, -1.0, 0.41}, {1.37, 2.0, 0.77}},
                                  {{0.62, 0.08, -1.0}, {3.0, 2.0, 0.5}}};
    std::size_t compared = 0;
    for (std::size_t b = 0; b < bricks.size(); ++b) {
      CAPTURE(b);
      const Box region = grown(bricks[b], reach);
      const WallSet part = WallSet::build(meshes, floor_only, region);
      CHECK(part.global_triangle_count() == n_whole);
      CHECK(part.triangle_count() < n_whole);
      CHECK(part.plane_count() == 1U);
      // The core (bounding box meets the region) is there, in whole-mesh order.
      std::vector<std::uint32_t> kept;
      for (std::size_t t = 0; t < part.triangle_count(); ++t)
        kept.push_back(part.global_triangle(t));
      CHECK(std::is_sorted(kept.begin(), kept.end()));
      for (std::size_t t = 0; t < n_whole; ++t) {
        Vec3 lo = whole.tri_corner[t][0], hi = lo;
        for (const Vec3& P : whole.tri_corner[t]) {
          lo = {std::min(lo.x, P.x), std::min(lo.y, P.y), std::min(lo.z, P.z)};
          hi = {std::max(hi.x, P.x), std::max(hi.y, P.y), std::max(hi.z, P.z)};
        }
        const bool meets = overlaps(Box{lo, hi}, region);
        const bool moving = whole.tri_part[t] == 2;
        if (!meets && !moving)
          continue;
        const auto it = std::lower_bound(kept.begin(), kept.end(), static_cast<std::uint32_t>(t));
        REQUIRE(it != kept.end());
        REQUIRE(*it == t);
        // Its one-ring is there too, so its derived data is the whole mesh's, also for edges and
        // corners out of reach: owners, activity, canonical side tests, vertex zones.
        const auto l = static_cast<std::size_t>(it - kept.begin());
        CHECK(part.tri_mask[l] == whole.tri_mask[t]);
        CHECK(part.tri_owner[l] == whole.tri_owner[t]);
        CHECK(part.tri_tie[l] == whole.tri_tie[t]);
        for (std::size_t k = 0; k < 3; ++k) {
          CHECK(part.side_sign[l][k] == whole.side_sign[t][k]);
          CHECK(part.side_base[l][k] == whole.side_base[t][k]);
          CHECK(part.side_normal[l][k] == whole.side_normal[t][k]);
          CHECK(part.global_triangle(part.zone_owner[3 * l + k]) == whole.zone_owner[3 * t + k]);
          CHECK(part.tri_zone_radius2[l][k] == whole.tri_zone_radius2[t][k]);
          CHECK(part.edge_use_begin[3 * l + k + 1] - part.edge_use_begin[3 * l + k] ==
                whole.edge_use_begin[3 * t + k + 1] - whole.edge_use_begin[3 * t + k]);
        }
      }
      // The pulley (a moving part) is whole wherever the region is.
      CHECK(part.part_triangle_begin[3] - part.part_triangle_begin[2] ==
            whole.part_triangle_begin[3] - whole.part_triangle_begin[2]);

      const ParticleStore p = spheres_near(whole, bricks[b], 11 + static_cast<unsigned>(b));
      REQUIRE(p.n_local > 100);
      const std::vector<Contact> expected = contacts(p, whole);
      const std::vector<Contact> got = contacts(p, part);
      CHECK(expected.size() > p.n_local / 2);
      REQUIRE(got.size() == expected.size());
      for (std::size_t k = 0; k < got.size(); ++k) {
        CAPTURE(k);
        CHECK(got[k] == expected[k]); // exact: same feature, point, distance and normal
      }
      compared += got.size();
    }
    CHECK(compared > 4000); // about 5 000 on faces, edges and vertices
  }

  TEST_CASE("contact history moves onto another subset by whole-mesh numbers") {
    // A re-cut swaps a rank's subset under its contact lists: the active contacts and their
    // history must come out of the next build unchanged.
    const std::vector<MeshWall> meshes = three_parts();
    const WallSet whole = WallSet::build(meshes, floor_only);
    const Box brick{{0.3, -1.0, 0.2}, {1.4, 2.0, 0.8}};
    const ParticleStore p = spheres_near(whole, brick, 5);
    REQUIRE(p.n_local > 50);
    const Box a = grown(brick, reach);
    const Box b{a.lo - Vec3{0.3, 0.3, 0.3}, a.hi + Vec3{0.0, 0.0, 0.2}};
    const WallSet first = WallSet::build(meshes, floor_only, a);
    const WallSet second = WallSet::build(meshes, floor_only, b);
    REQUIRE(first.triangle_count() != second.triangle_count());
    WallContacts c(2);
    c.build(p, first, 1.0, skin);
    c.for_each_hit(
        p, first, 1e-5, 1.0,
        [&](std::size_t i, const ContactGeometry&, std::uint32_t, double* h, const WallHit& hit) {
          h[0] = static_cast<double>(p.id[i]);
          h[1] = static_cast<double>(first.global_triangle(hit.index));
          return hit.feature != WallFeature::plane;
        });
    using Record = std::tuple<ParticleId, std::uint32_t, double, double>;
    const auto records = [&c] {
      std::vector<Record> r;
      c.for_each_active_history([&](ParticleId id, std::uint32_t f, std::span<const double> h) {
        r.emplace_back(id, f, h[0], h[1]);
      });
      std::sort(r.begin(), r.end());
      return r;
    };
    const std::vector<Record> before = records();
    REQUIRE(before.size() > 50);
    for (const auto& [id, f, h0, h1] : before) {
      CHECK(h0 == static_cast<double>(id));
      CHECK(h1 == static_cast<double>(f)); // reported by its whole-mesh number
    }
    c.build(p, second, 1.0, skin);
    CHECK(records() == before);
    CHECK(c.active_count() == before.size());
  }

  TEST_CASE("a moving part is kept whole and take_motion_state carries its motion over") {
    const std::vector<MeshWall> meshes = three_parts();
    WallSet whole = WallSet::build(meshes, floor_only);
    whole.set_motion(2, RigidMotion{{}, {0.0, 0.0, 3.0}, {2.2, 0.0, 0.0}});
    for (int k = 0; k < 50; ++k)
      whole.move(1e-3);
    // Far from the pulley: only it is kept, and it takes the moved vertices.
    WallSet part = WallSet::build(meshes, floor_only, Box{{-0.5, -0.5, -0.5}, {-0.4, -0.4, -0.4}});
    CHECK(part.triangle_count() == whole.part_triangle_begin[3] - whole.part_triangle_begin[2]);
    part.take_motion_state(whole);
    CHECK(part.part_moving[2] == 1);
    CHECK(part.travel == whole.travel);
    CHECK(part.version == whole.version + 1); // lists built on `whole` re-grid
    const std::uint32_t v0 = whole.part_vertex_begin[2];
    for (std::uint32_t v = 0; v < part.vertex_count(); ++v)
      CHECK(part.vertex[v] == whole.vertex[v0 + v]);
    for (std::size_t t = 0; t < part.triangle_count(); ++t)
      CHECK(part.tri_normal[t] == whole.tri_normal[part.global_triangle(t)]);
    // And both move on alike.
    whole.move(1e-3);
    part.move(1e-3);
    for (std::uint32_t v = 0; v < part.vertex_count(); ++v)
      CHECK(part.vertex[v] == whole.vertex[v0 + v]);
  }

  TEST_CASE("every triangle is validated, also where the region keeps none") {
    std::vector<MeshWall> meshes = three_parts();
    meshes[0].mesh.vertices.push_back({9.0, 9.0, 9.0});
    const auto n = static_cast<std::uint32_t>(meshes[0].mesh.vertices.size());
    meshes[0].mesh.triangles.push_back({n - 1, n - 1, 0});
    meshes[0].mesh.flags.push_back(meshes[0].mesh.flags.back());
    CHECK_THROWS_AS(WallSet::build(meshes, floor_only, Box{{0.0, 0.0, 0.0}, {0.1, 0.1, 0.1}}),
                    geometry::InvalidMesh);
  }
}
