// Liner assignment by region (geometry/liner_regions.h; docs/geometry.md, "Liner regions").

#include "tests/dem/wall/wall_test_meshes.h"

#include "core/errors.h"
#include "dem/wall/wall_set.h"
#include "geometry/liner_regions.h"
#include "geometry/mesh.h"
#include "geometry/mesh_io.h"
#include "geometry/tri_mesh.h"

#include <doctest/doctest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

using namespace chute::geometry;
using chute::design::Point2;

namespace {

constexpr double deg = std::numbers::pi / 180.0;

/// The plate y = 0, x in [0, length], z in [0, width], one quad per `step` along x and two strips
/// across, normals +y.
TriMesh grid_plate(double length, double width, int segments) {
  std::vector<Point2> line;
  for (int i = 0; i <= segments; ++i)
    line.push_back({length * i / segments, 0.0});
  return extrude_polyline(line, 0.0, width, true, "plate", "steel", 2);
}

LinerRegion box_region(std::string name, std::string liner, const Vec3& lo, const Vec3& hi) {
  return {std::move(name), std::move(liner), RegionBox{lo, hi}, std::nullopt};
}

LinerRegion normal_region(std::string name, const Vec3& direction, double within) {
  return {std::move(name), "ceramic", std::nullopt, RegionNormal{direction, within}};
}

const TriMesh* part_named(const RegionSplit& s, const std::string& name) {
  for (const TriMesh& p : s.parts)
    if (p.part == name)
      return &p;
  return nullptr;
}

/// The key of the InputError validate() throws, or "" if it accepts the regions.
std::string error_key(const std::vector<LinerRegion>& regions) {
  try {
    validate(regions, "mesh.import[0].regions");
  } catch (const chute::InputError& e) {
    MESSAGE(std::string(e.what()));
    return e.key();
  }
  return "";
}

std::size_t active_edge_count(const TriMesh& m) {
  std::size_t n = 0;
  for (const auto& f : m.flags)
    for (const bool e : f.edge)
      n += e ? 1U : 0U;
  return n;
}

/// Contacts a sphere of radius R at x has with the parts (species 1, 2, ... by part order).
std::vector<chute::dem::testing::Seen> contacts(const std::vector<TriMesh>& parts,
                                                const chute::dem::Vec3& x, double R) {
  std::vector<chute::dem::MeshWall> walls;
  for (std::size_t p = 0; p < parts.size(); ++p)
    walls.push_back(chute::dem::testing::wall_of(parts[p], static_cast<std::uint32_t>(p + 1)));
  return chute::dem::testing::contacts_of(chute::dem::WallSet::build(walls, {}), x, R);
}

} // namespace

