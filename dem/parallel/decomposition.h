#pragma once
// Weighted recursive coordinate bisection (RCB) of the domain into one brick per rank
// (docs/dem/parallel.md §2), and the load-imbalance measure that decides when
// to cut again. A chute stream fills a small part of the box, so equal bricks would leave most
// ranks idle: cuts follow the weight (particle count or measured cost per particle).

#include "dem/parallel/communicator.h"
#include "dem/setup.h"
#include "dem/vec3.h"

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace chute::dem::parallel {

/// Squared distance from x to the closed box b (0 inside).
double distance2(const Box& b, const Vec3& x);
/// Squared distance between two closed boxes (0 if they touch or overlap).
double distance2(const Box& a, const Box& b);

struct RcbOptions {
  std::size_t bins = 64; ///< histogram bins per refinement round (>= 2)
  /// The phase model (docs/dem/parallel.md §2, "which edge to cut"). Ranks meet at every step and
  /// inside every list build, so a step costs the slowest rank's step work plus, at a build, the
  /// slowest rank's build work: two bricks of equal total weight can still wait on each other
  /// turn about. Given each particle's build part b_i of its weight (0 <= b_i <= w_i, at the
  /// build rate) or a halo width, every node cuts across each edge its particles span and keeps
  /// the cut with the least max_c(S_c / n_c) + max_c(B_c / n_c) over its two children c (S the
  /// step weight plus ghost_cost x the weight within `halo` of the cut on the other side, B the
  /// build weight, n the ranks); the longest edge wins ties. Neither given: the longest edge.
  std::span<const double> build_weight;
  double halo = 0.0;         ///< [m] the halo cutoff (particles this close to a cut become ghosts)
  double ghost_cost = 0.125; ///< a ghost's extra work per unit of its weight (§2)
};

/// One brick per rank. Brick r is a closed box; where two bricks share a face, a point on it
/// belongs to the upper one (the cut test is x < cut -> lower), and points outside the domain
/// belong to the brick nearest along the cut tree (owner() clamps them into the domain first).
class Decomposition {
public:
  /// The whole domain as one brick.
  explicit Decomposition(const Box& domain = {});

  /// Collective. Cuts `domain` into comm.size() bricks so that every brick holds about the same
  /// weight of this rank's particles x (all ranks' particles together): at each level the node's
  /// ranks n split into n/2 and n - n/2, the cut goes across the longest edge of the bounding box
  /// of the node's particles (or, with the phase model of RcbOptions, across the edge of least
  /// modelled time) at the position where the weight below it is closest to the target
  /// share (a brick's weight is within one particle weight of the mean for P a power of two;
  /// docs/dem/parallel.md §2). `weight` empty means one per particle; otherwise finite and > 0,
  /// one per particle. The cuts come from allreduced integer histograms (weights quantised to
  /// 2^-32 of the largest), so every rank computes bit-identical bricks, and the result depends
  /// only on the global set of particles, not on which rank holds which. Nodes without particles
  /// are halved geometrically.
  static Decomposition rcb(const Communicator& comm, const Box& domain, std::span<const Vec3> x,
                           std::span<const double> weight = {}, const RcbOptions& options = {});

  int ranks() const { return static_cast<int>(bricks_.size()); }
  const Box& domain() const { return domain_; }
  const Box& brick(int r) const { return bricks_[static_cast<std::size_t>(r)]; }
  const std::vector<Box>& bricks() const { return bricks_; }

  /// The rank owning a particle at x (not collective).
  int owner(const Vec3& x) const;
  /// Ranks other than r whose brick lies within `cutoff` of brick r, ascending. The relation is
  /// symmetric, so it gives both the ranks r sends ghosts to and the ranks it receives from.
  std::vector<int> neighbours(int r, double cutoff) const;

  /// One cut of the tree (exposed for tests and reports).
  struct Node {
    std::uint32_t axis = 0; ///< 0 = x, 1 = y, 2 = z
    double cut = 0.0;       ///< lower child: coordinate < cut
    std::int32_t lower = 0; ///< child node index, or -(rank + 1) for a brick
    std::int32_t upper = 0;
  };
  const std::vector<Node>& tree() const { return tree_; }

  /// A decomposition rebuilt from its parts, as a checkpoint stored them (domain(), bricks(),
  /// tree() of an earlier rcb()); not collective. Throws InternalError for parts that do not fit
  /// together (a child index or rank out of range).
  static Decomposition from_parts(const Box& domain, std::vector<Box> bricks,
                                  std::vector<Node> tree);

private:
  Box domain_;
  std::vector<Box> bricks_;
  std::vector<Node> tree_; ///< root at 0; empty for a single brick
};

/// Collective. Load imbalance max / mean of the per-rank weights (1 when every rank is idle),
/// computed from the gathered values so every rank gets the same bits.
double imbalance(const Communicator& comm, double local_weight);

/// Collective, same answer on every rank: imbalance(comm, local_weight) > threshold.
bool needs_rebalance(const Communicator& comm, double local_weight, double threshold);

/// Checks a user's rebalance threshold (finite, >= 1); InputError under `key` otherwise.
void check_rebalance_threshold(double threshold, const std::string& key);

} // namespace chute::dem::parallel
