// The periodic boundary (docs/dem/periodic.md): a particle leaving through a periodic face
// re-enters at the other with its velocity; a pair across the face feels the force the same pair
// feels away from it (contact history kept through wraps and list builds); a settled periodic bed
// keeps its mass; a periodic box keeps its momentum; the width and the rank count are checked.

#include "tests/verification/verification_setup.h"

#include "core/errors.h"
#include "dem/simulation.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>

namespace {

using namespace chute::dem;
using namespace chute::dem::verification;

constexpr double R = 0.01;      // sphere radius [m]
constexpr double rho = 2500.0;  // [kg/m^3]
constexpr double half_z = 0.1;  // the periodic slab is z in [-0.1, 0.1] m
constexpr double width = 0.2;   // its period [m]
constexpr double dt = 1.0e-6;   // [s]
constexpr double skin = 2.0e-4; // [m]: a list build every 0.1 mm of travel

SimulationSetup frictional_setup(bool periodic_z) {
  Interaction in;
  in.restitution = 0.6;
  in.friction = 0.5;
  in.rolling_friction = 0.05;
  SimulationSetup s = make_setup({particle_material("ore", {1.0e7, 0.25, rho})}, in, dt, 1.0);
  s.skin = skin;
  s.domain = {{-1.0, -1.0, -half_z}, {1.0, 1.0, half_z}};
  if (!periodic_z)
    s.domain = {{-1.0, -1.0, -1.0}, {1.0, 1.0, 1.0}};
  s.periodic = {false, false, periodic_z};
  return s;
}

/// z - z_expected, taken modulo the period into (-width/2, width/2].
double periodic_gap(double z, double z_expected) {
  const double d = z - z_expected;
  return d - width * std::round(d / width);
}

TEST_CASE("a particle leaving through a periodic face re-enters at the other with its velocity") {
  // One sphere at z = 0.095 m moving +z at 1 m/s (and x at 0.3 m/s, spinning) for 0.02 s: it
  // travels 20 mm, leaves through z = 0.1 m and re-enters at z = -0.1 m; unwrapped it would be at
  // z = 0.115 m, so wrapped at 0.115 - 0.2 = -0.085 m. No force acts: velocity and spin are
  // unchanged bit for bit, nothing leaves the run.
  Simulation sim(frictional_setup(true));
  const Vec3 v{0.3, 0.0, 1.0};
  const Vec3 w{0.0, 5.0, 0.0};
  sim.add_particle(0, R, {0.0, 0.0, 0.095}, v, w);
  sim.run_until(0.02);
  const ParticleStore& p = sim.particles();
  REQUIRE(p.n_local == 1);
  CHECK(p.velocity[0] == v);
  CHECK(p.angular_velocity[0] == w);
  CHECK(p.position[0].x == doctest::Approx(0.3 * 0.02).epsilon(1e-9));
  CHECK(std::abs(periodic_gap(p.position[0].z, -0.085)) < 1e-9);
  // Wrapped at the list builds, so never further outside than the skin/2 trigger allows.
  CHECK(std::abs(p.position[0].z) <= half_z + 0.5 * skin);
  const Diagnostics d = sim.diagnostics();
  CHECK(d.mass_out == 0.0);
  CHECK(d.particles == 1);
  // It crossed: at 0.02 s the particle sits near the lower face, not beyond the upper one.
  CHECK(p.position[0].z < 0.0);

  // The same slab without the periodic axis: the sphere leaves through z = 0.1 m after 5 ms and
  // is removed, counted as mass out.
  SimulationSetup closed = frictional_setup(true);
  closed.periodic = {false, false, false};
  Simulation lost(closed);
  lost.add_particle(0, R, {0.0, 0.0, 0.095}, v, w);
  lost.run_until(0.02);
  CHECK(lost.diagnostics().particles == 0);
  CHECK(lost.diagnostics().mass_out == doctest::Approx(sphere_mass(rho, R)));
}

TEST_CASE("two spheres touching across a periodic face feel the force of the same pair away from "
          "it, through wraps and list builds") {
  // Spheres A and B (20 mm apart at contact) approach along z at 0.2 m/s relative, slide past
  // each other along x at 0.1 m/s relative with spin, and drift together along +z at 1 m/s; they
  // meet 10 ms in, and the contact lasts about 3 ms (Hertz, t_c ~ 2.87 (m*^2 / (R* E*^2
  // v))^(1/5)), 3 mm of drift. In the periodic run their centre starts so that one of them goes
  // through the face z = 0.1 m halfway through the contact: B (the upper) in the first case, so
  // the pair's tangential spring passes from the direct entry to the two image entries; A in the
  // second, B having wrapped before, so it passes back from the image entries to the direct one.
  // Lists are rebuilt every 0.1 mm of travel, 30 and more times during the contact. The
  // reference is the same pair centred at z = 0 in a closed box: by Galilean invariance the
  // velocities agree at every step to round-off (positions differ by 0.1 m: ~1e-17 m on an
  // overlap of ~1e-4 m). A lost spring (history not carried) changes the x velocities by about
  // mu F_n dt / m per step of the contact, ~1e-3 m/s: the 1e-9 m/s tolerance would catch it.
  const Vec3 drift{0.0, 0.0, 1.0};
  const auto place = [&](Simulation& sim, double zc) {
    sim.add_particle(0, R, {0.0, 0.0, zc - 0.011}, drift + Vec3{0.05, 0.0, 0.1}, {0.0, 4.0, 0.0});
    sim.add_particle(0, R, {0.0, 0.0, zc + 0.011}, drift + Vec3{-0.05, 0.0, -0.1}, {1.0, 0.0, 0.0});
  };
  // Contact from centre zc + 0.01 to zc + 0.013: B (at centre + 0.01) crosses 0.1 at
  // zc = 0.0785, A (at centre - 0.01) at zc = 0.0985.
  for (const double zc_periodic : {0.0785, 0.0985}) {
    CAPTURE(zc_periodic);
    Simulation across(frictional_setup(true));
    Simulation middle(frictional_setup(false));
    place(across, zc_periodic);
    place(middle, 0.0);
    double max_dv = 0.0, max_dw = 0.0, max_force = 0.0, max_df = 0.0;
    std::size_t steps_touching = 0, steps_across = 0;
    for (int n = 0; n < 20000; ++n) {
      across.step();
      middle.step();
      const ParticleStore& a = across.particles();
      const ParticleStore& m = middle.particles();
      for (std::size_t i = 0; i < 2; ++i) {
        REQUIRE(a.id[i] == m.id[i]);
        max_dv = std::max(max_dv, norm(a.velocity[i] - m.velocity[i]));
        max_dw = std::max(max_dw, norm(a.angular_velocity[i] - m.angular_velocity[i]));
        max_df = std::max(max_df, norm(a.force[i] - m.force[i]));
        max_force = std::max(max_force, norm(m.force[i]));
      }
      if (middle.diagnostics().pair_contacts == 1) {
        ++steps_touching;
        // Across: A and B stored on opposite sides of the slab (one of them wrapped).
        steps_across += std::abs(a.position[0].z - a.position[1].z) > 0.5 * width ? 1U : 0U;
        CHECK(across.diagnostics().pair_contacts == 1); // counted once, not once per image
      }
    }
    INFO("touching steps " << steps_touching << ", of them across the face " << steps_across);
    CHECK(steps_touching > 1000);               // the contact happened, and lasted ms
    CHECK(steps_across > 300);                  // much of it across the face
    CHECK(steps_across + 300 < steps_touching); // and much of it not: the pair went through
    CHECK(max_force > 1.0);                     // a real contact force [N]
    CHECK(max_dv < 1e-9);
    CHECK(max_dw < 1e-7);
    CHECK(max_df < 1e-8 * max_force);
  }
}

/// Owned particles of a store, every pair touching by the minimum image on the periodic axes.
struct Touching {
  std::size_t pairs = 0;
  std::size_t across = 0; ///< of them only through a periodic face
  double max_overlap = 0.0;
};
Touching touching_pairs(const ParticleStore& p, const Box& domain,
                        const std::array<bool, 3>& periodic) {
  Touching t;
  const Vec3 L = domain.hi - domain.lo;
  for (std::size_t i = 0; i < p.n_local; ++i)
    for (std::size_t j = i + 1; j < p.n_local; ++j) {
      Vec3 d = p.position[i] - p.position[j];
      const double direct = norm(d);
      if (periodic[0])
        d.x -= L.x * std::round(d.x / L.x);
      if (periodic[1])
        d.y -= L.y * std::round(d.y / L.y);
      if (periodic[2])
        d.z -= L.z * std::round(d.z / L.z);
      const double r = norm(d);
      const double overlap = p.radius[i] + p.radius[j] - r;
      if (overlap > 0.0) {
        ++t.pairs;
        t.across += direct > r + 1e-12 ? 1U : 0U;
        t.max_overlap = std::max(t.max_overlap, overlap);
      }
    }
  return t;
}

TEST_CASE("a settled bed periodic along x and z keeps its mass and rests across the faces") {
  // 150 spheres of 5 mm radius dropped on a floor in a 0.1 m x 0.1 m box periodic along x and z
  // (edges and corners imaged twice). The pack region is inset by R from the periodic faces so
  // that no sphere starts overlapping an image. After 0.5 s the bed rests: mass in the domain =
  // mass inserted = 150 m exactly, nothing out; it holds contacts across the faces, the contact
  // count of the run (each pair once) matches a brute-force minimum-image count, and no sphere
  // was pushed into a neighbour across a face (largest overlap a few per cent of R, as inside).
  Interaction in;
  in.restitution = 0.3;
  in.friction = 0.5;
  in.rolling_friction = 0.1;
  const double r = 0.005;
  SimulationSetup s =
      make_setup({particle_material("ore", {5.0e6, 0.25, rho}), wall_material("steel", 2.0e8, 0.3)},
                 in, 0.0, 0.5);
  s.gravity = {0.0, -9.81, 0.0};
  s.skin = 0.0;
  s.domain = {{-0.05, -0.01, -0.05}, {0.05, 0.3, 0.05}};
  s.periodic = {true, false, true};
  s.planes.push_back(floor_plane(1));
  s.packs.push_back(
      {0, {{r, 1.0}}, {{-0.05 + r, 0.01, -0.05 + r}, {0.05 - r, 0.12, 0.05 - r}}, 150, {}});
  Simulation sim(s);
  sim.run_until(0.5);
  const Diagnostics d = sim.diagnostics();
  const double m = sphere_mass(rho, r);
  CHECK(d.particles == 150);
  CHECK(d.mass_out == 0.0);
  CHECK(d.mass_inserted == doctest::Approx(150.0 * m).epsilon(1e-12));
  CHECK(d.mass_in_domain == doctest::Approx(d.mass_inserted).epsilon(1e-12));
  CHECK(d.kinetic_energy < 1e-3 * 150.0 * m * 9.81 * r); // at rest: below 0.1 % of m g R each
  const ParticleStore& p = sim.particles();
  for (std::size_t i = 0; i < p.n_local; ++i) {
    CHECK(std::abs(p.position[i].x) <= 0.05 + 0.5 * sim.setup().skin + 1e-3);
    CHECK(std::abs(p.position[i].z) <= 0.05 + 0.5 * sim.setup().skin + 1e-3);
    CHECK(p.position[i].y > 0.0);
  }
  const Touching t = touching_pairs(p, s.domain, s.periodic);
  INFO("touching pairs " << t.pairs << ", across a face " << t.across);
  CHECK(t.across > 10);
  CHECK(d.pair_contacts == t.pairs);
  CHECK(t.max_overlap < 0.05 * r);
}

TEST_CASE("a periodic run continued from a checkpoint goes on bit for bit") {
  // The bed of the test above, checkpointed at 0.1 s while it is still falling and piling up
  // across the faces: the run that wrote the checkpoint and a restart from it (owned particles
  // only, the image entries' pair records; the restart wraps and remakes the images at its
  // first build) reach 0.15 s with the same bits.
  Interaction in;
  in.restitution = 0.3;
  in.friction = 0.5;
  in.rolling_friction = 0.1;
  const double r = 0.005;
  SimulationSetup s =
      make_setup({particle_material("ore", {5.0e6, 0.25, rho}), wall_material("steel", 2.0e8, 0.3)},
                 in, 0.0, 0.15);
  s.gravity = {0.0, -9.81, 0.0};
  s.skin = 0.0;
  s.domain = {{-0.05, -0.01, -0.05}, {0.05, 0.3, 0.05}};
  s.periodic = {true, false, true};
  s.planes.push_back(floor_plane(1));
  s.packs.push_back(
      {0, {{r, 1.0}}, {{-0.05 + r, 0.01, -0.05 + r}, {0.05 - r, 0.12, 0.05 - r}}, 150, {}});
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() /
      ("chute_test_periodic_" + std::to_string(std::random_device{}()) + ".bin");
  Simulation run(s);
  run.run_until(0.1);
  run.write_checkpoint(file);
  run.run_until(0.15);
  Simulation again = Simulation::restart(s, file);
  again.run_until(0.15);
  std::filesystem::remove(file);
  const ParticleStore& a = run.particles();
  const ParticleStore& b = again.particles();
  REQUIRE(a.n_local == b.n_local);
  REQUIRE(run.steps() == again.steps());
  std::size_t same = 0;
  for (std::size_t i = 0; i < a.n_local; ++i)
    same += a.id[i] == b.id[i] && a.position[i] == b.position[i] && a.velocity[i] == b.velocity[i]
                ? 1U
                : 0U;
  CHECK(same == a.n_local);
  CHECK(touching_pairs(a, s.domain, s.periodic).across > 0);
}

TEST_CASE("a box periodic along every axis keeps its momentum through collisions across the "
          "faces") {
  // 150 frictional spheres with random velocities (up to 1 m/s), no gravity, in a 0.1 m cube
  // periodic along x, y and z: every pair force acts on both spheres (as two image entries when
  // the pair straddles a face), so the total momentum stays what it was to round-off, while
  // the spheres collide across the faces many times in 0.2 s.
  Interaction in;
  in.restitution = 0.8;
  in.friction = 0.4;
  const double r = 0.005;
  SimulationSetup s = make_setup({particle_material("ore", {5.0e6, 0.25, rho})}, in, 0.0, 0.2);
  s.skin = 0.0;
  s.domain = {{-0.05, -0.05, -0.05}, {0.05, 0.05, 0.05}};
  s.periodic = {true, true, true};
  s.packs.push_back({0,
                     {{r, 1.0}},
                     {{-0.05 + r, -0.05 + r, -0.05 + r}, {0.05 - r, 0.05 - r, 0.05 - r}},
                     150,
                     {1.0, 0.0, 0.0}}); // a speed for the time step's bound; replaced below
  Simulation sim(s);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  ParticleStore& p = sim.particles();
  Vec3 p0{};
  double scale = 0.0;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    p.velocity[i] = {u(rng), u(rng), u(rng)};
    p0 += p.mass[i] * p.velocity[i];
    scale += p.mass[i] * norm(p.velocity[i]);
  }
  sim.particles_changed();
  std::size_t steps_across = 0; // steps with a contact across a face (brute force)
  double max_drift = 0.0;
  while (sim.time() < 0.2) {
    sim.step();
    const ParticleStore& q = sim.particles();
    Vec3 momentum{};
    for (std::size_t i = 0; i < q.n_local; ++i)
      momentum += q.mass[i] * q.velocity[i];
    max_drift = std::max(max_drift, norm(momentum - p0));
    steps_across += touching_pairs(q, s.domain, s.periodic).across > 0 ? 1U : 0U;
  }
  INFO("momentum drift " << max_drift << " of sum m|v| " << scale
                         << "; steps with a contact across a face " << steps_across);
  CHECK(steps_across > 100);
  CHECK(sim.diagnostics().particles == 150);
  CHECK(sim.diagnostics().mass_out == 0.0);
  CHECK(max_drift < 1e-12 * scale);
}

