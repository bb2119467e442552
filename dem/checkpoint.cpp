// Checkpoint and restart of a Simulation (docs/dem/checkpoint.md): the state is packed into one
// payload (a case fingerprint, the shared state every rank holds alike, then one block per rank)
// that dem/io/checkpoint_file frames and writes atomically.

#include "core/errors.h"
#include "dem/io/checkpoint_file.h"
#include "dem/parallel/buffer.h"
#include "dem/parallel/communicator.h"
#include "dem/parallel/gather.h"
#include "dem/simulation.h"
#include "dem/simulation_state.h"
#include "dem/step_count.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <type_traits>

namespace chute::dem {
namespace {

using parallel::Bytes;
using parallel::HistoryRecords;
using parallel::Packer;
using parallel::Unpacker;

constexpr const char* key = "--restart";

/// A restored field that no run could have written (a forged or foreign-layout checkpoint whose
/// checksum matches): load_checkpoint turns it into InputError(--restart) naming the file.
struct Refused : std::runtime_error {
  using std::runtime_error::runtime_error;
};

template <class... Args> [[noreturn]] void refuse(fmt::format_string<Args...> f, Args&&... args) {
  throw Refused(fmt::format(f, std::forward<Args>(args)...));
}

/// A count read from the file, checked against the bytes left before anything of that size is
/// allocated (a forged count of 10^18 is an input error, not std::bad_alloc).
std::size_t get_count(Unpacker& in, std::size_t bytes_each, const char* field) {
  const auto n = in.get<std::uint64_t>();
  if (bytes_each > 0 && n > in.remaining() / bytes_each)
    refuse("{} = {} needs {} bytes each, more than the {} left in the file", field, n, bytes_each,
           in.remaining());
  return static_cast<std::size_t>(n);
}

void put_string(Packer& out, const std::string& s) {
  out.put(static_cast<std::uint64_t>(s.size()));
  out.put(std::span<const char>(s.data(), s.size()));
}

std::string get_string(Unpacker& in, const char* field = "string length") {
  std::string s(get_count(in, 1, field), '\0');
  in.get(std::span<char>(s.data(), s.size()));
  return s;
}

template <class T> void put_vector(Packer& out, const std::vector<T>& v, std::size_t n) {
  out.put(std::span<const T>(v.data(), n));
}

template <class T> std::vector<T> get_vector(Unpacker& in, std::size_t n) {
  if (n > in.remaining() / sizeof(T))
    refuse("an array of {} values needs more than the {} bytes left in the file", n,
           in.remaining());
  std::vector<T> v(n);
  in.get(std::span<T>(v));
  return v;
}

void put_records(Packer& out, const HistoryRecords& r) {
  out.put(static_cast<std::uint64_t>(r.history_size));
  out.put(static_cast<std::uint64_t>(r.size()));
  put_vector(out, r.carrier, r.size());
  put_vector(out, r.partner, r.size());
  put_vector(out, r.values, r.values.size());
}

/// `expected` doubles per record: this case's contact law keeps that many.
HistoryRecords get_records(Unpacker& in, std::size_t expected, const char* field) {
  const auto history_size = in.get<std::uint64_t>();
  if (history_size != expected)
    refuse("{} history length = {} doubles; this case's contact law keeps {}", field, history_size,
           expected);
  HistoryRecords r(expected);
  const std::size_t n =
      get_count(in, sizeof(ParticleId) + sizeof(std::uint64_t) + expected * sizeof(double), field);
  r.carrier = get_vector<ParticleId>(in, n);
  r.partner = get_vector<std::uint64_t>(in, n);
  r.values = get_vector<double>(in, n * r.history_size);
  return r;
}

/// What identifies the case a checkpoint belongs to: a restart of another case is refused.
struct Fingerprint {
  std::string law;
  std::vector<std::string> species;
  double time_step = 0.0;
  Box domain;
  std::uint64_t triangles = 0, planes = 0, streams = 0, packs = 0;
  /// FNV-1a over the walls as set up (every mesh's vertices, triangles, species, surface velocity
  /// and motion; every plane) and over the insertion (every pack's and stream's species, sizes,
  /// place, velocity, rate and times): walls or a stream that moved with the same counts are
  /// another case (docs/dem/checkpoint.md).
  std::uint64_t walls_hash = 0, insertion_hash = 0;
};

/// Incremental FNV-1a 64 over the bytes of plain values.
class Hash {
public:
  template <class T> void add(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* b = reinterpret_cast<const unsigned char*>(&v);
    for (std::size_t i = 0; i < sizeof(T); ++i) {
      h_ ^= b[i];
      h_ *= 1099511628211ull;
    }
  }
  void add(const Vec3& v) {
    add(v.x);
    add(v.y);
    add(v.z);
  }
  std::uint64_t value() const { return h_; }

private:
  std::uint64_t h_ = 14695981039346656037ull;
};

std::uint64_t walls_hash(const SimulationSetup& s) {
  Hash h;
  for (const MeshWall& m : s.meshes) {
    h.add(m.species);
    h.add(static_cast<std::uint64_t>(m.mesh.vertices.size()));
    for (const auto& v : m.mesh.vertices)
      for (const double x : v)
        h.add(x);
    for (const auto& t : m.mesh.triangles)
      for (const std::uint32_t i : t)
        h.add(i);
    if (const auto& sv = m.mesh.surface_velocity) {
      for (const double x : sv->linear)
        h.add(x);
      for (const double x : sv->angular)
        h.add(x);
      for (const double x : sv->axis_point)
        h.add(x);
    }
    if (m.motion) {
      h.add(m.motion->velocity);
      h.add(m.motion->angular_velocity);
      h.add(m.motion->centre);
    }
  }
  for (const PlaneWall& p : s.planes) {
    h.add(p.species);
    h.add(p.point);
    h.add(p.normal);
  }
  return h.value();
}

std::uint64_t insertion_hash(const SimulationSetup& s) {
  Hash h;
  const auto sizes = [&](const std::vector<SizeClass>& classes) {
    for (const SizeClass& c : classes) {
      h.add(c.radius);
      h.add(c.mass_fraction);
    }
  };
  for (const PackInsertion& p : s.packs) {
    h.add(p.species);
    sizes(p.sizes);
    h.add(p.region.lo);
    h.add(p.region.hi);
    h.add(p.count);
    h.add(p.velocity);
  }
  for (const StreamInsertion& st : s.streams) {
    h.add(st.species);
    h.add(st.packing);
    sizes(st.sizes);
    h.add(st.centre);
    h.add(st.half_u);
    h.add(st.half_v);
    h.add(st.mass_flow_rate);
    h.add(st.velocity);
    h.add(st.start_time);
    h.add(st.end_time);
  }
  return h.value();
}

void put_fingerprint(Packer& out, const Fingerprint& f) {
  put_string(out, f.law);
  out.put(static_cast<std::uint64_t>(f.species.size()));
  for (const auto& s : f.species)
    put_string(out, s);
  out.put(f.time_step);
  out.put(f.domain);
  out.put(f.triangles);
  out.put(f.planes);
  out.put(f.streams);
  out.put(f.packs);
  out.put(f.walls_hash);
  out.put(f.insertion_hash);
}

Fingerprint get_fingerprint(Unpacker& in) {
  Fingerprint f;
  f.law = get_string(in, "contact law name length");
  f.species.resize(get_count(in, sizeof(std::uint64_t), "species count"));
  for (auto& s : f.species)
    s = get_string(in, "species name length");
  f.time_step = in.get<double>();
  f.domain = in.get<Box>();
  f.triangles = in.get<std::uint64_t>();
  f.planes = in.get<std::uint64_t>();
  f.streams = in.get<std::uint64_t>();
  f.packs = in.get<std::uint64_t>();
  f.walls_hash = in.get<std::uint64_t>();
  f.insertion_hash = in.get<std::uint64_t>();
  return f;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v)
    s += (s.empty() ? "" : ", ") + x;
  return s;
}

/// The first difference between the checkpoint's case and this one, or empty.
std::string mismatch(const Fingerprint& file, const Fingerprint& here) {
  if (file.law != here.law)
    return fmt::format("contact law '{}' (this case: '{}')", file.law, here.law);
  if (file.species != here.species)
    return fmt::format("species [{}] (this case: [{}])", join(file.species), join(here.species));
  if (file.time_step != here.time_step)
    return fmt::format("time step {:.6g} s (this case: {:.6g} s; a changed material, size or "
                       "dem.time_step changes it)",
                       file.time_step, here.time_step);
  const auto same_box = [](const Box& a, const Box& b) {
    return a.lo.x == b.lo.x && a.lo.y == b.lo.y && a.lo.z == b.lo.z && a.hi.x == b.hi.x &&
           a.hi.y == b.hi.y && a.hi.z == b.hi.z;
  };
  if (!same_box(file.domain, here.domain))
    return "another dem.domain";
  if (file.triangles != here.triangles || file.planes != here.planes)
    return fmt::format("walls of {} triangles and {} planes (this case: {} and {})", file.triangles,
                       file.planes, here.triangles, here.planes);
  if (file.streams != here.streams || file.packs != here.packs)
    return fmt::format("{} streams and {} packs (this case: {} and {})", file.streams, file.packs,
                       here.streams, here.packs);
  if (file.walls_hash != here.walls_hash)
    return "walls that moved or changed (the same counts: another geometry, liner or belt speed)";
  if (file.insertion_hash != here.insertion_hash)
    return "another insertion (a pack or stream moved, or changed its sizes, rate, speed or times)";
  return {};
}

/// One rank's part of the state: its owned particles in store order and its contact history.
struct RankBlock {
  double mass_out = 0.0;
  std::uint64_t pair_contacts = 0, wall_contacts = 0;
  ParticleStore particles;
  HistoryRecords pairs, walls;
};

/// `b`'s counters and records with the owned particles of `p` (b.particles is for reading).
void put_block(Packer& out, const RankBlock& b, const ParticleStore& p) {
  const std::size_t n = p.n_local;
  out.put(b.mass_out);
  out.put(b.pair_contacts);
  out.put(b.wall_contacts);
  out.put(static_cast<std::uint64_t>(n));
  put_vector(out, p.id, n);
  put_vector(out, p.species, n);
  put_vector(out, p.radius, n);
  put_vector(out, p.mass, n);
  put_vector(out, p.position, n);
  put_vector(out, p.velocity, n);
  put_vector(out, p.angular_velocity, n);
  put_vector(out, p.force, n);
  put_vector(out, p.torque, n);
  put_vector(out, p.liquid, n);
  put_vector(out, p.liquid_flux, n);
  put_records(out, b.pairs);
  put_records(out, b.walls);
}

RankBlock get_block(Unpacker& in, std::size_t pair_history, std::size_t wall_history) {
  RankBlock b;
  b.mass_out = in.get<double>();
  b.pair_contacts = in.get<std::uint64_t>();
  b.wall_contacts = in.get<std::uint64_t>();
  constexpr std::size_t bytes_per_particle =
      sizeof(ParticleId) + sizeof(std::uint32_t) + 4 * sizeof(double) + 5 * sizeof(Vec3);
  const std::size_t n = get_count(in, bytes_per_particle, "particle count");
  const auto id = get_vector<ParticleId>(in, n);
  const auto species = get_vector<std::uint32_t>(in, n);
  const auto radius = get_vector<double>(in, n);
  const auto mass = get_vector<double>(in, n);
  const auto x = get_vector<Vec3>(in, n);
  const auto v = get_vector<Vec3>(in, n);
  const auto w = get_vector<Vec3>(in, n);
  const auto f = get_vector<Vec3>(in, n);
  const auto t = get_vector<Vec3>(in, n);
  const auto s = get_vector<double>(in, n);
  const auto ds = get_vector<double>(in, n);
  ParticleStore& p = b.particles;
  p.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    p.add_local(id[i], species[i], radius[i], mass[i], x[i], v[i], w[i], s[i]);
    p.force[i] = f[i];
    p.torque[i] = t[i];
    p.liquid_flux[i] = ds[i];
  }
  b.pairs = get_records(in, pair_history, "pair contact");
  b.walls = get_records(in, wall_history, "wall contact");
  return b;
}

