#include "tests/dem/io/io_test_support.h"

#include "dem/io/stl.h"

#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <numbers>

using namespace chute::dem;
using namespace chute::testing;

namespace {

/// A unit square in the plane z = 0.3 (normal +z), corners with awkward decimals, and one
/// triangle in the x = 0 plane.
chute::geometry::TriMesh sample_mesh(bool with_normals) {
  chute::geometry::TriMesh m;
  m.part = "spoon liner";
  m.vertices = {{0.1, 0.2, 0.3},
                {1.1, 0.2, 0.3},
                {1.1, 1.2, 0.3},
                {0.1, 1.2, 0.3},
                {0.0, 0.0, 0.0},
                {0.0, 1.0 / 3.0, 0.0},
                {0.0, 0.0, std::numbers::pi}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}, {4, 5, 6}};
  if (with_normals)
    m.normals = {{0, 0, 1}, {0, 0, 1}, {1, 0, 0}};
  return m;
}

} // namespace

TEST_SUITE("dem.io.stl") {
  TEST_CASE("ascii stl reads back: facet count, exact corners and normals") {
    for (const bool stored : {true, false}) {
      CAPTURE(stored);
      const auto m = sample_mesh(stored);
      const auto file = scratch_dir("stl") / "mesh.stl";
      write_stl_ascii(file, m);
      CHECK(read_file(file).rfind("solid spoon_liner\n", 0) == 0); // one-word solid name
      const auto facets = read_ascii_stl(file);
      REQUIRE(facets.size() == 3);
      for (std::size_t t = 0; t < 3; ++t)
        for (std::size_t c = 0; c < 3; ++c)
          CHECK(facets[t].corner[c] == m.vertices[m.triangles[t][c]]); // shortest round-trip
      // Right-hand rule on the corner order: the square faces +z, the last triangle
      // (0,0,0) -> (0,1/3,0) -> (0,0,pi) faces +x.
      CHECK(facets[0].normal == std::array<double, 3>{0, 0, 1});
      CHECK(facets[1].normal == std::array<double, 3>{0, 0, 1});
      CHECK(facets[2].normal[0] == doctest::Approx(1.0).epsilon(1e-15));
      CHECK(facets[2].normal[1] == doctest::Approx(0.0));
      CHECK(facets[2].normal[2] == doctest::Approx(0.0));
    }
  }

  TEST_CASE("binary stl: 84 + 50 n bytes, count and float corners") {
    const auto m = sample_mesh(true);
    const auto file = scratch_dir("stl_bin") / "mesh.stl";
    write_stl_binary(file, m);
    const std::string bytes = read_file(file);
    REQUIRE(bytes.size() == 84 + 50 * 3);
    CHECK(bytes.rfind("solid", 0) != 0); // must not look like an ASCII STL
    std::uint32_t count = 0;
    std::memcpy(&count, bytes.data() + 80, 4);
    CHECK(count == 3);
    std::array<float, 12> record{};
    const std::size_t third_facet = 84 + 50 * std::size_t{2}; // after the header and two facets
    std::memcpy(record.data(), bytes.data() + third_facet, sizeof record);
    CHECK(record[0] == 1.0f);
    CHECK(record[3 + 3 * 1 + 1] == static_cast<float>(1.0 / 3.0));
    CHECK(record[3 + 3 * 2 + 2] == static_cast<float>(std::numbers::pi));
  }
}
