// Weighted recursive coordinate bisection: exact splits of particles on a line, the median cut of a
// uniform cloud, balance within one particle weight for a chute-like jet, bit-identical bricks on
// every rank and for every way of dealing the same particles out, bricks that tile the domain, and
// the imbalance measure max/mean.

#include "parallel_test_support.h"

#include "core/errors.h"
#include "dem/parallel/decomposition.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

using namespace chute::dem;
using namespace chute::dem::parallel;
using chute::dem::parallel::test::comm;

namespace {

double volume(const Box& b) {
  const Vec3 s = b.hi - b.lo;
  return s.x * s.y * s.z;
}

bool inside(const Box& b, const Vec3& x) {
  return distance2(b, x) == 0.0;
}

/// The bricks and cuts as bytes, to compare decompositions bit for bit.
Bytes serialise(const Decomposition& d) {
  Bytes b;
  Packer out(b);
  for (const Box& brick : d.bricks())
    out.put(brick);
  for (const auto& n : d.tree()) {
    out.put(n.axis);
    out.put(n.cut);
    out.put(n.lower);
    out.put(n.upper);
  }
  return b;
}

/// Weight per brick, summed over all ranks' particles by their owner.
std::vector<double> brick_weights(const Decomposition& d, const std::vector<Vec3>& x,
                                  const std::vector<double>& w) {
  std::vector<double> per(static_cast<std::size_t>(comm().size()), 0.0);
  for (std::size_t i = 0; i < x.size(); ++i)
    per[static_cast<std::size_t>(d.owner(x[i]))] += w.empty() ? 1.0 : w[i];
  comm().sum(std::span<double>(per));
  return per;
}

/// This rank's share of 4000 points uniform in 4 m x 1 m x 1 m (a seed per rank).
std::vector<Vec3> uniform_cloud(std::uint64_t seed) {
  std::mt19937_64 rng(seed + static_cast<std::uint64_t>(comm().rank()));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> x;
  const std::size_t n = 4000 / static_cast<std::size_t>(comm().size());
  for (std::size_t k = 0; k < n; ++k)
    x.push_back({4.0 * u(rng), u(rng), u(rng)});
  return x;
}

void check_tiling(const Decomposition& d, const Box& domain) {
  double v = 0.0;
  for (const Box& b : d.bricks()) {
    v += volume(b);
    CHECK(b.lo.x >= domain.lo.x);
    CHECK(b.hi.x <= domain.hi.x);
    CHECK(b.lo.y >= domain.lo.y);
    CHECK(b.hi.y <= domain.hi.y);
    CHECK(b.lo.z >= domain.lo.z);
    CHECK(b.hi.z <= domain.hi.z);
  }
  CHECK(v == doctest::Approx(volume(domain)).epsilon(1e-12));
}

} // namespace

TEST_CASE("RCB of particles on a line gives every rank exactly N/P, in order along the line") {
  const int P = comm().size();
  const int r = comm().rank();
  CAPTURE(r);
  const Box domain{{0, 0, 0}, {3, 1, 1}};
  const std::size_t N = 120; // divisible by 1, 2 and 4
  std::vector<Vec3> xs;      // all particles (every rank knows them), x_k = 3 (k + 1/2) / N
  for (std::size_t k = 0; k < N; ++k)
    xs.push_back({3.0 * (static_cast<double>(k) + 0.5) / N, 0.5, 0.5});
  std::vector<Vec3> mine;
  for (auto k = static_cast<std::size_t>(r); k < N; k += static_cast<std::size_t>(P))
    mine.push_back(xs[k]);
  const Decomposition d = Decomposition::rcb(comm(), domain, mine);
  REQUIRE(d.ranks() == P);
  const std::vector<double> w = brick_weights(d, mine, {});
  const std::size_t per = N / static_cast<std::size_t>(P);
  for (int s = 0; s < P; ++s) {
    CHECK(w[static_cast<std::size_t>(s)] == static_cast<double>(per));
    // Brick s holds particles [s per, (s + 1) per): all cuts are across x, ordered.
    const Box& b = d.brick(s);
    CHECK(b.lo.x <= xs[static_cast<std::size_t>(s) * per].x);
    CHECK(b.hi.x > xs[(static_cast<std::size_t>(s) + 1) * per - 1].x);
  }
  check_tiling(d, domain);
}

