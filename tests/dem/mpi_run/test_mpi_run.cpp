// The DEM loop over MPI ranks (docs/dem/parallel.md §6): each case runs the same set-up serially
// (no communicator, on every rank) and domain-decomposed over all ranks, and compares the totals
// and every particle against the serial run and against closed-form values.

#define DOCTEST_CONFIG_IMPLEMENT
#include "tests/verification/verification_setup.h"

#include "core/errors.h"
#include "dem/parallel/communicator.h"
#include "dem/simulation.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>
#include <string>

namespace {

using namespace chute::dem;
std::unique_ptr<parallel::Communicator> world;
const parallel::Communicator& comm() {
  return *world;
}

constexpr double R = 0.005;
constexpr double rho = 2500.0;
const double sphere_mass = rho * (4.0 / 3.0) * std::numbers::pi * R * R * R;

SimulationSetup base_setup(double friction, double restitution) {
  SimulationSetup s;
  Material ore;
  ore.name = "ore";
  ore.youngs_modulus = 5.0e6;
  ore.poisson_ratio = 0.3;
  ore.density = rho;
  Material wall = ore;
  wall.name = "wall";
  wall.is_wall = true;
  wall.density = 0.0;
  s.properties.species = {ore, wall};
  Interaction in;
  in.restitution = restitution;
  in.friction = friction;
  s.properties.interactions.assign(4, in);
  s.model.normal = NormalModel::hertz;
  s.time_step = 1e-5;
  s.skin = 0.002;
  return s;
}

/// |a − b| <= tol · scale, componentwise.
void check_close(const Vec3& a, const Vec3& b, double tol, double scale) {
  CHECK(std::abs(a.x - b.x) <= tol * scale);
  CHECK(std::abs(a.y - b.y) <= tol * scale);
  CHECK(std::abs(a.z - b.z) <= tol * scale);
}

/// Every particle of the parallel run (gathered, by id) against the serial run (sorted by id).
void compare_particles(const Simulation& serial, const Simulation& par, double tol, double x_scale,
                       double v_scale) {
  const ParticleStore all = par.gather_particles();
  if (comm().rank() != 0)
    return;
  const ParticleStore ref = serial.gather_particles();
  REQUIRE(all.n_local == ref.n_local);
  std::vector<std::size_t> order(ref.n_local);
  for (std::size_t k = 0; k < order.size(); ++k)
    order[k] = k;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return ref.id[a] < ref.id[b]; });
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::size_t i = order[k];
    REQUIRE(all.id[k] == ref.id[i]);
    check_close(all.position[k], ref.position[i], tol, x_scale);
    check_close(all.velocity[k], ref.velocity[i], tol, v_scale);
    check_close(all.angular_velocity[k], ref.angular_velocity[i], tol, v_scale / R);
  }
}

/// Bitwise equality of every particle of two parallel runs (gathered by id on rank 0).
void require_identical(const Simulation& a, const Simulation& b) {
  const ParticleStore pa = a.gather_particles();
  const ParticleStore pb = b.gather_particles();
  if (comm().rank() != 0)
    return;
  REQUIRE(pa.n_local == pb.n_local);
  std::size_t differ = 0;
  const auto same = [](const Vec3& u, const Vec3& v) {
    return u.x == v.x && u.y == v.y && u.z == v.z;
  };
  for (std::size_t i = 0; i < pa.n_local; ++i)
    if (pa.id[i] != pb.id[i] || !same(pa.position[i], pb.position[i]) ||
        !same(pa.velocity[i], pb.velocity[i]) ||
        !same(pa.angular_velocity[i], pb.angular_velocity[i]))
      ++differ;
  CHECK(differ == 0);
}

/// Removes `file` once every rank is done with it (rank 0 removes it).
void remove_when_done(const std::filesystem::path& file) {
  comm().barrier();
  if (comm().rank() == 0)
    std::filesystem::remove(file);
}

/// "<a><n><b>", for per-rank-count file names.
std::string fmt_name(const std::string& a, int n, const std::string& b) {
  return a + std::to_string(n) + b;
}

