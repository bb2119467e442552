#pragma once
// The MPI boundary of the DEM (docs/dem/parallel.md §1; docs/ARCHITECTURE.md, `dem/`). Everything
// outside dem/parallel/ talks to other ranks only through this wrapper, so no other header needs
// <mpi.h> (pimpl). Every member function is collective over the communicator (all ranks call it, in
// the same order) unless it says otherwise.

#include <cstddef>
#include <cstdint>
#include <exception>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace chute::dem::parallel {

/// A message: raw bytes (buffer.h packs and unpacks them).
using Bytes = std::vector<std::byte>;

/// RAII guard of the MPI library: initialises MPI unless it is already running and finalises it
/// on destruction if this guard initialised it. Create one in main(), before any Communicator;
/// destroy every Communicator before it.
class MpiEnvironment {
public:
  MpiEnvironment(int& argc, char**& argv);
  ~MpiEnvironment();
  MpiEnvironment(const MpiEnvironment&) = delete;
  MpiEnvironment& operator=(const MpiEnvironment&) = delete;

  /// True between MPI_Init and MPI_Finalize (not collective).
  static bool running();

private:
  bool owner_ = false;
};

class Communicator {
public:
  /// A private duplicate of MPI_COMM_WORLD, so our messages never meet a library's.
  static Communicator world();
  ~Communicator();
  Communicator(Communicator&&) noexcept;
  Communicator& operator=(Communicator&&) noexcept;

  /// Not collective.
  int rank() const;
  int size() const;

  void barrier() const;

  /// Reductions; every rank gets the result. Integer sums, min and max are exact and therefore
  /// bitwise identical on all ranks; a double sum is rounded in an order MPI chooses, so control
  /// flow must never branch on it (use allgather() and reduce locally, as imbalance() does).
  double sum(double v) const;
  double max(double v) const;
  double min(double v) const;
  std::uint64_t sum(std::uint64_t v) const;
  std::uint64_t max(std::uint64_t v) const;
  std::uint64_t min(std::uint64_t v) const;
  /// Element-wise, in place.
  void sum(std::span<double> v) const;
  void max(std::span<double> v) const;
  void min(std::span<double> v) const;
  void sum(std::span<std::uint64_t> v) const;
  /// True on every rank if it is true on some rank.
  bool any(bool v) const;

  /// One value per rank, in rank order, on every rank.
  std::vector<double> allgather(double v) const;
  /// Every rank's bytes, in rank order, on every rank.
  std::vector<Bytes> allgather(std::span<const std::byte> v) const;
  /// Copies root's bytes into every rank's `v` (same size on all ranks).
  void broadcast(std::span<std::byte> v, int root) const;

  /// All-to-all: send[r] goes to rank r (send.size() == size()); returns what every rank sent
  /// here, indexed by source rank.
  std::vector<Bytes> alltoall(const std::vector<Bytes>& send) const;

  /// Pairwise exchange with a symmetric set of peers (each peer lists this rank too): send[k] goes
  /// to peers[k], recv[k] is resized to and filled with what peers[k] sent. Sizes are exchanged
  /// first. Collective over the peers only.
  void exchange(std::span<const int> peers, const std::vector<Bytes>& send,
                std::vector<Bytes>& recv) const;
  /// As exchange(), with receive sizes already known (recv[k] has exactly the size peers[k]
  /// sends): one message per peer and direction, no allocation once warm. For per-step updates.
  void exchange_sized(std::span<const int> peers, std::span<const std::span<const std::byte>> send,
                      std::span<const std::span<std::byte>> recv) const;

  /// Collective error check. Runs f() (local work only: it must not communicate); if it throws on
  /// any rank, every rank throws the same error: the InputError (same key and detail) or
  /// NoSolution of the lowest failing rank; any other exception as InternalError "rank r: what".
  /// So an input error found on one rank stops all ranks cleanly with one message, never a hang.
  template <class F> void collective(F&& f) const {
    std::exception_ptr error;
    try {
      f();
    } catch (...) {
      error = std::current_exception();
    }
    rethrow_collective(error);
  }
  /// The check of collective(): `local` is this rank's exception or null.
  void rethrow_collective(const std::exception_ptr& local) const;

  /// For work that communicates (a time step): an exception escaping f() on one rank, while the
  /// others may be waiting for it, aborts the whole job with "chute: rank r: what" on stderr
  /// (MPI_Abort, exit code 1) instead of hanging.
  template <class F> void abort_on_error(F&& f) const {
    try {
      f();
    } catch (const std::exception& e) {
      abort(e.what());
    } catch (...) {
      abort("unknown exception");
    }
  }
  /// Prints "chute: rank r: message" to stderr and aborts every rank (not collective).
  [[noreturn]] void abort(const std::string& message) const;

private:
  struct Impl;
  explicit Communicator(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

} // namespace chute::dem::parallel
