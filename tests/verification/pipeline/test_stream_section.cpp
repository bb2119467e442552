// Stream probes (verification/stream_section.h, docs/verification.md "Stream probes"): a
// synthetic stream of known thickness, speed, direction and width through a station.

#include "verification/stream_section.h"
#include "verification/verification.h"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

namespace {

using namespace chute;

constexpr double pi = std::numbers::pi;

/// A slab 0.2 m long at (1, 2) m along a surface sloping beta below horizontal, bins of a.
verification::StreamStation sloping_station(double beta, double a) {
  verification::StreamStation st;
  st.x = 1.0;
  st.y = 2.0;
  st.tx = std::cos(beta);
  st.ty = -std::sin(beta);
  st.half_length = 0.1;
  st.max_depth = 0.3;
  st.half_width = 0.5;
  st.bin_width = a;
  return st;
}

/// The landing footprint of a flat belt (t = +x) at y = -5 m, 1.3 m long, for spheres of R.
verification::StreamStation landing_station(double R) {
  verification::StreamStation st;
  st.x = 3.0;
  st.y = -5.0;
  st.half_length = 0.65;
  st.max_depth = 0.5;
  st.half_width = 0.5;
  st.bin_width = 2.0 * R;
  st.arriving_only = true;
  return st;
}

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
  verification::StreamStation st = sloping_station(beta, a);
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

TEST_CASE("stream section: on a curved spoon the slab reads the lip's direction in the arc's "
          "frame") {
  // A stream following a concave arc of radius R_2 = 0.8 m that ends at the lip with slope
  // beta = 37 deg: particles one radius off the surface, each moving along the local tangent,
  // whose slope u upstream of the lip is beta + u / R_2. Over the slab 2 L = 0.16 m ending at
  // the lip the plain mean direction is beta + L / R_2 (the mean of u / R_2 over [0, 2 L], a
  // uniform stream: 5.7 deg steeper); turned back into the arc's frame it is beta itself, and
  // the speed and the flux are those of the stream.
  const double R_2 = 0.8, beta = 37.0 * pi / 180.0, V = 6.5, R = 0.004, L = 0.08;
  const double m = 1e-3;
  // The lip and the arc's centre on the stream side, along the lip's normal.
  const double lip_x = 3.0, lip_y = -4.9;
  const double tx = std::cos(beta), ty = -std::sin(beta), nx = -ty, ny = tx;
  const double cx = lip_x + R_2 * nx, cy = lip_y + R_2 * ny;
  verification::StreamStation st;
  st.tx = tx;
  st.ty = ty;
  st.half_length = L;
  st.x = lip_x - L * tx;
  st.y = lip_y - L * ty;
  st.max_depth = 0.1;
  st.half_width = 0.5;
  st.bin_width = 2.0 * R;
  dem::ParticleStore p;
  dem::ParticleId id = 0;
  const int n = 400;
  // Along the tangent the points span R_2 sin(2 L / R_2) of the slab, one bin deep from the arc,
  // up to (2 L)^2 / (2 R_2) = 16 mm (two bins) off the tangent line.
  for (int i = 0; i < n; ++i) {
    // The arc angle back from the lip: u / R_2, u uniform over [0, 2 L).
    const double u = 2.0 * L * (i + 0.5) / n, a = u / R_2;
    // Turning the lip's normal-to-centre vector back by a (anticlockwise seen from +z here puts
    // the point upstream of the lip on the arc), then one radius inside the arc.
    const double ox = -(R_2 - R) * nx, oy = -(R_2 - R) * ny;
    const double rx = std::cos(a) * ox + std::sin(a) * oy,
                 ry = -std::sin(a) * ox + std::cos(a) * oy;
    const double slope = beta + a; // local slope below horizontal
    p.add_local(id++, 0, R, m, {cx + rx, cy + ry, 0.0},
                {V * std::cos(slope), -V * std::sin(slope), 0.0});
  }
  // The points lie upstream of the lip, on the stream side of the tangent, inside the slab.
  // Plain, the depth from the tangent line: a bin deeper than the 16 mm keeps the whole stream in
  // its layer.
  verification::StreamStation flat = st;
  flat.bin_width = 0.05;
  const verification::StreamSample plain = verification::measure_stream(flat, p);
  REQUIRE(plain.count == static_cast<std::size_t>(n));
  const auto plain_mean = verification::average_stream(flat, {plain}, 2000.0);
  REQUIRE(plain_mean);
  // Mean of the unit tangents over a in [0, 2L/R_2]: direction beta + L / R_2 exactly (symmetric
  // about the middle), speed V sin(L / R_2) / (L / R_2).
  CHECK(plain_mean->direction == doctest::Approx(beta + L / R_2).epsilon(1e-9));
  st.curvature = 1.0 / R_2;
  st.curved_length = 1.0;
  // Depth from the arc: every point one radius off it, in the first bin.
  const verification::StreamSample framed = verification::measure_stream(st, p);
  REQUIRE(framed.count == static_cast<std::size_t>(n));
  const auto in_frame = verification::average_stream(st, {framed}, 2000.0);
  REQUIRE(in_frame);
  CHECK(in_frame->direction == doctest::Approx(beta).epsilon(1e-9));
  CHECK(in_frame->speed == doctest::Approx(V).epsilon(1e-9));
  // In the arc's frame the stream is uniform, so its end state is the lip's too; on the plain
  // tangent the fit follows the turning stream towards the lip's end.
  CHECK(in_frame->end_direction == doctest::Approx(beta).epsilon(1e-9));
  CHECK(in_frame->end_speed == doctest::Approx(V).epsilon(1e-9));
  CHECK(plain_mean->end_direction < plain_mean->direction - 0.5 * L / R_2);
  CHECK(in_frame->mass_flow == doctest::Approx(n * m * V / (2.0 * L)).epsilon(1e-9));
  CHECK(framed.bin_mass[0] == doctest::Approx(n * m).epsilon(1e-12));
  // A surface curved over only the last 0.04 m: particles further up are turned by 0.04 / R_2.
  st.curved_length = 0.04;
  const auto short_arc =
      verification::average_stream(st, {verification::measure_stream(st, p)}, 2000.0);
  REQUIRE(short_arc);
  CHECK(short_arc->direction > beta + 1e-3);
  CHECK(short_arc->direction < plain_mean->direction);
}

TEST_CASE("stream section: on the receiving belt only the ore landing is the stream") {
  // The landing zone of a flat belt (t = +x): 100 particles falling onto it at (5, -4) m/s,
  // 20 already on it (centre one radius up) at the belt's 4.5 m/s, 10 bouncing off it at
  // (4.8, +1) m/s. The stream as it lands is the falling ones: along-belt speed 5 m/s, direction
  // atan(4 / 5) = 38.66 deg, not the mix (which the belt's speed pulls down).
  const double R = 0.01, m = 1e-3;
  verification::StreamStation st = landing_station(R);
  dem::ParticleStore p;
  dem::ParticleId id = 0;
  for (int i = 0; i < 100; ++i)
    p.add_local(id++, 0, R, m, {2.5 + 0.01 * i, -5.0 + 0.05 + 0.002 * i, 0.0}, {5.0, -4.0, 0.0});
  for (int i = 0; i < 20; ++i)
    p.add_local(id++, 0, R, m, {3.0 + 0.02 * i, -5.0 + R, 0.0}, {4.5, 0.0, 0.0});
  for (int i = 0; i < 10; ++i)
    p.add_local(id++, 0, R, m, {3.2 + 0.02 * i, -5.0 + 3.0 * R, 0.0}, {4.8, 1.0, 0.0});
  const verification::StreamSample s = verification::measure_stream(st, p);
  CHECK(s.count == 100);
  const auto a = verification::average_stream(st, {s}, 2000.0);
  REQUIRE(a);
  CHECK(a->along == doctest::Approx(5.0).epsilon(1e-12));
  CHECK(a->direction == doctest::Approx(std::atan(4.0 / 5.0)).epsilon(1e-12));
  CHECK(a->layer_share == doctest::Approx(1.0));
  // Without the filter the mix: (100 x 5 + 20 x 4.5 + 10 x 4.8) / 130 = 4.908 m/s, all in bins
  // the layer keeps or not by the profile.
  st.arriving_only = false;
  const verification::StreamSample all = verification::measure_stream(st, p);
  CHECK(all.count == 130);
  CHECK(all.mass_flow == doctest::Approx(m * (500.0 + 90.0 + 48.0) / 1.3).epsilon(1e-12));
  // On a burden 0.101 m deep the falling ore counts only a radius clear of its top: centres at
  // 0.05 + 0.002 i m above the belt, more than 2 R + 0.101 = 0.121 m for i >= 36, so 64 of 100.
  st.arriving_only = true;
  st.clear_height = 0.101;
  const verification::StreamSample above = verification::measure_stream(st, p);
  CHECK(above.count == 64);
  CHECK(above.momentum_x == doctest::Approx(64 * m * 5.0).epsilon(1e-12));
  CHECK(above.arrival_flux == doctest::Approx(64 * m * 4.0).epsilon(1e-12));
}

TEST_CASE("stream section: the landing speed is weighted by the flux onto the belt") {
  // Two sheets land in the same footprint: 50 particles at (5, -4) m/s and 50 at (3, -1) m/s.
  // In a slab the slow fallers stay 4 times longer, so a snapshot holds them in equal numbers
  // while the belt receives 4 of the fast ones for each slow one: the landing v_x is
  // (50 x 4 x 5 + 50 x 1 x 3) / (50 x 4 + 50 x 1) = 4.6 m/s, not the snapshot's mean 4.0 m/s.
  const double R = 0.01, m = 1e-3;
  verification::StreamStation st = landing_station(R);
  dem::ParticleStore p;
  dem::ParticleId id = 0;
  for (int i = 0; i < 50; ++i) {
    p.add_local(id++, 0, R, m, {2.5 + 0.02 * i, -4.8, 0.0}, {5.0, -4.0, 0.0});
    p.add_local(id++, 0, R, m, {2.5 + 0.02 * i, -4.7, 0.0}, {3.0, -1.0, 0.0});
  }
  const auto a = verification::average_stream(st, {verification::measure_stream(st, p)}, 2000.0);
  REQUIRE(a);
  CHECK(a->along == doctest::Approx(4.0).epsilon(1e-12));
  CHECK(a->arrival_along == doctest::Approx(4.6).epsilon(1e-12));
  CHECK(a->arrival_speed == doctest::Approx(std::hypot(4.6, 3.4)).epsilon(1e-12));
  CHECK(a->arrival_direction == doctest::Approx(std::atan2(3.4, 4.6)).epsilon(1e-12));
}

TEST_CASE("stream section: the arriving stream by distance from the footprint's start") {
  // The footprint runs from x = 2.35 m (the lip) to 3.65 m in bins of 2 R = 0.02 m. Near the lip
  // 30 particles arrive at (5, -4) m/s between 0.005 and 0.015 m from its start (bin 0); further
  // on 10 arrive at (4, -2) m/s 0.201 and 0.209 m from it (bin 10). Bin 0 carries
  // 30 x 4 / (30 x 4 + 10 x 2) = 6/7 of the flux at 5 m/s, bin 10 the other 1/7 at 4 m/s, and
  // their flux-weighted sum is the footprint's arrival speed.
  const double R = 0.01, m = 1e-3;
  const verification::StreamStation st = landing_station(R);
  dem::ParticleStore p;
  dem::ParticleId id = 0;
  for (int i = 0; i < 30; ++i)
    p.add_local(id++, 0, R, m, {2.355 + 0.01 * (i % 2), -4.8 + 0.001 * i, 0.0}, {5.0, -4.0, 0.0});
  for (int i = 0; i < 10; ++i)
    p.add_local(id++, 0, R, m, {2.551 + 0.008 * (i % 2), -4.8 + 0.001 * i, 0.0}, {4.0, -2.0, 0.0});
  const verification::StreamSample s = verification::measure_stream(st, p);
  REQUIRE(s.arrival_bin_flux.size() == 65);
  const auto a = verification::average_stream(st, {s, s}, 2000.0);
  REQUIRE(a);
  REQUIRE(a->arrival_profile.size() == 2);
  const auto& near = a->arrival_profile[0];
  const auto& far = a->arrival_profile[1];
  CHECK(near.from == doctest::Approx(0.0));
  CHECK(near.to == doctest::Approx(0.02));
  CHECK(near.flux_share == doctest::Approx(6.0 / 7.0).epsilon(1e-12));
  CHECK(near.along == doctest::Approx(5.0).epsilon(1e-12));
  CHECK(far.from == doctest::Approx(0.2));
  CHECK(far.to == doctest::Approx(0.22));
  CHECK(far.flux_share == doctest::Approx(1.0 / 7.0).epsilon(1e-12));
  CHECK(far.along == doctest::Approx(4.0).epsilon(1e-12));
  CHECK(a->arrival_along ==
        doctest::Approx(near.flux_share * near.along + far.flux_share * far.along).epsilon(1e-12));
  // The slab's last bin is cut at its end: 1.3 m over 0.03 m bins is 43 bins and a third.
  verification::StreamStation coarse = st;
  coarse.bin_width = 0.03;
  p.add_local(id++, 0, R, m, {3.64, -4.8, 0.0}, {5.0, -4.0, 0.0});
  const auto c =
      verification::average_stream(coarse, {verification::measure_stream(coarse, p)}, 2000.0);
  REQUIRE(c);
  REQUIRE(c->arrival_profile.size() == 3);
  CHECK(c->arrival_profile.back().from == doctest::Approx(1.29));
  CHECK(c->arrival_profile.back().to == doctest::Approx(1.3));
  // A slab without the landing filter has no profile.
  verification::StreamStation plain = st;
  plain.arriving_only = false;
  CHECK(verification::measure_stream(plain, p).arrival_bin_flux.empty());
}

TEST_CASE("stream section: a stream slowing along the slab reads its state at the slab's end") {
  // Particles on a lattice along a flat slab 2 L = 0.2 m long, 3 layers deep, moving at
  // 30 deg below horizontal with speed V(s) = 5 - 2 s (s from the slab's centre, metres): the
  // slab's mean is V(0) = 5 m/s (the lattice is symmetric in s), the end s = L reads
  // 5 - 2 x 0.1 = 4.8 m/s exactly (the fitted line is the profile), in the same direction.
  const double R = 0.01, a = 2.0 * R, m = 1e-3, beta = 30.0 * pi / 180.0;
  verification::StreamStation st = sloping_station(beta, a);
  dem::ParticleStore p;
  dem::ParticleId id = 0;
  for (int i = 0; i < 10; ++i)
    for (int layer = 0; layer < 3; ++layer) {
      const double s = -st.half_length + a * (i + 0.5), n = R + a * layer, V = 5.0 - 2.0 * s;
      p.add_local(id++, 0, R, m,
                  {st.x + s * st.tx + n * st.nx(), st.y + s * st.ty + n * st.ny(), 0.0},
                  {V * st.tx, V * st.ty, 0.0});
    }
  const auto avg = verification::average_stream(st, {verification::measure_stream(st, p)}, 2000.0);
  REQUIRE(avg);
  CHECK(avg->speed == doctest::Approx(5.0).epsilon(1e-12));
  CHECK(avg->end_speed == doctest::Approx(4.8).epsilon(1e-12));
  CHECK(avg->end_direction == doctest::Approx(beta).epsilon(1e-12));
  // A uniform stream reads its speed at the end too.
  for (std::size_t k = 0; k < p.n_local; ++k)
    p.velocity[k] = {5.0 * st.tx, 5.0 * st.ty, 0.0};
  const auto uniform =
      verification::average_stream(st, {verification::measure_stream(st, p)}, 2000.0);
  REQUIRE(uniform);
  CHECK(uniform->end_speed == doctest::Approx(5.0).epsilon(1e-12));
}

TEST_CASE("stream section: the landing's slowdown over the footprint is reported past 2 %") {
  // The slice's footprint (docs/verification.md "Where the landing speed is lost"): 4.66 m/s in
  // the first 25 mm past the lip, 4.50 m/s over the whole footprint, against the design's 5.09:
  // 0.16 m/s, 3.1 % of the design's, above the 2 % threshold.
  verification::VerificationResult r;
  r.landing_profile = {{0.0, 0.025, 0.18, 4.66}, {0.025, 0.05, 0.82, 4.465}};
  r.design_landing_distance = 0.129;
  r.comparisons.push_back({"exit speed at the spoon lip", "m/s", 6.37, 5.9, ""});
  r.comparisons.push_back({verification::landing_speed_quantity, "m/s", 5.09, 4.50, ""});
  const auto s = verification::landing_slowdown(r);
  REQUIRE(s);
  CHECK(s->near_to == doctest::Approx(0.025));
  CHECK(s->near_along == doctest::Approx(4.66));
  CHECK(s->footprint_along == doctest::Approx(4.50));
  CHECK(s->design_along == doctest::Approx(5.09));
  CHECK(s->design_landing_distance == doctest::Approx(0.129));
  // Under the threshold (0.16 m/s is 3.1 % of 5.09): nothing at 4 %.
  CHECK_FALSE(verification::landing_slowdown(r, 0.04));
  // One bin has no slowdown to show; nor has a landing the DEM did not measure.
  verification::VerificationResult one = r;
  one.landing_profile.resize(1);
  CHECK_FALSE(verification::landing_slowdown(one));
  verification::VerificationResult unmeasured = r;
  unmeasured.comparisons.back().simulated.reset();
  CHECK_FALSE(verification::landing_slowdown(unmeasured));
  // A stream that speeds up over the footprint is no slowdown.
  verification::VerificationResult faster = r;
  faster.landing_profile.front().along = 4.3;
  CHECK_FALSE(verification::landing_slowdown(faster));
}
