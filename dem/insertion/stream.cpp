#include "dem/insertion/stream.h"

#include "core/errors.h"
#include "dem/physical_ranges.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace chute::dem {
namespace {

bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

std::string show(const Vec3& v) {
  return fmt::format("({:.6g}, {:.6g}, {:.6g})", v.x, v.y, v.z);
}

/// Random positions tried per sphere and step before it waits for the next step.
constexpr std::size_t attempts_per_sphere = 1000;

/// A lattice stream's site spacing over the largest diameter: 2 % clear between neighbours, so
/// the jitter (below) never makes two spheres touch.
constexpr double lattice_spacing_factor = 1.02;
/// Each coordinate of a lattice site is moved by up to this many R_max at random, which breaks
/// the crystal's exact symmetry; 2·√3·0.01 = 0.035 < 0.04, the clearance above.
constexpr double lattice_jitter = 0.01;
/// 1/φ of the golden ratio: the site sizes' low-discrepancy sequence u_g = frac(1/2 + g/φ).
constexpr double inverse_golden_ratio = 0.6180339887498949;

} // namespace

StreamInserter::StreamInserter(const StreamInsertion& stream, double density,
                               const std::string& key)
    : stream_(stream), sizes_(stream.sizes, key + ".sizes"), key_(key), density_(density) {
  if (!(std::isfinite(density) && density > 0.0))
    throw InputError(key + ".species",
                     fmt::format("material density = {:.6g} kg/m^3 is out of range (expected "
                                 "finite and > 0 kg/m^3)",
                                 density));
  if (!finite(stream.centre))
    throw InputError(key + ".centre",
                     fmt::format("= {} m is out of range (expected finite)", show(stream.centre)));
  const double R_max = sizes_.largest_radius();
  half_u_ = norm(stream.half_u);
  half_v_ = norm(stream.half_v);
  // Wider than any domain (1e300 m) overflowed the rectangle's area and gave NaN speeds.
  for (const auto& [side, length] : {std::pair{".half_u", half_u_}, std::pair{".half_v", half_v_}})
    if (!(length <= 0.5 * ranges::max_domain_extent))
      throw InputError(key + side,
                       fmt::format("= {:.6g} m long is out of range (expected <= {:.3g} m, half "
                                   "the largest domain)",
                                   length, 0.5 * ranges::max_domain_extent));
  const double area = 4.0 * norm(cross(stream.half_u, stream.half_v));
  if (!(finite(stream.half_u) && finite(stream.half_v) && area > 0.0))
    throw InputError(key + ".half_v",
                     fmt::format("= {} m with half_u = {} m spans a rectangle of area {:.6g} m^2 "
                                 "(expected two finite, non-parallel, non-zero sides)",
                                 show(stream.half_v), show(stream.half_u), area));
  e_u_ = stream.half_u / half_u_;
  e_v_ = stream.half_v / half_v_;
  if (std::abs(dot(e_u_, e_v_)) > 1.0e-6)
    throw InputError(key + ".half_v",
                     fmt::format("= {} m is not perpendicular to half_u = {} m (expected a "
                                 "rectangle: |cos angle| <= 1e-6, got {:.6g})",
                                 show(stream.half_v), show(stream.half_u), dot(e_u_, e_v_)));
  if (!(half_u_ > R_max))
    throw InputError(key + ".half_u",
                     fmt::format("= {:.6g} m long is out of range (expected > the largest sphere "
                                 "radius, {:.6g} m)",
                                 half_u_, R_max));
  if (!(half_v_ > R_max))
    throw InputError(key + ".half_v",
                     fmt::format("= {:.6g} m long is out of range (expected > the largest sphere "
                                 "radius, {:.6g} m)",
                                 half_v_, R_max));
  Vec3 n = cross(e_u_, e_v_);
  n = n / norm(n);
  const double vn = dot(stream.velocity, n);
  if (!(finite(stream.velocity) && vn != 0.0))
    throw InputError(key + ".velocity",
                     fmt::format("= {} m/s does not cross the rectangle (expected finite with a "
                                 "component along its normal {}, got v.n = {:.6g} m/s)",
                                 show(stream.velocity), show(n), vn));
  normal_ = vn > 0.0 ? n : -n;
  normal_speed_ = std::abs(vn);
  if (!(std::isfinite(stream.mass_flow_rate) && stream.mass_flow_rate > 0.0))
    throw InputError(key + ".mass_flow_rate",
                     fmt::format("= {:.6g} kg/s is out of range (expected finite and > 0 kg/s)",
                                 stream.mass_flow_rate));
  if (!(std::isfinite(stream.start_time) && stream.start_time >= 0.0))
    throw InputError(
        key + ".start_time",
        fmt::format("= {:.6g} s is out of range (expected finite and >= 0 s)", stream.start_time));
  if (!(stream.end_time > stream.start_time))
    throw InputError(key + ".end_time",
                     fmt::format("= {:.6g} s is out of range (expected > start_time = {:.6g} s)",
                                 stream.end_time, stream.start_time));
  if (stream.packing == StreamPacking::lattice) {
    set_up_lattice();
    return;
  }
  const double centre_area = 4.0 * (half_u_ - R_max) * (half_v_ - R_max);
  volume_fraction_ = stream.mass_flow_rate / (density * normal_speed_ * centre_area);
  if (!(volume_fraction_ <= stream_max_volume_fraction))
    throw InputError(
        key + ".mass_flow_rate",
        fmt::format("= {:.6g} kg/s, the normal speed {:.6g} m/s and the area {:.6g} m^2 open to "
                    "sphere centres do not fit: the stream needs a volume fraction of {:.3f} "
                    "behind the rectangle (expected <= {:.2g}: lower the rate, raise the speed or "
                    "enlarge the rectangle)",
                    stream.mass_flow_rate, normal_speed_, centre_area, volume_fraction_,
                    stream_max_volume_fraction));
}

