#pragma once
// A loose random pack (dem/setup.h PackInsertion) by random sequential addition.

#include "dem/particles.h"
#include "dem/setup.h"

#include <cstddef>
#include <random>
#include <string>

namespace chute::dem {

/// Attempts per sphere before a pack is declared jammed.
inline constexpr std::size_t pack_attempts_per_sphere = 20000;

/// Adds `pack.count` spheres (radii from the size distribution, mass density · (4/3) π R³,
/// velocity `pack.velocity`, no spin, dry) to `store`, each wholly inside `pack.region` and
/// overlapping neither another new sphere nor any particle already in the store. Radii are drawn
/// first and placed largest first, each at uniformly random centres until one is free (a cell grid
/// makes each test O(1)). Ids are next_id, next_id + 1, ...; next_id is advanced. Returns the
/// number added (= count).
///
/// Throws InputError under `key` (e.g. "dem.insert[0]") for bad fields, and
/// `key.count` when the spheres do not fit: loose random packs jam near a volume fraction of
/// 0.3-0.38. Nothing is added to the store when it throws. Requires a store without ghosts.
std::size_t insert_pack(ParticleStore& store, const PackInsertion& pack, double density,
                        ParticleId& next_id, std::mt19937_64& rng, const std::string& key);

} // namespace chute::dem
