// The verification probes' fill level (docs/verification.md): ore at rest inside the chute's
// vertical section, as a bulk volume at a packing of 0.6, over the section area x chute width;
// the chute counts as blocked once it reaches verify.blockage_fill_fraction.

#include "tests/verification/pipeline/probe_fixture.h"
#include "verification/verification.h"

#include "dem/simulation.h"
#include "design/head_chute/head_chute.h"
#include "geometry/head_chute_mesh.h"
#include "geometry/mesh.h"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

namespace {

using namespace chute;

dem::SimulationSetup still_setup() {
  return testing::free_particles_setup();
}

} // namespace

TEST_CASE("fill level: ore at rest inside the chute section over its volume, blocked at the set "
          "fraction") {
  const design::HeadChuteInput in = testing::typical_head_chute();
  const design::HeadChuteDesign d = design::design_head_chute(in);
  REQUIRE(d.status == design::HeadChuteDesign::Status::designed);
  geometry::HeadChuteMeshOptions mo;
  mo.target_edge_length = 0.2;
  const geometry::MeshAssembly chute = geometry::mesh_head_chute(d, in, mo);
  const auto section = geometry::side_wall_outline(d, in, mo, 0.02);
  const double volume = std::abs(geometry::polygon_area(section)) * in.chute_width;
  REQUIRE(volume > 1.0);

  // Spheres at rest on a grid inside the section, one moving sphere inside, one at rest outside.
  dem::Simulation sim(still_setup());
  const double R = 0.05;
  std::size_t resting = 0;
  double x_lo = 1e9, x_hi = -1e9, y_lo = 1e9, y_hi = -1e9;
  for (const auto& p : section) {
    x_lo = std::min(x_lo, p.x), x_hi = std::max(x_hi, p.x);
    y_lo = std::min(y_lo, p.y), y_hi = std::max(y_hi, p.y);
  }
  for (double x = x_lo; x < x_hi; x += 0.25)
    for (double y = y_lo; y < y_hi; y += 0.25)
      if (geometry::inside_polygon(section, {x, y})) {
        sim.add_particle(0, R, {x, y, 0.0});
        ++resting;
      }
  REQUIRE(resting > 20);
  const design::Point2 inside = section[section.size() / 2];
  sim.add_particle(0, R, {x_lo - 1.0, y_lo - 1.0, 0.0});               // outside: not counted
  sim.add_particle(0, R, {0.5 * (x_lo + x_hi), y_hi + 2.0, 0.0});      // above it: not counted
  sim.add_particle(0, R, {inside.x, inside.y, 0.0}, {0.0, -3.0, 0.0}); // moving: not counted
  const double expected =
      static_cast<double>(resting) * 4.0 / 3.0 * std::numbers::pi * R * R * R / 0.6 / volume;

  for (const double threshold : {0.5 * expected, 2.0 * expected}) {
    CAPTURE(threshold);
    verification::VerifySettings settings;
    settings.rest_speed = 0.1;
    settings.blockage_fill_fraction = threshold;
    verification::VerificationProbes probes(d, in, chute, mo, settings, 1.0);
    probes.sample(sim);
    const verification::VerificationResult r = probes.evaluate(std::nullopt);
    REQUIRE(r.history.size() == 1);
    CHECK(r.history[0].fill == doctest::Approx(expected).epsilon(1e-12));
    CHECK(r.peak_fill == doctest::Approx(expected).epsilon(1e-12));
    CHECK(r.blocked == (threshold < expected));
    if (r.blocked) {
      CHECK(r.blockage_cause == "fill level");
      CHECK(*r.blockage_time == 0.0);
    }
  }
}