/// Hertz + Mindlin + SJKR + EPSD2 spheres in a W x W box with walls below and around (and a lid
/// at `height` if `lid`), gravity along -z; the caller adds the insertion.
constexpr double box_width = 0.1;
SimulationSetup cohesive_box(double height, bool lid) {
  SimulationSetup s = base_setup(0.5, 0.3);
  for (auto& in : s.properties.interactions) {
    in.rolling_friction = 0.3;
    in.cohesion_energy_density = 5.0e4;
  }
  s.model.cohesion = CohesionModel::sjkr;
  s.model.rolling = RollingModel::epsd2;
  s.gravity = {0.0, 0.0, -9.81};
  const double W = box_width;
  s.domain = {{-0.01, -0.01, -0.01}, {W + 0.01, W + 0.01, height + 0.01}};
  const Vec3 lo{0, 0, 0}, hi{W, W, height};
  s.planes = {{"x0", 1, lo, {1, 0, 0}},
              {"x1", 1, hi, {-1, 0, 0}},
              {"y0", 1, lo, {0, 1, 0}},
              {"y1", 1, hi, {0, -1, 0}},
              {"z0", 1, lo, {0, 0, 1}}};
  if (lid)
    s.planes.push_back({"z1", 1, hi, {0, 0, -1}});
  return s;
}

Vec3 momentum(const Simulation& sim) {
  const ParticleStore& p = sim.particles();
  std::array<double, 3> m{};
  for (std::size_t i = 0; i < p.n_local; ++i) {
    m[0] += p.mass[i] * p.velocity[i].x;
    m[1] += p.mass[i] * p.velocity[i].y;
    m[2] += p.mass[i] * p.velocity[i].z;
  }
  if (sim.communicator() != nullptr)
    sim.communicator()->sum(std::span<double>(m));
  return {m[0], m[1], m[2]};
}

} // namespace

TEST_CASE("an oblique two-sphere collision across a rank boundary matches the serial run") {
  // Hertz + Mindlin, e = 0.5, μ = 0.5, no gravity: the spheres meet off-centre (impact parameter
  // 4 mm of 2R = 10 mm), so the tangential history matters. RCB cuts between them (x is the
  // longest edge of their bounding box), so the contact is owned-ghost on two ranks.
  SimulationSetup s = base_setup(0.5, 0.5);
  s.gravity = {0.0, 0.0, 0.0};
  s.domain = {{-0.1, -0.1, -0.1}, {0.1, 0.1, 0.1}};
  s.end_time = 0.008;
  const auto place = [](Simulation& sim) {
    sim.add_particle(0, R, {-0.008, 0.002, 0.0}, {1.0, 0.0, 0.0});
    sim.add_particle(0, R, {0.008, -0.002, 0.0}, {-0.5, 0.0, 0.0});
  };
  Simulation serial(s);
  place(serial);
  Simulation par(s, comm());
  place(par);
  par.step();
  if (comm().size() > 1) // one sphere per rank: the contact will cross a rank boundary
    CHECK(comm().max(static_cast<std::uint64_t>(par.particles().n_local)) == 1U);
  serial.run_until(s.end_time);
  par.run_until(s.end_time);

  const Diagnostics ds = serial.diagnostics();
  const Diagnostics dp = par.diagnostics();
  CHECK(dp.particles == 2U);
  CHECK(dp.mass_in_domain == doctest::Approx(2.0 * sphere_mass).epsilon(1e-14));
  // They have collided and separated: kinetic energy was lost (e = 0.5), momentum was not.
  const double ke0 = 0.5 * sphere_mass * (1.0 + 0.25);
  CHECK(ds.kinetic_energy < 0.9 * ke0);
  CHECK(dp.pair_contacts == 0U);
  const Vec3 p = momentum(par);
  const double p0 = sphere_mass * 0.5;
  check_close(p, {p0, 0.0, 0.0}, 1e-12, p0);
  CHECK(std::abs(dp.kinetic_energy - ds.kinetic_energy) <= 1e-9 * ds.kinetic_energy);
  CHECK(std::abs(dp.rotational_energy - ds.rotational_energy) <= 1e-9 * ds.rotational_energy);
  CHECK(ds.rotational_energy > 1e-3 * ke0); // friction spun them up
  compare_particles(serial, par, 1e-9, 0.01, 1.0);
}

