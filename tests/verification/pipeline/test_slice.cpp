// The periodic slice across the chute width (docs/verification.md "Periodic slice"): the set-up
// (no side walls, periodic z, the stream per unit width), its checks, and a small case run both
// ways: the slice against the full width between frictionless side walls.

#include "tests/support/release_only.h"
#include "tests/verification/pipeline/small_transfer.h"
#include "verification/verification.h"

#include "core/errors.h"
#include "dem/simulation.h"
#include "design/head_chute/head_chute.h"
#include "design/head_chute/head_chute_evaluation.h"
#include "geometry/head_chute_mesh.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <numbers>
#include <optional>
#include <string>

namespace {

using namespace chute;

constexpr double R = 0.02; // DEM spheres of 40 mm

/// A small transfer: 400 kg/s (1440 t/h) on a flat 0.6 m burden in a 0.6 m chute (the stream
/// fills it: confined).
design::HeadChuteInput small_transfer() {
  return testing::small_transfer(400.0, 0.6);
}

/// With a frictionless side-wall species.
dem::SimulationSetup materials() {
  return testing::small_transfer_materials(true);
}

verification::VerifySettings settings(std::optional<double> slice) {
  verification::VerifySettings v;
  v.species = "ore";
  v.sizes = {{R, 1.0}};
  v.end_time = 2.5;
  v.feed_belt_length = 1.0;
  v.slice_width = slice;
  return v;
}

using Run = testing::PipelineRun;

/// The verification as `chute verify` runs it, serial, without output.
Run run(const design::HeadChuteInput& in, const design::HeadChuteDesign& d,
        const verification::VerifySettings& v, const std::string& side_wall_liner) {
  geometry::HeadChuteMeshOptions mo;
  mo.feed_belt_length = v.feed_belt_length;
  mo.target_edge_length = std::clamp(4.0 * R, 0.05, 0.15);
  mo.side_wall_liner = side_wall_liner;
  const geometry::MeshAssembly chute = geometry::mesh_head_chute(d, in, mo);
  const design::HeadChuteDesign compared = v.slice_width ? design::as_periodic_slice(in, d) : d;
  return testing::run_pipeline(materials(), in, d, compared, v, chute, mo);
}

std::optional<double> simulated(const verification::VerificationResult& r,
                                const std::string& quantity) {
  for (const auto& c : r.comparisons)
    if (c.quantity == quantity)
      return c.simulated;
  return std::nullopt;
}

} // namespace

TEST_CASE("slice: the set-up drops the side walls, is periodic along z and feeds mdot w / b_s") {
  const design::HeadChuteInput in = small_transfer();
  const design::HeadChuteDesign d = design::design_head_chute(in);
  REQUIRE(d.status != design::HeadChuteDesign::Status::no_discharge);
  REQUIRE(d.stream.confined);
  REQUIRE(d.stream.b_s == doctest::Approx(0.6));
  geometry::HeadChuteMeshOptions mo;
  mo.target_edge_length = 0.1;
  const geometry::MeshAssembly chute = geometry::mesh_head_chute(d, in, mo);
  const dem::SimulationSetup full =
      verification::verification_setup(materials(), settings(std::nullopt), d, in, chute, 1.0);
  const dem::SimulationSetup slice =
      verification::verification_setup(materials(), settings(0.2), d, in, chute, 1.0);
  // Full: every part, 400 kg/s over the burden less 2 R each side; slice: four parts fewer
  // (side walls, skirts), 400 x 0.2 / 0.6 = 133.3 kg/s over the whole 0.2 m, z periodic.
  CHECK(full.meshes.size() == chute.parts.size());
  CHECK(slice.meshes.size() == chute.parts.size() - 4);
  CHECK(full.streams[0].mass_flow_rate == doctest::Approx(400.0));
  CHECK(slice.streams[0].mass_flow_rate == doctest::Approx(400.0 * 0.2 / 0.6));
  CHECK(slice.streams[0].half_v.z == doctest::Approx(0.1));
  CHECK(full.streams[0].half_v.z == doctest::Approx(0.5 * (0.6 - 4.0 * R)));
  CHECK(slice.domain.lo.z == -0.1);
  CHECK(slice.domain.hi.z == 0.1);
  CHECK(slice.periodic == std::array<bool, 3>{false, false, true});
  CHECK(full.periodic == std::array<bool, 3>{false, false, false});
  CHECK(verification::slice_flow_scale(settings(0.2), d) == doctest::Approx(3.0));
  CHECK(verification::slice_flow_scale(settings(std::nullopt), d) == 1.0);
  // The width: at least 5 diameters (0.2 m for 40 mm spheres) and at most the chute's.
  CHECK_THROWS_WITH_AS(
      verification::verification_setup(materials(), settings(0.19), d, in, chute, 1.0),
      doctest::Contains("verify.slice_width = 0.19 m is out of range (expected 0.2 m"), InputError);
  CHECK_THROWS_WITH_AS(
      verification::verification_setup(materials(), settings(0.7), d, in, chute, 1.0),
      doctest::Contains("to the chute width 0.6 m"), InputError);
}

