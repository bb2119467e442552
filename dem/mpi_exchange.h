#pragma once
// Internal to dem/ (included by simulation_state.h only): the exchange policy of a parallel run
// (docs/dem/parallel.md §6): the weighted RCB decomposition and its re-cuts by the load model,
// migration of owned particles with their contact history, a restart's history handed to the
// lists at the first build, the ghost halo, the rank's wall subset and the stream gather.

#include "dem/parallel/buffer.h"
#include "dem/parallel/communicator.h"
#include "dem/parallel/decomposition.h"
#include "dem/parallel/gather.h"
#include "dem/parallel/halo.h"
#include "dem/parallel/load_model.h"
#include "dem/parallel/migration.h"
// RunState: from dem/simulation_state.h, which includes this header after defining it.

#include <algorithm>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace chute::dem::simulation_detail {

struct MpiExchange {
  parallel::Decomposition decomposition;
  parallel::Halo halo;
  bool decomposed = false;
  std::uint64_t global_count = 0; ///< particles over all ranks at the last build
  double global_radius = 0.0;     ///< largest radius over all ranks at the last build
  double imbalance = 1.0;
  std::uint64_t rebalances = 0;
  std::uint64_t last_rebalance_step = 0; ///< the step of the last re-cut
  bool hold_decomposition = false;       ///< the next build keeps the bricks (after a checkpoint)
  parallel::HistoryRecords pair_records;
  parallel::HistoryRecords wall_records;
  ParticleStore scratch; ///< stream insertion: the particles near the slab, from every rank
  // A parallel restart's contact history (docs/dem/checkpoint.md): records of the pairs and wall
  // contacts of this rank's block, or of every block on rank 0 when the rank count changed,
  // handed to the lists (or to migration) at the first build.
  parallel::HistoryRecords restored_pairs;
  parallel::HistoryRecords restored_walls;
  bool has_restored = false;

  /// The wall subset covers the needed region grown by this fraction of its largest extent, and
  /// is rebuilt once the needed region leaves it or it exceeds the needed region by twice that:
  /// on the quick chute verification, 7 instead of 41 subset builds per rank at 2 ranks, 11
  /// instead of 76 at 4, for 20 % more triangles held (docs/dem/parallel.md §5).
  static constexpr double wall_slack = 0.05;
  static constexpr double rebalance_threshold = 1.05;
  static constexpr std::uint64_t rebalance_min_steps = 100;

  bool owns(const RunState& s, const Vec3& x) const {
    return decomposed ? decomposition.owner(x) == s.comm->rank() : s.comm->rank() == 0;
  }

  /// Collective: the rebuild trigger of any rank.
  static bool any(const RunState& s, bool local) { return s.comm->any(local); }

  void before_removal(RunState&) const {} // a parallel run has no periodic axis

  /// A new RCB on the first build or past the imbalance threshold, then the owned particles and
  /// their contact history migrated to the ranks whose bricks hold them.
  void distribute(RunState& s) {
    const parallel::Communicator& c = *s.comm;
    // A rank's work is its particles, its listed pairs and above all its touching contacts with
    // particles and walls (a settled bed has several per particle, a falling stream almost
    // none), and the list builds they cost at the current build rate, so the imbalance and the
    // cuts weigh all of them (the load model, dem/parallel/load_model.h).
    const parallel::LoadModel load(s.builds, s.step, s.walls.triangle_count() > 0);
    imbalance = parallel::imbalance(
        c, std::visit(
               [&](const auto& e) { return load.rank_cost(s.particles.n_local, e.pairs, e.walls); },
               s.engine));
    // Re-cut past the threshold, at most every rebalance_min_steps steps (a re-cut costs about
    // two steps; a stream entering an empty box would otherwise re-cut at every build). The
    // build after a checkpoint keeps the bricks: a restart has no lists yet to weigh.
    if (!decomposed || (!hold_decomposition && imbalance > rebalance_threshold &&
                        s.step >= last_rebalance_step + rebalance_min_steps)) {
      last_rebalance_step = s.step;
      const parallel::ParticleCosts cost = std::visit(
          [&](const auto& e) { return load.particle_costs(s.particles, e.pairs, e.walls); },
          s.engine);
      parallel::RcbOptions cuts;
      cuts.build_weight = cost.build;
      cuts.halo = s.halo_cutoff(c.max(s.largest_radius()));
      decomposition = parallel::Decomposition::rcb(
          c, s.setup.domain,
          std::span<const Vec3>(s.particles.position.data(), s.particles.n_local), cost.total,
          cuts);
      decomposed = true;
      ++rebalances;
    }
    hold_decomposition = false;
    const parallel::MigrationPlan plan = parallel::plan_migration(c, decomposition, s.particles);
    std::visit(
        [&](auto& e) {
          parallel::export_pair_history(e.pairs, plan, pair_records);
          parallel::export_wall_history(e.walls, plan, wall_records);
        },
        s.engine);
    if (has_restored)
      hand_over_restored(s, plan);
    parallel::migrate(c, plan, s.particles, {&pair_records, &wall_records});
    std::visit(
        [&](auto& e) {
          parallel::import_pair_history(e.pairs, pair_records);
          parallel::import_wall_history(e.walls, wall_records);
        },
        s.engine);
    global_radius = c.max(s.largest_radius());
    global_count = c.sum(static_cast<std::uint64_t>(s.particles.n_local));
  }

