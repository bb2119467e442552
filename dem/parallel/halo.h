#pragma once
// Ghost (halo) particles: the communication plan that copies every owned particle within the
// ghost cut-off of another rank's brick to that rank, and the per-step forward update of those
// copies (docs/dem/parallel.md §3). With newton off each rank then computes
// every pair that touches one of its owned particles; no forces travel back.

#include "dem/parallel/communicator.h"
#include "dem/parallel/decomposition.h"
#include "dem/particles.h"

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace chute::dem::parallel {

/// Size of the halo of this rank, for the weak-scaling model (bench/README.md).
struct HaloStats {
  std::size_t neighbours = 0;  ///< ranks exchanged with (messages per forward, each way)
  std::size_t ghosts_sent = 0; ///< copies of owned particles held by other ranks
  std::size_t ghosts_received = 0;
  std::size_t bytes_per_forward = 0; ///< sent per forward update
};

class Halo {
public:
  Halo() = default;
  // The forward buffers are viewed through spans into this object: copying would alias them.
  Halo(const Halo&) = delete;
  Halo& operator=(const Halo&) = delete;
  Halo(Halo&&) noexcept = default;
  Halo& operator=(Halo&&) noexcept = default;

  /// Collective. Drops p's ghosts and appends, as ghosts, a copy of every particle owned by
  /// another rank s whose centre lies within `cutoff` of this rank's brick (closed-box distance;
  /// faces, edges and corners alike, whatever the bricks' arrangement). The cut-off must cover
  /// the neighbour list's reach: cutoff >= f_c 2 R_max + skin over all ranks. Owned particles
  /// must lie in their own brick (call migrate() first). Ghosts come in ascending sender rank,
  /// each sender's in its store order.
  void build(const Communicator& comm, const Decomposition& d, double cutoff, ParticleStore& p);

  /// Collective. Copies position, velocity, angular velocity and surface liquid of every
  /// original into its ghosts, by the plan of the last build(). Between the two the owned
  /// particles must keep their order and the ghosts must not change.
  void forward(const Communicator& comm, ParticleStore& p);

  std::span<const int> neighbours() const { return peers_; }
  HaloStats stats() const;

  /// Doubles per ghost in a forward update: x, v, ω (3 each) and s.
  static constexpr std::size_t forward_doubles = 10;

private:
  bool built_ = false;
  std::size_t n_local_ = 0;
  std::size_t n_ghost_ = 0;
  std::vector<int> peers_;
  // Per peer: owned store indices sent to it, and where its ghosts start in the store.
  std::vector<std::vector<std::uint32_t>> send_index_;
  std::vector<std::size_t> recv_begin_;
  std::vector<std::size_t> recv_count_;
  // Forward buffers (sized at build; no allocation per step).
  std::vector<std::vector<double>> send_values_;
  std::vector<std::vector<double>> recv_values_;
  std::vector<std::span<const std::byte>> send_bytes_;
  std::vector<std::span<std::byte>> recv_bytes_;
};

} // namespace chute::dem::parallel