LatticeLayers lattice_layers(double half_u, double half_v, double R_max) {
  const double spacing = 2.0 * R_max * lattice_spacing_factor;
  const double row = spacing * std::sqrt(3.0) / 2.0;
  const double u_max = half_u - R_max, v_max = half_v - R_max;
  // Layer A: rows along e_v stacked along e_u from the rectangle's first corner (shrunk by
  // R_max), alternate rows shifted by half a spacing; layer B sits in A's hollows, shifted by
  // (spacing / (2√3), spacing / 2).
  const auto fill = [&](double du, double dv, std::vector<LatticeSite>& out) {
    for (std::size_t j = 0;; ++j) {
      const double a = -u_max + du + static_cast<double>(j) * row;
      if (a > u_max + 1e-12 * R_max)
        break;
      const double shift = std::fmod(dv + (j % 2 == 1 ? 0.5 * spacing : 0.0), spacing);
      for (double b = -v_max + shift; b <= v_max + 1e-12 * R_max; b += spacing)
        out.push_back({a, b});
    }
  };
  LatticeLayers l;
  fill(0.0, 0.0, l.even);
  fill(spacing / (2.0 * std::sqrt(3.0)), 0.5 * spacing, l.odd);
  // Too small a rectangle for B: every layer is A, and layers no closer than a spacing.
  const bool offset = !l.odd.empty();
  if (!offset)
    l.odd = l.even;
  l.closest = offset ? spacing * std::sqrt(2.0 / 3.0) : spacing;
  return l;
}

double densest_lattice_fraction(double half_u, double half_v, const SizeSampler& sizes) {
  const LatticeLayers l = lattice_layers(half_u, half_v, sizes.largest_radius());
  const double per_layer =
      0.5 * static_cast<double>(l.even.size() + l.odd.size()) * sizes.mean_volume();
  return std::min(stream_max_lattice_volume_fraction,
                  per_layer / (4.0 * half_u * half_v * l.closest));
}

