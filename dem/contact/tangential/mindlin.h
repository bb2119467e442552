#pragma once
// Mindlin tangential spring with history and a Coulomb limit, as LIGGGHTS 3.8
// `tangential history` (docs/dem/contact-laws.md §3.2). History: the shear displacement ξ (3
// doubles).
//   ξ ← ξ + v_t Δt;  ξ ← ξ − (ξ·n) n   (projection, not magnitude preserving)
//   F_el = −k_t ξ;  F_c = μ |F_n|
//   k_t|ξ| > F_c:  F_t = F_el F_c/(k_t|ξ|), ξ ← −F_t/k_t   (slip, no dashpot)
//   otherwise:     F_t = −k_t ξ − γ_t v_t, capped at F_c    (stick; the cap is ours, see force())
// F_n is the normal-model force, plus the cohesion force with tangential_reduce
// (docs/dem/contact-laws.md §2).

#include "dem/contact/checks.h"
#include "dem/contact/slots.h"
#include "dem/physical_ranges.h"

#include <cmath>
#include <cstdint>

namespace chute::dem {

struct Mindlin {
  struct Params {
    double friction = 0.0; ///< μ [-]
    bool damping = true;   ///< tangential_damping
    bool reduce = false;   ///< tangential_reduce: cohesion enters the Coulomb limit
  };
  static constexpr std::size_t history_size = 3;
  static constexpr std::string_view word = "mindlin";
  static constexpr const char* name = "mindlin";
  static constexpr LiggghtsKeyword liggghts{.pair = "history", .wall = "history"};
  static constexpr bool branch_free = true;

  static Params mix(const ContactProperties& props, std::uint32_t a, std::uint32_t b) {
    contact_checks::require_pair(props, a, b);
    const double mu = props.interaction(a, b).friction;
    contact_checks::require_closed_range(
        mu, 0.0, ranges::max_friction, contact_checks::pair_key(props, a, b, "friction"), "", "mu");
    return {mu, props.options.tangential_damping, props.options.tangential_reduce};
  }

  /// Touching contacts only. `normal` carries k_t and γ_t, `coulomb_normal` the F_n of the limit.
  /// As LIGGGHTS, a spring beyond μ|F_n| slips (truncated, no dashpot). Unlike LIGGGHTS, a spring
  /// below the limit plus its dashpot is capped at μ|F_n| too: LIGGGHTS lets the dashpot push the
  /// force past the limit while a fast contact loads, which breaks the rigid-body sliding results
  /// (Chung & Ooi tests 6 and 8); capping the sum and rebasing the spring (LAMMPS) instead leaves
  /// the spring pointing against the slip and the friction falls below μ|F_n| as the slip slows.
  CHUTE_DEM_HOT static Vec3 force(const Params& p, const ContactGeometry& g,
                                  const NormalResult& normal, double coulomb_normal, double* h) {
    Vec3 xi{h[0] + g.v_t.x * g.dt, h[1] + g.v_t.y * g.dt, h[2] + g.v_t.z * g.dt};
    xi -= dot(xi, g.n) * g.n;
    const double k_t = normal.k_t;
    const double limit = p.friction * std::abs(coulomb_normal);
    const Vec3 spring_force = -k_t * xi;
    const double spring = std::sqrt(norm2(spring_force));
    // Every branch is computed and the outcome selected, so that the batched pair pass
    // (dem/force_pass.h) can run this on several contacts at once; the selected values are the
    // ones the branches would give, to the bit (an unselected quotient may be 0/0, never used).
    const bool slips = spring > limit;
    const Vec3 slip_force = spring_force * (limit / spring);
    const Vec3 slip_xi = slip_force * (-1.0 / k_t);
    Vec3 damped = spring_force - normal.gamma_t * g.v_t;
    const double total = std::sqrt(norm2(damped));
    damped = select(total > limit, damped * (limit / total), damped);
    const Vec3 stick_force = choose(p.damping, damped, spring_force);
    xi = select(slips, slip_xi, xi);
    h[0] = xi.x;
    h[1] = xi.y;
    h[2] = xi.z;
    return select(slips, slip_force, stick_force);
  }
};

} // namespace chute::dem
