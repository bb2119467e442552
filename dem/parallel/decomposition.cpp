#include "dem/parallel/decomposition.h"

#include "core/errors.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace chute::dem::parallel {
namespace {

double coord(const Vec3& x, std::uint32_t axis) {
  return axis == 0 ? x.x : (axis == 1 ? x.y : x.z);
}

void set_coord(Vec3& x, std::uint32_t axis, double v) {
  (axis == 0 ? x.x : (axis == 1 ? x.y : x.z)) = v;
}

Vec3 clamp_into(const Box& b, const Vec3& x) {
  return {std::clamp(x.x, b.lo.x, b.hi.x), std::clamp(x.y, b.lo.y, b.hi.y),
          std::clamp(x.z, b.lo.z, b.hi.z)};
}

std::uint32_t longest_axis(const Vec3& extent) {
  std::uint32_t axis = 0;
  if (extent.y > extent.x)
    axis = 1;
  if (extent.z > coord(extent, axis))
    axis = 2;
  return axis;
}

double gap(double lo, double hi, double v) {
  return v < lo ? lo - v : (v > hi ? v - hi : 0.0);
}

double gap(double alo, double ahi, double blo, double bhi) {
  return blo > ahi ? blo - ahi : (alo > bhi ? alo - bhi : 0.0);
}

/// A node of the RCB level being cut.
struct Work {
  Box box;
  int rank_begin = 0;
  int ranks = 0;
  std::int32_t parent = -1; ///< tree node whose child this is (-1: root)
  bool upper_side = false;
  std::uint32_t axis = 0; ///< the cut chosen
  double cut = 0.0;
  std::size_t first_search = 0; ///< this node's searches: [first_search, first_search + searches)
  std::size_t searches = 0;
  /// The ranks of the lower child, the lower half rounded down, and of the upper child.
  int lower_ranks() const { return ranks / 2; }
  int upper_ranks() const { return ranks - lower_ranks(); }
};

/// The search for one node's cut across one axis.
struct Search {
  std::size_t node = 0;
  std::uint32_t axis = 0;
  bool resolved = false;
  double cut = 0.0;
  double a = 0.0; ///< search range [a, b) along the axis
  double b = 0.0;
  std::uint64_t below = 0; ///< weight of the node's particles with coordinate < a
  double target = 0.0;     ///< weight the lower child should get
};

constexpr int max_rounds = 16;

} // namespace

double distance2(const Box& b, const Vec3& x) {
  const double dx = gap(b.lo.x, b.hi.x, x.x);
  const double dy = gap(b.lo.y, b.hi.y, x.y);
  const double dz = gap(b.lo.z, b.hi.z, x.z);
  return dx * dx + dy * dy + dz * dz;
}

double distance2(const Box& a, const Box& b) {
  const double dx = gap(a.lo.x, a.hi.x, b.lo.x, b.hi.x);
  const double dy = gap(a.lo.y, a.hi.y, b.lo.y, b.hi.y);
  const double dz = gap(a.lo.z, a.hi.z, b.lo.z, b.hi.z);
  return dx * dx + dy * dy + dz * dz;
}

Decomposition::Decomposition(const Box& domain) : domain_(domain), bricks_{domain} {}

