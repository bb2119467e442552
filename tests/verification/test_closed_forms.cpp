// Closed-form checks of the whole solver (docs/dem/solver.md, Verification): a sphere rolling and
// sliding on an incline made of a triangle mesh, slip-to-roll at 5/7, rolling resistance, energy
// conservation at e = 1 and μ = 0, liquid conservation with Easo bridges, and a cohesive sphere
// that sticks on a meshed liner below its critical angle and slides above it.

#include "verification_setup.h"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace {

using namespace chute::dem;
using namespace chute::dem::verification;

constexpr double pi = std::numbers::pi;
constexpr double g = 9.81;
const Elastic ore{1.0e7, 0.3, 2500.0};
constexpr double R = 0.005;

/// A sphere resting on a meshed plate; the incline is made by tilting gravity by θ about z, so
/// "down the slope" is +x.
Simulation sphere_on_plate(double theta, const Interaction& in, ContactModelSpec model = {},
                           double liner_E = 1.0e7) {
  SimulationSetup s =
      make_setup({particle_material("ore", ore), wall_material("liner", liner_E, 0.3)}, in, 2e-5);
  s.model = model;
  s.gravity = {g * std::sin(theta), -g * std::cos(theta), 0.0};
  s.meshes.emplace_back(meshed_plate(0.5, 10), 1U);
  Simulation sim(s);
  // Start over an inner vertex of the mesh, just touching.
  sim.add_particle(0, R, {0.0, R, 0.0});
  return sim;
}

/// Mean acceleration along x between t0 and t1.
double acceleration(Simulation& sim, double t0, double t1) {
  sim.run_until(t0);
  const double v0 = sim.particles().velocity[0].x;
  sim.run_until(t1);
  return (sim.particles().velocity[0].x - v0) / (t1 - t0);
}

} // namespace

TEST_CASE("incline of triangles: rolls without slip at a = 5/7 g sin θ when tan θ <= 3.5 μ") {
  Interaction in;
  in.restitution = 0.5;
  in.friction = 0.5;
  for (const double deg : {10.0, 25.0}) {
    CAPTURE(deg);
    const double th = deg * pi / 180.0;
    Simulation sim = sphere_on_plate(th, in);
    CHECK(acceleration(sim, 0.05, 0.25) ==
          doctest::Approx(5.0 / 7.0 * g * std::sin(th)).epsilon(5e-3));
    const auto& p = sim.particles();
    // No slip: the contact point is at rest, v = −ω_z R.
    CHECK(p.velocity[0].x == doctest::Approx(-p.angular_velocity[0].z * R).epsilon(2e-3));
    // One contact, the face contact, although the sphere crossed inner edges and vertices.
    CHECK(sim.diagnostics().wall_contacts == 1);
    CHECK(p.position[0].x > 0.02);
  }
}

TEST_CASE("wall loads: a sphere rolling down an incline presses m g cos θ, shears 2/7 m g sin θ") {
  // Rolling without slip: the friction force is (2/7) m g sin θ (I = 2/5 m R²), the normal force
  // m g cos θ; integrated over T they are the liner's impulses, whichever triangles carried them.
  Interaction in;
  in.restitution = 0.5;
  in.friction = 0.5;
  const double th = 15.0 * pi / 180.0;
  Simulation sim = sphere_on_plate(th, in);
  sim.run_until(0.05); // past the landing transient
  sim.track_wall_loads();
  sim.run_until(0.45); // 0.18 m down the slope: across a 0.1 m square of the mesh
  const Simulation::WallLoads loads = sim.wall_loads();
  REQUIRE(loads.normal_impulse.size() == 200); // 10 x 10 squares of two triangles
  CHECK(loads.duration == doctest::Approx(0.4).epsilon(1e-3));
  double normal = 0.0, shear = 0.0;
  std::size_t loaded = 0;
  for (std::size_t t = 0; t < loads.normal_impulse.size(); ++t) {
    normal += loads.normal_impulse[t];
    shear += loads.shear_impulse[t];
    loaded += loads.normal_impulse[t] > 0.0 ? 1U : 0U;
  }
  const double m = sphere_mass(ore.rho, R);
  CHECK(normal == doctest::Approx(m * g * std::cos(th) * loads.duration).epsilon(2e-3));
  CHECK(shear == doctest::Approx(2.0 / 7.0 * m * g * std::sin(th) * loads.duration).epsilon(1e-2));
  CHECK(loaded >= 2); // it rolled across triangles, and the loads followed it
  // Rolling without slip: the contact point does not slide, so Archard's sliding work (pressing
  // force x slip distance) stays near zero against m g cos θ x the distance rolled.
  double work = 0.0;
  for (const double w : loads.sliding_work)
    work += w;
  const double rolled = 0.5 * 5.0 / 7.0 * g * std::sin(th) * (0.45 * 0.45 - 0.05 * 0.05);
  CHECK(std::abs(work) < 1e-3 * m * g * std::cos(th) * rolled);
}

