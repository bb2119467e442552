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
#include <array>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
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
  // Same counts, another geometry or insertion (issue 17 item 7): the plate moved 1 mm, the stream
  // moved 1 mm or inserts at another rate.
  SimulationSetup moved_plate = setup;
  for (auto& v : moved_plate.meshes[0].mesh.vertices)
    v[1] += 1e-3;
  expect_error(good, moved_plate, "walls that moved");
  SimulationSetup moved_stream = setup;
  moved_stream.streams[0].centre.x += 1e-3;
  expect_error(good, moved_stream, "another insertion");
  SimulationSetup faster_stream = setup;
  faster_stream.streams[0].mass_flow_rate *= 1.01;
  expect_error(good, faster_stream, "another insertion");
}

TEST_CASE("a restart that takes no step rewrites its checkpoint whole, history included") {
  // Issue 17 item 8: `--restart` with the end time of the checkpoint took no step and rewrote
  // checkpoint.bin without the contact history (the restored records wait in the lists' import
  // queues until the first build), so an extension from it diverged.
  SimulationSetup s = wet_setup(CohesionModel::sjkr);
  s.end_time = 0.2;
  s.output.series_interval = 0.05;
  s.output.checkpoint_interval = 0.15;
  const fs::path whole = scratch("zero_whole"), split = scratch("zero_split");
  fs::remove_all(whole);
  fs::remove_all(split);
  {
    Simulation sim(s);
    run_with_output(sim, whole, nullptr);
  }
  SimulationSetup first = s;
  first.end_time = 0.15;
  {
    Simulation sim(first);
    run_with_output(sim, split, nullptr);
    REQUIRE(sim.diagnostics().pair_contacts > 20); // history worth losing
  }
  const std::string written = read_all(checkpoint_file(split));
  {
    std::vector<double> cadence;
    Simulation again = Simulation::restart(first, checkpoint_file(split), &cadence);
    const std::uint64_t steps = again.steps();
    run_with_output(again, split, nullptr, {}, cadence);
    CHECK(again.steps() == steps); // no step taken
  }
  CHECK(read_all(checkpoint_file(split)).size() == written.size());
  CHECK(read_all(checkpoint_file(split)) == written);
  // Extended from the rewritten file, the run ends as the uninterrupted one, byte for byte.
  std::vector<double> cadence;
  Simulation extended = Simulation::restart(s, checkpoint_file(split), &cadence);
  run_with_output(extended, split, nullptr, {}, cadence);
  CHECK(read_all(checkpoint_file(split)) == read_all(checkpoint_file(whole)));
}

namespace {

/// A checkpoint with a valid frame and checksum and forged contents: `edit` changes the payload
/// of a serial run's checkpoint, given where its one rank block starts and its particle count.
fs::path forge(const fs::path& good, const std::string& name,
               const std::function<void(std::vector<std::byte>&, std::size_t, std::size_t)>& edit) {
  std::vector<std::byte> payload = read_checkpoint_file(good);
  // The payload ends with [block count = 1][block size B][B bytes of the block].
  const auto u64_at = [&](std::size_t at) {
    std::uint64_t v = 0;
    std::memcpy(&v, payload.data() + at, sizeof v);
    return v;
  };
  std::size_t block = 0;
  for (std::size_t b = 32; b + 16 <= payload.size(); ++b)
    if (u64_at(payload.size() - b - 8) == b && u64_at(payload.size() - b - 16) == 1) {
      block = payload.size() - b;
      break;
    }
  REQUIRE(block > 0);
  const auto n = static_cast<std::size_t>(u64_at(block + 24));
  REQUIRE(n > 2);
  edit(payload, block, n);
  fs::path file = scratch(name + ".bin");
  write_checkpoint_file(file, payload);
  return file;
}

template <class T> void put_at(std::vector<std::byte>& payload, std::size_t at, const T& v) {
  std::memcpy(payload.data() + at, &v, sizeof v);
}

} // namespace

