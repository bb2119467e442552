#pragma once
// Simplified JKR cohesion (docs/dem/contact-laws.md §3.4; LIGGGHTS cohesion_model_sjkr.h,
// _sjkr2.h): F_coh = −k A while the surfaces overlap, k = cohesion energy density (Ω_CED for
// particle pairs, Ω_AED for particle-wall pairs, both read from the pair's
// cohesion_energy_density).
//   SJKR : A = π a², a² = [(R_i+R_j)² − r²][r² − (R_i−R_j)²]/(4r²)  (exact intersection circle)
//          wall: A = π (R_i² − d²)
//   SJKR2: A = 4π R* δ_n;  wall: A = 2π R_i δ_n  (not twice the SJKR wall value)
// No history, no range: nothing acts at a positive gap.

#include "dem/contact/checks.h"
#include "dem/contact/slots.h"
#include "dem/physical_ranges.h"

#include <algorithm>
#include <cstdint>
#include <numbers>

namespace chute::dem {

enum class SjkrArea { exact, linear };

template <SjkrArea Area> struct SjkrCohesion {
  struct Params {
    double k = 0.0; ///< cohesion energy density [J/m³]
  };
  static constexpr std::size_t history_size = 0;
  static constexpr std::string_view word = Area == SjkrArea::exact ? "sjkr" : "sjkr2";
  static constexpr const char* name = Area == SjkrArea::exact ? "sjkr" : "sjkr2";
  static constexpr bool has_range = false;
  static constexpr bool branch_free = true;
  static constexpr bool moves_liquid = false;
  static constexpr LiggghtsKeyword liggghts{.pair = word, .wall = word};

  static Params mix(const ContactProperties& props, std::uint32_t a, std::uint32_t b) {
    contact_checks::require_pair(props, a, b);
    const double k = props.interaction(a, b).cohesion_energy_density;
    contact_checks::require_closed_range(
        k, 0.0, ranges::max_cohesion_energy_density,
        contact_checks::pair_key(props, a, b, "cohesion_energy_density"), "J/m^3", "k");
    return {k};
  }
  static double contact_distance_factor(const ContactProperties&) { return 1.0; }

  /// Contact area A [m²] of a touching contact.
  CHUTE_DEM_HOT static double area(const ContactGeometry& g) {
    constexpr double pi = std::numbers::pi;
    if constexpr (Area == SjkrArea::exact) {
      if (g.is_wall)
        return pi * std::max(g.R_i * g.R_i - g.r * g.r, 0.0);
      const double r2 = g.r * g.r;
      const double sum = g.R_i + g.R_j;
      const double diff = g.R_i - g.R_j;
      return pi * std::max((sum * sum - r2) * (r2 - diff * diff) / (4.0 * r2), 0.0);
    } else {
      return g.is_wall ? 2.0 * pi * g.R_i * g.delta_n : 4.0 * pi * g.R_star * g.delta_n;
    }
  }

  CHUTE_DEM_HOT static CohesionResult touching(const Params& p, const ContactGeometry& g, double*) {
    CohesionResult r;
    r.normal = -p.k * area(g);
    return r;
  }
  static CohesionResult separated(const Params&, const ContactGeometry&, double*) { return {}; }
};

using Sjkr = SjkrCohesion<SjkrArea::exact>;
using Sjkr2 = SjkrCohesion<SjkrArea::linear>;

} // namespace chute::dem
