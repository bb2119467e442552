#include "dem/insertion/pack.h"

#include "core/errors.h"
#include "dem/insertion/placement_grid.h"
#include "dem/insertion/size_distribution.h"
#include "dem/physical_ranges.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

namespace chute::dem {
namespace {

bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

std::string show(const Vec3& v) {
  return fmt::format("({:.6g}, {:.6g}, {:.6g})", v.x, v.y, v.z);
}

/// The largest required volume fraction worth trying: far above any loose random pack.
constexpr double hopeless_fraction = 0.6;

[[noreturn]] void does_not_fit(const std::string& key, std::uint64_t count, std::size_t placed,
                               double fraction, const std::string& why) {
  throw InputError(key + ".count",
                   fmt::format("= {} spheres do not fit: placed {} (volume fraction {:.3f}) {}; a "
                               "loose random pack jams near a volume fraction of 0.3-0.38 "
                               "(expected fewer spheres or a larger region)",
                               count, placed, fraction, why));
}

} // namespace

std::size_t insert_pack(ParticleStore& store, const PackInsertion& pack, double density,
                        ParticleId& next_id, std::mt19937_64& rng, const std::string& key) {
  CHUTE_REQUIRE(store.ghost_count() == 0, "insert particles before ghosts are made");
  if (!(std::isfinite(density) && density > 0.0))
    throw InputError(key + ".species",
                     fmt::format("material density = {:.6g} kg/m^3 is out of range (expected "
                                 "finite and > 0 kg/m^3)",
                                 density));
  const SizeSampler sizes(pack.sizes, key + ".sizes");
  if (pack.count == 0)
    throw InputError(key + ".count", "= 0 is out of range (expected >= 1)");
  const Box& box = pack.region;
  if (!(finite(box.lo) && finite(box.hi) && box.hi.x > box.lo.x && box.hi.y > box.lo.y &&
        box.hi.z > box.lo.z))
    throw InputError(key + ".region",
                     fmt::format("= {} to {} m is out of range (expected hi > lo on every axis)",
                                 show(box.lo), show(box.hi)));
  if (!finite(pack.velocity))
    throw InputError(key + ".velocity", fmt::format("= {} m/s is out of range (expected finite)",
                                                    show(pack.velocity)));
  const Vec3 extent = box.hi - box.lo;
  // A region wider than any domain (1e300 m) overflowed the placement grid's cell count.
  if (!(std::max({extent.x, extent.y, extent.z}) <= ranges::max_domain_extent))
    throw InputError(key + ".region",
                     fmt::format("= {} to {} m is out of range (expected at most {:.3g} m along "
                                 "each axis, the largest domain)",
                                 show(box.lo), show(box.hi), ranges::max_domain_extent));
  const double R_max = sizes.largest_radius();
  const double shortest = std::min({extent.x, extent.y, extent.z});
  if (2.0 * R_max > shortest)
    throw InputError(key + ".region",
                     fmt::format("= {} to {} m is out of range (expected every side >= the largest "
                                 "diameter, {:.6g} m)",
                                 show(box.lo), show(box.hi), 2.0 * R_max));
  const double region_volume = extent.x * extent.y * extent.z;
  const auto count_d = static_cast<double>(pack.count);
  const double expected_fraction = count_d * sizes.mean_volume() / region_volume;
  if (expected_fraction > hopeless_fraction) // refused before any is placed: no "placed 0"
    throw InputError(
        key + ".count",
        fmt::format("= {} spheres would fill the region to a volume fraction of "
                    "{:.3f}; a loose random pack jams near 0.3-0.38 (expected at most "
                    "about {} spheres, or a larger region)",
                    pack.count, expected_fraction,
                    static_cast<std::uint64_t>(0.35 * region_volume / sizes.mean_volume())));

  // Radii first, largest placed first: the big spheres find room while the region is empty.
  const auto n = static_cast<std::size_t>(pack.count);
  std::vector<double> radius(n);
  for (double& r : radius)
    r = sizes.sample(rng);
  std::sort(radius.begin(), radius.end(), std::greater<>());

  insertion_detail::Frame frame;
  frame.origin = box.lo - Vec3{R_max, R_max, R_max};
  insertion_detail::PlacementGrid grid;
  std::size_t nearby = 0;
  const auto touches_region = [&](const Vec3& x, double R) {
    const double pad = R + R_max;
    return x.x > box.lo.x - pad && x.x < box.hi.x + pad && x.y > box.lo.y - pad &&
           x.y < box.hi.y + pad && x.z > box.lo.z - pad && x.z < box.hi.z + pad;
  };
  for (std::size_t j = 0; j < store.size(); ++j)
    nearby += touches_region(store.position[j], store.radius[j]) ? 1U : 0U;
  grid.reset(frame, extent + Vec3{2.0 * R_max, 2.0 * R_max, 2.0 * R_max}, R_max, n + nearby);
  for (std::size_t j = 0; j < store.size(); ++j)
    if (touches_region(store.position[j], store.radius[j]))
      grid.add(store.position[j], store.radius[j]);

  std::vector<Vec3> position;
  position.reserve(n);
  double placed_volume = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double R = radius[i];
    const Vec3 lo = box.lo + Vec3{R, R, R};
    const Vec3 span = extent - Vec3{2.0 * R, 2.0 * R, 2.0 * R};
    bool done = false;
    for (std::size_t attempt = 0; attempt < pack_attempts_per_sphere && !done; ++attempt) {
      const Vec3 x{lo.x + span.x * uniform01(rng), lo.y + span.y * uniform01(rng),
                   lo.z + span.z * uniform01(rng)};
      if (grid.is_free(x, R)) {
        grid.add(x, R);
        position.push_back(x);
        placed_volume += sphere_volume(R);
        done = true;
      }
    }
    if (!done)
      does_not_fit(key, pack.count, i, placed_volume / region_volume,
                   fmt::format("before {} random positions in a row were taken for the next "
                               "sphere (R = {:.6g} m)",
                               pack_attempts_per_sphere, R));
  }

  store.reserve(store.size() + n);
  for (std::size_t i = 0; i < n; ++i)
    store.add_local(next_id++, pack.species, radius[i], density * sphere_volume(radius[i]),
                    position[i], pack.velocity);
  return n;
}

} // namespace chute::dem
