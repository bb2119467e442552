// The agreement through the probes (verification.h, docs/verification.md "Agreement"): a
// synthetic steady stream leaving the spoon lip at a set speed along the lip's slope, sampled by
// VerificationProbes and judged by evaluate(). At the design's own speed and direction the DEM
// agrees to round-off on exit speed and landing speed and within 0.2 % on direction; 20 % slower it
// disagrees on both speeds by -20 %; the thickness (100 mm spheres, fewer than 10 across the
// design's stream) and the impact point (no particle on the hood) are not judged.

#include "tests/verification/pipeline/probe_fixture.h"
#include "verification/verification.h"

#include "dem/simulation.h"

#include <doctest/doctest.h>

#include <cmath>
#include <string>

namespace {

using namespace chute;

/// Samples a stream of `speed` leaving the lip along its slope for `samples` samples 20 ms apart:
/// at each sample two rows of 9 particles (R = 50 mm, 1.309 kg each: 18 x 1.309 / 0.02 s = 1178
/// kg/s, the design's 1111 kg/s within 6 %) are placed at the lip end of the lip station's slab
/// (1 mm upstream of the lip, where the slab's arc frame turns their velocity by about
/// 1 mm / R_2, 1.2e-3 rad: 0.14 % of direction), moving along the lip, every other block shifted 75
/// mm across so that blocks closer than 2 R along the lip (below 5 m/s) never touch. No gravity and
/// no walls: each block flies on in a straight line out of the domain's floor 0.6 m below the belt,
/// so the outflow, the lip's and the belt's series are steady once the first block has left (about
/// 0.2 s).
verification::VerificationResult steady_stream(double speed, int samples = 75) {
  const testing::ProbeFixture f;
  dem::SimulationSetup setup = testing::free_particles_setup(1e-4);
  setup.domain = {{-3.0, f.in.receiving.surface_y - 0.6, -5.0}, {9.0, 3.0, 5.0}};
  dem::Simulation sim(setup);
  const double R = 0.05;
  verification::VerifySettings settings;
  settings.sizes = {{R, 1.0}};
  verification::VerificationProbes probes(f.d, f.in, f.chute, f.mo, settings, 0.02 * samples);
  const double tx = std::cos(f.d.exit_angle), ty = -std::sin(f.d.exit_angle);
  const double nx = -ty, ny = tx; // the lip station's normal, into the stream
  // 1 mm back from the slab's end at the lip (its half length max(75 mm, 2 R) = 100 mm).
  const double cx = f.d.spoon.x_end - 1e-3 * tx, cy = f.d.spoon.y_end - 1e-3 * ty;
  for (int k = 0; k < samples; ++k) {
    sim.run_until(0.02 * k);
    for (const double depth : {R, 3.2 * R}) // apart by more than 2 R: no contact
      for (int j = 0; j < 9; ++j)
        sim.add_particle(0, R,
                         {cx + depth * nx, cy + depth * ny, -0.6 + 0.15 * j + 0.075 * (k % 2)},
                         {speed * tx, speed * ty, 0.0});
    probes.sample(sim);
  }
  return probes.evaluate(std::nullopt);
}

const verification::Agreement& item(const verification::VerificationResult& r,
                                    const std::string& quantity) {
  for (const auto& a : r.agreement.items)
    if (a.quantity == quantity)
      return a;
  FAIL("no agreement item " << quantity);
  return r.agreement.items.front();
}

} // namespace

TEST_CASE("agreement through the probes: a steady stream at the design's exit speed agrees") {
  const testing::ProbeFixture f;
  const verification::VerificationResult r = steady_stream(f.d.exit_speed);
  INFO(r.steady_note);
  REQUIRE(r.steady);
  REQUIRE(r.agreement.items.size() == 5);
  // Every particle moves at the design's velocity: the speeds agree to round-off (the two rows'
  // frame turns differ by 1e-6 rad, which shortens their mean by 1e-13 of it); the direction
  // reads the arc frame's turn 1 mm up the spoon, 100 x 1e-3 / R_2 % (R_2 less the row's depth).
  for (const char* q : {"exit speed", "exit direction", "landing speed"}) {
    CAPTURE(q);
    const auto& a = item(r, q);
    CHECK(a.judgement == verification::Judgement::agrees);
    REQUIRE(a.deviation);
    CHECK(std::abs(*a.deviation) < (std::string(q) == "exit direction" ? 0.2 : 1e-6));
  }
  CHECK(std::abs(*item(r, "exit direction").deviation) > 0.1);
  // 100 mm spheres across the design's lip thickness: fewer than 10, so not judged.
  REQUIRE(f.d.exit_thickness < 10 * 0.1);
  CHECK(r.particles_across_lip == doctest::Approx(f.d.exit_thickness / 0.1));
  const auto& thickness = item(r, "thickness at the lip");
  CHECK(thickness.judgement == verification::Judgement::not_judged);
  CHECK(thickness.reason.find("particles across the design's") != std::string::npos);
  const auto& impact = item(r, "impact point");
  CHECK(impact.judgement == verification::Judgement::not_judged);
  CHECK(impact.reason == "the DEM did not measure it");
  CHECK(r.agreement.headline ==
        "the analytic design agrees with the DEM within 0.1 % on exit speed, exit direction and "
        "landing speed (band +-10 %); not judged: thickness at the lip and impact point");
}

TEST_CASE("agreement through the probes: 20 % slower than designed disagrees on both speeds") {
  const testing::ProbeFixture f;
  const verification::VerificationResult r = steady_stream(0.8 * f.d.exit_speed);
  INFO(r.steady_note);
  REQUIRE(r.steady);
  // (0.8 v - v) / v = -20 % at the lip and along the belt (v cos psi both); the direction holds.
  for (const char* q : {"exit speed", "landing speed"}) {
    CAPTURE(q);
    const auto& a = item(r, q);
    CHECK(a.judgement == verification::Judgement::disagrees);
    CHECK(*a.deviation == doctest::Approx(-20.0).epsilon(1e-6));
  }
  CHECK(item(r, "exit direction").judgement == verification::Judgement::agrees);
  CHECK(r.agreement.headline ==
        "the analytic design agrees with the DEM within 0.1 % on exit direction (band +-10 %); "
        "not on exit speed (-20.0 %) and landing speed (-20.0 %); not judged: thickness at the "
        "lip and impact point");
}