TEST_CASE("spheres sliding across rank boundaries decelerate at mu g and roll at 5/7 v0") {
  // Six spheres in a row on a floor, v0 = 1 m/s along the row, no spin, μ = 0.5: they slide at
  // a = μ g until t* = 2 v0 / (7 μ g) = 58 ms, then roll at 5/7 v0 (Coulomb friction on a
  // uniform sphere). The row moves 7 cm, more than the 3 cm spacing, so every sphere crosses the
  // cuts with its wall-contact (Mindlin) history.
  SimulationSetup s = base_setup(0.5, 0.5);
  const double g = 9.81, mu = 0.5, v0 = 1.0;
  s.gravity = {0.0, 0.0, -g};
  s.domain = {{-0.05, -0.05, -0.01}, {0.4, 0.05, 0.1}};
  s.planes = {{"floor", 1, {0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}}};
  s.end_time = 0.1;
  const auto place = [&](Simulation& sim) {
    for (int k = 0; k < 6; ++k)
      sim.add_particle(0, R, {0.03 * k, 0.0, R}, {v0, 0.0, 0.0});
  };
  Simulation serial(s);
  place(serial);
  Simulation par(s, comm());
  place(par);

  const double t1 = 0.03; // sliding
  serial.run_until(t1);
  par.run_until(t1);
  const Vec3 p1 = momentum(par);
  const double M = 6.0 * sphere_mass;
  CHECK(p1.x / M == doctest::Approx(v0 - mu * g * t1).epsilon(5e-3));
  check_close(p1, momentum(serial), 1e-9, M * v0);
  compare_particles(serial, par, 1e-9, 0.1, v0);

  serial.run_until(s.end_time); // rolling
  par.run_until(s.end_time);
  const Vec3 p2 = momentum(par);
  CHECK(p2.x / M == doctest::Approx(5.0 / 7.0 * v0).epsilon(1e-2));
  check_close(p2, momentum(serial), 1e-9, M * v0);
  compare_particles(serial, par, 1e-9, 0.1, v0);
  const Diagnostics dp = par.diagnostics();
  CHECK(dp.wall_contacts == 6U);
  if (comm().size() > 1)
    CHECK(dp.rebalances > 1U); // spheres crossed cuts: the load moved and was re-cut
}

TEST_CASE("spheres sliding on a meshed liner across rank boundaries match the serial run") {
  // As above on a plate of 200 triangles (y = 0, gravity -y): every rank searches only the
  // triangles near its brick, and the wall history (Mindlin) crosses the cuts with the spheres.
  SimulationSetup s = base_setup(0.5, 0.5);
  const double g = 9.81, v0 = 1.0;
  s.gravity = {0.0, -g, 0.0};
  s.domain = {{-0.5, -0.05, -0.5}, {0.5, 0.1, 0.5}};
  s.meshes.emplace_back(chute::dem::verification::meshed_plate(0.5, 10), 1U);
  s.end_time = 0.1;
  const auto place = [&](Simulation& sim) {
    for (int k = 0; k < 6; ++k)
      sim.add_particle(0, R, {-0.2 + 0.03 * k, R, 0.0}, {v0, 0.0, 0.0});
  };
  Simulation serial(s);
  place(serial);
  Simulation par(s, comm());
  place(par);
  serial.run_until(s.end_time);
  par.run_until(s.end_time);
  const Vec3 p = momentum(par);
  const double M = 6.0 * sphere_mass;
  CHECK(p.x / M == doctest::Approx(5.0 / 7.0 * v0).epsilon(1e-2)); // rolling by then
  check_close(p, momentum(serial), 1e-9, M * v0);
  compare_particles(serial, par, 1e-9, 0.1, v0);
  const Diagnostics d = par.diagnostics();
  CHECK(d.wall_contacts == 6U);
  // Each rank holds only its part of the plate (docs/dem/parallel.md §5).
  CHECK(d.wall_triangles == 200U);
  if (comm().size() > 1)
    CHECK(d.max_wall_triangles < 200U);
  else
    CHECK(d.max_wall_triangles == 200U);
}