TEST_CASE("a forged checkpoint (valid checksum, impossible state) is refused naming the field") {
  // Issue 17 item 1: a radius of 1 m crashed the restart, a species out of range ran to its end,
  // NaN or negative radius, zero mass, NaN position, duplicate ids and a negative time were
  // accepted, a huge count ended in std::bad_alloc. Block layout (dem/checkpoint.cpp put_block):
  // mass out, 2 contact counts, n, then id[n] (8 B), species[n] (4 B), radius[n], mass[n],
  // position[n] (24 B), velocity, angular velocity, force, torque, liquid, liquid rate.
  const fs::path good = scratch("forge_good.bin");
  const SimulationSetup setup = wet_setup(CohesionModel::sjkr);
  double time = 0.0;
  std::uint64_t steps = 0;
  {
    Simulation sim(setup);
    sim.run_until(0.01);
    time = sim.time();
    steps = sim.steps();
    sim.write_checkpoint(good);
  }
  (void)Simulation::restart(setup, good); // the unforged file restarts
  const auto id_at = [](std::size_t b, std::size_t) { return b + 32; };
  const auto species_at = [](std::size_t b, std::size_t n) { return b + 32 + 8 * n; };
  const auto radius_at = [](std::size_t b, std::size_t n) { return b + 32 + 12 * n; };
  const auto mass_at = [](std::size_t b, std::size_t n) { return b + 32 + 20 * n; };
  const auto position_at = [](std::size_t b, std::size_t n) { return b + 32 + 28 * n; };
  const auto expect_refused =
      [&](const std::string& name, const std::string& words,
          const std::function<void(std::vector<std::byte>&, std::size_t, std::size_t)>& edit) {
        const fs::path file = forge(good, name, edit);
        try {
          (void)Simulation::restart(setup, file);
          FAIL("no error for the forged " << name);
        } catch (const chute::InputError& e) {
          CHECK(e.key() == "--restart");
          const std::string what = e.what();
          CHECK_MESSAGE(what.find(words) != std::string::npos, what);
          CHECK_MESSAGE(what.find(file.string()) != std::string::npos, what);
        }
      };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  expect_refused("radius_1m", "radius = 1 m",
                 [&](auto& p, std::size_t b, std::size_t n) { put_at(p, radius_at(b, n), 1.0); });
  expect_refused("radius_nan", "radius = nan", [&](auto& p, std::size_t b, std::size_t n) {
    put_at(p, radius_at(b, n) + 8, nan);
  });
  expect_refused("radius_negative", "radius = -0.005", [&](auto& p, std::size_t b, std::size_t n) {
    put_at(p, radius_at(b, n), -0.005);
  });
  expect_refused("species_99", "species index = 99", [&](auto& p, std::size_t b, std::size_t n) {
    put_at(p, species_at(b, n), std::uint32_t{99});
  });
  expect_refused("species_wall", "species index = 1", [&](auto& p, std::size_t b, std::size_t n) {
    put_at(p, species_at(b, n), std::uint32_t{1}); // steel, a wall material
  });
  expect_refused("mass_zero", "mass = 0 kg",
                 [&](auto& p, std::size_t b, std::size_t n) { put_at(p, mass_at(b, n), 0.0); });
  expect_refused("position_nan", "position = (nan",
                 [&](auto& p, std::size_t b, std::size_t n) { put_at(p, position_at(b, n), nan); });
  expect_refused("position_far", "outside dem.domain", [&](auto& p, std::size_t b, std::size_t n) {
    put_at(p, position_at(b, n), 1e300);
  });
  expect_refused("duplicate_id", "is held twice", [&](auto& p, std::size_t b, std::size_t) {
    std::uint64_t first = 0;
    std::memcpy(&first, p.data() + id_at(b, 0), sizeof first);
    put_at(p, id_at(b, 0) + 8, first);
  });
  expect_refused("count_huge", "particle count = 1000000000000000000",
                 [&](auto& p, std::size_t b, std::size_t) {
                   put_at(p, b + 24, std::uint64_t{1000000000000000000ULL});
                 });
  // The time: the 16 bytes of (t, step) right after the fingerprint.
  expect_refused("time_negative", "time = -", [&](auto& p, std::size_t, std::size_t) {
    std::array<std::byte, 16> pattern{};
    std::memcpy(pattern.data(), &time, 8);
    std::memcpy(pattern.data() + 8, &steps, 8);
    const auto at = std::search(p.begin(), p.end(), pattern.begin(), pattern.end());
    REQUIRE(at != p.end());
    put_at(p, static_cast<std::size_t>(at - p.begin()), -time);
  });
}

TEST_CASE("the checkpoint frame's checksum is FNV-1a 64") {
  // Published FNV-1a 64 test vectors (Fowler, Noll and Vo): "" and "a".
  CHECK(fnv1a64({}) == 0xcbf29ce484222325ULL);
  const std::array a = {std::byte{'a'}};
  CHECK(fnv1a64(a) == 0xaf63dc4c8601ec8cULL);
}