TEST_CASE("a stream across a periodic slab places no sphere on an image across the face") {
  // 1.5 kg/s of R = 4 mm spheres for 60 ms (a volume fraction of 0.26 behind the rectangle) through
  // a rectangle spanning the whole periodic width (z in [-0.02, 0.02] m, five diameters) at 1 m/s,
  // no gravity: the spheres keep their insertion velocity and never touch, so any overlap, through
  // a face or not, would be one the placement made. Placement sees the images near the slab: none.
  // The mass is what the rate asks, to half a sphere (docs/dem/insertion-and-time-step.md), and
  // none leaves.
  Interaction in;
  SimulationSetup s = make_setup({particle_material("ore", {5.0e6, 0.25, rho})}, in, 0.0, 0.06);
  s.skin = 0.0;
  const double r = 0.004;
  s.domain = {{-0.1, -0.2, -0.02}, {0.1, 0.1, 0.02}};
  s.periodic = {false, false, true};
  StreamInsertion st;
  st.sizes = {{r, 1.0}};
  st.centre = {0.0, 0.05, 0.0};
  st.half_u = {0.04, 0.0, 0.0};
  st.half_v = {0.0, 0.0, 0.02};
  st.mass_flow_rate = 1.5;
  st.velocity = {0.0, -1.0, 0.0};
  s.streams = {st};
  Simulation sim(s);
  sim.run_until(0.06);
  const Diagnostics d = sim.diagnostics();
  const double m = sphere_mass(rho, r);
  CHECK(d.particles > 100);
  CHECK(std::abs(d.mass_inserted - 1.5 * 0.06) <= 0.5 * m + 1e-12);
  CHECK(d.mass_out == 0.0);
  const Touching t = touching_pairs(sim.particles(), s.domain, s.periodic);
  CHECK(t.pairs == 0);
  CHECK(d.pair_contacts == 0);

  // The inserter keeps centres R inside the rectangle, so its own spheres cannot meet across
  // the face; spheres that drifted to a face can. A row of 10 spheres at rest at z = 0.0195 m
  // inside the insertion slab (y = 0.062 m): each batch must avoid
  // their images at z = -0.0205 m too (centres go down to z = -0.016 m, 4.5 mm from an image):
  // with the scratch store blind to the images, 3 spheres of these batches overlapped one.
  Simulation crowded(s);
  for (int k = 0; k < 10; ++k)
    crowded.add_particle(0, r, {-0.036 + 0.008 * k, 0.062, 0.0195});
  // Every batch for 20 ms: a new sphere overlapping anything at the step it was placed is the
  // placement's fault (later contacts are the stream running into the row, and allowed).
  std::size_t checked = 0, overlapping = 0;
  std::size_t before = crowded.particles().n_local;
  while (crowded.time() < 0.02) {
    crowded.step();
    const ParticleStore& q = crowded.particles();
    if (q.n_local == before)
      continue;
    for (std::size_t i = before; i < q.n_local; ++i) {
      ++checked;
      for (std::size_t j = 0; j < q.n_local; ++j) {
        if (j == i)
          continue;
        Vec3 dx = q.position[i] - q.position[j];
        dx.z -= 0.04 * std::round(dx.z / 0.04);
        overlapping += norm(dx) < q.radius[i] + q.radius[j] ? 1U : 0U;
      }
    }
    before = q.n_local;
  }
  CHECK(checked > 30);
  CHECK(overlapping == 0);
}