Decomposition Decomposition::rcb(const Communicator& comm, const Box& domain,
                                 std::span<const Vec3> x, std::span<const double> weight,
                                 const RcbOptions& options) {
  CHUTE_REQUIRE(options.bins >= 2, "RCB needs at least 2 histogram bins");
  CHUTE_REQUIRE(weight.empty() || weight.size() == x.size(), "RCB needs one weight per particle");
  CHUTE_REQUIRE(options.build_weight.empty() || options.build_weight.size() == weight.size(),
                "RCB build weights need one weight per particle");
  CHUTE_REQUIRE(options.halo >= 0.0 && std::isfinite(options.halo) && options.ghost_cost >= 0.0 &&
                    std::isfinite(options.ghost_cost),
                "RCB halo and ghost cost must be finite and >= 0");
  CHUTE_REQUIRE(domain.hi.x >= domain.lo.x && domain.hi.y >= domain.lo.y &&
                    domain.hi.z >= domain.lo.z,
                "RCB domain has min > max");
  Decomposition d(domain);
  const int P = comm.size();
  const std::size_t n = x.size();
  const std::size_t B = options.bins;

  // Integer weights: exact sums, so every rank sees the same histograms whatever the order.
  double w_max = 0.0;
  for (const double w : weight) {
    CHUTE_REQUIRE(std::isfinite(w) && w > 0.0, "RCB weights must be finite and > 0");
    w_max = std::max(w_max, w);
  }
  w_max = comm.max(w_max);
  std::vector<std::uint64_t> q(n, 1);
  if (!weight.empty())
    for (std::size_t i = 0; i < n; ++i)
      q[i] = std::max<std::uint64_t>(
          1, static_cast<std::uint64_t>(std::llround(std::ldexp(weight[i] / w_max, 32))));
  const std::span<const double> build = options.build_weight;
  const bool phases = !build.empty() || options.halo > 0.0;
  std::vector<std::uint64_t> qb(phases ? n : 0, 0);
  for (std::size_t i = 0; i < build.size(); ++i) {
    CHUTE_REQUIRE(build[i] >= 0.0 && build[i] <= weight[i], "RCB build weights must lie in [0, w]");
    qb[i] =
        std::min(q[i], static_cast<std::uint64_t>(std::llround(std::ldexp(build[i] / w_max, 32))));
  }
  if (P == 1)
    return d;

  std::vector<Vec3> xc(n);
  for (std::size_t i = 0; i < n; ++i)
    xc[i] = clamp_into(domain, x[i]);
  std::vector<std::int32_t> node_of(n, 0); // index into `level`, -1 once in a brick

  d.bricks_.assign(static_cast<std::size_t>(P), Box{});
  std::vector<Work> level(1);
  level[0].box = domain;
  level[0].ranks = P;
  constexpr double inf = std::numeric_limits<double>::infinity();

  while (!level.empty()) {
    const std::size_t A = level.size();

    // Bounding box of each node's particles: min of (x, -x).
    std::vector<double> bb(6 * A, inf);
    for (std::size_t i = 0; i < n; ++i) {
      if (node_of[i] < 0)
        continue;
      double* b = bb.data() + 6 * static_cast<std::size_t>(node_of[i]);
      const Vec3& p = xc[i];
      b[0] = std::min(b[0], p.x);
      b[1] = std::min(b[1], p.y);
      b[2] = std::min(b[2], p.z);
      b[3] = std::min(b[3], -p.x);
      b[4] = std::min(b[4], -p.y);
      b[5] = std::min(b[5], -p.z);
    }
    comm.min(bb);

    // The searches of this level: across the longest edge of each node's particles or, with a
    // phase model, across every edge they span, to be scored once resolved.
    std::vector<Search> search;
    for (std::size_t k = 0; k < A; ++k) {
      Work& w = level[k];
      w.first_search = search.size();
      w.searches = 0;
      const double* b = bb.data() + 6 * k;
      if (b[0] == inf) { // no particles: halve geometrically
        const double frac = static_cast<double>(w.lower_ranks()) / static_cast<double>(w.ranks);
        w.axis = longest_axis(w.box.hi - w.box.lo);
        const double lo = coord(w.box.lo, w.axis), hi = coord(w.box.hi, w.axis);
        w.cut = lo + (hi - lo) * frac;
        continue;
      }
      const Vec3 lo{b[0], b[1], b[2]};
      const Vec3 hi{-b[3], -b[4], -b[5]};
      const Vec3 extent = hi - lo;
      const bool point = extent.x == 0.0 && extent.y == 0.0 && extent.z == 0.0;
      const std::uint32_t longest =
          point ? longest_axis(w.box.hi - w.box.lo) : longest_axis(extent);
      // The longest edge first: it wins ties.
      for (std::uint32_t axis : {longest, (longest + 1) % 3, (longest + 2) % 3}) {
        if (axis != longest && (!phases || coord(extent, axis) == 0.0))
          continue;
        Search sr;
        sr.node = k;
        sr.axis = axis;
        sr.a = coord(lo, axis);
        sr.b = std::nextafter(coord(hi, axis), inf);
        sr.target = -1.0; // set from the first histogram
        search.push_back(sr);
        ++w.searches;
      }
    }

    // Refine every unresolved search at once: one allreduce per round.
    std::vector<double> edges;
    std::vector<std::uint64_t> hist;
    std::vector<std::size_t> open;
    std::vector<std::int32_t> slot_of(search.size(), -1);
    for (int round = 0; round < max_rounds; ++round) {
      open.clear();
      for (std::size_t k = 0; k < search.size(); ++k)
        if (!search[k].resolved) {
          slot_of[k] = static_cast<std::int32_t>(open.size());
          open.push_back(k);
        } else {
          slot_of[k] = -1;
        }
      if (open.empty())
        break;
      const std::size_t U = open.size();
      edges.assign(U * (B + 1), 0.0);
      for (std::size_t s = 0; s < U; ++s) {
        const Search& w = search[open[s]];
        double* e = edges.data() + s * (B + 1);
        for (std::size_t j = 0; j < B; ++j)
          e[j] = w.a + (w.b - w.a) * (static_cast<double>(j) / static_cast<double>(B));
        e[B] = w.b;
      }
      hist.assign(U * 2 * B, 0);
      for (std::size_t i = 0; i < n; ++i) {
        if (node_of[i] < 0)
          continue;
        const Work& node = level[static_cast<std::size_t>(node_of[i])];
        for (std::size_t t = node.first_search; t < node.first_search + node.searches; ++t) {
          const std::int32_t s = slot_of[t];
          if (s < 0)
            continue;
          const auto su = static_cast<std::size_t>(s);
          const Search& w = search[t];
          const double v = coord(xc[i], w.axis);
          if (v < w.a || v >= w.b)
            continue;
          const double* e = edges.data() + su * (B + 1);
          const auto j = static_cast<std::size_t>(std::upper_bound(e, e + B + 1, v) - e) - 1;
          hist[su * 2 * B + j] += q[i];
          hist[su * 2 * B + B + j] += 1;
        }
      }
      comm.sum(hist);

      const bool last = round + 1 == max_rounds;
      for (std::size_t s = 0; s < U; ++s) {
        Search& w = search[open[s]];
        const Work& node = level[w.node];
        const std::uint64_t* wh = hist.data() + s * 2 * B;
        const std::uint64_t* ch = wh + B;
        const double* e = edges.data() + s * (B + 1);
        if (w.target < 0.0) { // first round: every particle of the node is in the range
          std::uint64_t total = 0;
          for (std::size_t j = 0; j < B; ++j)
            total += wh[j];
          w.target = static_cast<double>(total) * static_cast<double>(node.lower_ranks()) /
                     static_cast<double>(node.ranks);
        }
        // The bin where the running weight reaches the target.
        std::uint64_t cum = w.below;
        std::size_t k = 0;
        for (; k + 1 < B; ++k) {
          if (static_cast<double>(cum + wh[k]) >= w.target)
            break;
          cum += wh[k];
        }
        const double lo = e[k], hi = e[k + 1];
        const double scale = std::max(
            {std::abs(lo), std::abs(hi), coord(domain.hi, w.axis) - coord(domain.lo, w.axis)});
        const bool split = ch[k] > 1 && hi - lo > 1e-12 * scale && !last;
        if (split) {
          w.a = lo;
          w.b = hi;
          w.below = cum;
          continue;
        }
        // One particle (or a stack at one coordinate) left in the bin: put it on the side that
        // brings the lower weight closer to the target.
        const double below_lo = std::abs(static_cast<double>(cum) - w.target);
        const double below_hi = std::abs(static_cast<double>(cum + wh[k]) - w.target);
        w.cut = below_lo <= below_hi ? lo : hi;
        w.cut = std::clamp(w.cut, coord(node.box.lo, w.axis), coord(node.box.hi, w.axis));
        w.resolved = true;
      }
    }

    // Score each node's cuts by the modelled time of a step (options.phases, docs/dem/parallel.md
    // §2) and keep the best; without a model the node has just the one.
    std::vector<std::uint64_t> sums;
    if (phases) {
      // Per search: weight and build weight below the cut and in the node, and the weight within
      // the halo below and above the cut (the ghosts each side receives). Integers: exact.
      constexpr std::size_t F = 6;
      sums.assign(F * search.size(), 0);
      for (std::size_t i = 0; i < n; ++i) {
        if (node_of[i] < 0)
          continue;
        const Work& node = level[static_cast<std::size_t>(node_of[i])];
        for (std::size_t t = node.first_search; t < node.first_search + node.searches; ++t) {
          const Search& w = search[t];
          const double v = coord(xc[i], w.axis);
          std::uint64_t* f = sums.data() + F * t;
          const bool below = v < w.cut;
          f[0] += below ? q[i] : 0U;
          f[1] += below ? qb[i] : 0U;
          f[2] += q[i];
          f[3] += qb[i];
          f[4] += below && v >= w.cut - options.halo ? q[i] : 0U;
          f[5] += !below && v < w.cut + options.halo ? q[i] : 0U;
        }
      }
      comm.sum(sums);
      const auto real = [](std::uint64_t v) { return static_cast<double>(v); };
      for (std::size_t k = 0; k < A; ++k) {
        Work& w = level[k];
        const auto nl = static_cast<double>(w.lower_ranks());
        const auto nu = static_cast<double>(w.upper_ranks());
        double best = inf;
        for (std::size_t t = w.first_search; t < w.first_search + w.searches; ++t) {
          const std::uint64_t* f = sums.data() + F * t;
          const double build_lo = real(f[1]), build_hi = real(f[3] - f[1]);
          const double step_lo = real(f[0] - f[1]) + options.ghost_cost * real(f[5]);
          const double step_hi =
              real(f[2] - f[0] - (f[3] - f[1])) + options.ghost_cost * real(f[4]);
          const double time =
              std::max(step_lo / nl, step_hi / nu) + std::max(build_lo / nl, build_hi / nu);
          if (time < best) {
            best = time;
            w.axis = search[t].axis;
            w.cut = search[t].cut;
          }
        }
      }
    } else {
      for (std::size_t k = 0; k < A; ++k)
        if (level[k].searches > 0) {
          level[k].axis = search[level[k].first_search].axis;
          level[k].cut = search[level[k].first_search].cut;
        }
    }

    // Record the cuts, make the children, move the particles down.
    std::vector<Work> next;
    std::vector<std::int32_t> lower_of(A, -1), upper_of(A, -1);
    for (std::size_t k = 0; k < A; ++k) {
      const Work& w = level[k];
      const auto t = static_cast<std::int32_t>(d.tree_.size());
      d.tree_.push_back({w.axis, w.cut, 0, 0});
      if (w.parent >= 0) {
        Node& parent = d.tree_[static_cast<std::size_t>(w.parent)];
        (w.upper_side ? parent.upper : parent.lower) = t;
      }
      const int nl = w.lower_ranks();
      Work lower, upper;
      lower.box = w.box;
      upper.box = w.box;
      set_coord(lower.box.hi, w.axis, w.cut);
      set_coord(upper.box.lo, w.axis, w.cut);
      lower.rank_begin = w.rank_begin;
      lower.ranks = nl;
      upper.rank_begin = w.rank_begin + nl;
      upper.ranks = w.upper_ranks();
      lower.parent = upper.parent = t;
      upper.upper_side = true;
      for (Work* c : {&lower, &upper}) {
        Node& self = d.tree_[static_cast<std::size_t>(t)];
        std::int32_t& link = c->upper_side ? self.upper : self.lower;
        if (c->ranks == 1) {
          d.bricks_[static_cast<std::size_t>(c->rank_begin)] = c->box;
          link = -(c->rank_begin + 1);
          (c->upper_side ? upper_of : lower_of)[k] = -1;
        } else {
          (c->upper_side ? upper_of : lower_of)[k] = static_cast<std::int32_t>(next.size());
          next.push_back(*c);
        }
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (node_of[i] < 0)
        continue;
      const auto k = static_cast<std::size_t>(node_of[i]);
      const Work& w = level[k];
      node_of[i] = coord(xc[i], w.axis) < w.cut ? lower_of[k] : upper_of[k];
    }
    level.swap(next);
  }
  return d;
}

Decomposition Decomposition::from_parts(const Box& domain, std::vector<Box> bricks,
                                        std::vector<Node> tree) {
  CHUTE_REQUIRE(!bricks.empty(), "a decomposition has at least one brick");
  CHUTE_REQUIRE(!tree.empty() || bricks.size() == 1, "several bricks need a tree");
  // Children come after their parent, so owner() always terminates.
  const auto fits = [&](std::int32_t child, std::size_t parent) {
    return child < 0 ? static_cast<std::size_t>(-(child + 1)) < bricks.size()
                     : static_cast<std::size_t>(child) < tree.size() &&
                           static_cast<std::size_t>(child) > parent;
  };
  for (std::size_t k = 0; k < tree.size(); ++k)
    CHUTE_REQUIRE(tree[k].axis < 3 && fits(tree[k].lower, k) && fits(tree[k].upper, k),
                  "decomposition tree out of range");
  Decomposition d(domain);
  d.bricks_ = std::move(bricks);
  d.tree_ = std::move(tree);
  return d;
}

int Decomposition::owner(const Vec3& x) const {
  if (tree_.empty())
    return 0;
  const Vec3 p = clamp_into(domain_, x);
  std::size_t node = 0;
  for (;;) {
    const Node& t = tree_[node];
    const std::int32_t child = coord(p, t.axis) < t.cut ? t.lower : t.upper;
    if (child < 0)
      return -child - 1;
    node = static_cast<std::size_t>(child);
  }
}

std::vector<int> Decomposition::neighbours(int r, double cutoff) const {
  CHUTE_REQUIRE(cutoff >= 0.0 && std::isfinite(cutoff), "ghost cut-off must be finite and >= 0");
  std::vector<int> out;
  const Box& mine = brick(r);
  for (int s = 0; s < ranks(); ++s)
    if (s != r && distance2(mine, brick(s)) <= cutoff * cutoff)
      out.push_back(s);
  return out;
}

double imbalance(const Communicator& comm, double local_weight) {
  const std::vector<double> w = comm.allgather(local_weight);
  double total = 0.0, most = 0.0;
  for (const double v : w) {
    total += v;
    most = std::max(most, v);
  }
  const double mean = total / static_cast<double>(w.size());
  return mean > 0.0 ? most / mean : 1.0;
}

bool needs_rebalance(const Communicator& comm, double local_weight, double threshold) {
  CHUTE_REQUIRE(threshold >= 1.0 && std::isfinite(threshold),
                "rebalance threshold must be finite and >= 1");
  return imbalance(comm, local_weight) > threshold;
}

void check_rebalance_threshold(double threshold, const std::string& key) {
  if (!(threshold >= 1.0) || !std::isfinite(threshold))
    throw InputError(key, fmt::format("= {} is out of range (expected a finite imbalance >= 1, "
                                      "max/mean load)",
                                      threshold));
}

} // namespace chute::dem::parallel
