#pragma once
// Gathers per-particle records from every rank, in id order (docs/dem/parallel.md §6.3): the one
// routine behind the stream insertion's neighbourhood (every rank), the gather of a parallel run's
// particles for output (rank 0) and the merge of a checkpoint's rank blocks (local). Sorting by
// the global id makes the result independent of the decomposition, which is what lets a parallel
// run place and write the same spheres as the serial run.

#include "dem/parallel/buffer.h"
#include "dem/parallel/communicator.h"
#include "dem/particles.h"

#include <algorithm>
#include <concepts>
#include <span>
#include <type_traits>
#include <vector>

namespace chute::dem::parallel {

/// A record that travels as raw bytes and is keyed by the particle's global id.
template <class Record>
concept IdRecord = std::is_trivially_copyable_v<Record> && std::default_initializable<Record> &&
    requires(const Record& r) {
  { r.id } -> std::convertible_to<ParticleId>;
};

/// Concatenates the parts in order and sorts the records by id. Ids are unique over a run's
/// owned particles, so the order is the same whatever the parts' order.
template <IdRecord Record>
std::vector<Record> merge_by_id(const std::vector<std::vector<Record>>& parts) {
  std::vector<Record> all;
  std::size_t n = 0;
  for (const auto& p : parts)
    n += p.size();
  all.reserve(n);
  for (const auto& p : parts)
    all.insert(all.end(), p.begin(), p.end());
  std::sort(all.begin(), all.end(), [](const Record& a, const Record& b) { return a.id < b.id; });
  return all;
}

/// Who receives a gather_by_id.
enum class GatherTo { root, all };

/// Collective. Every rank's `mine`, in id order, on rank 0 (`root`; the other ranks get none) or
/// on every rank (`all`).
template <IdRecord Record>
std::vector<Record> gather_by_id(const Communicator& comm, std::span<const Record> mine,
                                 GatherTo to) {
  Bytes bytes;
  Packer out(bytes);
  out.put(mine);
  std::vector<Bytes> received;
  if (to == GatherTo::all) {
    received = comm.allgather(std::span<const std::byte>(bytes));
  } else { // an all-to-all whose messages to the other ranks are empty
    std::vector<Bytes> send;
    send.reserve(static_cast<std::size_t>(comm.size()));
    send.push_back(std::move(bytes));
    send.resize(static_cast<std::size_t>(comm.size()));
    received = comm.alltoall(send);
  }
  if (to == GatherTo::root && comm.rank() != 0)
    return {};
  std::vector<std::vector<Record>> parts(received.size());
  for (std::size_t r = 0; r < received.size(); ++r) {
    CHUTE_REQUIRE(received[r].size() % sizeof(Record) == 0, "a gather message of part records");
    parts[r].resize(received[r].size() / sizeof(Record));
    Unpacker in(received[r]);
    in.get(std::span<Record>(parts[r]));
  }
  return merge_by_id(parts);
}

} // namespace chute::dem::parallel
