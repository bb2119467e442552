#include "dem/neighbour/pair_list.h"

#include "core/errors.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>

namespace chute::dem {

void PairList::build(const ParticleStore& p, double contact_distance_factor, double skin,
                     bool images) {
  CHUTE_REQUIRE(contact_distance_factor >= 1.0 && std::isfinite(contact_distance_factor),
                "contact distance factor must be finite and >= 1");
  CHUTE_REQUIRE(skin >= 0.0 && std::isfinite(skin), "neighbour skin must be finite and >= 0");
  CHUTE_REQUIRE(p.n_local <= p.size(), "more owned particles than the store holds");

  collect_carried(p, images);
  find_pairs(p, contact_distance_factor, skin);
  attach_history(p, contact_distance_factor);
  import_first_.clear();
  import_second_.clear();
  import_history_.clear();

  built_ = true;
  skin_ = skin;
  contact_distance_factor_ = contact_distance_factor;
  n_local_built_ = p.n_local;
  n_ghost_built_ = p.ghost_count();
  x_built_.assign(p.position.begin(), p.position.begin() + static_cast<std::ptrdiff_t>(p.n_local));
  ids_built_.assign(p.id.begin(), p.id.end());
}

bool PairList::needs_rebuild(const ParticleStore& p) const {
  if (!built_ || p.n_local != n_local_built_ || p.ghost_count() != n_ghost_built_)
    return true;
  const double limit2 = 0.25 * skin_ * skin_;
  const Vec3* x = p.position.data();
  const Vec3* x0 = x_built_.data();
  bool moved = false;
  for (std::size_t i = 0; i < n_local_built_; ++i)
    moved |= norm2(x[i] - x0[i]) > limit2; // no early exit: the loop vectorises
  return moved;
}

namespace {

constexpr std::uint64_t hash_multiplier = 0x9E3779B97F4A7C15ULL; // 2^64 / golden ratio

} // namespace

std::uint32_t PairList::index_of(ParticleId id) const {
  const std::size_t mask = slot_used_.size() - 1;
  auto h = static_cast<std::size_t>((id * hash_multiplier) >> slot_shift_);
  while (slot_used_[h] != 0) {
    if (slot_id_[h] == id)
      return slot_index_[h];
    h = (h + 1) & mask;
  }
  return no_index;
}

// Old active entries as per-particle partner lists of the new store: entry (a, b) goes to the
// list of the particle with id a, a counting sort by its store index (CSR, carried_begin_). The
// store index comes straight from the old list when the store still holds the same ids in the
// same order (the common case); otherwise from an open-addressing table id -> index built over
// the store (one entry per particle, not per pair). O(A + n) for A active pairs, n particles.
// With periodic images the table is always used: an id held twice maps to its owned copy, so the
// entries of a pair group under one particle however its direct and image entries changed.
void PairList::collect_carried(const ParticleStore& p, bool images) {
  old_history_.swap(history_);
  const std::size_t n = p.size();
  carried_begin_.assign(n + 1, 0);
  carried_.clear();
  carried_index_.clear();
  grouped_.clear();
  const std::size_t imported = import_first_.size();
  by_id_ = false;
  if (active_count_ == 0 && imported == 0)
    return;

  const bool same_store =
      ids_built_.size() == n && std::equal(ids_built_.begin(), ids_built_.end(), p.id.begin());
  by_id_ = !same_store || imported > 0 || images;
  if (by_id_) {
    // Load factor <= 1/2, and at least 2 slots: an empty store (every particle gone) would
    // otherwise give one slot and a shift by 64 bits, undefined.
    const std::size_t T = std::bit_ceil(std::max<std::size_t>(2 * n, 2));
    slot_shift_ = 64U - static_cast<unsigned>(std::countr_zero(T));
    slot_used_.assign(T, 0);
    slot_id_.resize(T);
    slot_index_.resize(T);
    const std::size_t mask = T - 1;
    for (std::size_t i = 0; i < n; ++i) {
      const ParticleId id = p.id[i];
      auto h = static_cast<std::size_t>((id * hash_multiplier) >> slot_shift_);
      while (slot_used_[h] != 0 && slot_id_[h] != id)
        h = (h + 1) & mask;
      if (slot_used_[h] != 0)
        continue; // a periodic image with the same id: the first (owned) copy keeps the id
      slot_used_[h] = 1;
      slot_id_[h] = id;
      slot_index_[h] = static_cast<std::uint32_t>(i);
    }
  }

  for (std::size_t k = 0; k < pairs_; ++k) {
    if (active_[k] == 0)
      continue;
    const std::uint32_t i = same_store ? first_[k] : index_of(id_first_[k]);
    if (i == no_index)
      continue; // the particle is gone
    carried_.push_back({id_first_[k], id_second_[k], static_cast<std::uint32_t>(k)});
    carried_index_.push_back(i);
    ++carried_begin_[std::size_t{i} + 1];
  }
  // Imported records act as further active entries of the old list, after its pairs_ entries.
  if (imported > 0) {
    old_history_.resize(pairs_ * history_size_);
    old_history_.insert(old_history_.end(), import_history_.begin(), import_history_.end());
  }
  for (std::size_t q = 0; q < imported; ++q) {
    const std::uint32_t i = index_of(import_first_[q]);
    if (i == no_index)
      continue;
    carried_.push_back(
        {import_first_[q], import_second_[q], static_cast<std::uint32_t>(pairs_ + q)});
    carried_index_.push_back(i);
    ++carried_begin_[std::size_t{i} + 1];
  }
  for (std::size_t i = 0; i < n; ++i)
    carried_begin_[i + 1] += carried_begin_[i];
  carried_fill_.assign(carried_begin_.begin(), carried_begin_.end() - 1);
  grouped_.resize(carried_.size());
  for (std::size_t e = 0; e < carried_.size(); ++e)
    grouped_[carried_fill_[carried_index_[e]]++] = carried_[e];
}

void PairList::grow(std::size_t capacity) {
  first_.resize(capacity);
  second_.resize(capacity);
  id_first_.resize(capacity);
  id_second_.resize(capacity);
}

// Linked-cell search over the half stencil: a particle's own cell (partners after it) and the 13
// forward neighbour cells, so every unordered pair is tested once. Cells are sorted by key
// (z, y, x with x fastest), so the three cells of one stencil row (x - 1 .. x + 1) are
// consecutive occupied cells and their particles one contiguous run of the sorted arrays. The
// first occupied cell of each forward row is found by a cursor that only moves forward, since
// the row's key grows with the current cell's key: O(cells) in total, no search.
void PairList::find_pairs(const ParticleStore& p, double fc, double skin) {
  const std::size_t n = p.size();
  const std::size_t nl = p.n_local;
  cells_.build(p, n, largest_cutoff(p, fc, skin));

  const auto order = cells_.order();
  sx_.resize(n);
  sy_.resize(n);
  sz_.resize(n);
  sr_.resize(n);
  sid_.resize(n);
  sidx_.resize(n);
  for (std::size_t s = 0; s < n; ++s) {
    const std::uint32_t i = order[s];
    sx_[s] = p.position[i].x;
    sy_[s] = p.position[i].y;
    sz_[s] = p.position[i].z;
    sr_[s] = p.radius[i];
    sid_[s] = p.id[i];
    sidx_[s] = i;
  }

  const auto keys = cells_.occupied_keys();
  const auto begin = cells_.occupied_begin();
  const std::size_t occupied = keys.size();
  const auto dims = cells_.dims();
  const std::uint64_t nx = dims[0];
  const std::uint64_t ny = dims[1];
  const std::uint64_t nz = dims[2];
  // Forward rows of the half stencil as (dy, dz); the own row (dz = dy = 0) is span 0.
  constexpr std::array<int, 4> row_dy{-1, 0, 1, 1};
  constexpr std::array<int, 4> row_dz{1, 1, 1, 0};
  std::array<std::size_t, 4> cursor{};
  std::array<std::uint32_t, 5> span_lo{};
  std::array<std::uint32_t, 5> span_hi{};

  const double* X = sx_.data();
  const double* Y = sy_.data();
  const double* Z = sz_.data();
  const double* R = sr_.data();
  const ParticleId* ID = sid_.data();
  const std::uint32_t* IDX = sidx_.data();
  std::size_t np = 0;

  std::uint64_t ix = 0;
  std::uint64_t iy = 0;
  std::uint64_t iz = 0;
  for (std::size_t c = 0; c < occupied; ++c) {
    const std::uint64_t kc = keys[c];
    // Cell coordinates: step along the row when the next occupied cell is in it, else divide.
    if (c > 0 && kc - keys[c - 1] < nx - ix) {
      ix += kc - keys[c - 1];
    } else {
      const auto cc = cells_.coords(kc);
      ix = cc[0];
      iy = cc[1];
      iz = cc[2];
    }

    // Span 0, the own row: the rest of this cell, then cell x + 1 if occupied (the next key).
    span_hi[0] = begin[c + 1];
    if (ix + 1 < nx && c + 1 < occupied && keys[c + 1] == kc + 1)
      span_hi[0] = begin[c + 2];
    std::size_t spans = 1;
    std::size_t others = 0; // candidates in the forward rows
    for (std::size_t r = 0; r < 4; ++r) {
      if ((row_dy[r] < 0 && iy == 0) || (row_dy[r] > 0 && iy + 1 >= ny) ||
          (row_dz[r] > 0 && iz + 1 >= nz))
        continue;
      const std::uint64_t y = row_dy[r] < 0 ? iy - 1 : iy + static_cast<std::uint64_t>(row_dy[r]);
      const std::uint64_t z = iz + static_cast<std::uint64_t>(row_dz[r]);
      const std::uint64_t base = (z * ny + y) * nx;
      const std::uint64_t lo = base + (ix > 0 ? ix - 1 : 0);
      const std::uint64_t hi = base + std::min(ix + 1, nx - 1);
      std::size_t cur = cursor[r];
      while (cur < occupied && keys[cur] < lo)
        ++cur;
      cursor[r] = cur;
      std::size_t e = cur;
      while (e < occupied && keys[e] <= hi)
        ++e;
      if (e > cur) {
        span_lo[spans] = begin[cur];
        span_hi[spans] = begin[e];
        others += begin[e] - begin[cur];
        ++spans;
      }
    }

    for (std::uint32_t s = begin[c]; s < begin[c + 1]; ++s) {
      span_lo[0] = s + 1;
      // Room for every candidate, so the loop below writes without checks: each candidate is
      // written at np and kept by advancing np (no branch on the distance test).
      const std::size_t need = np + (span_hi[0] - span_lo[0]) + others;
      if (need > first_.size())
        grow(std::max(need, 2 * first_.size() + 1024));
      std::uint32_t* F = first_.data();
      std::uint32_t* S = second_.data();
      ParticleId* A = id_first_.data();
      ParticleId* B = id_second_.data();
      const double xs = X[s];
      const double ys = Y[s];
      const double zs = Z[s];
      const double rs = R[s];
      const std::uint32_t is = IDX[s];
      const ParticleId ids = ID[s];
      const bool ghost_s = is >= nl;
      for (std::size_t r = 0; r < spans; ++r)
        for (std::uint32_t q = span_lo[r]; q < span_hi[r]; ++q) {
          const double dx = xs - X[q];
          const double dy = ys - Y[q];
          const double dz = zs - Z[q];
          const double r2 = dx * dx + dy * dy + dz * dz;
          const double cut = fc * (rs + R[q]) + skin;
          const std::uint32_t iq = IDX[q];
          const ParticleId idq = ID[q];
          const bool keep = r2 <= cut * cut && !(ghost_s && iq >= nl) && ids != idq;
          const bool s_first = ids < idq;
          F[np] = s_first ? is : iq;
          S[np] = s_first ? iq : is;
          A[np] = s_first ? ids : idq;
          B[np] = s_first ? idq : ids;
          np += keep ? 1U : 0U;
        }
    }
  }
  CHUTE_REQUIRE(np < std::numeric_limits<std::uint32_t>::max(),
                "the pair list indexes pairs with 32 bits");
  pairs_ = np;
}

// New entries start with zero history and inactive; an old active entry with the same (id, id)
// hands its history over if the pair is still within interaction range
// (docs/dem/neighbour-search.md §5).
void PairList::attach_history(const ParticleStore& p, double fc) {
  const std::size_t pairs = pairs_;
  history_.assign(pairs * history_size_, 0.0);
  active_.assign(pairs, 0);
  active_count_ = 0;
  if (grouped_.empty())
    return;
  const std::size_t n_local = p.n_local;
  for (std::size_t k = 0; k < pairs; ++k) {
    const std::uint32_t i = first_[k];
    // Entries were grouped by the store index of their first id. Looked up by id, an id held
    // twice (a particle and its periodic image) maps to its first, owned copy: a pair whose
    // first is an image finds its history there, under the owned copy's index.
    const std::uint32_t group = by_id_ && i >= n_local ? index_of(id_first_[k]) : i;
    const std::uint32_t lo = carried_begin_[group];
    const std::uint32_t hi = carried_begin_[std::size_t{group} + 1];
    for (std::uint32_t e = lo; e < hi; ++e) {
      if (grouped_[e].b != id_second_[k])
        continue;
      const std::uint32_t j = second_[k];
      const double reach = fc * (p.radius[i] + p.radius[j]);
      if (norm2(p.position[i] - p.position[j]) < reach * reach) {
        const std::size_t from = std::size_t{grouped_[e].k} * history_size_;
        std::copy_n(old_history_.begin() + static_cast<std::ptrdiff_t>(from), history_size_,
                    history_.begin() + static_cast<std::ptrdiff_t>(k * history_size_));
        active_[k] = 1;
        ++active_count_;
      }
      break;
    }
  }
}

void PairList::import_history(ParticleId first_id, ParticleId second_id,
                              std::span<const double> history) {
  CHUTE_REQUIRE(first_id < second_id, "imported pair history must have first_id < second_id");
  CHUTE_REQUIRE(history.size() == history_size_, "imported pair history of the wrong length");
  import_first_.push_back(first_id);
  import_second_.push_back(second_id);
  import_history_.insert(import_history_.end(), history.begin(), history.end());
}

} // namespace chute::dem