TEST_CASE("slice: a periodic slice agrees with the full width between frictionless side walls in "
          "mass flow per unit width and exit speed" *
          chute::testing::release_only()) {
  // The small transfer verified twice with 40 mm spheres for 2.5 s: over the whole 0.6 m width
  // between side walls of a frictionless material, and as a 0.2 m periodic slice (5 diameters,
  // the smallest allowed) fed a third of the throughput. Far from frictionless walls the stream
  // is the same across the width, so the mass flow per unit width past the spoon lip (the lip
  // station's sum m (v . t) / L) and the mean speed there agree within 10 % (2026-12-24, the
  // chute as verify meshes it, back plate, packed inflow and the belt's wrap: 352 and
  // 357 kg/s/m, 4.78 and 4.53 m/s; with a loose inflow and a closed pulley the slice passed
  // 12 % more, docs/verification.md "Periodic slice"). Not the outflow from the domain: the runs
  // are not steady by the detector in 2.5 s; both average over the second half.
  const design::HeadChuteInput in = small_transfer();
  const design::HeadChuteDesign d = design::design_head_chute(in);
  REQUIRE(d.stream.confined);
  const Run full = run(in, d, settings(std::nullopt), "frictionless");
  const Run slice = run(in, d, settings(0.2), "");
  INFO("full width: " << full.seconds << " s wall, " << full.particles << " particles; slice: "
                      << slice.seconds << " s, " << slice.particles << " particles");
  REQUIRE(slice.result.slice_width);
  CHECK(slice.result.slice_flow_scale == doctest::Approx(3.0));
  CHECK(slice.result.inflow_rate == doctest::Approx(400.0 / 3.0));
  // Per unit width: the full stream's over 0.6 m; the slice's, already scaled by b_s / w = 3 to
  // the full stream in its comparison, over 0.6 m too (that is its own flow over 0.2 m).
  const auto lip_full = simulated(full.result, "mass flow past the spoon lip");
  const auto lip_slice = simulated(slice.result, "mass flow past the spoon lip");
  const auto v_full = simulated(full.result, "exit speed at the spoon lip");
  const auto v_slice = simulated(slice.result, "exit speed at the spoon lip");
  REQUIRE(lip_full);
  REQUIRE(lip_slice);
  REQUIRE(v_full);
  REQUIRE(v_slice);
  const double q_full = *lip_full / 0.6;
  const double q_slice = *lip_slice / 0.6;
  INFO("past the lip per unit width " << q_full << " (full) against " << q_slice
                                      << " kg/s/m (slice); exit speed " << *v_full << " against "
                                      << *v_slice << " m/s");
  CHECK(q_full > 0.2 * 400.0 / 0.6); // a stream runs over the lip in both
  CHECK(q_slice == doctest::Approx(q_full).epsilon(0.10));
  CHECK(*v_slice == doctest::Approx(*v_full).epsilon(0.10));
  // The slice's flows are its own x 3 in the comparisons, its inflow a third of the design's.
  const auto out_slice = simulated(slice.result, "mass flow through the chute");
  REQUIRE(out_slice);
  CHECK(*out_slice == doctest::Approx(3.0 * slice.result.outflow_rate).epsilon(1e-12));
  CHECK(slice.result.history.back().mass_inserted ==
        doctest::Approx(full.result.history.back().mass_inserted / 3.0).epsilon(0.01));
  // The slice has no side walls: no verdict on them, nothing goes out past them.
  for (const auto& part : slice.result.parts)
    CHECK((part.verdict == "not in the slice") == verification::is_side_part(part.part));
  for (const auto& sp : slice.result.spills)
    CHECK(sp.place != "outside the side walls");
}