/// Every block's particles in one store, sorted by id, and their records (a pair that crossed
/// a rank boundary was listed on both ranks: kept once).
RankBlock merge(std::vector<RankBlock> blocks) {
  RankBlock all;
  struct At { // where a particle is: its block and its index there
    ParticleId id;
    std::size_t block, index;
  };
  std::vector<std::vector<At>> parts(blocks.size());
  for (std::size_t b = 0; b < blocks.size(); ++b)
    for (std::size_t i = 0; i < blocks[b].particles.n_local; ++i)
      parts[b].push_back({blocks[b].particles.id[i], b, i});
  for (const At& at : parallel::merge_by_id(parts)) {
    const ParticleStore& p = blocks[at.block].particles;
    const std::size_t i = at.index;
    const std::size_t k =
        all.particles.add_local(at.id, p.species[i], p.radius[i], p.mass[i], p.position[i],
                                p.velocity[i], p.angular_velocity[i], p.liquid[i]);
    all.particles.force[k] = p.force[i];
    all.particles.torque[k] = p.torque[i];
    all.particles.liquid_flux[k] = p.liquid_flux[i];
  }
  all.pairs = HistoryRecords(blocks.empty() ? 0 : blocks[0].pairs.history_size);
  all.walls = HistoryRecords(blocks.empty() ? 0 : blocks[0].walls.history_size);
  struct PairRef {
    ParticleId lo, hi;
    std::size_t block, k;
  };
  std::vector<PairRef> refs;
  for (std::size_t bi = 0; bi < blocks.size(); ++bi) {
    const RankBlock& b = blocks[bi];
    all.mass_out += b.mass_out;
    all.pair_contacts += b.pair_contacts;
    all.wall_contacts += b.wall_contacts;
    for (std::size_t k = 0; k < b.pairs.size(); ++k)
      refs.push_back({std::min(b.pairs.carrier[k], b.pairs.partner[k]),
                      std::max(b.pairs.carrier[k], b.pairs.partner[k]), bi, k});
    for (std::size_t k = 0; k < b.walls.size(); ++k)
      all.walls.add(b.walls.carrier[k], b.walls.partner[k], b.walls.history(k));
  }
  std::sort(refs.begin(), refs.end(), [](const PairRef& a, const PairRef& b) {
    return std::tie(a.lo, a.hi, a.block) < std::tie(b.lo, b.hi, b.block);
  });
  for (std::size_t r = 0; r < refs.size(); ++r)
    if (r == 0 || refs[r].lo != refs[r - 1].lo || refs[r].hi != refs[r - 1].hi)
      all.pairs.add(refs[r].lo, refs[r].hi, blocks[refs[r].block].pairs.history(refs[r].k));
  return all;
}

