// libFuzzer target: the checkpoint reader (dem/checkpoint.cpp behind dem/io/checkpoint_file.cpp).
// Every input is a checkpoint *payload*: the target frames it with a valid magic, version, length
// and checksum (write_checkpoint_file), so the fuzzer's bytes reach the payload's unpacking and
// the validation of the restored state instead of stopping at the checksum. A restart of the
// fixed case below must give a Simulation or an InputError; anything else (a crash, a sanitizer
// report, another exception, an allocation past -rss_limit_mb, a hang past -timeout) is a fault.
//
// CHUTE_FUZZ_WRITE_SEED=FILE: run the case 200 steps, write its checkpoint's payload to FILE and
// exit (how tests/fuzz/corpus/checkpoint/settled.bin was made).

#include "core/errors.h"
#include "dem/io/checkpoint_file.h"
#include "dem/simulation.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <span>
#include <string>
#include <unistd.h>

namespace {

using namespace chute::dem;

// tests/cases/dem/malformed_dem_base.yaml with 8 spheres: Hertz + Mindlin + SJKR + EPSD2 (history
// in pairs and on walls), a box of plane walls.
SimulationSetup small_case() {
  SimulationSetup s;
  Material ore;
  ore.name = "ore";
  ore.youngs_modulus = 5.0e6;
  ore.poisson_ratio = 0.3;
  ore.density = 2500.0;
  Material steel;
  steel.name = "steel";
  steel.is_wall = true;
  steel.youngs_modulus = 200.0e6;
  steel.poisson_ratio = 0.3;
  s.properties.species = {ore, steel};
  Interaction oo;
  oo.restitution = 0.3;
  oo.friction = 0.5;
  oo.rolling_friction = 0.3;
  oo.cohesion_energy_density = 5.0e4;
  Interaction os = oo;
  os.friction = 0.4;
  os.cohesion_energy_density = 2.0e4;
  s.properties.interactions = {oo, os, os, oo};
  s.model.normal = NormalModel::hertz;
  s.model.cohesion = CohesionModel::sjkr;
  s.model.rolling = RollingModel::epsd2;
  s.gravity = {0.0, 0.0, -9.81};
  s.domain = {{-0.01, -0.01, -0.01}, {0.11, 0.11, 0.11}};
  s.time_step = 2e-5;
  s.end_time = 0.02;
  const Vec3 lo{0, 0, 0};
  const Vec3 hi{0.1, 0.1, 0.1};
  s.planes = {{"x0", 1, lo, {1, 0, 0}},  {"x1", 1, hi, {-1, 0, 0}}, {"y0", 1, lo, {0, 1, 0}},
              {"y1", 1, hi, {0, -1, 0}}, {"z0", 1, lo, {0, 0, 1}},  {"z1", 1, hi, {0, 0, -1}}};
  PackInsertion pack;
  pack.species = 0;
  pack.sizes = {{0.005, 1.0}};
  pack.region = {{0.01, 0.01, 0.01}, {0.09, 0.09, 0.03}};
  pack.count = 8;
  s.packs = {pack};
  return s;
}

std::filesystem::path scratch_file() {
  return std::filesystem::temp_directory_path() /
         ("chute_fuzz_checkpoint_" + std::to_string(::getpid()) + ".bin");
}

std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  const char* seed = std::getenv("CHUTE_FUZZ_WRITE_SEED");
  if (seed == nullptr)
    return 0;
  Simulation sim(small_case());
  for (int k = 0; k < 200; ++k)
    sim.step();
  const std::filesystem::path file = scratch_file();
  sim.write_checkpoint(file);
  const std::vector<std::byte> payload = read_checkpoint_file(file);
  std::ofstream(seed, std::ios::binary)
      .write(reinterpret_cast<const char*>(payload.data()),
             static_cast<std::streamsize>(payload.size()));
  std::filesystem::remove(file);
  std::exit(0);
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* bytes, std::size_t size) {
  static const std::filesystem::path file = scratch_file();
  write_checkpoint_file(file, std::span(reinterpret_cast<const std::byte*>(bytes), size));
  try {
    Simulation sim = Simulation::restart(small_case(), file);
    sim.step(); // the restored state must also take a step
  } catch (const chute::InputError&) {
    // refused with a message: the reader's job
  }
  return 0;
}
