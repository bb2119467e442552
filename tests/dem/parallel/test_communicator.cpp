// The communicator wrapper on 1, 2 and 4 ranks: reductions against closed-form sums over the
// ranks, gathers, all-to-all and pairwise exchanges with rank-coded payloads, and the collective
// error check (an input error on one rank reaches every rank, with no hang).

#include "parallel_test_support.h"

#include "core/errors.h"
#include "dem/parallel/communicator.h"

#include <doctest/doctest.h>

#include <cstdint>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

using namespace chute::dem::parallel;
using chute::dem::parallel::test::comm;

namespace {

/// Byte j of the message from rank `from` to rank `to`.
std::byte code(int from, int to, std::size_t j) {
  return static_cast<std::byte>((31 * from + 7 * to + static_cast<int>(j)) & 0xFF);
}

Bytes message(int from, int to, std::size_t length) {
  Bytes b(length);
  for (std::size_t j = 0; j < length; ++j)
    b[j] = code(from, to, j);
  return b;
}

bool is_message(const Bytes& b, int from, int to, std::size_t length) {
  return b == message(from, to, length);
}

/// The alltoall test's message length from rank `from` to rank `to`: 2 to + from bytes.
std::size_t alltoall_length(int from, int to) {
  return 2 * static_cast<std::size_t>(to) + static_cast<std::size_t>(from);
}

/// The ring test's message length from rank `from`: 100 + 13 from bytes.
std::size_t ring_length(int from) {
  return 100 + 13 * static_cast<std::size_t>(from);
}

} // namespace

TEST_CASE("reductions over the ranks equal the closed-form sums") {
  const int r = comm().rank();
  const int P = comm().size();
  CAPTURE(r);
  const double Pd = P;
  // Σ_{r<P} (r + 1) = P (P + 1) / 2, Σ (r + 1)² = P (P + 1)(2P + 1) / 6.
  CHECK(comm().sum(r + 1.0) == doctest::Approx(Pd * (Pd + 1) / 2));
  CHECK(comm().max(r + 1.0) == Pd);
  CHECK(comm().min(r + 1.0) == 1.0);
  const auto ru = static_cast<std::uint64_t>(r);
  const auto Pu = static_cast<std::uint64_t>(P);
  CHECK(comm().sum((ru + 1) * (ru + 1)) == Pu * (Pu + 1) * (2 * Pu + 1) / 6);
  CHECK(comm().max(ru) == Pu - 1);
  CHECK(comm().min(ru + 10) == 10);
  std::vector<double> v{1.0, r * 1.0, -r * 1.0};
  comm().sum(std::span<double>(v));
  CHECK(v[0] == Pd);
  CHECK(v[1] == doctest::Approx(Pd * (Pd - 1) / 2));
  std::vector<double> mx{-r * 1.0, r * 2.0};
  comm().max(std::span<double>(mx));
  CHECK(mx[0] == 0.0);
  CHECK(mx[1] == 2.0 * (Pd - 1));
  comm().min(std::span<double>(mx)); // already equal on all ranks
  CHECK(mx[1] == 2.0 * (Pd - 1));
  std::vector<std::uint64_t> c{ru, 1};
  comm().sum(std::span<std::uint64_t>(c));
  CHECK(c[0] == Pu * (Pu - 1) / 2);
  CHECK(c[1] == Pu);
  CHECK(comm().any(r == P - 1));
  CHECK_FALSE(comm().any(false));
}

TEST_CASE("gathers and broadcast deliver every rank's values in rank order") {
  const int r = comm().rank();
  const int P = comm().size();
  CAPTURE(r);
  const std::vector<double> g = comm().allgather(1.5 * r);
  REQUIRE(g.size() == static_cast<std::size_t>(P));
  for (int s = 0; s < P; ++s)
    CHECK(g[static_cast<std::size_t>(s)] == 1.5 * s);
  // Rank s contributes s + 1 bytes (rank 0 one byte; lengths differ on purpose).
  const Bytes mine = message(r, -1, static_cast<std::size_t>(r) + 1);
  const std::vector<Bytes> all = comm().allgather(mine);
  REQUIRE(all.size() == static_cast<std::size_t>(P));
  for (int s = 0; s < P; ++s)
    CHECK(is_message(all[static_cast<std::size_t>(s)], s, -1, static_cast<std::size_t>(s) + 1));
  Bytes b = r == P - 1 ? message(P - 1, 0, 9) : Bytes(9);
  comm().broadcast(b, P - 1);
  CHECK(is_message(b, P - 1, 0, 9));
}