void StreamInserter::set_up_lattice() {
  LatticeLayers l = lattice_layers(half_u_, half_v_, sizes_.largest_radius());
  sites_[0] = std::move(l.even);
  sites_[1] = std::move(l.odd);
  const double per_layer =
      0.5 * static_cast<double>(sites_[0].size() + sites_[1].size()) * sizes_.mean_volume();
  const double area = 4.0 * half_u_ * half_v_;
  layer_spacing_ = per_layer * density_ * normal_speed_ / stream_.mass_flow_rate;
  volume_fraction_ = stream_.mass_flow_rate / (density_ * normal_speed_ * area);
  const double densest = densest_lattice_fraction(half_u_, half_v_, sizes_);
  if (!(layer_spacing_ >= l.closest && volume_fraction_ <= stream_max_lattice_volume_fraction))
    throw InputError(
        key_ + ".mass_flow_rate",
        fmt::format("= {:.6g} kg/s, the normal speed {:.6g} m/s and the rectangle {:.6g} m x "
                    "{:.6g} m do not fit a packed stream: it needs a volume fraction of {:.3f} "
                    "in the rectangle (expected <= {:.3f}, what layers of these spheres hold "
                    "packed no denser than random close packing: lower the rate, raise the "
                    "speed or enlarge the rectangle)",
                    stream_.mass_flow_rate, normal_speed_, 2.0 * half_u_, 2.0 * half_v_,
                    volume_fraction_, densest));
  order_.reserve(std::max(sites_[0].size(), sites_[1].size()));
}

InputError StreamInserter::blocked(const std::string& what) const {
  return {key_ + ".mass_flow_rate",
          fmt::format("= {:.6g} kg/s, the normal speed {:.6g} m/s and the rectangle {:.6g} m x "
                      "{:.6g} m do not fit: {} (particles already there block it; expected a lower "
                      "rate, a higher speed or a larger rectangle)",
                      stream_.mass_flow_rate, normal_speed_, 2.0 * half_u_, 2.0 * half_v_, what)};
}

double StreamInserter::layer_time(std::uint64_t k) const {
  return stream_.start_time + static_cast<double>(k) * layer_spacing_ / normal_speed_;
}

bool StreamInserter::carried(std::uint64_t k) const {
  // Layer k stands for the mass of [t_k, t_k + a / |v·n|): carried if its middle is before t_end,
  // so the total is ṁ (t_end − t_start) to within half a layer.
  return layer_time(k) + 0.5 * layer_spacing_ / normal_speed_ < stream_.end_time;
}

std::uint64_t StreamInserter::sites_before(std::uint64_t k) const {
  return (k + 1) / 2 * sites_[0].size() + k / 2 * sites_[1].size();
}

