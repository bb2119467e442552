#pragma once
// Migration of owned particles to the rank whose brick holds them, with all per-particle state
// and with their contact history (docs/dem/parallel.md §4). Called on
// re-neighbouring steps only, before the halo and the contact lists are rebuilt:
//
//   plan    = plan_migration(comm, d, p);
//   export_pair_history(pairs, plan, pair_records);   // from the lists of the last build
//   export_wall_history(walls, plan, wall_records);
//   migrate(comm, plan, p, {&pair_records, &wall_records});
//   import_pair_history(pairs, pair_records);         // queued for the next build
//   import_wall_history(walls, wall_records);
//   halo.build(...); pairs.build(...); walls.build(...);

#include "core/errors.h"
#include "dem/parallel/communicator.h"
#include "dem/parallel/decomposition.h"
#include "dem/particles.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <span>
#include <utility>
#include <vector>

namespace chute::dem::parallel {

/// Contact-history records that travel with a migrating particle, the `carrier`. The key is
/// (carrier id, partner): for a pair the partner is the other particle's id and the record is
/// the pair's history in the pair list's canonical orientation (smaller id first, so it needs no
/// flip on any rank); for a wall contact the partner is the wall feature as WallContacts numbers
/// it: the whole-mesh number of the triangle, or the whole-mesh triangle count + plane index, the
/// same on every rank whatever part of the mesh each holds.
struct HistoryRecords {
  explicit HistoryRecords(std::size_t doubles_per_record = 0) : history_size(doubles_per_record) {}

  std::size_t history_size;
  std::vector<ParticleId> carrier;
  std::vector<std::uint64_t> partner;
  std::vector<double> values; ///< record k at [k history_size, (k + 1) history_size)

  std::size_t size() const { return carrier.size(); }
  std::span<const double> history(std::size_t k) const {
    return {values.data() + k * history_size, history_size};
  }
  void add(ParticleId carrier_id, std::uint64_t partner_key, std::span<const double> h) {
    CHUTE_REQUIRE(h.size() == history_size, "history record of the wrong length");
    carrier.push_back(carrier_id);
    partner.push_back(partner_key);
    values.insert(values.end(), h.begin(), h.end());
  }
  void clear() {
    carrier.clear();
    partner.clear();
    values.clear();
  }
};

/// Owned particles that leave this rank at the next migrate().
struct MigrationPlan {
  std::vector<std::size_t> index; ///< store indices, ascending
  std::vector<int> destination;   ///< new owner of index[k]
  /// (id, destination) sorted by id, for destination_of().
  std::vector<std::pair<ParticleId, int>> by_id;
  std::size_t n_local = 0; ///< owned count the plan was made for

  std::size_t size() const { return index.size(); }
  /// The rank a leaving particle goes to, or -1 if it stays.
  int destination_of(ParticleId id) const {
    const auto it =
        std::lower_bound(by_id.begin(), by_id.end(), std::pair<ParticleId, int>{id, -1});
    return it != by_id.end() && it->first == id ? it->second : -1;
  }
};

/// Not collective. Every owned particle whose owner(x) is another rank.
MigrationPlan plan_migration(const Communicator& comm, const Decomposition& d,
                             const ParticleStore& p);

struct MigrationStats {
  std::size_t sent = 0;     ///< particles that left this rank
  std::size_t received = 0; ///< particles that arrived
};

/// Collective. Drops the ghosts, sends the planned particles with every ParticleStore field and
/// every record of `histories` whose carrier leaves (to the carrier's destination), removes them
/// here and appends the arrivals as owned particles (ascending source rank, each in the sender's
/// order). On return each `histories[h]` holds the records that arrived with the new particles.
/// The store must be the one the plan was made for.
MigrationStats migrate(const Communicator& comm, const MigrationPlan& plan, ParticleStore& p,
                       std::span<HistoryRecords* const> histories = {});
MigrationStats migrate(const Communicator& comm, const MigrationPlan& plan, ParticleStore& p,
                       std::initializer_list<HistoryRecords*> histories);

/// Records of every active pair of a PairList that has a leaving particle, one per leaving side
/// (both, if both leave). Uses the list of the last build (size, is_active, first_id, second_id,
/// history), valid until the list is rebuilt, whatever happened to the store since.
template <class PairListLike>
void export_pair_history(const PairListLike& pairs, const MigrationPlan& plan,
                         HistoryRecords& out) {
  out.history_size = pairs.history_size();
  out.clear();
  if (plan.size() == 0)
    return;
  const std::size_t hs = pairs.history_size();
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (!pairs.is_active(k))
      continue;
    const ParticleId a = pairs.first_id(k), b = pairs.second_id(k);
    const std::span<const double> h(pairs.history(k), hs);
    if (plan.destination_of(a) >= 0)
      out.add(a, b, h);
    if (plan.destination_of(b) >= 0)
      out.add(b, a, h);
  }
}

/// Records of every active wall contact of a leaving particle. Needs the hook
/// `walls.for_each_active_history(f)`, f(ParticleId, std::uint32_t feature, std::span<const
/// double>) (docs/dem/parallel.md §4.3).
template <class WallContactsLike>
void export_wall_history(const WallContactsLike& walls, const MigrationPlan& plan,
                         HistoryRecords& out) {
  out.history_size = walls.history_size();
  out.clear();
  if (plan.size() == 0)
    return;
  walls.for_each_active_history(
      [&](ParticleId id, std::uint32_t feature, std::span<const double> h) {
        if (plan.destination_of(id) >= 0)
          out.add(id, feature, h);
      });
}

/// Hands arrived pair records to the list for its next build. Needs the hook
/// `pairs.import_history(ParticleId first_id, ParticleId second_id, std::span<const double>)`,
/// first_id < second_id (docs/dem/parallel.md §4.3).
template <class PairListLike>
void import_pair_history(PairListLike& pairs, const HistoryRecords& in) {
  for (std::size_t k = 0; k < in.size(); ++k) {
    const ParticleId a = in.carrier[k], b = in.partner[k];
    pairs.import_history(std::min(a, b), std::max(a, b), in.history(k));
  }
}

/// Hands arrived wall records to the contacts for their next build. Needs the hook
/// `walls.import_history(ParticleId, std::uint32_t feature, std::span<const double>)`.
template <class WallContactsLike>
void import_wall_history(WallContactsLike& walls, const HistoryRecords& in) {
  for (std::size_t k = 0; k < in.size(); ++k)
    walls.import_history(in.carrier[k], static_cast<std::uint32_t>(in.partner[k]), in.history(k));
}

} // namespace chute::dem::parallel
