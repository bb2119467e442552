// Stream probes (verification/stream_section.h, docs/verification.md "Stream probes"): a
// synthetic stream of known thickness, speed, direction and width through a station.

#include "verification/stream_section.h"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

namespace {

using namespace chute;

constexpr double pi = std::numbers::pi;

} // namespace

TEST_CASE("stream section: speed, direction, mass flow and both thicknesses of a known stream") {
  // A stream leaving at 30 deg below horizontal at 5 m/s: a block of particles of R = 10 mm on a
  // cubic lattice of spacing a = 2R, h = 60 mm thick (3 layers), w = 0.4 m wide (20 across), over
  // the slab's length 2 L = 0.2 m (10 along). Mass per particle m = rho_p 4/3 pi R^3; the block's
  // bulk density rho_b = m / a^3 (one particle per lattice cell) = rho_p pi / 6.
  // Flux: sum m v / 2L = N m V / 2L, N = 3 x 20 x 10 = 600; then
  // h_flux = mdot / (rho_b V w) = N m / (2L rho_b w) = N a^3 / (2L w) = 600 x 8e-6 / 0.08 = 0.06 m.
  // Profile edge: layers at n = R, 3R, 5R fill bins 0-2 of width 2R equally, bin 3 is empty: the
  // layer ends at 3 x 2R = 60 mm. A particle falling onto the stream 0.25 m out is not in it.
  const double R = 0.01, a = 2.0 * R, rho_p = 2500.0, V = 5.0, beta = 30.0 * pi / 180.0;
  const double m = rho_p * 4.0 / 3.0 * pi * R * R * R;
  verification::StreamStation st;
  st.x = 1.0;
  st.y = 2.0;
  st.tx = std::cos(beta);
  st.ty = -std::sin(beta);
  st.half_length = 0.1;
  st.max_depth = 0.3;
  st.half_width = 0.5;
  st.bin_width = a;
  dem::ParticleStore p;
  dem::ParticleId id = 0;
  const auto put = [&](double s, double n, double z, double speed) {
    const double x = st.x + s * st.tx + n * st.nx(), y = st.y + s * st.ty + n * st.ny();
    p.add_local(id++, 0, R, m, {x, y, z}, {speed * st.tx, speed * st.ty, 0.0});
  };
  for (int i = 0; i < 10; ++i)
    for (int layer = 0; layer < 3; ++layer)
      for (int k = 0; k < 20; ++k)
        put(-st.half_length + a * (i + 0.5), R + a * layer, -0.2 + a * (k + 0.5), V);
  // Not the stream: outside the slab along the tangent, too deep, at rest, moving backwards.
  put(0.15, R, 0.0, V);
  put(0.0, 0.35, 0.0, V);
  put(0.0, R + 3 * a, 0.0, 0.0);
  put(0.0, R + 4 * a, 0.0, -V);
  // Falling onto the stream, in the slab but above the layer: counted in the slab, not the layer.
  p.add_local(id++, 0, R, m, {st.x + 0.25 * st.nx(), st.y + 0.25 * st.ny(), 0.0}, {0.0, -8.0, 0.0});
  const verification::StreamSample s = verification::measure_stream(st, p);
  CHECK(s.count == 601);
  CHECK(s.mass == doctest::Approx(601 * m).epsilon(1e-12));
  CHECK(s.bin_mass[0] == doctest::Approx(200 * m).epsilon(1e-12));
  CHECK(s.bin_mass[3] == 0.0);
  CHECK(s.width == doctest::Approx(0.4).epsilon(1e-9)); // centres span 0.38 m, plus 2 R
  const double rho_b = rho_p * pi / 6.0;
  // Two samples, one empty: the flux averages to half; speed and direction are unchanged.
  const auto one = verification::average_stream(st, {s}, rho_b);
  REQUIRE(one);
  CHECK(one->speed == doctest::Approx(V).epsilon(1e-12));
  CHECK(one->direction == doctest::Approx(beta).epsilon(1e-12));
  CHECK(one->along == doctest::Approx(V).epsilon(1e-12));
  CHECK(one->flux_thickness == doctest::Approx(0.06).epsilon(1e-9));
  CHECK(one->envelope == doctest::Approx(0.06).epsilon(1e-9));
  CHECK(one->layer_share == doctest::Approx(600.0 / 601.0).epsilon(1e-12));
  CHECK(one->mass_flow == doctest::Approx(600 * m * V / 0.2).epsilon(1e-12));
  const auto two = verification::average_stream(st, {s, verification::StreamSample{}}, rho_b);
  REQUIRE(two);
  CHECK(two->mass_flow == doctest::Approx(0.5 * one->mass_flow).epsilon(1e-12));
  CHECK(two->speed == doctest::Approx(V).epsilon(1e-12));
  CHECK_FALSE(verification::average_stream(st, {verification::StreamSample{}}, rho_b));
}

TEST_CASE("stream section: the flux thickness scales with the stream's depth, the speed is "
          "mass-weighted") {
  // Sweep 1..5 layers: h_flux = layers x 2R exactly; a faster top layer raises the mean speed by
  // its mass share (layers of equal mass: V_mean = (sum V_layer) / layers).
  const double R = 0.01, a = 2.0 * R, m = 1.0;
  verification::StreamStation st;
  st.half_length = 0.1;
  st.half_width = 0.5;
  st.bin_width = a;
  for (int layers = 1; layers <= 5; ++layers) {
    CAPTURE(layers);
    dem::ParticleStore p;
    dem::ParticleId id = 0;
    double speed_sum = 0.0;
    for (int layer = 0; layer < layers; ++layer) {
      const double v = 3.0 + 0.5 * layer;
      speed_sum += v;
      for (int i = 0; i < 10; ++i)
        for (int k = 0; k < 20; ++k)
          p.add_local(id++, 0, R, m, {-0.1 + a * (i + 0.5), R + a * layer, -0.2 + a * (k + 0.5)},
                      {v, 0.0, 0.0});
    }
    const auto avg =
        verification::average_stream(st, {verification::measure_stream(st, p)}, m / (a * a * a));
    REQUIRE(avg);
    const double v_mean = speed_sum / layers;
    CHECK(avg->speed == doctest::Approx(v_mean).epsilon(1e-12));
    // mdot = N m v_mean / 2L; h = mdot / (rho_b v_mean w) = N a^3 / (2L w) = layers x a.
    CHECK(avg->flux_thickness == doctest::Approx(layers * a).epsilon(1e-9));
    CHECK(avg->envelope == doctest::Approx(layers * a).epsilon(1e-9));
  }
}