TEST_CASE("RCB puts a heavy particle on the side that brings each cut closest to its target") {
  // Six particles on a line, weights 1 1 1 1 10 1 (W = 15). Two ranks: the lower brick's target
  // is 7.5; the reachable lower weights are the prefix sums 0 1 2 3 4 14 15, the closest is 4.
  // Four ranks: then 4 -> 2 + 2 (target 2), and 11 -> 10 + 1 (target 5.5: 10 beats 0).
  const int P = comm().size();
  const int r = comm().rank();
  CAPTURE(r);
  const Box domain{{0, 0, 0}, {6, 1, 1}};
  const std::vector<double> all_w{1, 1, 1, 1, 10, 1};
  std::vector<Vec3> x;
  std::vector<double> w;
  for (std::size_t k = 0; k < all_w.size(); ++k)
    if (static_cast<int>(k % static_cast<std::size_t>(P)) == r) {
      x.push_back({static_cast<double>(k) + 0.5, 0.5, 0.5});
      w.push_back(all_w[k]);
    }
  const Decomposition d = Decomposition::rcb(comm(), domain, x, w);
  const std::vector<double> per = brick_weights(d, x, w);
  const std::vector<double> expected =
      P == 1 ? std::vector<double>{15}
             : (P == 2 ? std::vector<double>{4, 11} : std::vector<double>{2, 2, 10, 1});
  CHECK(per == expected);
}

TEST_CASE("RCB of a uniform cloud cuts the longest edge at its median") {
  const int P = comm().size();
  const int r = comm().rank();
  CAPTURE(r);
  // 4 m x 1 m x 1 m: the cuts of 2 and 4 ranks are all across x, at x = 4 k / P. The sample
  // median of n uniform points has standard deviation L / (2 sqrt n) = 4 / (2 sqrt 4000) = 0.032 m
  // (lower levels: sqrt 2 larger); 0.15 m is > 3 sigma.
  const Box domain{{0, 0, 0}, {4, 1, 1}};
  const std::vector<Vec3> mine = uniform_cloud(11);
  const Decomposition d = Decomposition::rcb(comm(), domain, mine);
  for (int s = 0; s < P; ++s) {
    const Box& b = d.brick(s);
    CHECK(std::abs(b.lo.x - 4.0 * s / P) < 0.15);
    CHECK(std::abs(b.hi.x - 4.0 * (s + 1) / P) < 0.15);
    CHECK(b.lo.y == 0.0);
    CHECK(b.hi.y == 1.0);
  }
  const std::vector<double> w = brick_weights(d, mine, {});
  for (int s = 0; s < P; ++s)
    CHECK(std::abs(w[static_cast<std::size_t>(s)] - 4000.0 / P) <= 1.0);
}

TEST_CASE("weighted RCB of a chute-like jet balances within one particle, same on all ranks") {
  const int P = comm().size();
  const int r = comm().rank();
  CAPTURE(r);
  const Box domain{{-1, 0, 0}, {2, 0.8, 1.5}};
  ParticleStore p;
  test::deal_particles(p, domain, 3000, 7);
  std::vector<Vec3> x(p.position.begin(), p.position.end());
  std::mt19937_64 rng(100 + static_cast<std::uint64_t>(r));
  std::uniform_real_distribution<double> u(0.5, 2.0);
  std::vector<double> w(x.size());
  double w_max = 0.0, total = 0.0;
  for (double& v : w) {
    v = u(rng);
    w_max = std::max(w_max, v);
    total += v;
  }
  w_max = comm().max(w_max);
  total = comm().sum(total);
  const Decomposition d = Decomposition::rcb(comm(), domain, x, w);
  const std::vector<double> per = brick_weights(d, x, w);
  // Each cut misses its target by at most w/2 and a brick inherits its share of the misses
  // above it: w (1/2 + 1/4 + ...) = w (1 - 1/P) for P a power of two.
  for (int s = 0; s < P; ++s)
    CHECK(std::abs(per[static_cast<std::size_t>(s)] - total / P) <= w_max * (1.0 - 1.0 / P));
  check_tiling(d, domain);
  // Bit-identical on every rank.
  const std::vector<Bytes> all = comm().allgather(serialise(d));
  for (const Bytes& b : all)
    CHECK(b == all[0]);
  // Unweighted: counts within one particle.
  const Decomposition dc = Decomposition::rcb(comm(), domain, x);
  const std::vector<double> count = brick_weights(dc, x, {});
  for (int s = 0; s < P; ++s)
    CHECK(std::abs(count[static_cast<std::size_t>(s)] - 3000.0 / P) <= 1.0 - 1.0 / P);
}