TEST_SUITE("geometry.liner_regions") {
  TEST_CASE("a closed box split by normal into its six faces has the analytic face areas") {
    const double a = 1.0, b = 2.0, c = 3.0;
    // Remeshed so that each face holds many triangles (remeshing keeps the box's edges).
    const TriMesh box =
        remesh(closed_box({0, 0, 0}, {a, b, c}, "box", "steel"), {0.25, 3, 60.0, 1e-3});
    REQUIRE(box.size() > 100);
    const std::vector<LinerRegion> faces{normal_region("x_plus", {1, 0, 0}, 30 * deg),
                                         normal_region("x_minus", {-1, 0, 0}, 30 * deg),
                                         normal_region("y_plus", {0, 2, 0}, 30 * deg),
                                         normal_region("y_minus", {0, -1, 0}, 30 * deg),
                                         normal_region("z_plus", {0, 0, 1}, 30 * deg),
                                         normal_region("z_minus", {0, 0, -5}, 30 * deg)};
    const RegionSplit s = split_by_regions(box, faces);
    const std::array<double, 6> expected = {b * c, b * c, a * c, a * c, a * b, a * b};
    REQUIRE(s.parts.size() == 6);
    CHECK(s.unclaimed_triangles == 0);
    CHECK(part_named(s, "box") == nullptr); // every triangle claimed: the import's part is dropped
    std::size_t total = 0;
    for (std::size_t r = 0; r < faces.size(); ++r) {
      CAPTURE(faces[r].name);
      const TriMesh* p = part_named(s, faces[r].name);
      REQUIRE(p != nullptr);
      // The remesher moves vertices within the flat faces only: the face areas stay exact to
      // rounding (1e-9 relative).
      CHECK(area(*p) == doctest::Approx(expected[r]).epsilon(1e-9));
      CHECK(s.region_area[r] == doctest::Approx(expected[r]).epsilon(1e-9));
      CHECK(s.region_triangles[r] == p->size());
      CHECK(p->liner == "ceramic");
      CHECK_FALSE(p->closed);
      // A flat face: every triangle's normal is the face's (outward) direction.
      const Vec3& d = faces[r].normal->direction;
      const double l = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      for (const Vec3& n : p->normals)
        CHECK((n[0] * d[0] + n[1] * d[1] + n[2] * d[2]) / l == doctest::Approx(1.0).epsilon(1e-12));
      // Its border is the box edge loop (4 sides), all of it active; no inner edge is.
      CHECK(report(*p).border_edges == report(*p).active_edges);
      total += p->size();
    }
    CHECK(total == box.size());
  }

  TEST_CASE("a flat plate split by two boxes: triangle counts and areas, first match wins") {
    // 4 m x 1 m, eight 0.5 m columns of two quads: 32 triangles, 2 per quad, 4 per column.
    const TriMesh plate = grid_plate(4.0, 1.0, 8);
    REQUIRE(plate.size() == 32);
    const LinerRegion a = box_region("hood", "ceramic", {0.0, -0.1, -1.0}, {1.5, 0.1, 2.0});
    const LinerRegion b = box_region("walls", "steel_400", {1.0, -0.1, -1.0}, {3.0, 0.1, 2.0});

    SUBCASE("a first: columns 0-2 to a, 3-5 to b, 6-7 stay in the plate") {
      const RegionSplit s = split_by_regions(plate, {a, b});
      CHECK(s.region_triangles == std::vector<std::size_t>{12, 12});
      CHECK(s.unclaimed_triangles == 8);
      REQUIRE(s.parts.size() == 3);
      CHECK(s.parts[0].part == "hood");
      CHECK(s.parts[0].liner == "ceramic");
      CHECK(s.parts[1].part == "walls");
      CHECK(s.parts[1].liner == "steel_400");
      CHECK(s.parts[2].part == "plate");
      CHECK(s.parts[2].liner == "steel");
      CHECK(area(s.parts[0]) == doctest::Approx(1.5).epsilon(1e-12));
      CHECK(area(s.parts[1]) == doctest::Approx(1.5).epsilon(1e-12));
      CHECK(area(s.parts[2]) == doctest::Approx(1.0).epsilon(1e-12));
      CHECK(s.region_area[0] == doctest::Approx(1.5).epsilon(1e-12));
      // Vertices are re-indexed per part: a 3 x 2 block of quads has 4 x 3 corners.
      CHECK(s.parts[0].vertices.size() == 12);
      CHECK(s.parts[1].vertices.size() == 12);
      CHECK(s.parts[2].vertices.size() == 9);
    }
    SUBCASE("b first: b takes columns 2-5 (x 1-3), a only 0-1") {
      const RegionSplit s = split_by_regions(plate, {b, a});
      CHECK(s.region_triangles == std::vector<std::size_t>{16, 8});
      CHECK(s.region_area[0] == doctest::Approx(2.0).epsilon(1e-12));
      CHECK(s.region_area[1] == doctest::Approx(1.0).epsilon(1e-12));
      CHECK(s.unclaimed_triangles == 8);
    }
    SUBCASE("a region that matches nothing gets no part; the box and the normal must both accept") {
      // Above the plate: no centroid inside.
      const LinerRegion off = box_region("off", "ceramic", {0.0, 0.5, 0.0}, {4.0, 1.0, 1.0});
      // Right box, wrong normal (the plate faces +y).
      LinerRegion down = a;
      down.name = "down";
      down.normal = RegionNormal{{0.0, -1.0, 0.0}, 30 * deg};
      LinerRegion up = a;
      up.name = "up";
      up.normal = RegionNormal{{0.0, 1.0, 0.0}, 30 * deg};
      const RegionSplit s = split_by_regions(plate, {off, down, up});
      CHECK(s.region_triangles == std::vector<std::size_t>{0, 0, 12});
      REQUIRE(s.parts.size() == 2);
      CHECK(s.parts[0].part == "up");
      CHECK(s.parts[1].part == "plate");
      CHECK(area(s.parts[1]) == doctest::Approx(2.5).epsilon(1e-12));
    }
  }

  TEST_CASE("the split conserves triangles and area and keeps each triangle's flags") {
    // A remeshed extruded arc (curved: many active edges) split by two boxes and a cone.
    std::vector<Point2> arc;
    for (int i = 0; i <= 40; ++i)
      arc.push_back({1.5 * std::cos(1.2 * i / 40.0), 1.5 * std::sin(1.2 * i / 40.0)});
    TriMesh m =
        remesh(extrude_polyline(arc, -0.6, 0.6, true, "spoon", "steel", 12), {0.08, 3, 60.0, 1e-3});
    const std::vector<LinerRegion> regions{
        box_region("left", "ceramic", {-2.0, -2.0, -1.0}, {2.0, 2.0, -0.2}),
        normal_region("steep", {-1.0, 0.0, 0.0}, 20 * deg),
        box_region("right", "uhmwpe", {-2.0, -2.0, 0.25}, {2.0, 2.0, 1.0})};
    const RegionSplit s = split_by_regions(m, regions);
    std::size_t triangles = 0, active = 0;
    double a = 0.0;
    for (const TriMesh& p : s.parts) {
      triangles += p.size();
      a += area(p);
      active += active_edge_count(p);
      CHECK(p.flags.size() == p.size());
      CHECK(p.normals.size() == p.size());
    }
    CHECK(s.unclaimed_triangles > 0);
    for (const std::size_t n : s.region_triangles)
      CHECK(n > 0);
    CHECK(triangles == m.size());
    CHECK(a == doctest::Approx(area(m)).epsilon(1e-12));
    // The flags are the unsplit mesh's, triangle by triangle: the count of active edge uses is
    // the same.
    compute_flags(m, 1e-3);
    CHECK(active == active_edge_count(m));
  }

  TEST_CASE("a sphere crossing from one liner to the next on a flat plate feels no edge") {
    // The plate split at x = 2 m. With the unsplit mesh's flags the seam is inactive: exactly one
    // face contact at the analytic overlap everywhere along a path across the seam, with the
    // liner changing at x = 2. Recomputing the flags per part (the seam becomes a border, so
    // active) gives a second, edge contact within sqrt(R^2 - h^2) of the seam: the false edge.
    const TriMesh plate = grid_plate(4.0, 1.0, 8);
    const RegionSplit s =
        split_by_regions(plate, {box_region("hood", "ceramic", {0, -1, -1}, {2, 1, 2})});
    REQUIRE(s.parts.size() == 2);
    const double R = 0.05, h = 0.5 * R;
    std::size_t false_edges = 0;
    std::vector<TriMesh> recomputed = s.parts;
    for (TriMesh& p : recomputed)
      compute_flags(p, 1e-3);
    for (int i = 0; i < 400; ++i) {
      const double x = 1.8 + 0.001 * (i + 0.5); // never exactly on the seam (measure zero)
      CAPTURE(x);
      const chute::dem::Vec3 at{x, h, 0.3};
      const auto seen = contacts(s.parts, at, R);
      REQUIRE(seen.size() == 1);
      CHECK(seen[0].g.delta_n == doctest::Approx(R - h).epsilon(1e-12));
      CHECK(seen[0].g.n.y == doctest::Approx(1.0).epsilon(1e-12));
      CHECK(seen[0].species == (x < 2.0 ? 1U : 2U));
      const auto seen_recomputed = contacts(recomputed, at, R);
      if (std::abs(x - 2.0) < std::sqrt(R * R - h * h))
        false_edges += seen_recomputed.size() == 2 ? 1U : 0U;
      else
        CHECK(seen_recomputed.size() == 1);
    }
    // sqrt(R^2 - h^2) = 43.3 mm on each side: 86 of the 1 mm steps.
    CHECK(false_edges == 86);
  }

  TEST_CASE("a region border on a fold stays active, a border on the flat does not") {
    // A plate folded at x = 1 (the second panel rises at 26.6 deg), split by normal at the fold.
    const TriMesh fold = extrude_polyline({{0, 0}, {0.5, 0}, {1, 0}, {1.5, 0.25}, {2, 0.5}}, 0.0,
                                          1.0, true, "fold", "steel", 2);
    const RegionSplit s = split_by_regions(fold, {normal_region("flat", {0, 1, 0}, 10 * deg)});
    REQUIRE(s.parts.size() == 2);
    CHECK(s.region_triangles[0] == 8);
    // Unsplit flags: the border (2 x 4 along x, 2 x 2 across at the ends: 12 edges) and the fold
    // (2 edges, counted once per side) are active; inner edges of each panel are not.
    const std::size_t border_uses = 12, fold_uses = 4;
    CHECK(active_edge_count(s.parts[0]) + active_edge_count(s.parts[1]) == border_uses + fold_uses);
  }

  TEST_CASE("nothing claimed: the mesh stays one part, closed if it was") {
    TriMesh box = closed_box({0, 0, 0}, {1, 1, 1}, "box", "steel");
    box.closed = true;
    const RegionSplit s =
        split_by_regions(box, {box_region("far", "ceramic", {5, 5, 5}, {6, 6, 6})});
    REQUIRE(s.parts.size() == 1);
    CHECK(s.parts[0].part == "box");
    CHECK(s.parts[0].closed);
    CHECK(s.parts[0].size() == 12);
    CHECK(s.region_triangles[0] == 0);
  }

  TEST_CASE("bad regions: InputError naming the field") {
    const LinerRegion ok = box_region("hood", "ceramic", {0, 0, 0}, {1, 1, 1});
    CHECK(error_key({ok}).empty());
    const std::string at = "mesh.import[0].regions[1]";

    LinerRegion r = ok;
    r.name = "walls";
    r.box->min[1] = 1.0; // min = max on y
    CHECK(error_key({ok, r}) == at + ".box.min");
    r.box->min[1] = 2.0; // above max
    CHECK(error_key({ok, r}) == at + ".box.min");
    r = ok;
    r.name = "walls";
    r.box->max[2] = std::numeric_limits<double>::quiet_NaN();
    CHECK(error_key({ok, r}) == at + ".box.max");
    r.box->max[2] = std::numeric_limits<double>::infinity();
    CHECK(error_key({ok, r}) == at + ".box.max");

    r = normal_region("walls", {0, 0, 0}, 30 * deg);
    CHECK(error_key({ok, r}) == at + ".normal.direction");
    r.normal->direction = {0, std::numeric_limits<double>::quiet_NaN(), 1};
    CHECK(error_key({ok, r}) == at + ".normal.direction");
    r.normal->direction = {0, 0, 1};
    for (const double w : {0.0, -10 * deg, 180.5 * deg, std::numeric_limits<double>::infinity()}) {
      CAPTURE(w);
      r.normal->within = w;
      CHECK(error_key({ok, r}) == at + ".normal.within");
    }
    r.normal->within = 180 * deg; // the closed end of (0, 180] deg
    CHECK(error_key({ok, r}).empty());

    r = ok;
    CHECK(error_key({ok, r}) == at + ".name"); // duplicate
    r.name = "hood/walls";
    CHECK(error_key({ok, r}) == at + ".name"); // not valid as a file name
    r.name = "";
    CHECK(error_key({ok, r}) == at + ".name");
    r.name = "walls";
    r.liner = "";
    CHECK(error_key({ok, r}) == at + ".liner");
    r.liner = "steel";
    r.box.reset();
    CHECK(error_key({ok, r}) == at); // no selector
    // split_by_regions checks too.
    CHECK_THROWS_AS(split_by_regions(grid_plate(1.0, 1.0, 2), {ok, r}), chute::InputError);
  }
}