TEST_CASE("a periodic axis narrower than two neighbour cut-offs is refused naming the key") {
  // Spheres of R = 10 mm, f_c = 1 and skin 0.2 mm: cut-off 2 R + skin = 20.2 mm, so the slab
  // must be at least 40.4 mm wide; 40 mm is refused, at set-up for inserted spheres and at the
  // first step for spheres the caller places.
  SimulationSetup s = frictional_setup(true);
  s.domain.lo.z = -0.02;
  s.domain.hi.z = 0.02;
  s.packs.push_back({0, {{R, 1.0}}, {{-0.5, -0.5, -0.01}, {0.5, 0.5, 0.01}}, 4, {1.0, 0.0, 0.0}});
  try {
    Simulation sim(s);
    FAIL("expected an InputError");
  } catch (const chute::InputError& e) {
    const std::string what = e.what();
    CHECK(what.find("dem.domain.periodic") != std::string::npos);
    CHECK(what.find("0.04 m wide along z") != std::string::npos);
    CHECK(what.find("at least 0.0404 m") != std::string::npos);
  }
  s.packs.clear();
  Simulation placed(s);
  placed.add_particle(0, R, {0.0, 0.0, 0.0});
  CHECK_THROWS_WITH_AS(placed.step(), doctest::Contains("dem.domain.periodic"), chute::InputError);
  s.domain.lo.z = -0.0203;
  s.domain.hi.z = 0.0203; // 40.6 mm: allowed
  Simulation wide(s);
  wide.add_particle(0, R, {0.0, 0.0, 0.0});
  CHECK_NOTHROW(wide.step());
}

} // namespace