TEST_CASE("a moving meshed plate is whole on every rank, and restarts carry its motion") {
  // Spheres at rest on a plate that translates at V (a rigid mesh motion, as a belt): friction
  // spins them up until they roll, at 2/7 V (angular momentum about the contact point is
  // conserved). The plate is a moving part, so every rank holds all of it; a checkpoint taken
  // while the spheres still slip restarts with the plate where it was.
  SimulationSetup s = base_setup(0.5, 0.5);
  const double g = 9.81, V = 0.3;
  s.gravity = {0.0, -g, 0.0};
  s.domain = {{-0.5, -0.05, -0.5}, {0.5, 0.1, 0.5}};
  s.meshes.emplace_back(chute::dem::verification::meshed_plate(0.4, 10), 1U,
                        MeshMotion{{V, 0.0, 0.0}, {}, {}});
  const double t1 = 0.008, t2 = 0.04; // slip ends at V / (3.5 mu g) = 0.0175 s
  s.end_time = t2;
  const auto place = [&](Simulation& sim) {
    for (int k = 0; k < 6; ++k)
      sim.add_particle(0, R, {-0.3 + 0.1 * k, R, 0.05 * k - 0.1}, {});
  };
  const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                     fmt_name("chute_mpi_moving_np", comm().size(), ".bin");
  Simulation serial(s);
  place(serial);
  Simulation par(s, comm());
  place(par);
  par.run_until(t1);
  par.write_checkpoint(file);
  serial.run_until(t2);
  par.run_until(t2);
  const double M = 6.0 * sphere_mass;
  CHECK(momentum(par).x / M == doctest::Approx(2.0 / 7.0 * V).epsilon(1e-2));
  compare_particles(serial, par, 1e-9, 0.1, V);
  const Diagnostics d = par.diagnostics();
  CHECK(d.wall_contacts == 6U);
  CHECK(d.max_wall_triangles == 200U); // a moving part is never split

  Simulation again = Simulation::restart(s, comm(), file);
  again.run_until(t2);
  require_identical(par, again);
  Simulation alone = Simulation::restart(s, file);
  alone.run_until(t2);
  compare_particles(alone, par, 1e-9, 0.1, V);
  remove_when_done(file);
}

TEST_CASE("a periodic case runs on one rank and is refused on more, naming the key") {
  // docs/dem/periodic.md: the halo does not image across a periodic face. One rank runs the
  // serial step (no communicator), more ranks are an input error on every rank.
  SimulationSetup s = base_setup(0.5, 0.5);
  s.domain = {{-0.1, -0.1, -0.1}, {0.1, 0.1, 0.1}};
  s.periodic = {false, false, true};
  s.end_time = 0.01;
  if (comm().size() == 1) {
    Simulation one(s, comm());
    CHECK(one.communicator() == nullptr);
    return;
  }
  CHECK_THROWS_WITH_AS(Simulation(s, comm()), doctest::Contains("dem.domain.periodic"),
                       chute::InputError);
}

TEST_CASE("a stream inserts the same spheres whatever the rank count") {
  // 0.5 kg/s of R = 4 mm spheres for 20 ms into an empty box: placement must see every rank's
  // spheres near the slab, so ids, positions and the inserted mass equal the serial run's.
  SimulationSetup s = base_setup(0.5, 0.5);
  s.time_step = 0.0;
  s.domain = {{-0.1, -0.1, -0.1}, {0.1, 0.1, 0.1}};
  StreamInsertion st;
  st.species = 0;
  st.sizes = {{0.004, 1.0}};
  st.centre = {0.0, 0.05, 0.0};
  st.half_u = {0.02, 0.0, 0.0};
  st.half_v = {0.0, 0.0, 0.02};
  st.mass_flow_rate = 0.5;
  st.velocity = {0.0, -1.0, 0.0};
  st.end_time = 0.02; // all of it in by the end, whatever the batches
  s.streams = {st};
  s.end_time = 0.02;
  Simulation serial(s);
  Simulation par(s, comm());
  serial.run_until(s.end_time);
  par.run_until(s.end_time);
  const Diagnostics ds = serial.diagnostics();
  const Diagnostics dp = par.diagnostics();
  const double m4 = rho * (4.0 / 3.0) * std::numbers::pi * 0.004 * 0.004 * 0.004;
  CHECK(std::abs(ds.mass_inserted - 0.5 * s.end_time) <= 0.5 * m4); // |M - inserted| <= m/2
  CHECK(dp.particles == ds.particles);
  CHECK(dp.mass_inserted == ds.mass_inserted);
  CHECK(std::abs(dp.kinetic_energy - ds.kinetic_energy) <= 1e-9 * ds.kinetic_energy);
  compare_particles(serial, par, 1e-9, 0.1, 1.0);
}