TEST_CASE("wall loads: a sphere sliding down an incline does Archard's sliding work "
          "m g cos θ ∫ v_slip dt") {
  // tan θ > 3.5 μ: it slides. The centre accelerates at g (sin θ − μ cos θ) and the spin at
  // (5/2) μ g cos θ / R, so the contact point's slip v_x + ω_z R grows at
  // a_s = g (sin θ − 3.5 μ cos θ) from s_0 at t_0; over T the sliding work is the normal force
  // times the slip distance, m g cos θ (s_0 T + a_s T² / 2) (here about 0.30 m of slip).
  Interaction in;
  in.restitution = 0.5;
  in.friction = 0.1;
  const double th = 30.0 * pi / 180.0;
  Simulation sim = sphere_on_plate(th, in);
  sim.run_until(0.05);
  const auto& p = sim.particles();
  // The slope runs down +x (the rolling case: v_x = -ω_z R): slip along the slope.
  const double s0 = p.velocity[0].x + p.angular_velocity[0].z * R;
  sim.track_wall_loads();
  sim.run_until(0.2);
  const Simulation::WallLoads loads = sim.wall_loads();
  REQUIRE(loads.sliding_work.size() == loads.normal_impulse.size());
  double work = 0.0;
  for (const double w : loads.sliding_work)
    work += w;
  const double T = loads.duration, m = sphere_mass(ore.rho, R);
  const double a_s = g * (std::sin(th) - 3.5 * 0.1 * std::cos(th));
  CHECK(s0 > 0.0);
  CHECK(work == doctest::Approx(m * g * std::cos(th) * (s0 * T + 0.5 * a_s * T * T)).epsilon(1e-2));
}

TEST_CASE("incline of triangles: slides at a = g (sin θ − μ cos θ) when tan θ > 3.5 μ") {
  Interaction in;
  in.restitution = 0.5;
  in.friction = 0.1;
  const double th = 30.0 * pi / 180.0;
  Simulation sim = sphere_on_plate(th, in);
  sim.run_until(0.05);
  const double w0 = sim.particles().angular_velocity[0].z;
  const double a = acceleration(sim, 0.05, 0.2);
  CHECK(a == doctest::Approx(g * (std::sin(th) - 0.1 * std::cos(th))).epsilon(5e-3));
  const double w_dot = (sim.particles().angular_velocity[0].z - w0) / 0.15;
  CHECK(std::abs(w_dot) == doctest::Approx(2.5 * 0.1 * g * std::cos(th) / R).epsilon(5e-3));
}

TEST_CASE("sphere launched sliding on a flat liner rolls after t = 2 v0 / (7 μ g) at 5/7 v0") {
  Interaction in;
  in.restitution = 0.5;
  in.friction = 0.3;
  Simulation sim = sphere_on_plate(0.0, in);
  sim.run_until(0.02); // settle onto the plate
  const double v0 = 0.5;
  sim.particles().velocity[0] = {v0, 0.0, 0.0};
  sim.particles().angular_velocity[0] = {};
  const double t_slip = 2.0 * v0 / (7.0 * 0.3 * g);
  sim.run_until(0.02 + 0.5 * t_slip);
  // Still slipping half-way: v = v0 − μ g t.
  CHECK(sim.particles().velocity[0].x ==
        doctest::Approx(v0 - 0.3 * g * 0.5 * t_slip).epsilon(5e-3));
  sim.run_until(0.02 + 1.5 * t_slip);
  CHECK(sim.particles().velocity[0].x == doctest::Approx(5.0 / 7.0 * v0).epsilon(5e-3));
  CHECK(-sim.particles().angular_velocity[0].z * R ==
        doctest::Approx(5.0 / 7.0 * v0).epsilon(5e-3));
}

