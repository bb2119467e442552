#pragma once
// Hertz normal force with the LIGGGHTS δ^{1/4} dashpot (docs/dem/contact-laws.md §3.1, LIGGGHTS
// normal_model_hertz.h): S_n = 2E*√(R*δ), k_n = 4/3 E*√(R*δ), γ_n = −2√(5/6) β √(S_n m*),
// F_n = k_n δ − γ_n v_n, optionally clipped to F_n >= 0 (limit_force). Mindlin gets
// k_t = 8G*√(R*δ) and γ_t = −2√(5/6) β √(k_t m*).

#include "dem/contact/checks.h"
#include "dem/contact/mixing.h"
#include "dem/contact/slots.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace chute::dem {

struct Hertz {
  struct Params {
    double E_star = 0.0; ///< E* [Pa]
    double G_star = 0.0; ///< G* [Pa]
    double beta = 0.0;   ///< ln e/√(ln²e + π²) [-]
    bool limit_force = false;
    double gamma_ratio = 0.0; ///< γ_t/γ_n = √(k_t/S_n) = √(4G*/E*), set by mix [-]
  };
  static constexpr std::size_t history_size = 0;
  static constexpr std::string_view word = "hertz";
  static constexpr const char* name = "hertz";
  static constexpr bool own_adhesion = false;
  static constexpr bool branch_free = true;
  static constexpr LiggghtsKeyword liggghts{.pair = "hertz", .wall = "hertz"};

  static Params mix(const ContactProperties& props, std::uint32_t a, std::uint32_t b) {
    contact_checks::require_pair(props, a, b);
    contact_checks::elastic(props, a);
    contact_checks::elastic(props, b);
    const Interaction& in = props.interaction(a, b);
    contact_checks::restitution(in.restitution,
                                contact_checks::pair_key(props, a, b, "restitution"));
    const Material& ma = props.species[a];
    const Material& mb = props.species[b];
    Params p{mixing::effective_youngs_modulus(ma, mb), mixing::effective_shear_modulus(ma, mb),
             mixing::damping_beta(in.restitution), props.options.limit_force};
    p.gamma_ratio = std::sqrt(4.0 * p.G_star / p.E_star);
    return p;
  }

  /// Touching contacts only (g.delta_n > 0).
  CHUTE_DEM_HOT static NormalResult force(const Params& p, const ContactGeometry& g,
                                          double* /*history*/) {
    constexpr double c = 1.8257418583505538; // 2√(5/6)
    const double root = std::sqrt(g.R_star * g.delta_n);
    const double S_n = 2.0 * p.E_star * root;
    const double k_n = (4.0 / 3.0) * p.E_star * root;
    const double gamma_n = -c * p.beta * std::sqrt(S_n * g.m_star);
    NormalResult r;
    r.elastic = k_n * g.delta_n;
    r.force = r.elastic - gamma_n * g.v_n;
    r.force = choose(p.limit_force, std::max(r.force, 0.0), r.force);
    r.k_t = 8.0 * p.G_star * root;
    r.gamma_t = gamma_n * p.gamma_ratio; // −2√(5/6) β √(k_t m*) without a second root

    return r;
  }

  /// Undamped Hertz impact duration t_c = 2.868 [m*²/(R* E*² v)]^{1/5} (docs/dem/contact-laws.md
  /// §3.1).
  static double collision_time(const Params& p, double m_star, double R_star, double v_impact) {
    return mixing::power_law_contact_time((4.0 / 3.0) * p.E_star * std::sqrt(R_star), 1.5, m_star,
                                          v_impact);
  }
};

} // namespace chute::dem
