// A DEM run's limits are checked before it starts, and a run that dies mid-way still leaves its
// outputs whole (issue 17 items 3 and 9; docs/dem/mesh-walls.md "cost limit",
// docs/dem/output-and-export.md).

#include "tests/verification/verification_setup.h"

#include "core/errors.h"
#include "dem/run.h"
#include "dem/simulation.h"

#include <doctest/doctest.h>

#include <string>

namespace {

using namespace chute::dem;

/// A 2 m plate of 8 x 8 squares (0.25 m, 128 triangles) at y = 0, and optionally one 2 km
/// triangle 1 m below it in the same part.
chute::geometry::TriMesh plate_with(bool huge_triangle) {
  chute::geometry::TriMesh m = verification::meshed_plate(1.0, 8);
  if (huge_triangle) {
    const auto base = static_cast<std::uint32_t>(m.vertices.size());
    m.vertices.push_back({-1.0, -1.0, -1.0});
    m.vertices.push_back({-1.0, -1.0, 1999.0});
    m.vertices.push_back({1999.0, -1.0, -1.0});
    m.triangles.push_back({base, base + 1, base + 2});
    m.flags.clear(); // WallSet::build derives them
  }
  return m;
}

/// 20 spheres of 5 mm settling on the plate.
SimulationSetup pack_on_plate(bool huge_triangle) {
  using namespace chute::dem::verification;
  Interaction in;
  in.restitution = 0.3;
  in.friction = 0.5;
  SimulationSetup s = make_setup(
      {particle_material("ore", {5.0e6, 0.25, 2500.0}), wall_material("steel", 2.0e8, 0.3)}, in,
      0.0, 0.01);
  s.gravity = {0.0, -9.81, 0.0};
  s.domain = {{-1.1, -0.1, -1.1}, {1.1, 0.5, 1.1}};
  s.skin = 0.0;
  s.packs.push_back({0, {{0.005, 1.0}}, {{-0.05, 0.01, -0.05}, {0.05, 0.06, 0.05}}, 20, {}});
  s.meshes.emplace_back(plate_with(huge_triangle), 1);
  return s;
}

} // namespace

TEST_SUITE("dem run") {
  TEST_CASE("a wall grid that would exhaust memory is refused before the run, not at its first "
            "step") {
    // Issue 17 item 3: the 2 km triangle among 0.25 m ones was refused by the first list build,
    // after run_with_output had opened series.csv. The Simulation now estimates the grid for the
    // reaches its spheres can have (f_c R + skin, R = 5 mm: cells of half the median triangle,
    // 0.125 m; (A / c²)(2 g / c + 1) with A = 2e6 m², g ~ 0.13 m: ~4e8 > 3e7 entries).
    CHECK_NOTHROW(Simulation(pack_on_plate(false)));
    try {
      const Simulation sim(pack_on_plate(true));
      FAIL("a Simulation with a 2 km wall triangle was set up");
    } catch (const chute::InputError& e) {
      CHECK(e.key() == "dem.walls");
      const std::string m = e.what();
      CHECK_MESSAGE(m.find("(cell, triangle) entries") != std::string::npos, m);
      CHECK_MESSAGE(m.find("at most 3e+07 entries") != std::string::npos, m);
      CHECK_MESSAGE(m.find("2828") != std::string::npos, m); // the longest edge, 2000 √2 m
    }
  }
}