TEST_CASE("the phase model cuts a stream beside a bed across the edge that halves both phases") {
  // 4 m x 1 m x 1 m: a "stream" of 2000 points in x < 2 whose work is mostly list builds (w = 1,
  // b = 0.8) beside a "bed" of 2000 in x > 2 whose work is mostly steps (w = 1, b = 0.1). Cut
  // across x (the longest edge) the halves hold equal weight but wait on each other in turn: the
  // model's time per unit is max(0.2, 0.9) + max(0.8, 0.1) = 1.7 against 1.0 for a cut across y
  // or z, where each half holds half the stream and half the bed.
  const int P = comm().size();
  const int r = comm().rank();
  CAPTURE(r);
  const Box domain{{0, 0, 0}, {4, 1, 1}};
  std::mt19937_64 rng(21 + static_cast<std::uint64_t>(r));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> x;
  std::vector<double> w, b;
  const std::size_t n = 4000 / static_cast<std::size_t>(P);
  for (std::size_t k = 0; k < n; ++k) {
    const bool stream = k % 2 == 0;
    x.push_back({(stream ? 0.0 : 2.0) + 2.0 * u(rng), u(rng), u(rng)});
    w.push_back(1.0);
    b.push_back(stream ? 0.8 : 0.1);
  }
  RcbOptions phases;
  phases.build_weight = b;
  const Decomposition d = Decomposition::rcb(comm(), domain, x, w, phases);
  check_tiling(d, domain);
  const std::vector<double> build = brick_weights(d, x, b);
  const std::vector<double> total = brick_weights(d, x, w);
  const double mean_build = 0.45 * 4000.0 / P;
  for (int s = 0; s < P; ++s) {
    CAPTURE(s);
    CHECK(std::abs(total[static_cast<std::size_t>(s)] - 4000.0 / P) <= 1.0);
    // Binomial scatter of the stream's share of a brick: 4 % at 1000 points a brick.
    CHECK(std::abs(build[static_cast<std::size_t>(s)] - mean_build) <= 0.1 * mean_build);
  }
  if (P > 1)
    CHECK(d.tree()[0].axis != 0U);
  const std::vector<Bytes> all = comm().allgather(serialise(d));
  for (const Bytes& bytes : all)
    CHECK(bytes == all[0]);
  // Without the model the cut goes across x, and the stream's brick does 8 times the builds.
  if (P == 2) {
    const Decomposition plain = Decomposition::rcb(comm(), domain, x, w);
    CHECK(plain.tree()[0].axis == 0U);
    const std::vector<double> plain_build = brick_weights(plain, x, b);
    CHECK(plain_build[0] == doctest::Approx(8.0 * plain_build[1]).epsilon(0.05));
  }
}

TEST_CASE("with a halo, the phase model still cuts a uniform cloud across its longest edge") {
  // Every axis balances both phases of a uniform cloud alike (b = 0.3 w everywhere); the ghosts
  // decide: a cut across x (1 m x 1 m) copies a quarter of what one across y or z (4 m x 1 m)
  // copies. So the bricks are those of the cloud without the model.
  const int r = comm().rank();
  CAPTURE(r);
  const Box domain{{0, 0, 0}, {4, 1, 1}};
  const std::vector<Vec3> x = uniform_cloud(31);
  const std::vector<double> w(x.size(), 1.0), b(x.size(), 0.3);
  RcbOptions phases;
  phases.build_weight = b;
  phases.halo = 0.1;
  const Decomposition d = Decomposition::rcb(comm(), domain, x, w, phases);
  const Decomposition plain = Decomposition::rcb(comm(), domain, x, w);
  CHECK(serialise(d) == serialise(plain));
  for (const Decomposition::Node& node : d.tree())
    CHECK(node.axis == 0U);
}