TEST_CASE("rolling resistance: rolling on a flat decelerates at 5/7 μ_r g (CDT and EPSD2)") {
  for (const RollingModel rolling : {RollingModel::cdt, RollingModel::epsd2}) {
    Interaction in;
    in.restitution = 0.5;
    in.friction = 0.5;
    in.rolling_friction = 0.05;
    ContactModelSpec model;
    model.rolling = rolling;
    Simulation sim = sphere_on_plate(0.0, in, model);
    sim.run_until(0.02);
    const double v0 = 0.5;
    sim.particles().velocity[0] = {v0, 0.0, 0.0};
    sim.particles().angular_velocity[0] = {0.0, 0.0, -v0 / R};
    const double a = acceleration(sim, 0.05, 0.3);
    CHECK(a == doctest::Approx(-5.0 / 7.0 * 0.05 * g).epsilon(2e-2));
  }
}

TEST_CASE("energy is conserved with e = 1 and μ = 0 (bouncing spheres, walls, gravity)") {
  Interaction in;
  in.restitution = 1.0;
  in.friction = 0.0;
  SimulationSetup s =
      make_setup({particle_material("ore", ore), wall_material("liner", 1.0e7, 0.3)}, in, 1e-5);
  s.gravity = {0.0, -g, 0.0};
  s.planes.push_back(floor_plane(1));
  s.planes.push_back({"left", 1, {-0.05, 0, 0}, {1, 0, 0}});
  s.planes.push_back({"right", 1, {0.05, 0, 0}, {-1, 0, 0}});
  Simulation sim(s);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 8; ++k)
    sim.add_particle(0, R, {0.04 * u(rng), 0.02 + 0.012 * k, 0.0}, {0.3 * u(rng), 0.0, 0.0});
  const auto energy = [&] {
    const Diagnostics d = sim.diagnostics();
    return d.kinetic_energy + d.rotational_energy + d.potential_energy;
  };
  const double E0 = energy();
  double worst = 0.0;
  int contact_free = 0;
  int collisions = 0;
  for (int k = 0; k < 50000; ++k) {
    sim.step();
    const Diagnostics d = sim.diagnostics();
    collisions += (d.pair_contacts + d.wall_contacts) > 0 ? 1 : 0;
    if (d.pair_contacts == 0 && d.wall_contacts == 0) {
      ++contact_free;
      worst = std::max(worst, std::abs(energy() - E0) / E0);
    }
  }
  CHECK(collisions > 1000); // the spheres did collide, many times
  CHECK(contact_free > 1000);
  CHECK(worst < 1e-4);
}

TEST_CASE("Easo bridges: liquid is conserved to round-off while it moves between spheres") {
  Interaction in;
  in.restitution = 0.5;
  in.friction = 0.3;
  Material wet = particle_material("ore", ore);
  wet.liquid_content = 0.01;
  SimulationSetup s = make_setup({wet, wall_material("liner", 1.0e7, 0.3)}, in, 2e-5);
  s.model.cohesion = CohesionModel::easo;
  for (const PlaneWall& p : std::vector<PlaneWall>{{"x0", 1, {-0.04, 0, 0}, {1, 0, 0}},
                                                   {"x1", 1, {0.04, 0, 0}, {-1, 0, 0}},
                                                   {"y0", 1, {0, -0.04, 0}, {0, 1, 0}},
                                                   {"y1", 1, {0, 0.04, 0}, {0, -1, 0}},
                                                   {"z0", 1, {0, 0, -0.04}, {0, 0, 1}},
                                                   {"z1", 1, {0, 0, 0.04}, {0, 0, -1}}})
    s.planes.push_back(p);
  Simulation sim(s);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  // A 4 x 4 x 3 lattice (no initial overlaps) of two sizes, shaken by random velocities; unequal
  // spheres exchange liquid when their bridges rupture.
  for (int k = 0; k < 48; ++k) {
    const double r = k % 2 == 0 ? R : 0.6 * R;
    const int ix = k % 4, iy = (k / 4) % 4, iz = k / 16; // the lattice's cell
    const Vec3 x{-0.0225 + 0.015 * ix, -0.0225 + 0.015 * iy, -0.015 + 0.015 * iz};
    sim.add_particle(0, r, x, {0.5 * u(rng), 0.5 * u(rng), 0.5 * u(rng)});
  }
  const double V0 = sim.diagnostics().liquid_volume;
  sim.run_until(0.2);
  const double V1 = sim.diagnostics().liquid_volume;
  CHECK(std::abs(V1 - V0) / V0 < 1e-12);
  // Some liquid moved: not every particle still holds its initial content.
  double spread = 0.0;
  for (std::size_t i = 0; i < sim.particles().n_local; ++i)
    spread = std::max(spread, std::abs(sim.particles().liquid[i] - 0.01));
  CHECK(spread > 1e-6);
}

