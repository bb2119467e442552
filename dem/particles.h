#pragma once
// Particles as structure-of-arrays. The first n_local entries are owned by this process; entries
// from n_local on are ghosts (copies of a neighbour rank's particles, issue 7). Physics code reads
// both and integrates only the owned ones; nothing here knows about MPI.

#include "dem/vec3.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace chute::dem {

/// Global particle id: unique across ranks and stable for a particle's whole life.
using ParticleId = std::uint64_t;

struct ParticleStore {
  std::vector<Vec3> position;         ///< x [m]
  std::vector<Vec3> velocity;         ///< v [m/s]
  std::vector<Vec3> angular_velocity; ///< ω [rad/s]
  std::vector<Vec3> force;            ///< accumulated force [N]
  std::vector<Vec3> torque;           ///< accumulated torque [N m]
  std::vector<double> radius;         ///< R [m]
  std::vector<double> mass;           ///< m [kg]
  std::vector<double> liquid;      ///< surface liquid content s, volume fraction of the solid [-]
  std::vector<double> liquid_flux; ///< ds/dt accumulated in the force pass [1/s]
  std::vector<std::uint32_t> species; ///< index into the species table
  std::vector<ParticleId> id;         ///< global id
  std::size_t n_local = 0;            ///< owned particles: indices [0, n_local)

  std::size_t size() const { return radius.size(); }
  std::size_t ghost_count() const { return size() - n_local; }

  /// Appends an owned particle (only while there are no ghosts) and returns its index.
  std::size_t add_local(ParticleId pid, std::uint32_t species_index, double R, double m,
                        const Vec3& x, const Vec3& v = {}, const Vec3& w = {}, double s = 0.0) {
    const std::size_t i = push(pid, species_index, R, m, x, v, w, s);
    n_local = size();
    return i;
  }

  /// Appends a ghost copy after the owned particles.
  std::size_t add_ghost(ParticleId pid, std::uint32_t species_index, double R, double m,
                        const Vec3& x, const Vec3& v, const Vec3& w, double s) {
    return push(pid, species_index, R, m, x, v, w, s);
  }

  /// Drops every ghost.
  void clear_ghosts() { resize(n_local); }

  /// Removes owned particle i by moving the last owned one into its place (no ghosts allowed).
  void remove_local(std::size_t i) {
    const std::size_t last = n_local - 1;
    if (i != last)
      copy(last, i);
    resize(last);
    n_local = last;
  }

  /// Reorders the owned particles: new index k holds the particle that was at order[k]. Used to
  /// sort particles by cell so neighbours sit close in memory.
  void permute_local(const std::vector<std::size_t>& order) {
    permute(position, order);
    permute(velocity, order);
    permute(angular_velocity, order);
    permute(force, order);
    permute(torque, order);
    permute(radius, order);
    permute(mass, order);
    permute(liquid, order);
    permute(liquid_flux, order);
    permute(species, order);
    permute(id, order);
  }

  void reserve(std::size_t n) {
    position.reserve(n);
    velocity.reserve(n);
    angular_velocity.reserve(n);
    force.reserve(n);
    torque.reserve(n);
    radius.reserve(n);
    mass.reserve(n);
    liquid.reserve(n);
    liquid_flux.reserve(n);
    species.reserve(n);
    id.reserve(n);
  }

private:
  std::size_t push(ParticleId pid, std::uint32_t species_index, double R, double m, const Vec3& x,
                   const Vec3& v, const Vec3& w, double s) {
    position.push_back(x);
    velocity.push_back(v);
    angular_velocity.push_back(w);
    force.push_back({});
    torque.push_back({});
    radius.push_back(R);
    mass.push_back(m);
    liquid.push_back(s);
    liquid_flux.push_back(0.0);
    species.push_back(species_index);
    id.push_back(pid);
    return size() - 1;
  }

  void resize(std::size_t n) {
    position.resize(n);
    velocity.resize(n);
    angular_velocity.resize(n);
    force.resize(n);
    torque.resize(n);
    radius.resize(n);
    mass.resize(n);
    liquid.resize(n);
    liquid_flux.resize(n);
    species.resize(n);
    id.resize(n);
  }

  void copy(std::size_t from, std::size_t to) {
    position[to] = position[from];
    velocity[to] = velocity[from];
    angular_velocity[to] = angular_velocity[from];
    force[to] = force[from];
    torque[to] = torque[from];
    radius[to] = radius[from];
    mass[to] = mass[from];
    liquid[to] = liquid[from];
    liquid_flux[to] = liquid_flux[from];
    species[to] = species[from];
    id[to] = id[from];
  }

  template <class T> void permute(std::vector<T>& a, const std::vector<std::size_t>& order) {
    std::vector<T> out;
    out.reserve(a.size());
    for (const std::size_t k : order)
      out.push_back(a[k]);
    for (std::size_t k = order.size(); k < a.size(); ++k)
      out.push_back(a[k]); // ghosts keep their place
    a.swap(out);
  }
};

} // namespace chute::dem