  void make_ghosts(RunState& s) {
    halo.build(*s.comm, decomposition, s.halo_cutoff(global_radius), s.particles);
  }

  /// This rank holds only the triangles its particles can reach before the next build: its
  /// brick grown by the largest reach (docs/dem/parallel.md §5, §6). Any subset covering that
  /// region gives the same forces, so it is rebuilt only when the bricks or the reach have moved
  /// by more than a slack; contact history is keyed by whole-mesh numbers, so it carries over.
  void fit_walls(RunState& s, double contact_distance_factor) const {
    const double reach = contact_distance_factor * global_radius + s.skin;
    const Box& brick = decomposition.brick(s.comm->rank());
    const Box region = grown(brick, reach);
    const Vec3 span = region.hi - region.lo;
    const double slack = wall_slack * std::max({span.x, span.y, span.z});
    if (!s.walls.region || !contains(*s.walls.region, region) ||
        !contains(grown(region, 2.0 * slack), *s.walls.region)) {
      WallSet subset = WallSet::build(s.setup.meshes, s.setup.planes, grown(region, slack));
      subset.take_motion_state(s.walls);
      s.walls = std::move(subset);
    }
  }

  void forward(RunState& s) { halo.forward(*s.comm, s.particles); }

  /// Every rank's owned particles near stream k's slab, in id order, on every rank: each rank
  /// then inserts every sphere with the same random stream, so placement sees what the serial
  /// run sees.
  ParticleStore& stream_neighbours(RunState& s, std::size_t k, double batch) {
    const Box near = s.stream_neighbourhood(k, batch, global_radius);
    struct Near {
      ParticleId id;
      std::uint32_t species;
      double radius;
      double mass;
      Vec3 x;
    };
    const ParticleStore& p = s.particles;
    std::vector<Near> mine;
    for (std::size_t i = 0; i < p.n_local; ++i)
      if (inside(near, p.position[i]))
        mine.push_back({p.id[i], p.species[i], p.radius[i], p.mass[i], p.position[i]});
    scratch = ParticleStore{};
    for (const Near& q :
         parallel::gather_by_id(*s.comm, std::span<const Near>(mine), parallel::GatherTo::all))
      scratch.add_local(q.id, q.species, q.radius, q.mass, q.x);
    return scratch;
  }

  /// This rank keeps the spheres its brick owns.
  void keep_inserted(RunState& s, const ParticleStore& placed, std::size_t first) const {
    for (std::size_t i = first; i < placed.n_local; ++i) {
      if (!owns(s, placed.position[i]))
        continue;
      s.particles.clear_ghosts(); // a rebuild follows (changed)
      s.particles.add_local(placed.id[i], placed.species[i], placed.radius[i], placed.mass[i],
                            placed.position[i], placed.velocity[i], placed.angular_velocity[i],
                            s.setup.properties.species[placed.species[i]].liquid_content);
    }
  }

private:
  /// A restart's records at its first parallel build: a record goes with each of its particles
  /// that this rank owns and `plan` sends away, and stays in this rank's lists if one of them
  /// stays (as the lists of an uninterrupted run carry it); records with no particle owned here
  /// belong to another rank's block.
  void hand_over_restored(RunState& s, const parallel::MigrationPlan& plan) {
    const ParticleStore& p = s.particles;
    std::vector<ParticleId> owned(p.id.begin(),
                                  p.id.begin() + static_cast<std::ptrdiff_t>(p.n_local));
    std::sort(owned.begin(), owned.end());
    const auto is_owned = [&](ParticleId id) {
      return std::binary_search(owned.begin(), owned.end(), id);
    };
    std::visit(
        [&](auto& e) {
          for (std::size_t k = 0; k < restored_pairs.size(); ++k) {
            const ParticleId a = restored_pairs.carrier[k];
            const ParticleId b = restored_pairs.partner[k];
            const std::span<const double> h = restored_pairs.history(k);
            bool stays = false;
            for (const auto& [side, other] : {std::pair{a, b}, std::pair{b, a}}) {
              if (!is_owned(side))
                continue;
              if (plan.destination_of(side) >= 0)
                pair_records.add(side, other, h);
              else
                stays = true;
            }
            if (stays)
              e.pairs.import_history(std::min(a, b), std::max(a, b), h);
          }
          for (std::size_t k = 0; k < restored_walls.size(); ++k) {
            const ParticleId id = restored_walls.carrier[k];
            if (!is_owned(id))
              continue;
            const auto feature = static_cast<std::uint32_t>(restored_walls.partner[k]);
            if (plan.destination_of(id) >= 0)
              wall_records.add(id, feature, restored_walls.history(k));
            else
              e.walls.import_history(id, feature, restored_walls.history(k));
          }
        },
        s.engine);
    restored_pairs.clear();
    restored_walls.clear();
    has_restored = false;
  }
};

} // namespace chute::dem::simulation_detail