/// Restored values, checked as a case file's are (docs/dem/checkpoint.md, "Validation").
void check_finite(const Vec3& v, const std::string& field) {
  if (!(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z)))
    refuse("{} = ({}, {}, {}) is not finite", field, v.x, v.y, v.z);
}

void check_amount(double v, const char* field, const char* unit) {
  if (!(std::isfinite(v) && v >= 0.0))
    refuse("{} = {} {} (expected finite and >= 0 {})", field, v, unit, unit);
}

/// t = n Δt: the solver adds Δt at every step, so the two agree to round-off.
void check_time(double time, std::uint64_t step, double dt) {
  if (!(std::isfinite(time) && time >= 0.0))
    refuse("time = {} s (expected finite and >= 0 s)", time);
  if (static_cast<double>(step) > max_run_steps)
    refuse("step = {} (allowed: at most {:.0e} steps, docs/dem/insertion-and-time-step.md)", step,
           max_run_steps);
  const double expected = static_cast<double>(step) * dt;
  if (!(std::abs(time - expected) <= 1e-6 * std::max(expected, dt)))
    refuse("time = {} s at step {}, but {} steps of dt = {} s are {} s", time, step, step, dt,
           expected);
}

void check_stream(const StreamInserter::State& st, const StreamInsertion& stream, std::size_t k) {
  if (!(std::isfinite(st.inserted_mass) && st.inserted_mass >= 0.0))
    refuse("stream {} inserted mass = {} kg (expected finite and >= 0 kg)", k, st.inserted_mass);
  double r_max = 0.0;
  for (const SizeClass& c : stream.sizes)
    r_max = std::max(r_max, c.radius);
  if (!(std::isfinite(st.pending_radius) && st.pending_radius >= 0.0 &&
        st.pending_radius <= r_max * (1.0 + 1e-9)))
    refuse("stream {} next sphere radius = {} m (allowed: 0 to {} m, its largest size)", k,
           st.pending_radius, r_max);
  if (!(std::isfinite(st.skipped_mass) && st.skipped_mass >= 0.0))
    refuse("stream {} mass left out at taken sites = {} kg (expected finite and >= 0 kg)", k,
           st.skipped_mass);
}