TEST_CASE("RCB depends only on the global particle set, not on which rank holds which") {
  const int P = comm().size();
  const int r = comm().rank();
  CAPTURE(r);
  const Box domain{{0, 0, 0}, {1, 2, 1}};
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> all;
  std::vector<double> wall;
  for (int k = 0; k < 999; ++k) {
    all.push_back({u(rng), 2.0 * u(rng) * u(rng), u(rng)});
    wall.push_back(0.1 + u(rng));
  }
  // Dealt round robin, and in reversed contiguous blocks.
  std::vector<Vec3> xa, xb;
  std::vector<double> wa, wb;
  const std::size_t block =
      (all.size() + static_cast<std::size_t>(P) - 1) / static_cast<std::size_t>(P);
  for (std::size_t k = 0; k < all.size(); ++k) {
    if (static_cast<int>(k % static_cast<std::size_t>(P)) == r) {
      xa.push_back(all[k]);
      wa.push_back(wall[k]);
    }
    if (static_cast<int>(k / block) == P - 1 - r) {
      xb.push_back(all[k]);
      wb.push_back(wall[k]);
    }
  }
  const Decomposition da = Decomposition::rcb(comm(), domain, xa, wa);
  const Decomposition db = Decomposition::rcb(comm(), domain, xb, wb);
  CHECK(serialise(da) == serialise(db));
}

TEST_CASE("RCB without particles halves the domain geometrically") {
  const int P = comm().size();
  const Box domain{{0, 0, 0}, {2, 1, 1}};
  const Decomposition d = Decomposition::rcb(comm(), domain, {});
  for (const Box& b : d.bricks())
    CHECK(volume(b) == doctest::Approx(2.0 / P).epsilon(1e-14));
  check_tiling(d, domain);
}

TEST_CASE("owner() names the brick that contains the point, outside points go to the nearest") {
  const int r = comm().rank();
  CAPTURE(r);
  const Box domain{{0, 0, 0}, {1, 1, 1}};
  ParticleStore p;
  test::deal_particles(p, domain, 800, 3);
  const Decomposition d =
      Decomposition::rcb(comm(), domain, std::vector<Vec3>(p.position.begin(), p.position.end()));
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-0.2, 1.2);
  for (int k = 0; k < 2000; ++k) {
    const Vec3 x{u(rng), u(rng), u(rng)};
    const int o = d.owner(x);
    REQUIRE(o >= 0);
    REQUIRE(o < d.ranks());
    const Vec3 c{std::clamp(x.x, 0.0, 1.0), std::clamp(x.y, 0.0, 1.0), std::clamp(x.z, 0.0, 1.0)};
    CHECK(inside(d.brick(o), c));
  }
  // Neighbour relation is symmetric and equals the box distance test.
  for (int a = 0; a < d.ranks(); ++a)
    for (const int b : d.neighbours(a, 0.05)) {
      const std::vector<int> back = d.neighbours(b, 0.05);
      CHECK(std::find(back.begin(), back.end(), a) != back.end());
      CHECK(distance2(d.brick(a), d.brick(b)) <= 0.05 * 0.05);
    }
}

TEST_CASE("imbalance is max over mean of the rank loads, rebalancing past the threshold") {
  const int P = comm().size();
  const int r = comm().rank();
  // Loads r + 1: max P, mean (P + 1)/2.
  const double expected = 2.0 * P / (P + 1.0);
  CHECK(imbalance(comm(), r + 1.0) == doctest::Approx(expected));
  CHECK(imbalance(comm(), 0.0) == 1.0);
  CHECK(imbalance(comm(), 5.0) == 1.0);
  CHECK(needs_rebalance(comm(), r + 1.0, 1.1) == (P > 1));
  CHECK_FALSE(needs_rebalance(comm(), r + 1.0, expected + 0.01));
  CHECK_NOTHROW(check_rebalance_threshold(1.2, "dem.parallel.rebalance_threshold"));
  for (const double bad :
       {0.9, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    try {
      check_rebalance_threshold(bad, "dem.parallel.rebalance_threshold");
      CHECK(false);
    } catch (const chute::InputError& e) {
      CHECK(e.key() == "dem.parallel.rebalance_threshold");
      CHECK(e.detail().find("expected a finite imbalance >= 1") != std::string::npos);
    }
  }
}
