// Checkpoint and restart of a Simulation (docs/dem/checkpoint.md): the state is packed into one
// payload (a case fingerprint, the shared state every rank holds alike, then one block per rank)
// that dem/io/checkpoint_file frames and writes atomically.

#include "core/errors.h"
#include "dem/io/checkpoint_file.h"
#include "dem/parallel/buffer.h"
#include "dem/parallel/communicator.h"
#include "dem/simulation.h"
#include "dem/simulation_state.h"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>
#include <sstream>
#include <tuple>

namespace chute::dem {
namespace {

using parallel::Bytes;
using parallel::HistoryRecords;
using parallel::Packer;
using parallel::Unpacker;

constexpr const char* key = "--restart";

void put_string(Packer& out, const std::string& s) {
  out.put(static_cast<std::uint64_t>(s.size()));
  out.put(std::span<const char>(s.data(), s.size()));
}

std::string get_string(Unpacker& in) {
  std::string s(static_cast<std::size_t>(in.get<std::uint64_t>()), '\0');
  in.get(std::span<char>(s.data(), s.size()));
  return s;
}

template <class T> void put_vector(Packer& out, const std::vector<T>& v, std::size_t n) {
  out.put(std::span<const T>(v.data(), n));
}

template <class T> std::vector<T> get_vector(Unpacker& in, std::size_t n) {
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

HistoryRecords get_records(Unpacker& in) {
  HistoryRecords r(static_cast<std::size_t>(in.get<std::uint64_t>()));
  const auto n = static_cast<std::size_t>(in.get<std::uint64_t>());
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
};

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
}

Fingerprint get_fingerprint(Unpacker& in) {
  Fingerprint f;
  f.law = get_string(in);
  f.species.resize(static_cast<std::size_t>(in.get<std::uint64_t>()));
  for (auto& s : f.species)
    s = get_string(in);
  f.time_step = in.get<double>();
  f.domain = in.get<Box>();
  f.triangles = in.get<std::uint64_t>();
  f.planes = in.get<std::uint64_t>();
  f.streams = in.get<std::uint64_t>();
  f.packs = in.get<std::uint64_t>();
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

RankBlock get_block(Unpacker& in) {
  RankBlock b;
  b.mass_out = in.get<double>();
  b.pair_contacts = in.get<std::uint64_t>();
  b.wall_contacts = in.get<std::uint64_t>();
  const auto n = static_cast<std::size_t>(in.get<std::uint64_t>());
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
  b.pairs = get_records(in);
  b.walls = get_records(in);
  return b;
}

/// Every block's particles in one store, sorted by id, and their records (a pair that crossed
/// a rank boundary was listed on both ranks: kept once).
RankBlock merge(std::vector<RankBlock> blocks) {
  RankBlock all;
  std::vector<std::pair<ParticleId, std::pair<std::size_t, std::size_t>>> order;
  for (std::size_t b = 0; b < blocks.size(); ++b)
    for (std::size_t i = 0; i < blocks[b].particles.n_local; ++i)
      order.push_back({blocks[b].particles.id[i], {b, i}});
  std::sort(order.begin(), order.end());
  for (const auto& [pid, at] : order) {
    const ParticleStore& p = blocks[at.first].particles;
    const std::size_t i = at.second;
    const std::size_t k =
        all.particles.add_local(pid, p.species[i], p.radius[i], p.mass[i], p.position[i],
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
      },
      s.engine);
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
    out.put(static_cast<std::uint8_t>(s.decomposed ? 1 : 0));
    out.put(static_cast<std::uint64_t>(s.decomposition.bricks().size()));
    put_vector(out, s.decomposition.bricks(), s.decomposition.bricks().size());
    // Field by field: a Node has padding, whose bytes would make equal states differ on disk.
    out.put(static_cast<std::uint64_t>(s.decomposition.tree().size()));
    for (const parallel::Decomposition::Node& node : s.decomposition.tree()) {
      out.put(node.axis);
      out.put(node.cut);
      out.put(node.lower);
      out.put(node.upper);
    }
    out.put(s.rebalances);
    out.put(s.last_rebalance_step);
    out.put(s.global_count);
    out.put(s.global_radius);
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
  s.hold_decomposition = true;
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
      s.builds = in.get<std::uint64_t>();
      s.next_id = in.get<ParticleId>();
      s.mass_inserted = in.get<double>();
      s.setup.gravity = in.get<Vec3>();
      std::istringstream rng(get_string(in));
      rng >> s.rng;
      for (StreamInserter& st : s.streams)
        st.restore(in.get<StreamInserter::State>());
      WallSet& w = s.walls;
      CHUTE_REQUIRE(in.get<std::uint64_t>() == w.part_count(), "wall part count");
      for (std::size_t part = 0; part < w.part_count(); ++part) {
        const auto n = static_cast<std::size_t>(in.get<std::uint64_t>());
        const std::uint32_t v0 = w.part_vertex_begin[part];
        CHUTE_REQUIRE(n == (w.part_moving[part] != 0 ? w.part_vertex_begin[part + 1] - v0 : 0U),
                      "moving wall vertex count");
        const std::vector<Vec3> moved = get_vector<Vec3>(in, n);
        std::copy(moved.begin(), moved.end(), w.vertex.begin() + v0);
      }
      w.part_motion = get_vector<RigidMotion>(in, w.part_count());
      w.part_surface_axis = get_vector<Vec3>(in, w.part_count());
      w.part_surface_linear = get_vector<Vec3>(in, w.part_count());
      w.part_surface_angular = get_vector<Vec3>(in, w.part_count());
      w.travel = in.get<double>();
      w.version = in.get<std::uint64_t>();
      for (std::size_t part = 0; part < w.part_count(); ++part)
        if (w.part_moving[part] != 0)
          w.refresh_geometry(part);
      const auto n_caller = static_cast<std::size_t>(in.get<std::uint64_t>());
      std::vector<double> caller = get_vector<double>(in, n_caller);
      if (caller_state != nullptr)
        *caller_state = std::move(caller);
      const bool decomposed = in.get<std::uint8_t>() != 0;
      auto bricks = get_vector<Box>(in, static_cast<std::size_t>(in.get<std::uint64_t>()));
      std::vector<parallel::Decomposition::Node> tree(
          static_cast<std::size_t>(in.get<std::uint64_t>()));
      for (parallel::Decomposition::Node& node : tree) {
        node.axis = in.get<std::uint32_t>();
        node.cut = in.get<double>();
        node.lower = in.get<std::int32_t>();
        node.upper = in.get<std::int32_t>();
      }
      s.rebalances = in.get<std::uint64_t>();
      s.last_rebalance_step = in.get<std::uint64_t>();
      s.global_count = in.get<std::uint64_t>();
      s.global_radius = in.get<double>();
      std::vector<RankBlock> blocks(static_cast<std::size_t>(in.get<std::uint64_t>()));
      for (RankBlock& b : blocks) {
        const auto bytes = static_cast<std::size_t>(in.get<std::uint64_t>());
        Bytes raw(bytes);
        in.get(std::span<std::byte>(raw));
        Unpacker block(raw);
        b = get_block(block);
        CHUTE_REQUIRE(block.done(), "checkpoint rank block has trailing bytes");
      }
      CHUTE_REQUIRE(in.done(), "checkpoint has trailing bytes");

      const int ranks = s.comm == nullptr ? 1 : s.comm->size();
      const int rank = s.comm == nullptr ? 0 : s.comm->rank();
      const bool same_layout = static_cast<std::size_t>(ranks) == blocks.size();
      RankBlock own;
      if (same_layout) {
        own = std::move(blocks[static_cast<std::size_t>(rank)]);
        if (s.comm != nullptr && decomposed) {
          s.decomposition = parallel::Decomposition::from_parts(s.setup.domain, std::move(bricks),
                                                                std::move(tree));
          s.decomposed = true;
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
            CHUTE_REQUIRE(own.pairs.history_size == e.pairs.history_size() &&
                              own.walls.history_size == e.walls.history_size(),
                          "checkpoint history records of another length");
            if (s.comm == nullptr) {
              parallel::import_pair_history(e.pairs, own.pairs);
              parallel::import_wall_history(e.walls, own.walls);
            }
          },
          s.engine);
      if (s.comm != nullptr) {
        s.restored_pairs = std::move(own.pairs);
        s.restored_walls = std::move(own.walls);
        s.has_restored = true;
      }
      s.changed = true;
      s.hold_decomposition = true;
      std::visit([](auto& e) { e.walls.search_all_next_build(); }, s.engine);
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
    s.global_count = s.comm->sum(static_cast<std::uint64_t>(s.particles.n_local));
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