std::size_t count_particles(const std::vector<RankBlock>& blocks) {
  std::size_t n = 0;
  for (const RankBlock& b : blocks)
    n += b.particles.n_local;
  return n;
}

/// Every particle and contact record of the blocks: the species a particle species of this case,
/// the radius within the case's inserted sizes (the time step and the skin were chosen for them),
/// the mass that of its species' density to a factor 1000, the position inside the domain grown
/// by the skin (a particle leaves the run at the list build after its exit), finite motion, ids
/// unique and below the next id; contact records between existing particles, finite history.
void check_particles(const std::vector<RankBlock>& blocks, const SimulationSetup& setup, double dt,
                     double skin, ParticleId next_id) {
  const auto& species = setup.properties.species;
  double r_lo = std::numeric_limits<double>::infinity(), r_hi = 0.0;
  const auto widen = [&](const std::vector<SizeClass>& sizes) {
    for (const SizeClass& c : sizes) {
      r_lo = std::min(r_lo, c.radius);
      r_hi = std::max(r_hi, c.radius);
    }
  };
  for (const PackInsertion& pk : setup.packs)
    widen(pk.sizes);
  for (const StreamInsertion& st : setup.streams)
    widen(st.sizes);
  const Box& d = setup.domain;
  const Vec3 span = d.hi - d.lo;
  const double smallest_extent = std::min({span.x, span.y, span.z});
  if (!(r_hi > 0.0)) { // no insertion: the case's particles came from the caller
    r_lo = 0.0;
    r_hi = 0.25 * smallest_extent;
  } else {
    r_lo *= 1.0 - 1e-9;
    r_hi *= 1.0 + 1e-9;
  }
  const Box grown{{d.lo.x - skin, d.lo.y - skin, d.lo.z - skin},
                  {d.hi.x + skin, d.hi.y + skin, d.hi.z + skin}};
  // A particle that crosses the whole domain in one step was not in a run of this case.
  const double v_max = norm(span) / dt;
  std::string particle_species; // "0 (ore), 2 (coal)"
  for (std::size_t k = 0; k < species.size(); ++k)
    if (!species[k].is_wall)
      particle_species +=
          fmt::format("{}{} ({})", particle_species.empty() ? "" : ", ", k, species[k].name);
  std::vector<ParticleId> ids;
  ids.reserve(count_particles(blocks));
  for (const RankBlock& b : blocks) {
    check_amount(b.mass_out, "mass out", "kg");
    const ParticleStore& p = b.particles;
    for (std::size_t i = 0; i < p.n_local; ++i) {
      const auto at = [&] { return fmt::format("particle {} (id {})", i, p.id[i]); };
      if (p.id[i] >= next_id)
        refuse("{}: id not below the next id {}", at(), next_id);
      ids.push_back(p.id[i]);
      const std::uint32_t sp = p.species[i];
      if (sp >= species.size() || species[sp].is_wall)
        refuse("{}: species index = {} (allowed: a particle species, {})", at(), sp,
               particle_species);
      const double R = p.radius[i];
      if (!(R >= r_lo && R <= r_hi) || !(R > 0.0))
        refuse("{}: radius = {} m (allowed: {:.6g} to {:.6g} m, the case's inserted sizes)", at(),
               R, r_lo, r_hi);
      const double sphere = species[sp].density * 4.0 / 3.0 * std::numbers::pi * R * R * R;
      const double m = p.mass[i];
      if (!(std::isfinite(m) && m > 0.0 &&
            (!(sphere > 0.0) || (m >= 1e-3 * sphere && m <= 1e3 * sphere))))
        refuse("{}: mass = {} kg (allowed: > 0 kg, within a factor 1000 of ρ 4/3 π R³ = {:.6g} "
               "kg)",
               at(), m, sphere);
      const Vec3& x = p.position[i];
      check_finite(x, at() + " position");
      if (!simulation_detail::inside(grown, x))
        refuse("{}: position ({}, {}, {}) m is outside dem.domain grown by the skin {} m", at(),
               x.x, x.y, x.z, skin);
      check_finite(p.velocity[i], at() + " velocity");
      if (!(norm(p.velocity[i]) <= v_max))
        refuse("{}: speed = {} m/s crosses the domain in one step (allowed: <= {:.6g} m/s)", at(),
               norm(p.velocity[i]), v_max);
      check_finite(p.angular_velocity[i], at() + " angular velocity");
      check_finite(p.force[i], at() + " force");
      check_finite(p.torque[i], at() + " torque");
      if (!(std::isfinite(p.liquid[i]) && p.liquid[i] >= 0.0))
        refuse("{}: surface liquid = {} (expected finite and >= 0)", at(), p.liquid[i]);
      if (!std::isfinite(p.liquid_flux[i]))
        refuse("{}: surface liquid rate = {} is not finite", at(), p.liquid_flux[i]);
    }
  }
  std::sort(ids.begin(), ids.end());
  if (const auto twin = std::adjacent_find(ids.begin(), ids.end()); twin != ids.end())
    refuse("particle id {} is held twice", *twin);
  const auto exists = [&](ParticleId id) { return std::binary_search(ids.begin(), ids.end(), id); };
  for (const RankBlock& b : blocks) {
    for (std::size_t k = 0; k < b.pairs.size(); ++k) {
      const ParticleId a = b.pairs.carrier[k], c = b.pairs.partner[k];
      if (a == c || !exists(a) || !exists(c))
        refuse("pair contact {}: particles {} and {} (expected two particles of the file)", k, a,
               c);
    }
    for (std::size_t k = 0; k < b.walls.size(); ++k)
      if (!exists(b.walls.carrier[k]))
        refuse("wall contact {}: particle {} is not in the file", k, b.walls.carrier[k]);
    for (const HistoryRecords* r : {&b.pairs, &b.walls})
      for (const double v : r->values)
        if (!std::isfinite(v))
          refuse("contact history value = {} is not finite", v);
  }
}

} // namespace