std::size_t StreamInserter::insert_lattice(ParticleStore& store, double time, double dt,
                                           ParticleId& next_id, std::mt19937_64& rng) {
  std::uint64_t last = next_layer_; // one past the last layer due in this call
  while (layer_time(last) < time + dt && carried(last))
    ++last;
  if (last == next_layer_)
    return 0;
  const auto mass_of = [&](double R) { return density_ * sphere_volume(R); };
  const double R_max = sizes_.largest_radius();
  // Layer k's centres lie at ξ_k = |v·n| (time − t_k) − R_max downstream of the plane: where
  // the block, moving at v, holds it now (at t_k the layer is just behind the plane).
  const auto xi = [&](std::uint64_t k) { return normal_speed_ * (time - layer_time(k)) - R_max; };
  const double xi_hi = xi(next_layer_), xi_lo = xi(last - 1);
  const double pad = 2.0 * R_max + lattice_jitter * R_max;
  const auto near_block = [&](const Vec3& x, double R) {
    const Vec3 d = x - stream_.centre;
    const double s = dot(d, normal_);
    const double reach = R + pad;
    return s > xi_lo - reach && s < xi_hi + reach && std::abs(dot(d, e_u_)) < half_u_ + reach &&
           std::abs(dot(d, e_v_)) < half_v_ + reach;
  };
  const std::uint64_t new_sites = sites_before(last) - sites_before(next_layer_);
  insertion_detail::Frame frame;
  frame.e1 = e_u_;
  frame.e2 = e_v_;
  frame.e3 = normal_;
  frame.origin =
      stream_.centre - (half_u_ + pad) * e_u_ - (half_v_ + pad) * e_v_ + (xi_lo - pad) * normal_;
  load_grid(store, near_block, frame,
            {2.0 * (half_u_ + pad), 2.0 * (half_v_ + pad), xi_hi - xi_lo + 2.0 * pad}, new_sites);

  store.reserve(store.size() + new_sites);
  std::size_t added = 0;
  const auto jitter = [&] { return lattice_jitter * R_max * (2.0 * uniform01(rng) - 1.0); };
  for (std::uint64_t k = next_layer_; k < last; ++k) {
    const std::vector<LatticeSite>& sites = sites_[k % 2];
    // A random filling order spreads the size sequence over the layer.
    order_.resize(sites.size());
    for (std::size_t p = 0; p < order_.size(); ++p)
      order_[p] = p;
    std::shuffle(order_.begin(), order_.end(), rng);
    const std::uint64_t first_site = sites_before(k);
    for (std::size_t p = 0; p < order_.size(); ++p) {
      const auto g = static_cast<double>(first_site + p);
      const double u = std::fmod(0.5 + g * inverse_golden_ratio, 1.0);
      const double R = sizes_.radius(sizes_.class_at(u));
      const LatticeSite& site = sites[order_[p]];
      const Vec3 x = stream_.centre + (site.a + jitter()) * e_u_ + (site.b + jitter()) * e_v_ +
                     (xi(k) + jitter()) * normal_;
      if (!grid_.is_free(x, R)) {
        skipped_mass_ += mass_of(R);
        continue;
      }
      grid_.add(x, R);
      store.add_local(next_id++, stream_.species, R, mass_of(R), x, stream_.velocity);
      inserted_mass_ += mass_of(R);
      ++added;
    }
  }
  next_layer_ = last;
  if (skipped_mass_ > 0.01 * inserted_mass_ + 10.0 * mass_of(R_max))
    throw blocked(
        fmt::format("by t = {:.6g} s {:.6g} kg of the packed stream found its sites taken", time,
                    skipped_mass_));
  return added;
}

double StreamInserter::mass_due(double t) const {
  const double elapsed =
      std::clamp(t - stream_.start_time, 0.0, stream_.end_time - stream_.start_time);
  return stream_.mass_flow_rate * elapsed;
}

std::uint64_t StreamInserter::steps_per_batch(double dt) const {
  if (stream_.packing == StreamPacking::lattice) {
    // One layer per call: the layer due is placed whole, where the block holds it.
    const double k = layer_spacing_ / (normal_speed_ * dt);
    return k >= 2.0 ? static_cast<std::uint64_t>(std::min(k, 1e6)) : 1U;
  }
  // A dense stream gets shorter batches: a batch lands on the previous one's spheres still in
  // the slab, and random placement needs room near the 0.3 limit.
  const double k = 2.0 * sizes_.largest_radius() / (normal_speed_ * dt) *
                   std::max(0.0, 1.0 - volume_fraction_ / stream_max_volume_fraction);
  // Capped far above any real case, so the cast stays defined for a crawling stream.
  return k >= 2.0 ? static_cast<std::uint64_t>(std::min(k, 1e6)) : 1U;
}

