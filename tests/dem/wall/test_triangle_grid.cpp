// The wall candidate search (TriangleGrid, WallContacts::build; docs/dem/mesh-walls.md §5) against
// brute force: every triangle within reach by the exact point-triangle distance, over a plate, a
// faceted trough and a rotating pulley, for spheres of several sizes, before and after the moving
// part turns.

#include "tests/dem/wall/wall_test_meshes.h"

#include "core/errors.h"
#include "dem/wall/triangle.h"
#include "dem/wall/triangle_grid.h"
#include "dem/wall/wall_contacts.h"
#include "dem/wall/wall_set.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <string>
#include <tuple>
#include <vector>

using namespace chute::dem;
using namespace chute::dem::testing;

namespace {

double distance_to(const WallSet& w, std::size_t t, const Vec3& x) {
  const auto& P = w.tri_corner[t];
  return norm(x - closest_point_on_triangle(x, P[0], P[1], P[2]).point);
}

/// Every triangle within `reach` of x, and every plane within it, ascending.
std::vector<std::uint32_t> brute_force(const WallSet& w, const Vec3& x, double reach) {
  std::vector<std::uint32_t> out;
  for (std::size_t t = 0; t < w.triangle_count(); ++t) {
    if (distance_to(w, t, x) <= reach)
      out.push_back(static_cast<std::uint32_t>(t));
  }
  for (std::size_t k = 0; k < w.plane_count(); ++k)
    if (dot(x - w.plane_point[k], w.plane_normal[k]) <= reach)
      out.push_back(static_cast<std::uint32_t>(w.triangle_count() + k));
  return out;
}

/// Spheres of radius 4-25 mm, half of them within 30 mm of a random triangle, the rest anywhere
/// in the walls' box.
ParticleStore spheres(const WallSet& w, unsigned seed, std::size_t n) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  ParticleStore p;
  for (std::size_t k = 0; k < n; ++k) {
    const double R = 0.004 + 0.021 * u(rng);
    Vec3 x;
    if (k % 2 == 0) {
      const auto t = static_cast<std::size_t>(u(rng) * static_cast<double>(w.triangle_count()));
      const auto& P = w.tri_corner[std::min(t, w.triangle_count() - 1)];
      double a = u(rng), b = u(rng);
      if (a + b > 1.0) {
        a = 1.0 - a;
        b = 1.0 - b;
      }
      x = P[0] + a * (P[1] - P[0]) + b * (P[2] - P[0]) +
          0.03 * Vec3{2.0 * u(rng) - 1.0, 2.0 * u(rng) - 1.0, 2.0 * u(rng) - 1.0};
    } else {
      x = {-0.1 + 2.5 * u(rng), -0.6 + 1.4 * u(rng), -0.1 + 1.2 * u(rng)};
    }
    p.add_local(static_cast<ParticleId>(k), 0, R, 1.0, x);
  }
  return p;
}

} // namespace

