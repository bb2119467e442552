#pragma once
// Internal to dem/ (included by simulation_state.h only): the exchange policy of a serial run.
// Nothing travels between ranks; the only ghosts are the periodic images of docs/dem/periodic.md:
// ghost g = n_local + k copies particle image_origin[k] shifted by image_shift[k] (a multiple of
// the domain's extent along each periodic axis), made at every list build, moved with their
// originals at every other step.

#include "core/errors.h"
#include "dem/particles.h"
// RunState: from dem/simulation_state.h, which includes this header after defining it.

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace chute::dem::simulation_detail {

inline double& component(Vec3& v, int axis) {
  return axis == 0 ? v.x : axis == 1 ? v.y : v.z;
}
inline double component(const Vec3& v, int axis) {
  return axis == 0 ? v.x : axis == 1 ? v.y : v.z;
}

struct SerialExchange {
  std::vector<std::uint32_t> image_origin;
  std::vector<Vec3> image_shift;
  ParticleStore scratch; ///< a periodic run's stream insertion: the particles and images nearby

  static bool any(const RunState&, bool local) { return local; }

  /// Owned particles beyond a periodic face are moved back by the domain's extent, so that they
  /// re-enter at the other face with the same velocity (and spin, liquid, contact history, which
  /// are keyed by id). Between builds a particle may be outside by up to skin/2: its images and
  /// the pair list's skin cover it.
  static void before_removal(RunState& s) {
    if (!s.periodic_any)
      return;
    for (int a = 0; a < 3; ++a) {
      if (!s.setup.periodic[static_cast<std::size_t>(a)])
        continue;
      const double lo = component(s.setup.domain.lo, a);
      const double extent = component(s.setup.domain.hi, a) - lo;
      for (std::size_t i = 0; i < s.particles.n_local; ++i) {
        double& x = component(s.particles.position[i], a);
        if (x < lo || x >= lo + extent)
          x -= extent * std::floor((x - lo) / extent);
        if (x >= lo + extent) // round-off of a particle a hair below lo
          x = lo;
      }
    }
  }

  void distribute(RunState&) const {}

  /// Appends, as ghosts, the periodic images of every owned particle (and, for a second periodic
  /// axis, of the images already made: edges and corners) whose centre lies within the ghost
  /// cut-off f_c 2 R_max + skin of a periodic face: all partners across the face that the pair
  /// list can need before the next build (as for the halo of a parallel run, parallel.md §3).
  void make_ghosts(RunState& s) {
    image_origin.clear();
    image_shift.clear();
    if (!s.periodic_any)
      return;
    ParticleStore& p = s.particles;
    const double cutoff = s.halo_cutoff(s.largest_radius());
    for (int a = 0; a < 3; ++a) {
      if (!s.setup.periodic[static_cast<std::size_t>(a)])
        continue;
      const double lo = component(s.setup.domain.lo, a);
      const double hi = component(s.setup.domain.hi, a);
      const double extent = hi - lo;
      if (!(extent >= 2.0 * cutoff))
        throw InputError("dem.domain.periodic",
                         fmt::format("= {}: the domain is {:.6g} m wide along {}, less than two "
                                     "neighbour cut-offs (2 x {:.6g} m, the cut-off f_c 2 R_max + "
                                     "skin); allowed: a width of at least {:.6g} m",
                                     "xyz"[a], extent, "xyz"[a], cutoff, 2.0 * cutoff));
      Vec3 period{};
      component(period, a) = extent;
      const std::size_t n = p.size();
      for (std::size_t i = 0; i < n; ++i) {
        const double x = component(p.position[i], a);
        const bool owned = i < p.n_local;
        const auto origin = owned ? static_cast<std::uint32_t>(i) : image_origin[i - p.n_local];
        const Vec3 base = owned ? Vec3{} : image_shift[i - p.n_local];
        if (x < lo + cutoff)
          add_image(p, origin, base + period);
        if (x >= hi - cutoff)
          add_image(p, origin, base - period);
      }
    }
  }

  void fit_walls(RunState&, double) const {} // a serial run holds every wall

  /// Moves the images with their originals (position, velocity, spin, liquid), as the halo's
  /// forward update does: every step that does not rebuild, before the force pass.
  void forward(RunState& s) const {
    ParticleStore& p = s.particles;
    const std::size_t n_local = p.n_local;
    const std::size_t images = image_origin.size();
    for (std::size_t k = 0; k < images; ++k) {
      const std::size_t g = n_local + k;
      const std::uint32_t o = image_origin[k];
      p.position[g] = p.position[o] + image_shift[k];
      p.velocity[g] = p.velocity[o];
      p.angular_velocity[g] = p.angular_velocity[o];
      p.liquid[g] = p.liquid[o];
    }
  }

  /// Without periodic axes the stream places its spheres in the run's store itself. With them
  /// the new spheres must not overlap the images across a periodic face either, so the owned
  /// particles and images near the slab go into a scratch store, in store order.
  ParticleStore& stream_neighbours(RunState& s, std::size_t k, double batch) {
    if (!s.periodic_any)
      return s.particles;
    const Box near = s.stream_neighbourhood(k, batch, s.largest_radius());
    const ParticleStore& p = s.particles;
    scratch = ParticleStore{};
    for (std::size_t i = 0; i < p.size(); ++i)
      if (inside(near, p.position[i]))
        scratch.add_local(p.id[i], p.species[i], p.radius[i], p.mass[i], p.position[i]);
    return scratch;
  }

  /// Spheres placed in the run's store are wetted there; those placed in the scratch store join
  /// the owned particles (the images are remade at the rebuild that follows).
  static void keep_inserted(RunState& s, const ParticleStore& placed, std::size_t first) {
    if (&placed == &s.particles) {
      s.wet(first);
      return;
    }
    s.particles.clear_ghosts();
    const std::size_t first_new = s.particles.n_local;
    for (std::size_t i = first; i < placed.n_local; ++i)
      s.particles.add_local(placed.id[i], placed.species[i], placed.radius[i], placed.mass[i],
                            placed.position[i], placed.velocity[i], placed.angular_velocity[i]);
    s.wet(first_new);
  }

private:
  void add_image(ParticleStore& p, std::uint32_t origin, const Vec3& shift) {
    p.add_ghost(p.id[origin], p.species[origin], p.radius[origin], p.mass[origin],
                p.position[origin] + shift, p.velocity[origin], p.angular_velocity[origin],
                p.liquid[origin]);
    image_origin.push_back(origin);
    image_shift.push_back(shift);
  }
};

} // namespace chute::dem::simulation_detail