bool StreamInserter::due(double time, double dt, std::mt19937_64& rng) {
  CHUTE_REQUIRE(std::isfinite(time) && std::isfinite(dt) && dt > 0.0, "time and dt > 0 finite");
  if (time >= stream_.end_time || time + dt <= stream_.start_time)
    return false;
  if (stream_.packing == StreamPacking::lattice)
    return layer_time(next_layer_) < time + dt && carried(next_layer_);
  if (pending_radius_ == 0.0)
    pending_radius_ = sizes_.sample(rng);
  return inserted_mass_ + 0.5 * density_ * sphere_volume(pending_radius_) <= mass_due(time + dt);
}

std::size_t StreamInserter::insert(ParticleStore& store, double time, double dt,
                                   ParticleId& next_id, std::mt19937_64& rng) {
  CHUTE_REQUIRE(store.ghost_count() == 0, "insert particles before ghosts are made");
  if (stream_.packing == StreamPacking::lattice)
    return insert_lattice(store, time, dt, next_id, rng);
  if (!due(time, dt, rng))
    return 0;
  const double mass_due_now = mass_due(time + dt);
  const auto mass_of = [&](double R) { return density_ * sphere_volume(R); };

  // Slab of sphere surfaces [0, H] behind the plane; centres at depth s in [R, R + H].
  const double R_max = sizes_.largest_radius();
  const double R_min = sizes_.smallest_radius();
  const double H = std::max(normal_speed_ * dt, 4.0 * R_max);
  const Vec3 upstream = -normal_;
  const auto near_slab = [&](const Vec3& x, double R) {
    const Vec3 d = x - stream_.centre;
    const double pad = R + R_max;
    const double s = dot(d, upstream);
    return s > R_min - pad && s < R_max + H + pad && std::abs(dot(d, e_u_)) < half_u_ + pad &&
           std::abs(dot(d, e_v_)) < half_v_ + pad;
  };
  const auto expected_new =
      static_cast<std::size_t>((mass_due_now - inserted_mass_) / sizes_.mean_mass(density_)) + 1;

  insertion_detail::Frame frame;
  frame.e1 = e_u_;
  frame.e2 = e_v_;
  frame.e3 = upstream;
  frame.origin = stream_.centre - (half_u_ + R_max) * e_u_ - (half_v_ + R_max) * e_v_ +
                 (R_min - R_max) * upstream;
  load_grid(store, near_slab, frame,
            {2.0 * (half_u_ + R_max), 2.0 * (half_v_ + R_max), H + 3.0 * R_max - R_min},
            expected_new);

  store.reserve(store.size() + expected_new);
  std::size_t added = 0;
  while (inserted_mass_ + 0.5 * mass_of(pending_radius_) <= mass_due_now) {
    const double R = pending_radius_;
    bool placed = false;
    for (std::size_t attempt = 0; attempt < attempts_per_sphere && !placed; ++attempt) {
      const double a = (half_u_ - R) * (2.0 * uniform01(rng) - 1.0);
      const double b = (half_v_ - R) * (2.0 * uniform01(rng) - 1.0);
      const double s = R + H * uniform01(rng);
      const Vec3 x = stream_.centre + a * e_u_ + b * e_v_ + s * upstream;
      if (grid_.is_free(x, R)) {
        grid_.add(x, R);
        store.add_local(next_id++, stream_.species, R, mass_of(R), x, stream_.velocity);
        placed = true;
      }
    }
    if (!placed)
      break;
    ++added;
    inserted_mass_ += mass_of(R);
    pending_radius_ = sizes_.sample(rng);
  }

  const double backlog = mass_due_now - inserted_mass_;
  const double slab_mass = stream_.mass_flow_rate * H / normal_speed_;
  if (backlog > slab_mass + 10.0 * mass_of(R_max))
    throw blocked(
        fmt::format("at t = {:.6g} s {:.6g} kg are still waiting for room behind the rectangle",
                    time, backlog));
  return added;
}

} // namespace chute::dem