TEST_SUITE("dem.wall.search") {
  TEST_CASE("a grid cell lists every triangle within reach of any of its points, ascending") {
    const WallSet w = WallSet::build(three_parts(), {});
    std::vector<std::uint32_t> all(w.triangle_count());
    for (std::size_t t = 0; t < all.size(); ++t)
      all[t] = static_cast<std::uint32_t>(t);
    for (const double reach : {0.01, 0.035, 0.2}) {
      CAPTURE(reach);
      TriangleGrid grid;
      grid.build(w, all, reach);
      CHECK(grid.reach() == reach);
      CHECK(grid.triangle_count() == all.size());
      std::mt19937_64 rng(7);
      std::uniform_real_distribution<double> u(0.0, 1.0);
      std::size_t exact = 0, listed = 0;
      for (int k = 0; k < 4000; ++k) {
        const Vec3 x{-0.3 + 2.9 * u(rng), -0.8 + 1.8 * u(rng), -0.3 + 1.6 * u(rng)};
        std::vector<std::uint32_t> near;
        for (const TriangleGrid::Entry& e : grid.near(x)) {
          near.push_back(e.triangle);
          const auto& P = w.tri_corner[e.triangle];
          const Box b = bounding_box(P[0], P[1], P[2]);
          CHECK(static_cast<double>(e.lo[0]) <= b.lo.x);
          CHECK(static_cast<double>(e.hi[2]) >= b.hi.z);
        }
        CHECK(std::is_sorted(near.begin(), near.end()));
        CHECK(std::adjacent_find(near.begin(), near.end()) == near.end());
        const std::vector<std::uint32_t> want = brute_force(w, x, reach);
        exact += want.size();
        listed += near.size();
        for (const std::uint32_t t : want) {
          CAPTURE(t);
          CHECK(std::binary_search(near.begin(), near.end(), t));
        }
      }
      CHECK(exact > 0);
      // A cell of edge 1.5 reach lists the triangles near a 3.5-reach neighbourhood, not the mesh.
      CHECK(listed < 12 * exact + 4000);
    }
  }

  TEST_CASE("a wall grid that would exhaust memory is refused with its estimate") {
    // Issue 17 item 3: one 2 km triangle beside a plate of 0.25 m ones (cells of 0.125 m from
    // the median) was binned in (2000 / 0.125)² ~ 2.6e8 cells and exhausted memory after 30 s.
    // Estimate: A = 2e6 m², g = 0.01 + 0.125 m, (A / 0.125²)(2 g / 0.125 + 1) ~ 4e8 > 3e7.
    chute::geometry::TriMesh big =
        plate({0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, 2.0, 2.0, 8, 8, 0.0);
    const auto base = static_cast<std::uint32_t>(big.vertices.size());
    big.vertices.push_back({0.0, -1.0, 0.0});
    big.vertices.push_back({2000.0, -1.0, 0.0});
    big.vertices.push_back({0.0, -1.0, 2000.0});
    big.triangles.push_back({base, base + 2, base + 1});
    const WallSet w = WallSet::build({wall_of(big)}, {});
    std::vector<std::uint32_t> all(w.triangle_count());
    for (std::size_t t = 0; t < all.size(); ++t)
      all[t] = static_cast<std::uint32_t>(t);
    TriangleGrid grid;
    try {
      grid.build(w, all, 0.01);
      FAIL("a 2 km triangle was binned");
    } catch (const chute::InputError& e) {
      CHECK(e.key() == "dem.walls");
      CHECK_MESSAGE(std::string(e.what()).find("entries") != std::string::npos, e.what());
      CHECK_MESSAGE(std::string(e.what()).find("2828") != std::string::npos, e.what());
    }
    // The plate alone is far within the limit.
    const WallSet small = WallSet::build(
        {wall_of(plate({0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, 2.0, 2.0, 8, 8, 0.0))},
        {});
    std::vector<std::uint32_t> some(small.triangle_count());
    for (std::size_t t = 0; t < some.size(); ++t)
      some[t] = static_cast<std::uint32_t>(t);
    CHECK_NOTHROW(grid.build(small, some, 0.01));
  }

  TEST_CASE("the grid's cost estimate: a hand calculation, an upper bound, the worst reach") {
    // One right triangle with 1 m legs in the plane y = 0, searched for r = 10 mm. Its box side
    // is 1 m, so the cell is max(1.5 r, 0.5 · 1 m) = 0.5 m; g = r + cell = 0.51 m (the listing
    // radius's 1e-9 padding is below the tolerance). A = 0.5 m², P = 2 + √2 m:
    //   entries = (A + P g + π g²) / c² · (2 g / c + 1)
    //           = (0.5 + 3.41421 · 0.51 + π · 0.2601) / 0.25 · 3.04 = 37.19
    // Cells: the box grown by r is 1.02 x 0.02 x 1.02 m: (⌊1.02/0.5⌋+1)² · 1 = 9.
    chute::geometry::TriMesh one;
    one.vertices = {{0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, {1.0, 0.0, 0.0}};
    one.triangles = {{0, 1, 2}};
    const WallSet single = WallSet::build({wall_of(one)}, {});
    const std::vector<std::uint32_t> first{0};
    const GridCost c = TriangleGrid::estimate_cost(single, first, 0.01);
    CHECK(c.cell == doctest::Approx(0.5));
    CHECK(c.cells == 9.0);
    const double g = 0.51, A = 0.5, P = 2.0 + std::sqrt(2.0);
    CHECK(c.entries ==
          doctest::Approx((A + P * g + std::numbers::pi * g * g) / 0.25 * (2.0 * g / 0.5 + 1.0))
              .epsilon(1e-6));
    CHECK(c.entries == doctest::Approx(37.19).epsilon(1e-3));
    CHECK(c.longest_edge == doctest::Approx(std::sqrt(2.0)));
    CHECK(c.triangles == 1);
    CHECK(c.bytes > 44.0 * c.entries);

    // An upper bound on what build() bins, over reaches where the cell is set by the triangles
    // (small reach) and by the reach (large), on a plate and on a faceted trough.
    for (const auto& mesh :
         {plate({0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, 2.0, 2.0, 8, 8, 0.0),
          trough(24, 12)}) {
      const WallSet w = WallSet::build({wall_of(mesh)}, {});
      std::vector<std::uint32_t> all(w.triangle_count());
      for (std::size_t t = 0; t < all.size(); ++t)
        all[t] = static_cast<std::uint32_t>(t);
      for (const double reach : {0.002, 0.01, 0.05, 0.1, 0.3, 1.0}) {
        CAPTURE(reach);
        TriangleGrid grid;
        grid.build(w, all, reach);
        const GridCost e = TriangleGrid::estimate_cost(w, all, reach);
        CHECK(e.cell == grid.cell_size());
        CHECK(static_cast<double>(grid.entry_count()) <= e.entries);
        // Not a gross overestimate either: within a factor of 8 of the entries binned (the
        // estimate counts every cell of the grown triangle's slab, the binning's plane and edge
        // tests keep fewer: 5.6 times fewer at most on these meshes).
        CHECK(e.entries <= 8.0 * static_cast<double>(grid.entry_count()));
      }
      // The worst reach of a range is at least the estimate at any reach in it (the sweep), and
      // equals one of them.
      const double lo = 0.005, hi = 0.5;
      const GridCost worst = TriangleGrid::worst_cost(w, all, lo, hi);
      double largest = 0.0;
      for (double r = lo; r <= hi; r *= 1.05) {
        const double at = TriangleGrid::estimate_cost(w, all, r).entries;
        CHECK(at <= worst.entries * (1.0 + 1e-9));
        largest = std::max(largest, at);
      }
      CHECK(worst.entries >= largest);
      CHECK(worst.entries <= 1.2 * largest); // the sweep's 5 % steps come close to the turn
      CHECK(worst.reach >= lo);
      CHECK(worst.reach <= hi);
    }
  }

  TEST_CASE("a moving 2 km triangle is refused by the wall lists' check, with the totals") {
    // check_grid_cost adds the still and the moving grids: the plate alone passes, the plate
    // beside a moving 2 km triangle (its own part, so its own grid, cells of 1.5 reach or of the
    // triangle) does not.
    const auto plate_wall = [] {
      return wall_of(plate({0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, 2.0, 2.0, 8, 8, 0.0));
    };
    CHECK_NOTHROW(WallContacts::check_grid_cost(WallSet::build({plate_wall()}, {}), 0.01, 0.05));
    chute::geometry::TriMesh big;
    big.vertices = {{0.0, -1.0, 0.0}, {0.0, -1.0, 2000.0}, {2000.0, -1.0, 0.0}};
    big.triangles = {{0, 1, 2}};
    // Alone in its grid the big triangle's cell is 1000 m: cheap. Beside 0.25 m triangles in one
    // still grid, expensive (the test above); in a moving part of its own, cheap again.
    WallSet moving = WallSet::build({plate_wall(), wall_of(big)}, {});
    moving.set_motion(1, RigidMotion{{0.0, 0.0, 0.0}, {0.0, 0.1, 0.0}, {0.0, 0.0, 0.0}});
    CHECK_NOTHROW(WallContacts::check_grid_cost(moving, 0.01, 0.05));
    // The big triangle among the plate's still ones: refused, naming the quantity, the
    // estimate's memory and the limit.
    chute::geometry::TriMesh joined =
        plate({0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, 2.0, 2.0, 8, 8, 0.0);
    const auto base = static_cast<std::uint32_t>(joined.vertices.size());
    for (const auto& v : big.vertices)
      joined.vertices.push_back(v);
    joined.triangles.push_back({base, base + 1, base + 2});
    WallSet still_and_moving = WallSet::build({wall_of(joined), plate_wall()}, {});
    still_and_moving.set_motion(1, RigidMotion{{0.0, 0.0, 0.1}, {}, {}});
    try {
      WallContacts::check_grid_cost(still_and_moving, 0.01, 0.05);
      FAIL("a still 2 km triangle among 0.25 m ones passed");
    } catch (const chute::InputError& e) {
      CHECK(e.key() == "dem.walls");
      const std::string m = e.what();
      CHECK_MESSAGE(m.find("entries") != std::string::npos, m);
      CHECK_MESSAGE(m.find("GB") != std::string::npos, m);
      CHECK_MESSAGE(m.find("at most 3e+07 entries") != std::string::npos, m);
      CHECK_MESSAGE(m.find("among 257 triangles") != std::string::npos, m); // 129 + 128
    }
  }

  TEST_CASE("triangles much larger than the reach are binned in a bounded number of cells") {
    // A 2 m plate of 32 triangles of 0.5 m, searched for 10 mm: cells of a quarter metre, not
    // of 15 mm (which would bin each triangle in thousands of cells).
    const WallSet w = WallSet::build(
        {wall_of(plate({0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, 2.0, 2.0, 4, 4, 0.0))},
        {});
    std::vector<std::uint32_t> all(w.triangle_count());
    for (std::size_t t = 0; t < all.size(); ++t)
      all[t] = static_cast<std::uint32_t>(t);
    TriangleGrid grid;
    grid.build(w, all, 0.01);
    CHECK(grid.cell_size() >= 0.25);
    CHECK(grid.entry_count() < 40 * all.size());
    // Still every triangle within reach is listed.
    for (const double x : {0.004, 0.5, 0.9999, 1.3, 1.996})
      for (const double h : {-0.009, 0.0, 0.0099}) {
        const auto near = grid.near({x, h, 0.77});
        std::size_t exact = 0;
        for (std::size_t t = 0; t < all.size(); ++t)
          if (distance_to(w, t, {x, h, 0.77}) <= 0.01) {
            ++exact;
            CHECK(std::any_of(near.begin(), near.end(),
                              [&](const TriangleGrid::Entry& e) { return e.triangle == t; }));
          }
        CHECK(exact > 0);
      }
  }

  TEST_CASE("wall candidates equal brute force for spheres of several sizes and a moving part") {
    const std::vector<PlaneWall> planes{{"floor", 1, {0.0, -0.5, 0.0}, {0.0, 1.0, 0.0}}};
    WallSet w = WallSet::build(three_parts(), planes);
    ParticleStore p = spheres(w, 3, 1500);
    const double f_c = 1.2, skin = 0.006;
    WallContacts contacts(2);
    const auto check_all = [&] {
      contacts.build(p, w, f_c, skin);
      for (std::size_t i = 0; i < p.n_local; ++i) {
        CAPTURE(i);
        const auto got = contacts.candidates(i);
        const std::vector<std::uint32_t> want =
            brute_force(w, p.position[i], f_c * p.radius[i] + skin);
        CHECK(std::vector<std::uint32_t>(got.begin(), got.end()) == want);
      }
    };
    check_all();
    CHECK(contacts.grid_entry_count() > 0);

    SUBCASE("the pulley turns: its triangles are searched where they are now") {
      for (int k = 0; k < 40; ++k)
        w.move(1e-3); // 0.12 rad
      check_all();
    }
    SUBCASE("a larger sphere re-grids for its reach") {
      const double cell = contacts.cell_size();
      p.add_local(100000, 0, 0.06, 1.0, {0.9, 0.05, 0.5});
      check_all();
      CHECK(contacts.cell_size() > cell);
    }
  }

  TEST_CASE("a particle keeps its list while it moved less than skin - horizon, same contacts") {
    // Also against lists searched afresh before every pass: the pass skips a candidate by its
    // distance at the search less the motion since, which must never skip a contact.
    const std::vector<PlaneWall> planes{{"floor", 1, {0.0, -0.5, 0.0}, {0.0, 1.0, 0.0}}};
    WallSet w = WallSet::build(three_parts(), planes);
    ParticleStore p = spheres(w, 5, 800);
    const double f_c = 1.0, skin = 0.008, horizon = 0.5 * skin;
    WallContacts kept(1), searched(1), fresh(1);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::size_t kept_lists = 0;
    for (int build = 0; build < 12; ++build) {
      CAPTURE(build);
      searched.search_all_next_build();
      kept.build(p, w, f_c, skin, horizon);
      searched.build(p, w, f_c, skin, horizon);
      CHECK(searched.kept_count() == 0);
      kept_lists += kept.kept_count();
      CHECK(kept.kept_count() + kept.searched_count() == p.n_local);
      for (std::size_t i = 0; i < p.n_local; ++i) {
        // Every feature within f_c R + horizon of where the particle is now is listed.
        const auto got = kept.candidates(i);
        for (const std::uint32_t t : brute_force(w, p.position[i], f_c * p.radius[i] + horizon))
          CHECK(std::binary_search(got.begin(), got.end(), t));
      }
      // Three steps up to the next build: particles move up to 0.15 horizon a step, the pulley
      // turns by a travel of 0.05 horizon a step (3 rad/s, 1.005 m from its centre at most):
      // 0.6 horizon in all. Both lists give the same contacts each step.
      const Vec3 d{u(rng), u(rng), u(rng)};
      const Vec3 drift = (0.1 * horizon / norm(d)) * d;
      for (int step = 0; step < 3; ++step) {
        for (std::size_t i = 0; i < p.n_local; ++i)
          p.position[i] += drift + (0.05 * horizon / std::sqrt(3.0)) * Vec3{u(rng), u(rng), u(rng)};
        w.move(0.05 * horizon / (3.0 * 1.005));
        CHECK_FALSE(kept.needs_rebuild(p, w));
        // One pass: every contact (particle, triangle, distance, steps held), counting history.
        const auto pass = [&](WallContacts& contacts) {
          std::vector<std::tuple<std::size_t, std::uint32_t, double, double>> seen;
          contacts.for_each_hit(p, w, 1e-4, f_c,
                                [&](std::size_t i, const ContactGeometry& g, std::uint32_t,
                                    double* h, const WallHit& hit) {
                                  h[0] += 1.0;
                                  seen.emplace_back(i, hit.index, g.r, h[0]);
                                  return true;
                                });
          return seen;
        };
        fresh.search_all_next_build();
        fresh.build(p, w, f_c, skin, horizon);
        const auto a = pass(kept);
        const auto b = pass(searched);
        const auto c = pass(fresh);
        CHECK(!a.empty());
        CHECK(a == b); // the same contacts, in the same order, with the same history
        CHECK(a == c);
      }
    }
    CHECK(kept_lists > 0);
  }
}
