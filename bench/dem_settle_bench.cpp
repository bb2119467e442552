// The peer benchmark's settle case (bench/liggghts/settle.in) in chute: N cohesive
// spheres (R = 5 mm, Hertz + Mindlin history + SJKR + EPSD2) poured as a loose pack into a
// W x W x 0.46 m box and settled; two timed phases, collapse and dense. Prints particle-timesteps
// per second per phase and the peak memory, for bench/dem_vs_liggghts.sh and bench/dem_vs_peers.sh
// to compare. Under mpirun it runs domain-decomposed over the ranks and prints the halo traffic.
//
//   [mpirun -np P] bench_dem_settle [N=10000] [NCOLL=25000] [NDENSE=10000] [LAW=full] [PACK]
//
// LAW: full (Hertz + Mindlin + SJKR + EPSD2, settle.in's law), hertz_mindlin (the same without
// cohesion and rolling resistance: LAMMPS' gran/hertz/history and granular hertz/material +
// mindlin), hertz_mindlin_rolling (with EPSD2: LAMMPS' granular + rolling sds). PACK: write the
// pack after the set-up step as a LAMMPS data file (atom_style sphere), so that LAMMPS, whose
// create_atoms does not avoid overlaps, starts from the same spheres.

#include "dem/parallel/communicator.h"
#include "dem/simulation.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

namespace {

using namespace chute::dem;
using Clock = std::chrono::steady_clock;

SimulationSetup settle_case(std::uint64_t n, const std::string& law) {
  SimulationSetup s;
  Material ore;
  ore.name = "ore";
  ore.youngs_modulus = 5.0e6;
  ore.poisson_ratio = 0.3;
  ore.density = 2500.0;
  Material wall = ore; // settle.in gives the walls atom type 1: the particles' own material
  wall.name = "wall";
  wall.is_wall = true;
  wall.density = 0.0;
  s.properties.species = {ore, wall};
  Interaction in;
  in.restitution = 0.3;
  in.friction = 0.5;
  in.rolling_friction = 0.3;
  in.cohesion_energy_density = law == "full" ? 5.0e4 : 0.0;
  s.properties.interactions.assign(4, in);
  s.model.normal = NormalModel::hertz;
  s.model.cohesion = law == "full" ? CohesionModel::sjkr : CohesionModel::none;
  s.model.rolling = law == "hertz_mindlin" ? RollingModel::none : RollingModel::epsd2;
  const double W = 0.2 * std::sqrt(static_cast<double>(n) / 10000.0);
  const double H = 0.46;
  s.gravity = {0.0, 0.0, -9.81};
  s.domain = {{-0.01, -0.01, -0.01}, {W + 0.01, W + 0.01, H + 0.01}};
  s.time_step = 1e-5;
  s.skin = 0.002;
  s.end_time = 1.0;
  const Vec3 lo{0, 0, 0};
  const Vec3 hi{W, W, H};
  s.planes = {{"x0", 1, lo, {1, 0, 0}},  {"x1", 1, hi, {-1, 0, 0}}, {"y0", 1, lo, {0, 1, 0}},
              {"y1", 1, hi, {0, -1, 0}}, {"z0", 1, lo, {0, 0, 1}},  {"z1", 1, hi, {0, 0, -1}}};
  PackInsertion pack;
  pack.species = 0;
  pack.sizes = {{0.005, 1.0}};
  pack.region = {lo, {W, W, 0.44}};
  pack.count = n;
  s.packs = {pack};
  return s;
}

double peak_memory_mib() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmHWM:", 0) == 0)
      return std::atof(line.c_str() + 6) / 1024.0;
  return 0.0;
}

// The pack as a LAMMPS data file (atom_style sphere: id type diameter density x y z), the box
// being chute's domain; velocities are left out (zero), as the set-up step barely moved them.
void write_lammps_pack(const Simulation& sim, const std::string& path) {
  const ParticleStore& p = sim.particles();
  const auto& dom = sim.setup().domain;
  std::ofstream out(path);
  out << fmt::format("chute settle pack, {} spheres\n\n{} atoms\n1 atom types\n\n", p.n_local,
                     p.n_local);
  out << fmt::format("{:.9g} {:.9g} xlo xhi\n{:.9g} {:.9g} ylo yhi\n{:.9g} {:.9g} zlo zhi\n\n",
                     dom.lo.x, dom.hi.x, dom.lo.y, dom.hi.y, dom.lo.z, dom.hi.z);
  out << "Atoms # sphere\n\n";
  for (std::size_t i = 0; i < p.n_local; ++i) {
    const double m = p.mass[i], R = p.radius[i];
    const double rho = m / (4.0 / 3.0 * std::numbers::pi * R * R * R);
    out << fmt::format("{} 1 {:.9g} {:.9g} {:.12g} {:.12g} {:.12g}\n", i + 1, 2.0 * R, rho,
                       p.position[i].x, p.position[i].y, p.position[i].z);
  }
}

double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Wall-clock and process CPU seconds of one phase. On a loaded machine the wall clock scatters
// with the other jobs; the CPU time of the same work (the STATE hash says it is the same) does
// much less, so comparisons of two builds read the CPU time.
struct PhaseTime {
  double wall = 0.0;
  double cpu = 0.0;
};