TEST_CASE(
    "spheres leaving the domain count as mass out at the next list build, on any rank count") {
  // Ten free spheres, 30 mm apart, cross the domain's +x face at 3 m/s: each one leaves the run at
  // the first list build after its exit (the skin/2 = 1 mm trigger, every 34 steps), held until
  // then no further out than the travel since the last build, and the mass in and out always adds
  // up to what was inserted.
  SimulationSetup s = base_setup(0.5, 0.3);
  s.domain = {{-0.2, -0.05, -0.05}, {0.1, 0.05, 0.05}};
  s.end_time = 0.1;
  for (const bool parallel : {false, true}) {
    CAPTURE(parallel);
    Simulation sim = parallel ? Simulation(s, comm()) : Simulation(s);
    for (int k = 0; k < 10; ++k)
      sim.add_particle(0, R, {0.085 - 0.03 * k, 0.0, 0.0}, {3.0, 0.0, 0.0});
    const double total = 10.0 * sphere_mass;
    std::uint64_t builds = 0;
    double out = 0.0;
    std::size_t removals = 0;
    bool removed_between_builds = false;
    double farthest = -1.0;
    while (sim.time() < s.end_time) {
      sim.step();
      const Diagnostics d = sim.diagnostics();
      CHECK(d.mass_in_domain + d.mass_out == doctest::Approx(total).epsilon(1e-12));
      if (d.mass_out != out) {
        ++removals;
        removed_between_builds = removed_between_builds || d.list_builds == builds;
      }
      out = d.mass_out;
      builds = d.list_builds;
      const ParticleStore& p = sim.particles();
      for (std::size_t i = 0; i < p.n_local; ++i)
        farthest = std::max(farthest, p.position[i].x - s.domain.hi.x);
    }
    CHECK(sim.diagnostics().particles == 0U);
    CHECK(sim.diagnostics().mass_out == doctest::Approx(total).epsilon(1e-12));
    CHECK_FALSE(removed_between_builds);
    CHECK(removals == 10U); // one build each: they exit 1000 steps apart
    if (parallel)
      farthest = comm().max(farthest);              // the rank holding the +x face saw it
    CHECK(farthest > 0.0);                          // held outside for a while ...
    CHECK(farthest <= 0.5 * s.skin + 3e-5 + 1e-12); // ... by at most skin/2 and one step
  }
}

TEST_CASE("a cohesive settle of 500 spheres agrees with the serial run") {
  // Hertz + Mindlin + SJKR + EPSD2, a loose pack of 500 spheres dropped in a box for 50 ms.
  // Chaotic: totals agree within a few percent; count and mass exactly (no sphere leaves).
  SimulationSetup s = cohesive_box(0.16, true);
  PackInsertion pack;
  pack.species = 0;
  pack.sizes = {{R, 1.0}};
  pack.region = {{0, 0, 0}, {box_width, box_width, 0.15}};
  pack.count = 500;
  s.packs = {pack};
  s.end_time = 0.05;
  Simulation serial(s);
  Simulation par(s, comm());
  serial.run_until(s.end_time);
  par.run_until(s.end_time);
  const Diagnostics ds = serial.diagnostics();
  const Diagnostics dp = par.diagnostics();
  CHECK(dp.particles == 500U);
  CHECK(ds.particles == 500U);
  CHECK(dp.mass_in_domain == doctest::Approx(500.0 * sphere_mass).epsilon(1e-12));
  CHECK(dp.mass_in_domain == doctest::Approx(ds.mass_in_domain).epsilon(1e-12));
  CHECK(dp.mass_out == 0.0);
  CHECK(dp.kinetic_energy == doctest::Approx(ds.kinetic_energy).epsilon(0.03));
  CHECK(dp.potential_energy == doctest::Approx(ds.potential_energy).epsilon(1e-3));
  // Most of the pack is still falling freely: E_kin is of order M (g t)^2 / 2.
  const double free_fall = 0.5 * 500.0 * sphere_mass * std::pow(9.81 * s.end_time, 2);
  CHECK(dp.kinetic_energy > 0.3 * free_fall);
  CHECK(dp.kinetic_energy < 1.01 * free_fall);
  CHECK(static_cast<double>(dp.pair_contacts) ==
        doctest::Approx(static_cast<double>(ds.pair_contacts)).epsilon(0.1));
  CHECK(dp.load_imbalance < 1.3);
}

