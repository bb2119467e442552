#include "tests/dem/wall/wall_test_meshes.h"

#include "dem/wall/wall_contacts.h"
#include "dem/wall/wall_set.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace chute::dem;
using namespace chute::dem::testing;

TEST_SUITE("dem.wall.plane") {
  TEST_CASE("a plane wall: overlap R - h and the plane normal, also for an oblique plane") {
    const double R = 0.01;
    SUBCASE("floor") {
      const WallSet w = WallSet::build({}, {PlaneWall{"floor", 2, {0.0, 0.0, 0.0}, {0, 1, 0}}});
      const auto seen = contacts_of(w, {0.3, 0.004, -7.0}, R, {0.1, -0.2, 0.0});
      REQUIRE(seen.size() == 1);
      CHECK(seen[0].hit.feature == WallFeature::plane);
      CHECK(seen[0].species == 2);
      CHECK(seen[0].g.delta_n == doctest::Approx(R - 0.004).epsilon(1e-12));
      CHECK(seen[0].g.n.y == 1.0);
      CHECK(seen[0].g.v_n == doctest::Approx(-0.2).epsilon(1e-12));
      CHECK(seen[0].g.v_t.x == doctest::Approx(0.1).epsilon(1e-12));
      CHECK(contacts_of(w, {0.3, 1.001 * R, 0.0}, R).empty());
    }
    SUBCASE("oblique plane with a non-unit normal: it is normalised") {
      const Vec3 n_in{1.0, 2.0, 2.0}; // |n| = 3
      const Vec3 P{0.5, -0.2, 0.1};
      const WallSet w = WallSet::build({}, {PlaneWall{"ramp", 0, P, n_in}});
      const Vec3 n = n_in / 3.0;
      const Vec3 x = P + 0.006 * n + Vec3{2.0, -2.0, 1.0} * 0.3; // (2,-2,1) is perpendicular to n
      const auto seen = contacts_of(w, x, R);
      REQUIRE(seen.size() == 1);
      CHECK(seen[0].g.delta_n == doctest::Approx(R - 0.006).epsilon(1e-10));
      CHECK(norm(seen[0].g.n - n) < 1e-15);
      CHECK(norm(seen[0].hit.point - (x - 0.006 * n)) < 1e-12);
    }
  }

  TEST_CASE("box_planes: six planes with inward normals, a sphere in a corner touches three") {
    const Box box{{-1.0, 0.0, 2.0}, {1.0, 3.0, 2.5}};
    const auto planes = box_planes(box, 4);
    REQUIRE(planes.size() == 6);
    const Vec3 centre = 0.5 * (box.lo + box.hi);
    for (const PlaneWall& p : planes) {
      CAPTURE(p.name);
      CHECK(norm(p.normal) == 1.0);
      CHECK(p.species == 4);
      // The box centre is on the inner side, at half the box width along the normal.
      const double h = dot(centre - p.point, p.normal);
      CHECK(h > 0.0);
      const Vec3 half = 0.5 * (box.hi - box.lo);
      CHECK(h == doctest::Approx(std::abs(dot(half, p.normal))).epsilon(1e-15));
    }
    const WallSet w = WallSet::build({}, planes);
    const double R = 0.02;
    const Vec3 x = box.hi - Vec3{0.01, 0.015, 0.005};
    const auto seen = contacts_of(w, x, R);
    REQUIRE(seen.size() == 3);
    std::vector<double> d;
    for (const auto& s : seen) {
      d.push_back(R - s.g.delta_n);
      CHECK(dot(s.g.n, x - s.hit.point) > 0.0); // the normal points from the wall to the centre
    }
    std::sort(d.begin(), d.end());
    CHECK(d[0] == doctest::Approx(0.005).epsilon(1e-10));
    CHECK(d[1] == doctest::Approx(0.010).epsilon(1e-10));
    CHECK(d[2] == doctest::Approx(0.015).epsilon(1e-10));
  }

  TEST_CASE("plane history is kept per (particle, plane) and ends at separation") {
    const WallSet w = WallSet::build({}, box_planes({{0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}}, 0));
    const double R = 0.02;
    ParticleStore p;
    p.add_local(1, 0, R, 1.0, {0.01, 0.5, 0.5});  // touches x_min only
    p.add_local(2, 0, R, 1.0, {0.5, 0.01, 0.99}); // touches y_min and z_max
    WallContacts c(1);
    c.build(p, w, 1.0, 0.2 * R);
    const auto pass = [&] {
      std::vector<double> values;
      c.for_each_hit(
          p, w, 1e-5, 1.0,
          [&](std::size_t, const ContactGeometry&, std::uint32_t, double* h, const WallHit& hit) {
            h[0] += 1.0 + static_cast<double>(hit.index); // plane-specific increments
            values.push_back(h[0]);
            return true;
          });
      std::sort(values.begin(), values.end());
      return values;
    };
    CHECK(pass() == std::vector<double>{1.0, 3.0, 6.0});
    CHECK(pass() == std::vector<double>{2.0, 6.0, 12.0});
    CHECK(c.active_count() == 3);
    p.position[1].z = 0.5; // leaves z_max; the history of that contact ends
    CHECK(pass() == std::vector<double>{3.0, 9.0});
    CHECK(c.active_count() == 2);
  }
}