namespace {

Fingerprint fingerprint_of(const Simulation& sim, const WallSet& walls, double dt) {
  Fingerprint f;
  f.law = sim.contact_law_name();
  for (const auto& sp : sim.setup().properties.species)
    f.species.push_back(sp.name);
  f.time_step = dt;
  f.domain = sim.setup().domain;
  f.triangles = walls.global_triangle_count();
  f.planes = walls.plane_count();
  f.streams = sim.setup().streams.size();
  f.packs = sim.setup().packs.size();
  f.walls_hash = walls_hash(sim.setup());
  f.insertion_hash = insertion_hash(sim.setup());
  return f;
}

} // namespace

void Simulation::write_checkpoint(const std::filesystem::path& path,
                                  std::span<const double> caller_state) {
  State& s = *state_;
  // This rank's block.
  RankBlock mine;
  mine.mass_out = s.mass_out;
  mine.pair_contacts = s.pair_contacts;
  mine.wall_contacts = s.wall_contacts;
  std::visit(
      [&](const auto& e) {
        mine.pairs = HistoryRecords(e.pairs.history_size());
        for (std::size_t k = 0; k < e.pairs.size(); ++k)
          if (e.pairs.is_active(k))
            mine.pairs.add(e.pairs.first_id(k), e.pairs.second_id(k),
                           std::span<const double>(e.pairs.history(k), e.pairs.history_size()));
        mine.walls = HistoryRecords(e.walls.history_size());
        e.walls.for_each_active_history(
            [&](ParticleId id, std::uint32_t feature, std::span<const double> h) {
              mine.walls.add(id, feature, h);
            });
        // History not yet attached to a list: a restart's records before its first build (a
        // restart that takes no step rewrites its checkpoint with them, not without them).
        e.pairs.for_each_imported_history(
            [&](ParticleId a, ParticleId b, std::span<const double> h) {
              mine.pairs.add(a, b, h);
            });
        e.walls.for_each_imported_history(
            [&](ParticleId id, std::uint32_t feature, std::span<const double> h) {
              mine.walls.add(id, feature, h);
            });
      },
      s.engine);
  if (s.mpi.has_restored) { // a parallel restart's records, handed to the lists at the first build
    for (std::size_t k = 0; k < s.mpi.restored_pairs.size(); ++k)
      mine.pairs.add(s.mpi.restored_pairs.carrier[k], s.mpi.restored_pairs.partner[k],
                     s.mpi.restored_pairs.history(k));
    for (std::size_t k = 0; k < s.mpi.restored_walls.size(); ++k)
      mine.walls.add(s.mpi.restored_walls.carrier[k], s.mpi.restored_walls.partner[k],
                     s.mpi.restored_walls.history(k));
  }
  // Rank 0 receives every rank's block, in rank order (a serial run has just its own).
  std::vector<Bytes> blocks(s.comm == nullptr ? 1U : static_cast<std::size_t>(s.comm->size()));
  Packer block_out(blocks[0]);
  put_block(block_out, mine, s.particles);
  if (s.comm != nullptr)
    blocks = s.comm->alltoall(blocks);

  const auto write = [&] {
    if (!is_root())
      return;
    Bytes payload;
    Packer out(payload);
    put_fingerprint(out, fingerprint_of(*this, s.walls, s.dt));
    out.put(s.time);
    out.put(s.step);
    out.put(s.builds);
    out.put(s.next_id);
    out.put(s.mass_inserted);
    out.put(s.setup.gravity);
    std::ostringstream rng;
    rng << s.rng;
    put_string(out, rng.str());
    for (const StreamInserter& st : s.streams)
      out.put(st.state());
    // Moving walls: their vertices and motions (the derived data is recomputed on restart). A
    // moving part is whole on every rank, and moves alike on all; still parts keep their input
    // vertices, whatever part of them a rank holds.
    out.put(static_cast<std::uint64_t>(s.walls.part_count()));
    for (std::size_t part = 0; part < s.walls.part_count(); ++part) {
      const bool moving = s.walls.part_moving[part] != 0;
      const std::uint32_t v0 = s.walls.part_vertex_begin[part];
      const std::size_t n = moving ? s.walls.part_vertex_begin[part + 1] - v0 : 0U;
      out.put(static_cast<std::uint64_t>(n));
      out.put(std::span<const Vec3>(s.walls.vertex.data() + v0, n));
    }
    put_vector(out, s.walls.part_motion, s.walls.part_count());
    put_vector(out, s.walls.part_surface_axis, s.walls.part_count());
    put_vector(out, s.walls.part_surface_linear, s.walls.part_count());
    put_vector(out, s.walls.part_surface_angular, s.walls.part_count());
    out.put(s.walls.travel);
    out.put(s.walls.version);
    out.put(static_cast<std::uint64_t>(caller_state.size()));
    out.put(caller_state);
    // The decomposition, for a restart on the same rank count.
    out.put(static_cast<std::uint8_t>(s.mpi.decomposed ? 1 : 0));
    out.put(static_cast<std::uint64_t>(s.mpi.decomposition.bricks().size()));
    put_vector(out, s.mpi.decomposition.bricks(), s.mpi.decomposition.bricks().size());
    // Field by field: a Node has padding, whose bytes would make equal states differ on disk.
    out.put(static_cast<std::uint64_t>(s.mpi.decomposition.tree().size()));
    for (const parallel::Decomposition::Node& node : s.mpi.decomposition.tree()) {
      out.put(node.axis);
      out.put(node.cut);
      out.put(node.lower);
      out.put(node.upper);
    }
    out.put(s.mpi.rebalances);
    out.put(s.mpi.last_rebalance_step);
    out.put(s.mpi.global_count);
    out.put(s.mpi.global_radius);
    out.put(static_cast<std::uint64_t>(blocks.size()));
    for (const Bytes& b : blocks) {
      out.put(static_cast<std::uint64_t>(b.size()));
      out.put(std::span<const std::byte>(b));
    }
    write_checkpoint_file(path, payload);
  };
  if (s.comm == nullptr)
    write();
  else
    s.comm->collective(write);
  // Rebuild the lists at the next step, as the restarted run will, on the same bricks (a restart
  // has no lists to weigh a re-cut by): from here both runs do the same arithmetic in the same
  // order.
  s.changed = true;
  s.mpi.hold_decomposition = true;
  std::visit([](auto& e) { e.walls.search_all_next_build(); }, s.engine);
}