PhaseTime timed_phase(Simulation& sim, std::uint64_t steps) {
  if (sim.communicator() != nullptr)
    sim.communicator()->barrier();
  const auto t0 = Clock::now();
  const double c0 = process_cpu_seconds();
  for (std::uint64_t k = 0; k < steps; ++k)
    sim.step();
  if (sim.communicator() != nullptr)
    sim.communicator()->barrier();
  return {std::chrono::duration<double>(Clock::now() - t0).count(), process_cpu_seconds() - c0};
}

// FNV-1a over the bytes of every owned particle's id, position, velocity and angular velocity in
// id order: two builds that give the same hash computed the same trajectory to the bit.
std::uint64_t state_hash(const ParticleStore& p) {
  std::vector<std::size_t> order(p.n_local);
  for (std::size_t i = 0; i < order.size(); ++i)
    order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });
  std::uint64_t h = 1469598103934665603ULL;
  auto add = [&h](const void* data, std::size_t bytes) {
    const auto* c = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < bytes; ++k)
      h = (h ^ c[k]) * 1099511628211ULL;
  };
  for (const std::size_t i : order) {
    add(&p.id[i], sizeof(p.id[i]));
    add(&p.position[i], sizeof(Vec3));
    add(&p.velocity[i], sizeof(Vec3));
    add(&p.angular_velocity[i], sizeof(Vec3));
  }
  return h;
}

} // namespace

int main(int argc, char** argv) {
  const std::uint64_t n = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 10000;
  const std::uint64_t n_collapse = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 25000;
  const std::uint64_t n_dense = argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 10000;
  const std::string law = argc > 4 ? argv[4] : "full";
  const std::string pack_path = argc > 5 ? argv[5] : "";
  if (law != "full" && law != "hertz_mindlin" && law != "hertz_mindlin_rolling") {
    fmt::print(stderr,
               "bench_dem_settle: LAW = '{}' (expected full, hertz_mindlin or "
               "hertz_mindlin_rolling)\n",
               law);
    return 2;
  }

  std::optional<parallel::MpiEnvironment> mpi;
  std::unique_ptr<parallel::Communicator> comm;
  if (std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMI_SIZE") != nullptr) {
    mpi.emplace(argc, argv);
    comm = std::make_unique<parallel::Communicator>(parallel::Communicator::world());
  }
  const auto t0 = Clock::now();
  std::unique_ptr<Simulation> made = comm ? std::make_unique<Simulation>(settle_case(n, law), *comm)
                                          : std::make_unique<Simulation>(settle_case(n, law));
  Simulation& sim = *made;
  sim.step(); // the set-up step (lists, first forces), untimed as LIGGGHTS' "run 1"
  const double t_setup = std::chrono::duration<double>(Clock::now() - t0).count();
  if (!pack_path.empty() && !comm)
    write_lammps_pack(sim, pack_path);
  const auto N = static_cast<double>(sim.particle_count());

  const PhaseTime collapse = timed_phase(sim, n_collapse);
  const double t_collapse = collapse.wall;
  const Diagnostics after_collapse = sim.diagnostics();
  const PhaseTime dense = timed_phase(sim, n_dense);
  const double t_dense = dense.wall;
  const Diagnostics d = sim.diagnostics();
  double z_max = 0.0;
  for (std::size_t i = 0; i < sim.particles().n_local; ++i)
    z_max = std::max(z_max, sim.particles().position[i].z); // centres, as bound(all,zmax)
  if (comm)
    z_max = comm->max(z_max);
  const double peak = comm ? comm->max(peak_memory_mib()) : peak_memory_mib();
  if (!sim.is_root())
    return 0;

  const int ranks = comm ? comm->size() : 1;
  fmt::print("chute settle: {} particles, {}, dt = {:g} s, setup {:.2f} s, {} rank(s)\n", N,
             sim.contact_law_name(), sim.time_step(), t_setup, ranks);
  fmt::print("PHASE collapse steps={} seconds={:.3f} particle_steps_per_second={:.4g} "
             "contacts={} cpu_seconds={:.3f}\n",
             n_collapse, t_collapse, N * static_cast<double>(n_collapse) / t_collapse,
             after_collapse.pair_contacts, collapse.cpu);
  fmt::print("PHASE dense steps={} seconds={:.3f} particle_steps_per_second={:.4g} contacts={} "
             "wall_contacts={} zmax={:.4f} list_builds={} listed_pairs={} cpu_seconds={:.3f}\n",
             n_dense, t_dense, N * static_cast<double>(n_dense) / t_dense, d.pair_contacts,
             d.wall_contacts, z_max, d.list_builds, d.neighbour_pairs, dense.cpu);
  if (!comm)
    fmt::print("STATE hash={:016x}\n", state_hash(sim.particles()));
  if (comm)
    fmt::print("HALO ranks={} ghosts={} max_ghosts_per_rank={} ghost_fraction={:.4f} "
               "max_neighbours={} max_bytes_per_step={} imbalance={:.3f} rebalances={}\n",
               ranks, d.ghosts, d.max_ghosts, static_cast<double>(d.ghosts) / N,
               d.max_halo_neighbours, d.max_halo_bytes, d.load_imbalance, d.rebalances);
  fmt::print("MEMORY peak_MiB={:.1f}\n", peak);
  return 0;
}
