#pragma once
// Velocity Verlet for translation and rotation of the owned particles (docs/dem/solver.md, Time
// integration): a half kick with the old forces, a drift, new forces, a half kick. Spheres: I =
// (2/5) m R².

#include "dem/particles.h"

#include <cstddef>

namespace chute::dem {

/// v += Δt/2 F/m and ω += Δt/2 T/I for every owned particle.
inline void half_kick(ParticleStore& p, double dt) {
  const double h = 0.5 * dt;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    // One division: 1/(m R²) gives both 1/m and 1/I = 2.5/(m R²).
    const double R2 = p.radius[i] * p.radius[i];
    const double inv_mR2 = 1.0 / (p.mass[i] * R2);
    const double inv_m = inv_mR2 * R2;
    const double inv_I = 2.5 * inv_mR2;
    p.velocity[i] += (h * inv_m) * p.force[i];
    p.angular_velocity[i] += (h * inv_I) * p.torque[i];
  }
}

/// x += Δt v for every owned particle.
inline void drift(ParticleStore& p, double dt) {
  for (std::size_t i = 0; i < p.n_local; ++i)
    p.position[i] += dt * p.velocity[i];
}

/// Starts a force pass: F = m g, T = 0, no liquid flux.
inline void reset_forces(ParticleStore& p, const Vec3& gravity) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.force[i] = p.mass[i] * gravity;
    p.torque[i] = {};
    p.liquid_flux[i] = 0.0;
  }
}

/// s += Δt ds/dt (explicit, as LIGGGHTS' transport equation), never below zero by round-off.
inline void update_liquid(ParticleStore& p, double dt) {
  for (std::size_t i = 0; i < p.n_local; ++i) {
    const double s = p.liquid[i] + dt * p.liquid_flux[i];
    p.liquid[i] = s > 0.0 ? s : 0.0;
  }
}

} // namespace chute::dem