TEST_CASE("alltoall sends buffer s of every rank to rank s") {
  const int r = comm().rank();
  const int P = comm().size();
  CAPTURE(r);
  std::vector<Bytes> send(static_cast<std::size_t>(P));
  for (int s = 0; s < P; ++s) // length 2 s + r, so some are empty (0 -> 0)
    send[static_cast<std::size_t>(s)] = message(r, s, alltoall_length(r, s));
  const std::vector<Bytes> recv = comm().alltoall(send);
  REQUIRE(recv.size() == static_cast<std::size_t>(P));
  for (int s = 0; s < P; ++s)
    CHECK(is_message(recv[static_cast<std::size_t>(s)], s, r, alltoall_length(s, r)));
}

TEST_CASE("pairwise exchange with ring neighbours, with and without known sizes") {
  const int r = comm().rank();
  const int P = comm().size();
  CAPTURE(r);
  std::set<int> ring;
  if (P > 1) {
    ring.insert((r + 1) % P);
    ring.insert((r + P - 1) % P);
  }
  const std::vector<int> peers(ring.begin(), ring.end());
  std::vector<Bytes> send;
  send.reserve(peers.size());
  for (const int s : peers)
    send.push_back(message(r, s, ring_length(r)));
  std::vector<Bytes> recv;
  comm().exchange(peers, send, recv);
  REQUIRE(recv.size() == peers.size());
  for (std::size_t k = 0; k < peers.size(); ++k)
    CHECK(is_message(recv[k], peers[k], r, ring_length(peers[k])));

  // Same messages into pre-sized buffers.
  std::vector<Bytes> into(peers.size());
  std::vector<std::span<const std::byte>> out_spans;
  std::vector<std::span<std::byte>> in_spans;
  for (std::size_t k = 0; k < peers.size(); ++k) {
    into[k].resize(ring_length(peers[k]));
    out_spans.emplace_back(send[k]);
    in_spans.emplace_back(into[k]);
  }
  comm().exchange_sized(peers, out_spans, in_spans);
  for (std::size_t k = 0; k < peers.size(); ++k)
    CHECK(is_message(into[k], peers[k], r, ring_length(peers[k])));
}

TEST_CASE("an input error on rank 1 only is reported on every rank, without a hang") {
  const int r = comm().rank();
  const int P = comm().size();
  const int failing = std::min(1, P - 1);
  CAPTURE(r);
  const std::string key = "dem.insert[0].radius";
  const std::string detail = "= -0.01 m is out of range (expected > 0 m)";
  bool caught = false;
  try {
    comm().collective([&] {
      if (r == failing)
        throw chute::InputError(key, detail);
    });
  } catch (const chute::InputError& e) {
    caught = true;
    CHECK(e.key() == key);
    CHECK(e.detail() == detail);
    CHECK(std::string(e.what()) == key + " " + detail);
  }
  CHECK(caught);
  // Every rank left the check: the communicator is still in step.
  CHECK(comm().sum(std::uint64_t{1}) == static_cast<std::uint64_t>(P));
}

TEST_CASE("collective errors: lowest failing rank wins, other errors name the rank, none is none") {
  const int r = comm().rank();
  const int P = comm().size();
  CAPTURE(r);
  // Every rank fails with its own key: all report rank 0's.
  try {
    comm().collective([&] { throw chute::InputError("key.rank" + std::to_string(r), "= bad"); });
    CHECK(false);
  } catch (const chute::InputError& e) {
    CHECK(e.key() == "key.rank0");
  }
  // A bug on the last rank becomes an InternalError naming that rank and the particle.
  try {
    comm().collective([&] {
      if (r == P - 1)
        throw std::runtime_error("particle 42 has a non-finite position");
    });
    CHECK(false);
  } catch (const chute::InternalError& e) {
    CHECK(std::string(e.what()) ==
          "rank " + std::to_string(P - 1) + ": particle 42 has a non-finite position");
  }
  try {
    comm().collective([&] {
      if (r == 0)
        throw chute::NoSolution("the stream misses the plate");
    });
    CHECK(false);
  } catch (const chute::NoSolution& e) {
    CHECK(std::string(e.what()) == "the stream misses the plate");
  }
  CHECK_NOTHROW(comm().collective([] {}));
}
