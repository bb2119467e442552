#pragma once
// Rolling resistance slots (docs/dem/contact-laws.md §3.3; LIGGGHTS rolling_model_cdt.h, _epsd2.h).
// Each returns the resisting moment M_r; the law applies T_i −= M_r, T_j += M_r. Torsion (rotation
// about n) is not resisted.
//   none
//   CDT  : M_r = μ_r R* |f_el| ω̂_rel with its component along n removed (f_el = k_n δ_n for
//          Hertz, f_hys for EEPA); no history
//   EPSD2: M ← M + k_r ω_rel,t Δt, k_r = k_t R*²;  |M| <= μ_r R* |F_n| (scaled back onto the
//          limit), no dashpot; history M (3 doubles), neither rotated nor re-projected

#include "dem/contact/checks.h"
#include "dem/contact/slots.h"
#include "dem/physical_ranges.h"

#include <cmath>
#include <cstdint>

namespace chute::dem {

struct NoRolling {
  struct Params {};
  static constexpr std::size_t history_size = 0;
  static constexpr std::string_view word = "none";
  static constexpr bool branch_free = true;
  static constexpr const char* name = "";
  static constexpr LiggghtsKeyword liggghts{.pair = "", .wall = ""};

  static Params mix(const ContactProperties&, std::uint32_t, std::uint32_t) { return {}; }
  CHUTE_DEM_HOT static Vec3 torque(const Params&, const ContactGeometry&, const NormalResult&,
                                   double, double*) {
    return {};
  }
};

namespace detail {
inline double rolling_friction(const ContactProperties& props, std::uint32_t a, std::uint32_t b) {
  contact_checks::require_pair(props, a, b);
  const double mu_r = props.interaction(a, b).rolling_friction;
  contact_checks::require_closed_range(mu_r, 0.0, ranges::max_friction,
                                       contact_checks::pair_key(props, a, b, "rolling_friction"),
                                       "", "mu_r");
  return mu_r;
}
} // namespace detail

struct Cdt {
  struct Params {
    double mu_r = 0.0; ///< μ_r [-]
  };
  static constexpr std::size_t history_size = 0;
  static constexpr std::string_view word = "cdt";
  static constexpr bool branch_free = true;
  static constexpr const char* name = "cdt";
  static constexpr LiggghtsKeyword liggghts{.pair = "cdt", .wall = "cdt"};

  static Params mix(const ContactProperties& props, std::uint32_t a, std::uint32_t b) {
    return {detail::rolling_friction(props, a, b)};
  }
  CHUTE_DEM_HOT static Vec3 torque(const Params& p, const ContactGeometry& g,
                                   const NormalResult& normal, double, double*) {
    const double w = norm(g.omega_rel);
    Vec3 m = (p.mu_r * g.R_star * std::abs(normal.elastic) / w) * g.omega_rel;
    m -= dot(m, g.n) * g.n;
    return select(w > 0.0, m, Vec3{});
  }
};

struct Epsd2 {
  struct Params {
    double mu_r = 0.0; ///< μ_r [-]
  };
  static constexpr std::size_t history_size = 3;
  static constexpr std::string_view word = "epsd2";
  static constexpr bool branch_free = true;
  static constexpr const char* name = "epsd2";
  static constexpr LiggghtsKeyword liggghts{.pair = "epsd2", .wall = "epsd2"};

  static Params mix(const ContactProperties& props, std::uint32_t a, std::uint32_t b) {
    return {detail::rolling_friction(props, a, b)};
  }
  CHUTE_DEM_HOT static Vec3 torque(const Params& p, const ContactGeometry& g,
                                   const NormalResult& normal, double coulomb_normal, double* h) {
    const Vec3 w_t = g.omega_rel - dot(g.omega_rel, g.n) * g.n;
    const double k_r = normal.k_t * g.R_star * g.R_star;
    Vec3 m{h[0], h[1], h[2]};
    // Keep the stored moment in the current tangent plane. LIGGGHTS leaves it as it was, so when
    // the normal turns (a sphere rolling from a face onto an edge) part of it becomes an undamped
    // torque about the normal that spins a resting, adhesive sphere up without limit.
    m -= dot(m, g.n) * g.n;
    m += (k_r * g.dt) * w_t;
    const double limit = p.mu_r * g.R_star * std::abs(coulomb_normal);
    const double mag = norm(m);
    m = select(mag > limit, m * (limit / mag), m);
    h[0] = m.x;
    h[1] = m.y;
    h[2] = m.z;
    return m;
  }
};

} // namespace chute::dem