void Simulation::load_checkpoint(const std::filesystem::path& checkpoint,
                                 std::vector<double>* caller_state) {
  State& s = *state_;
  Bytes payload;
  if (s.comm == nullptr) {
    payload = read_checkpoint_file(checkpoint, key);
  } else {
    // Rank 0 reads (the file need not be on every node) and hands the bytes on.
    s.comm->collective([&] {
      if (s.comm->rank() == 0)
        payload = read_checkpoint_file(checkpoint, key);
    });
    std::uint64_t size = payload.size();
    s.comm->broadcast(std::as_writable_bytes(std::span<std::uint64_t>(&size, 1)), 0);
    payload.resize(static_cast<std::size_t>(size));
    s.comm->broadcast(std::span<std::byte>(payload), 0);
  }

  const auto restore = [&] {
    try {
      Unpacker in(payload);
      const std::string problem =
          mismatch(get_fingerprint(in), fingerprint_of(*this, s.walls, s.dt));
      if (!problem.empty())
        throw InputError(
            key, fmt::format("'{}' was written by another case: {}", checkpoint.string(), problem));
      s.time = in.get<double>();
      s.step = in.get<std::uint64_t>();
      check_time(s.time, s.step, s.dt);
      s.builds = in.get<std::uint64_t>();
      s.next_id = in.get<ParticleId>();
      s.mass_inserted = in.get<double>();
      check_amount(s.mass_inserted, "inserted mass", "kg");
      s.setup.gravity = in.get<Vec3>();
      check_finite(s.setup.gravity, "gravity");
      std::istringstream rng(get_string(in, "random-number state length"));
      rng >> s.rng;
      if (rng.fail())
        refuse("the random-number state is not a std::mt19937_64 state");
      for (std::size_t k = 0; k < s.streams.size(); ++k) {
        const auto st = in.get<StreamInserter::State>();
        check_stream(st, s.setup.streams[k], k);
        s.streams[k].restore(st);
      }
      WallSet& w = s.walls;
      if (const auto parts = in.get<std::uint64_t>(); parts != w.part_count())
        refuse("wall part count = {} (this case: {})", parts, w.part_count());
      for (std::size_t part = 0; part < w.part_count(); ++part) {
        const auto n = static_cast<std::size_t>(in.get<std::uint64_t>());
        const std::uint32_t v0 = w.part_vertex_begin[part];
        const std::size_t expected =
            w.part_moving[part] != 0 ? w.part_vertex_begin[part + 1] - v0 : 0U;
        if (n != expected)
          refuse("moving wall part {}: {} vertices (this case: {})", part, n, expected);
        const std::vector<Vec3> moved = get_vector<Vec3>(in, n);
        for (const Vec3& x : moved)
          check_finite(x, fmt::format("moving wall part {} vertex", part));
        std::copy(moved.begin(), moved.end(), w.vertex.begin() + v0);
      }
      w.part_motion = get_vector<RigidMotion>(in, w.part_count());
      w.part_surface_axis = get_vector<Vec3>(in, w.part_count());
      w.part_surface_linear = get_vector<Vec3>(in, w.part_count());
      w.part_surface_angular = get_vector<Vec3>(in, w.part_count());
      for (std::size_t part = 0; part < w.part_count(); ++part) {
        const RigidMotion& m = w.part_motion[part];
        check_finite(m.velocity, "wall motion velocity");
        check_finite(m.angular_velocity, "wall motion angular velocity");
        check_finite(m.centre, "wall motion centre");
        check_finite(w.part_surface_axis[part], "wall surface-velocity axis");
        check_finite(w.part_surface_linear[part], "wall surface velocity");
        check_finite(w.part_surface_angular[part], "wall surface angular velocity");
      }
      w.travel = in.get<double>();
      check_amount(w.travel, "wall travel", "m");
      w.version = in.get<std::uint64_t>();
      for (std::size_t part = 0; part < w.part_count(); ++part)
        if (w.part_moving[part] != 0)
          w.refresh_geometry(part);
      std::vector<double> caller =
          get_vector<double>(in, get_count(in, sizeof(double), "caller state count"));
      for (const double c : caller)
        if (!std::isfinite(c)) // its meaning is the caller's (run_with_output checks its own)
          refuse("caller state value = {} is not finite", c);
      if (caller_state != nullptr)
        *caller_state = std::move(caller);
      const bool decomposed = in.get<std::uint8_t>() != 0;
      auto bricks = get_vector<Box>(in, get_count(in, sizeof(Box), "decomposition brick count"));
      std::vector<parallel::Decomposition::Node> tree(
          get_count(in, sizeof(std::uint32_t) + sizeof(double) + 2 * sizeof(std::int32_t),
                    "decomposition tree size"));
      for (parallel::Decomposition::Node& node : tree) {
        node.axis = in.get<std::uint32_t>();
        node.cut = in.get<double>();
        node.lower = in.get<std::int32_t>();
        node.upper = in.get<std::int32_t>();
      }
      s.mpi.rebalances = in.get<std::uint64_t>();
      s.mpi.last_rebalance_step = in.get<std::uint64_t>();
      s.mpi.global_count = in.get<std::uint64_t>();
      s.mpi.global_radius = in.get<double>();
      check_amount(s.mpi.global_radius, "largest radius", "m");
      const auto [pair_history, wall_history] = std::visit(
          [](const auto& e) { return std::pair(e.pairs.history_size(), e.walls.history_size()); },
          s.engine);
      std::vector<RankBlock> blocks(get_count(in, sizeof(std::uint64_t), "rank block count"));
      if (blocks.empty())
        refuse("rank block count = 0 (a run has at least one rank)");
      for (std::size_t bi = 0; bi < blocks.size(); ++bi) {
        Bytes raw(get_count(in, 1, "rank block size"));
        in.get(std::span<std::byte>(raw));
        Unpacker block(raw);
        blocks[bi] = get_block(block, pair_history, wall_history);
        if (!block.done())
          refuse("rank block {} has {} bytes after its contact history", bi, block.remaining());
      }
      if (!in.done())
        refuse("{} bytes after the last rank block", in.remaining());
      check_particles(blocks, s.setup, s.dt, s.skin, s.next_id);
      if (s.mpi.global_count != 0 && s.mpi.global_count != count_particles(blocks))
        refuse("particle count at the last build = {}, but the rank blocks hold {}",
               s.mpi.global_count, count_particles(blocks));

      const int ranks = s.comm == nullptr ? 1 : s.comm->size();
      const int rank = s.comm == nullptr ? 0 : s.comm->rank();
      const bool same_layout = static_cast<std::size_t>(ranks) == blocks.size();
      RankBlock own;
      if (same_layout) {
        own = std::move(blocks[static_cast<std::size_t>(rank)]);
        if (s.comm != nullptr && decomposed) {
          s.mpi.decomposition = parallel::Decomposition::from_parts(
              s.setup.domain, std::move(bricks), std::move(tree));
          s.mpi.decomposed = true;
        }
      } else if (rank == 0) {
        own = merge(std::move(blocks)); // a fresh decomposition at the first build spreads them
      } else {
        own.pairs = HistoryRecords(blocks.empty() ? 0 : blocks[0].pairs.history_size);
        own.walls = HistoryRecords(blocks.empty() ? 0 : blocks[0].walls.history_size);
      }
      s.particles = std::move(own.particles);
      s.mass_out = own.mass_out;
      s.pair_contacts = static_cast<std::size_t>(own.pair_contacts);
      s.wall_contacts = static_cast<std::size_t>(own.wall_contacts);
      std::visit(
          [&](auto& e) {
            if (s.comm == nullptr) {
              parallel::import_pair_history(e.pairs, own.pairs);
              parallel::import_wall_history(e.walls, own.walls);
            }
          },
          s.engine);
      if (s.comm != nullptr) {
        s.mpi.restored_pairs = std::move(own.pairs);
        s.mpi.restored_walls = std::move(own.walls);
        s.mpi.has_restored = true;
      }
      s.changed = true;
      s.mpi.hold_decomposition = true;
      std::visit([](auto& e) { e.walls.search_all_next_build(); }, s.engine);
    } catch (const Refused& e) {
      // The checksum matched, yet no run writes this: refused as a case file's bad value is.
      throw InputError(key, fmt::format("'{}' is not a state a run can continue from: {}",
                                        checkpoint.string(), e.what()));
    } catch (const InternalError& e) {
      // The checksum matched, so the bytes are as written: by a chute whose layout differs.
      throw InputError(key, fmt::format("'{}' does not fit this chute's checkpoint layout ({})",
                                        checkpoint.string(), e.what()));
    }
  };
  if (s.comm == nullptr) {
    restore();
  } else {
    s.comm->collective(restore);
    s.mpi.global_count = s.comm->sum(static_cast<std::uint64_t>(s.particles.n_local));
  }
}

Simulation Simulation::restart(SimulationSetup setup, const std::filesystem::path& checkpoint,
                               std::vector<double>* caller_state) {
  Simulation sim(std::move(setup), nullptr, false);
  sim.load_checkpoint(checkpoint, caller_state);
  return sim;
}

Simulation Simulation::restart(SimulationSetup setup, const parallel::Communicator& comm,
                               const std::filesystem::path& checkpoint,
                               std::vector<double>* caller_state) {
  Simulation sim(std::move(setup), &comm, false);
  sim.load_checkpoint(checkpoint, caller_state);
  return sim;
}

} // namespace chute::dem
