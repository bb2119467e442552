#pragma once
// DMT adhesion (docs/dem/contact-laws.md §3.8; Derjaguin, Muller & Toporov 1975; the `dmt`
// normal model of LAMMPS' pair granular): a constant pull F_coh = −2π Δγ R* while the surfaces
// overlap, Δγ = the pair's surface_energy (the work of adhesion; LAMMPS' γ is Δγ/2), R* = R_i R_j /
// (R_i + R_j), wall: R* = R_i. Unlike SJKR's pull it does not grow with the contact area, so a bed
// pressed harder on a wall keeps the same pull per contact and its wall yield locus stays straight
// (docs/calibration.md §2a). No history, no range. Also the sum SJKR + DMT: SJKR for the pairs
// whose cohesion_energy_density is set, DMT for those whose surface_energy is set (ore-ore SJKR,
// ore-wall DMT, as example 09 calibrates them).

#include "dem/contact/checks.h"
#include "dem/contact/cohesion/sjkr.h"
#include "dem/contact/cohesion/sum.h"
#include "dem/contact/slots.h"

#include <cstdint>
#include <numbers>
#include <string_view>

namespace chute::dem {

struct Dmt {
  struct Params {
    double pull = 0.0; ///< 2π Δγ [N/m]; the pull is this times R*
  };
  static constexpr std::size_t history_size = 0;
  static constexpr std::string_view word = "dmt";
  static constexpr const char* name = "dmt";
  static constexpr bool has_range = false;
  static constexpr bool branch_free = true;
  static constexpr bool moves_liquid = false;
  static constexpr LiggghtsKeyword liggghts{
      .pair = "",
      .wall = "",
      .pair_note = "LIGGGHTS 3.8 has no DMT cohesion model; the export leaves the constant pull "
                   "out (LAMMPS' pair granular has it as normal model dmt)"};

  static Params mix(const ContactProperties& props, std::uint32_t a, std::uint32_t b) {
    contact_checks::require_pair(props, a, b);
    const double w = props.interaction(a, b).surface_energy;
    contact_checks::require_non_negative(w, contact_checks::pair_key(props, a, b, "surface_energy"),
                                         "J/m^2");
    return {2.0 * std::numbers::pi * w};
  }
  static double contact_distance_factor(const ContactProperties&) { return 1.0; }

  CHUTE_DEM_HOT static CohesionResult touching(const Params& p, const ContactGeometry& g, double*) {
    CohesionResult r;
    r.normal = -p.pull * g.R_star;
    return r;
  }
  static CohesionResult separated(const Params&, const ContactGeometry&, double*) { return {}; }
};

struct SjkrDmt : CohesionSum<Sjkr, Dmt> {
  static constexpr std::string_view word = "sjkr+dmt";
  static constexpr const char* name = "sjkr + dmt";
  static constexpr bool branch_free = true;
  static constexpr LiggghtsKeyword liggghts{
      .pair = "sjkr",
      .wall = "sjkr",
      .pair_note = "cohesion SJKR + DMT has no LIGGGHTS equivalent (one cohesion model per pair "
                   "style); exported as SJKR alone, the constant DMT pull is left out"};
};

} // namespace chute::dem