TEST_CASE("checkpoints restart on the same rank count bit for bit and on another count alike") {
  // A cohesive pack settling in a box while a stream pours onto it (docs/dem/checkpoint.md).
  SimulationSetup s = cohesive_box(0.16, false);
  s.time_step = 0.0;
  const double W = box_width;
  s.packs = {{0, {{R, 1.0}}, {{0, 0, 0}, {W, W, 0.06}}, 300, {}}};
  StreamInsertion st;
  st.species = 0;
  st.sizes = {{0.004, 1.0}};
  st.centre = {0.05, 0.05, 0.14};
  st.half_u = {0.02, 0.0, 0.0};
  st.half_v = {0.0, 0.02, 0.0};
  st.mass_flow_rate = 0.5;
  st.velocity = {0.0, 0.0, -1.0};
  s.streams = {st};
  const double t1 = 0.06, t2 = 0.075;
  s.end_time = t2;
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  const std::filesystem::path file = dir / fmt_name("chute_mpi_ckpt_np", comm().size(), ".bin");

  Simulation par(s, comm());
  par.run_until(t1);
  REQUIRE(par.diagnostics().pair_contacts > 100);
  par.write_checkpoint(file);
  par.run_until(t2);
  const Diagnostics d = par.diagnostics();

  SUBCASE("same rank count: bit for bit") {
    Simulation again = Simulation::restart(s, comm(), file);
    again.run_until(t2);
    CHECK(again.steps() == par.steps());
    require_identical(par, again);
  }
  SUBCASE("serial restart of an N-rank checkpoint: the same run to round-off") {
    Simulation serial = Simulation::restart(s, file);
    serial.run_until(t2);
    const Diagnostics ds = serial.diagnostics();
    CHECK(ds.particles == d.particles);
    CHECK(ds.mass_inserted == d.mass_inserted);
    CHECK(ds.mass_in_domain == doctest::Approx(d.mass_in_domain).epsilon(1e-12));
    CHECK(ds.kinetic_energy == doctest::Approx(d.kinetic_energy).epsilon(1e-6));
    compare_particles(serial, par, 1e-7, 0.1, 1.0);
  }
  SUBCASE("N-rank restart of a serial checkpoint") {
    const std::filesystem::path mine = dir / fmt_name("chute_serial_ckpt_np", comm().size(),
                                                      fmt_name("_rank", comm().rank(), ".bin"));
    Simulation serial(s);
    serial.run_until(t1);
    serial.write_checkpoint(mine);
    const std::size_t at_t1 = serial.particles().n_local;
    serial.run_until(t2);
    comm().barrier();
    // Every rank's serial run wrote the same state; restart from rank 0's file.
    const std::filesystem::path first =
        dir / fmt_name("chute_serial_ckpt_np", comm().size(), "_rank0.bin");
    Simulation spread = Simulation::restart(s, comm(), first);
    CHECK(spread.particle_count() == at_t1);
    spread.run_until(t2);
    const Diagnostics dp = spread.diagnostics();
    const Diagnostics ds = serial.diagnostics();
    CHECK(dp.particles == ds.particles);
    CHECK(dp.mass_inserted == ds.mass_inserted);
    CHECK(dp.kinetic_energy == doctest::Approx(ds.kinetic_energy).epsilon(1e-6));
    compare_particles(serial, spread, 1e-7, 0.1, 1.0);
    comm().barrier();
    std::filesystem::remove(mine);
  }
  remove_when_done(file);
}

