// Checkpoint and restart (docs/dem/checkpoint.md): a run restarted from a checkpoint continues
// bit for bit as the run that wrote it, for every kind of state a chute run carries (packs and a
// stream still inserting, pair and wall contact history, rolling resistance, liquid bridges and
// surface liquid, a moving wall); a damaged or foreign checkpoint is an input error.

#include "tests/verification/verification_setup.h"

#include "core/errors.h"
#include "dem/io/checkpoint_file.h"
#include "dem/run.h"
#include "dem/simulation.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <unistd.h>

namespace {

using namespace chute::dem;
namespace fs = std::filesystem;

std::string read_all(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

fs::path scratch(const std::string& name) {
  // One folder per process (a Release and a sanitizer run may overlap), removed at exit.
  struct Folder {
    fs::path dir =
        fs::temp_directory_path() / ("chute_test_checkpoint_" + std::to_string(::getpid()));
    Folder() { fs::create_directories(dir); }
    Folder(const Folder&) = delete;
    Folder& operator=(const Folder&) = delete;
    ~Folder() {
      std::error_code ignored;
      fs::remove_all(dir, ignored);
    }
  };
  static const Folder folder;
  return folder.dir / name;
}

/// Wet cohesive ore: a pack settling on a slowly tilting meshed plate while a stream pours in.
SimulationSetup wet_setup(CohesionModel cohesion) {
  using namespace chute::dem::verification;
  Material ore = particle_material("ore", {5.0e6, 0.25, 3000.0});
  ore.contact_angle = 0.5;
  ore.liquid_content = 0.05;
  Material steel = wall_material("steel", 2.0e8, 0.3);
  steel.contact_angle = 1.0;
  Interaction in;
  in.restitution = 0.3;
  in.friction = 0.5;
  in.rolling_friction = 0.2;
  in.cohesion_energy_density = 3.0e4;
  SimulationSetup s = make_setup({ore, steel}, in, 0.0, 0.1);
  s.gravity = {0.0, -9.81, 0.0};
  s.domain = {{-0.2, -0.1, -0.2}, {0.2, 0.4, 0.2}};
  s.time_step = 0.0; // from the Rayleigh time
  s.skin = 0.0;
  s.model = {NormalModel::hertz, cohesion, RollingModel::epsd2};
  s.packs.push_back({0, {{0.005, 1.0}}, {{-0.08, 0.01, -0.08}, {0.08, 0.08, 0.08}}, 150, {}});
  StreamInsertion st;
  st.species = 0;
  st.sizes = {{0.004, 0.5}, {0.006, 0.5}};
  st.centre = {0.0, 0.3, 0.0};
  st.half_u = {0.03, 0.0, 0.0};
  st.half_v = {0.0, 0.0, 0.03};
  st.mass_flow_rate = 1.0;
  st.velocity = {0.3, -1.0, 0.0};
  s.streams.push_back(st);
  // The plate tilts about z through its centre at 0.5 rad/s.
  s.meshes.emplace_back(meshed_plate(0.15, 6), 1,
                        MeshMotion{{0.0, 0.0, 0.0}, {0.0, 0.0, 0.5}, {0.0, 0.0, 0.0}});
  return s;
}

void require_identical(const Simulation& a, const Simulation& b) {
  REQUIRE(a.steps() == b.steps());
  REQUIRE(a.time() == b.time());
  const ParticleStore& p = a.particles();
  const ParticleStore& q = b.particles();
  REQUIRE(p.n_local == q.n_local);
  std::size_t differ = 0;
  const auto same = [](const Vec3& u, const Vec3& v) {
    return u.x == v.x && u.y == v.y && u.z == v.z;
  };
  for (std::size_t i = 0; i < p.n_local; ++i)
    if (p.id[i] != q.id[i] || !same(p.position[i], q.position[i]) ||
        !same(p.velocity[i], q.velocity[i]) ||
        !same(p.angular_velocity[i], q.angular_velocity[i]) || !same(p.force[i], q.force[i]) ||
        p.liquid[i] != q.liquid[i])
      ++differ;
  CHECK(differ == 0);
  const Diagnostics da = a.diagnostics(), db = b.diagnostics();
  CHECK(da.mass_inserted == db.mass_inserted);
  CHECK(da.mass_out == db.mass_out);
  CHECK(da.kinetic_energy == db.kinetic_energy);
  CHECK(da.liquid_volume == db.liquid_volume);
  CHECK(da.pair_contacts == db.pair_contacts);
  CHECK(da.wall_contacts == db.wall_contacts);
}

void check_restart_is_exact(CohesionModel cohesion, const std::string& name) {
  const fs::path file = scratch(name + ".bin");
  Simulation run(wet_setup(cohesion));
  run.run_until(0.15);
  // The checkpoint must carry real contact history, or the test proves little.
  const Diagnostics at = run.diagnostics();
  REQUIRE(at.pair_contacts > 20);
  REQUIRE(at.wall_contacts > 5);
  REQUIRE(at.liquid_volume > 0.0);
  const std::vector<double> caller{1.5, -2.0, 3.25};
  run.write_checkpoint(file, caller);
  run.run_until(0.25);

  std::vector<double> back;
  Simulation again = Simulation::restart(wet_setup(cohesion), file, &back);
  CHECK(back == caller);
  CHECK(again.time() == doctest::Approx(0.15).epsilon(0.01));
  again.run_until(0.25);
  require_identical(run, again);
  // The stream kept inserting after the restart (its queue and the random stream carried on).
  CHECK(again.diagnostics().mass_inserted > at.mass_inserted);
}

} // namespace

TEST_CASE("a restart continues bit for bit: SJKR, Mindlin history, EPSD2, a tilting plate") {
  check_restart_is_exact(CohesionModel::sjkr, "sjkr");
}

TEST_CASE("a restart continues bit for bit: SJKR + Easo liquid bridges and surface liquid") {
  check_restart_is_exact(CohesionModel::sjkr_easo, "easo");
}

TEST_CASE("run_with_output resumes its series and snapshots where the checkpoint left them") {
  SimulationSetup s = wet_setup(CohesionModel::sjkr);
  s.end_time = 0.06;
  s.output.series_interval = 0.01;
  s.output.vtk_interval = 0.02;
  s.output.checkpoint_interval = 0.03;
  const fs::path whole = scratch("whole"), split = scratch("split");
  fs::remove_all(whole);
  fs::remove_all(split);
  {
    Simulation sim(s);
    run_with_output(sim, whole, nullptr);
  }
  SimulationSetup first = s;
  first.end_time = 0.03;
  {
    Simulation sim(first);
    run_with_output(sim, split, nullptr);
  }
  std::vector<double> cadence;
  Simulation resumed = Simulation::restart(s, checkpoint_file(split), &cadence);
  run_with_output(resumed, split, nullptr, {}, cadence);
  const auto text = read_all;
  const std::string series = text(whole / "series.csv");
  CHECK(std::count(series.begin(), series.end(), '\n') == 8); // header + t = 0, 0.01, ..., 0.06
  CHECK(text(split / "series.csv") == series);
  CHECK(text(split / "particles.pvd") == text(whole / "particles.pvd"));
  CHECK(fs::exists(split / "particles" / "particles_00003.vtu"));
  // Both end checkpoints hold the same state, byte for byte.
  CHECK(text(checkpoint_file(split)) == text(checkpoint_file(whole)));
}

TEST_CASE("damaged, foreign and missing checkpoints are input errors naming --restart") {
  const fs::path good = scratch("good.bin");
  {
    Simulation sim(wet_setup(CohesionModel::sjkr));
    sim.run_until(0.01);
    sim.write_checkpoint(good);
  }
  const auto expect_error = [](const fs::path& file, const SimulationSetup& setup,
                               const std::string& words) {
    try {
      (void)Simulation::restart(setup, file);
      FAIL("no error for " << file);
    } catch (const chute::InputError& e) {
      CHECK(e.key() == "--restart");
      CHECK_MESSAGE(std::string(e.what()).find(words) != std::string::npos, e.what());
    }
  };
  const SimulationSetup setup = wet_setup(CohesionModel::sjkr);
  expect_error(scratch("nowhere.bin"), setup, "does not exist");

  const std::string bytes = read_all(good);
  const auto write = [](const fs::path& f, const std::string& b) {
    std::ofstream(f, std::ios::binary) << b;
    return f;
  };
  expect_error(write(scratch("truncated.bin"), bytes.substr(0, bytes.size() / 2)), setup,
               "truncated");
  std::string flipped = bytes;
  flipped[flipped.size() - 7] = static_cast<char>(flipped[flipped.size() - 7] ^ 0x10);
  expect_error(write(scratch("flipped.bin"), flipped), setup, "checksum");
  expect_error(write(scratch("text.bin"), "solid plate\nendsolid\n" + bytes), setup,
               "not a chute DEM checkpoint");

  SimulationSetup renamed = setup;
  renamed.properties.species[0].name = "other_ore";
  expect_error(good, renamed, "species");
  SimulationSetup stiffer = setup;
  stiffer.properties.species[0].youngs_modulus *= 4.0; // a shorter Rayleigh time step
  expect_error(good, stiffer, "time step");
  SimulationSetup dry = setup;
  dry.model.cohesion = CohesionModel::none;
  expect_error(good, dry, "contact law");
}

TEST_CASE("the checkpoint frame's checksum is FNV-1a 64") {
  // Published FNV-1a 64 test vectors (Fowler, Noll and Vo): "" and "a".
  CHECK(fnv1a64({}) == 0xcbf29ce484222325ULL);
  const std::byte a[] = {std::byte{'a'}};
  CHECK(fnv1a64(a) == 0xaf63dc4c8601ec8cULL);
}
