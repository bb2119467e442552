#pragma once
// Helpers for the contact-law tests: property tables, single-contact geometries, and small
// integrators that drive one contact (1-D normal impact, 3-D sphere on a plane wall).

#include "dem/contact/geometry.h"
#include "dem/contact/properties.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

namespace chute::dem::testing {

constexpr double pi = std::numbers::pi;

inline double sphere_mass(double rho, double R) {
  return rho * 4.0 / 3.0 * pi * R * R * R;
}

inline Material particle(const std::string& name, double E, double nu, double rho) {
  Material m;
  m.name = name;
  m.youngs_modulus = E;
  m.poisson_ratio = nu;
  m.density = rho;
  return m;
}

inline Material wall(const std::string& name, double E, double nu) {
  Material m;
  m.name = name;
  m.youngs_modulus = E;
  m.poisson_ratio = nu;
  m.is_wall = true;
  return m;
}

/// Species list with the same interaction for every pair.
inline ContactProperties properties(std::vector<Material> species, const Interaction& in) {
  ContactProperties p;
  p.species = std::move(species);
  p.interactions.assign(p.species.size() * p.species.size(), in);
  return p;
}

/// A particle-particle contact along n = +z (i above j) with overlap delta (negative: gap).
inline ContactGeometry pair_contact(double R_i, double R_j, double m_i, double m_j, double delta,
                                    double dt = 1e-6) {
  ContactGeometry g;
  g.n = {0.0, 0.0, 1.0};
  g.delta_n = delta;
  g.r = R_i + R_j - delta;
  g.R_i = R_i;
  g.R_j = R_j;
  g.R_star = R_i * R_j / (R_i + R_j);
  g.m_i = m_i;
  g.m_j = m_j;
  g.m_star = m_i * m_j / (m_i + m_j);
  g.c_i = R_i - 0.5 * delta;
  g.c_j = R_j - 0.5 * delta;
  g.dt = dt;
  return g;
}

/// A particle-wall contact, wall below along n = +z, centre-to-wall distance d = R − delta. The
/// lever arm is LIGGGHTS' c_i = R − δ/2 (surface_model_default.h uses it for walls too).
inline ContactGeometry wall_contact(double R, double m, double delta, double dt = 1e-6) {
  ContactGeometry g;
  g.n = {0.0, 0.0, 1.0};
  g.delta_n = delta;
  g.r = R - delta;
  g.R_i = R;
  g.R_star = R;
  g.m_i = m;
  g.m_star = m;
  g.c_i = R - 0.5 * delta;
  g.dt = dt;
  g.is_wall = true;
  return g;
}

/// The same geometry seen from j: n, velocities and radii swapped (particle pairs only).
inline ContactGeometry swapped(const ContactGeometry& g) {
  ContactGeometry s = g;
  s.n = -g.n;
  std::swap(s.R_i, s.R_j);
  std::swap(s.m_i, s.m_j);
  std::swap(s.c_i, s.c_j);
  std::swap(s.liquid_i, s.liquid_j);
  s.v_t = -g.v_t;
  s.omega_rel = -g.omega_rel;
  return s; // v_n = (v_j − v_i)·(−n) is unchanged
}

struct Impact {
  double delta_max = 0.0; ///< [m]
  double force_max = 0.0; ///< [N]
  double duration = 0.0;  ///< first touch to last touch [s]
  double v_out = 0.0;     ///< rebound normal speed (positive = separating) [m/s]
};

/// Head-on impact at approach speed v0 integrated with RK4 in the relative coordinate,
/// m* dv_n/dt = F_n(δ, v_n), dδ/dt = −v_n, from first touch to separation (crossing interpolated).
/// `g` supplies radii and masses; `force(g, history)` returns the normal force component.
template <class Force>
Impact normal_impact(ContactGeometry g, double v0, double dt, std::vector<double>& history,
                     Force&& force) {
  Impact out;
  double delta = 0.0;
  double v = -v0;
  double t = 0.0;
  const auto accel = [&](double d, double vn) {
    ContactGeometry s = g;
    s.delta_n = d;
    s.r = g.is_wall ? g.R_i - d : g.R_i + g.R_j - d;
    s.c_i = g.R_i - 0.5 * d;
    s.c_j = g.is_wall ? 0.0 : g.R_j - 0.5 * d;
    s.v_n = vn;
    std::vector<double> h = history; // stages must not advance the history
    return force(s, h.data()) / g.m_star;
  };
  for (int step = 0; step < 100000000; ++step) {
    const double k1d = -v, k1v = accel(delta, v);
    const double k2d = -(v + 0.5 * dt * k1v),
                 k2v = accel(delta + 0.5 * dt * k1d, v + 0.5 * dt * k1v);
    const double k3d = -(v + 0.5 * dt * k2v),
                 k3v = accel(delta + 0.5 * dt * k2d, v + 0.5 * dt * k2v);
    const double k4d = -(v + dt * k3v), k4v = accel(delta + dt * k3d, v + dt * k3v);
    const double nd = delta + dt / 6.0 * (k1d + 2.0 * k2d + 2.0 * k3d + k4d);
    const double nv = v + dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    if (nd <= 0.0 && step > 0) {
      const double frac = delta / (delta - nd);
      out.duration = t + frac * dt;
      out.v_out = v + frac * (nv - v);
      return out;
    }
    delta = nd;
    v = nv;
    t += dt;
    out.delta_max = std::max(out.delta_max, delta);
    ContactGeometry s = g;
    s.delta_n = delta;
    s.r = g.is_wall ? g.R_i - delta : g.R_i + g.R_j - delta;
    s.c_i = g.R_i - 0.5 * delta;
    s.c_j = g.is_wall ? 0.0 : g.R_j - 0.5 * delta;
    s.v_n = v;
    out.force_max = std::max(out.force_max, force(s, history.data()));
  }
  return out;
}

} // namespace chute::dem::testing