TEST_CASE("a restart is bit for bit wherever the checkpoint falls between re-cuts") {
  // A restart has no contact lists yet to weigh the ranks' work by, so its first build must keep
  // the bricks as the uninterrupted run does. Checkpoints spread over a settle that re-cuts often
  // (docs/dem/parallel.md §6) land both where a re-cut is due and where it is not (without that
  // rule, 0.056 s and 0.08 s diverge at 2 ranks, 0.05 s and 0.066 s at 4).
  SimulationSetup s = cohesive_box(0.16, false);
  s.time_step = 0.0;
  s.packs = {{0, {{R, 1.0}}, {{0, 0, 0}, {box_width, box_width, 0.1}}, 400, {}}};
  const double t_end = 0.09;
  s.end_time = t_end;
  const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                     fmt_name("chute_mpi_recut_np", comm().size(), ".bin");
  std::uint64_t rebalances = 0;
  for (const double t_checkpoint : {0.05, 0.056, 0.066, 0.08}) {
    CAPTURE(t_checkpoint);
    Simulation par(s, comm());
    par.run_until(t_checkpoint);
    par.write_checkpoint(file);
    par.run_until(t_end);
    rebalances = par.diagnostics().rebalances;
    Simulation again = Simulation::restart(s, comm(), file);
    again.run_until(t_end);
    CHECK(again.steps() == par.steps());
    require_identical(par, again);
  }
  // Re-cuts after the first decomposition happened, or the case tests nothing at P > 1.
  if (comm().size() > 1)
    CHECK(rebalances > 2);
  remove_when_done(file);
}

TEST_CASE("a long settle agrees with the serial run as a bed: height, coordination, rest") {
  // 500 cohesive spheres settle into a bed over 0.6 s (about 5000 steps at the Rayleigh step).
  // Over long runs trajectories may diverge from round-off on, so the runs are compared as a bed,
  // not sphere by sphere: mean height, coordination number and rest, as a user reads a run.
  SimulationSetup s = cohesive_box(0.2, false);
  s.time_step = 0.0;
  s.packs = {{0, {{R, 1.0}}, {{0, 0, 0}, {box_width, box_width, 0.15}}, 500, {}}};
  s.end_time = 0.6;
  Simulation serial(s);
  Simulation par(s, comm());
  serial.run_until(s.end_time);
  par.run_until(s.end_time);
  const Diagnostics ds = serial.diagnostics();
  const Diagnostics dp = par.diagnostics();
  const double M = 500.0 * sphere_mass;
  const double g = 9.81;
  // At rest: the kinetic energy is a tiny fraction of the potential energy of the bed.
  CHECK(ds.kinetic_energy < 1e-3 * ds.potential_energy);
  CHECK(dp.kinetic_energy < 1e-3 * dp.potential_energy);
  // The bed's mean height (E_p = M g z_mean) within 1 %: a 1 % packing difference.
  const double z_serial = ds.potential_energy / (M * g);
  const double z_par = dp.potential_energy / (M * g);
  CHECK(z_serial > 2.0 * R);
  CHECK(z_serial < 0.06);
  CHECK(z_par == doctest::Approx(z_serial).epsilon(0.01));
  // Mean coordination number 2 C / N within 5 %.
  const double Z_serial = 2.0 * static_cast<double>(ds.pair_contacts) / 500.0;
  const double Z_par = 2.0 * static_cast<double>(dp.pair_contacts) / 500.0;
  CHECK(Z_serial > 3.0);
  CHECK(Z_par == doctest::Approx(Z_serial).epsilon(0.05));
}

int main(int argc, char** argv) {
  parallel::MpiEnvironment mpi(argc, argv);
  world = std::make_unique<parallel::Communicator>(parallel::Communicator::world());
  doctest::Context context(argc, argv);
  if (world->rank() != 0) {
    context.setOption("minimal", true);
    context.setOption("no-colors", true);
  }
  const int result = context.run();
  const bool failed = world->any(result != 0);
  world.reset();
  return failed ? 1 : 0;
}