namespace {

/// Normal force on a cohesive sphere resting on a wall tilted by θ: Hertz balances the weight's
/// normal part plus the SJKR pull k π (R² − d²) at the equilibrium overlap
/// (docs/dem/contact-laws.md §3.4).
double resting_normal_force(double theta, double m, double E_star, double k) {
  const double c = m * g * std::cos(theta);
  double lo = 0.0;
  double hi = 0.5 * R;
  for (int it = 0; it < 200; ++it) {
    const double d = 0.5 * (lo + hi);
    const double f =
        4.0 / 3.0 * E_star * std::sqrt(R) * std::pow(d, 1.5) - c - k * pi * (2.0 * R * d - d * d);
    (f < 0.0 ? lo : hi) = d;
  }
  return 4.0 / 3.0 * E_star * std::sqrt(R) * std::pow(lo, 1.5);
}

} // namespace

TEST_CASE("a cohesive sphere sticks on a meshed liner below its critical angle, slides above") {
  // SJKR wall adhesion raises the normal force and with it the friction limit: the critical
  // angle solves m g sin θ_c = μ N(θ_c). Rolling resistance above μ keeps the sphere from
  // rolling, so it slides once friction gives way.
  const Elastic soft{5.0e6, 0.3, 2500.0};
  const double mu = 0.3;
  const double k = 2.0e4;
  Interaction in;
  in.restitution = 0.3;
  in.friction = mu;
  in.rolling_friction = 0.5;
  in.cohesion_energy_density = k;
  const double m = sphere_mass(soft.rho, R);
  const double E_star = effective_modulus(soft.E, soft.nu, soft.E, soft.nu);
  double lo = 0.0;
  double hi = 0.5 * pi;
  for (int it = 0; it < 100; ++it) {
    const double th = 0.5 * (lo + hi);
    (m * g * std::sin(th) < mu * resting_normal_force(th, m, E_star, k) ? lo : hi) = th;
  }
  const double critical = lo;
  // Dry, it would be atan(μ) = 16.7 deg; the adhesion roughly doubles it.
  CHECK(critical * 180.0 / pi > 30.0);
  ContactModelSpec model;
  model.cohesion = CohesionModel::sjkr;
  model.rolling = RollingModel::epsd2;
  for (const double offset_deg : {-4.0, 4.0}) {
    CAPTURE(offset_deg);
    SimulationSetup s = make_setup(
        {particle_material("ore", soft), wall_material("liner", soft.E, soft.nu)}, in, 2e-5);
    s.model = model;
    // Settle on the level liner first, then tilt: the contact is formed as on a real chute.
    s.gravity = {0.0, -g, 0.0};
    s.meshes.emplace_back(meshed_plate(0.5, 10), 1U);
    Simulation sim(s);
    sim.add_particle(0, R, {0.0, R, 0.0});
    sim.run_until(0.05);
    const double th = critical + offset_deg * pi / 180.0;
    // Tilting gravity is the same as tilting the liner; a new Simulation would lose the contact,
    // so the tilt is applied to this one through its particles' frame: rotate gravity in place.
    sim.set_gravity({g * std::sin(th), -g * std::cos(th), 0.0});
    const double x0 = sim.particles().position[0].x;
    sim.run_until(0.35);
    const double moved = sim.particles().position[0].x - x0;
    if (offset_deg < 0.0)
      CHECK(std::abs(moved) < 1e-4);
    else
      CHECK(moved > 0.01);
  }
}

TEST_CASE(
    "a moving mesh wall hits a resting sphere elastically: the sphere leaves at twice its speed") {
  // A plate translating at u towards a free sphere (e = 1, μ = 0, no gravity): in the wall's
  // frame the sphere arrives at −u and leaves at +u, so in the lab it leaves at 2u.
  Interaction in;
  in.restitution = 1.0;
  in.friction = 0.0;
  SimulationSetup s =
      make_setup({particle_material("ore", ore), wall_material("liner", 1.0e7, 0.3)}, in, 1e-5);
  const double u = 0.4;
  s.meshes.emplace_back(meshed_plate(0.1, 4), 1U, MeshMotion{{0.0, u, 0.0}, {}, {}});
  Simulation sim(s);
  sim.add_particle(0, R, {0.013, 0.02, -0.021});
  sim.run_until(0.2);
  CHECK(sim.particles().velocity[0].y == doctest::Approx(2.0 * u).epsilon(1e-3));
  CHECK(std::abs(sim.particles().velocity[0].x) < 1e-9);
  CHECK(std::abs(sim.particles().angular_velocity[0].z) < 1e-9);
}