// The exports the imported (and split) parts go through (docs/geometry.md, "File formats").
TEST_SUITE("geometry.mesh_io") {
  TEST_CASE(
      "OFF (written by CGAL) keeps 17 digits: doubles round-trip exactly, STL names the part") {
    namespace fs = std::filesystem;
    const fs::path dir =
        fs::temp_directory_path() /
        ("chute_liner_regions_" +
         std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
    fs::create_directories(dir);
    TriMesh m = grid_plate(1.0, 1.0, 3);
    m.part = "impact_plate";
    // Coordinates that need all 17 digits (0.1 + 1e-13 is not a short decimal in binary).
    for (Vec3& v : m.vertices)
      for (double& x : v)
        x = x / 3.0 + 0.1 + 1e-13;
    write_mesh(dir / "p.off", m, MeshFormat::off);
    const PolygonSoup back = read_polygon_soup(dir / "p.off", "impact_plate");
    REQUIRE(back.points.size() == m.vertices.size());
    for (std::size_t i = 0; i < back.points.size(); ++i)
      CHECK(back.points[i] == m.vertices[i]); // exact: 17 significant digits round-trip a double
    REQUIRE(back.triangles.size() == m.size());
    for (std::size_t t = 0; t < m.size(); ++t)
      for (std::size_t k = 0; k < 3; ++k)
        CHECK(back.triangles[t][k] == m.triangles[t][k]);

    write_mesh(dir / "a.stl", m, MeshFormat::stl_ascii);
    write_mesh(dir / "b.stl", m, MeshFormat::stl_binary);
    std::string first_line, header(80, '\0');
    std::getline(std::ifstream(dir / "a.stl"), first_line);
    std::ifstream(dir / "b.stl", std::ios::binary).read(header.data(), 80);
    CHECK(first_line == "solid impact_plate");
    CHECK(header.find("impact_plate") != std::string::npos);
    // 84 + 50 bytes per triangle.
    CHECK(fs::file_size(dir / "b.stl") == 84 + 50 * m.size());
    fs::remove_all(dir);
  }
}
