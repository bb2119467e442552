#pragma once
// The four slots a contact law is composed of (docs/dem/contact-laws.md §1): normal, tangential
// (always Mindlin), cohesion and rolling. Each slot model is a struct with static members only: a
// plain Params struct, mix() from the properties, history_size, and a static force function that
// reads its inputs and writes only its own history; and its traits, from which the registry
// builds the case-file word tables and the closed table of laws (law_table.h): `word` (its word
// in the case file), `name` (in a law's name, "" for the empty slots), `liggghts` (how the export
// writes it), and per slot `own_adhesion` (normal: takes no cohesion term) or `moves_liquid` and
// `has_range` (cohesion). What one slot hands to the next travels in the return values declared
// here.

#include "dem/contact/geometry.h"
#include "dem/contact/properties.h"

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace chute::dem {

/// What a normal model returns for a touching contact.
struct NormalResult {
  double force = 0.0;   ///< F_n on i along n (spring + dashpot + EEPA f_o, after limit_force) [N]
  double elastic = 0.0; ///< spring part: Hertz k_n δ_n, EEPA f_hys (CDT reads |elastic|) [N]
  double k_t = 0.0;     ///< tangential stiffness for Mindlin [N/m]
  double gamma_t = 0.0; ///< tangential dashpot coefficient (before tangential_damping) [kg/s]
};

/// What a cohesion term returns (touching or separated).
struct CohesionResult {
  double normal = 0.0;    ///< along n on i; negative attracts [N]
  Vec3 tangential;        ///< on i (Easo viscous shear) [N]
  bool active = false;    ///< a separated contact still carries a bridge
  double liquid_to_i = 0; ///< liquid volume moved to i at a rupture [m³]
  double liquid_to_j = 0; ///< to j [m³]
};

/// How a slot model is written in a LIGGGHTS 3.8 granular model (dem/io/liggghts_export.cpp): the
/// word after `model`, `tangential`, `cohesion` or `rolling_friction`, for particle pairs and for
/// walls ("" writes nothing). A note says what the export loses and becomes a warning: pair_note
/// when the pair model is not the same model (the export is then inexact), wall_note when the
/// case has walls.
struct LiggghtsKeyword {
  std::string_view pair;
  std::string_view wall;
  std::string_view pair_note = {};
  std::string_view wall_note = {};
};

/// A slot model may declare `static constexpr bool branch_free = true` when its force function,
/// on a touching contact, takes no branch that depends on the contact (its outcomes are
/// selects), so the compiler can run it on several contacts in SIMD lanes; the default is false.
template <class M> constexpr bool branch_free() {
  if constexpr (requires { M::branch_free; })
    return M::branch_free;
  else
    return false;
}

/// Traits every slot model carries.
template <class M>
concept SlotTraits = requires {
  { M::word } -> std::convertible_to<std::string_view>;
  { M::name } -> std::convertible_to<const char*>;
  { M::liggghts } -> std::convertible_to<LiggghtsKeyword>;
  { M::history_size } -> std::convertible_to<std::size_t>;
};

template <class M>
concept NormalSlot = SlotTraits<M> &&
    requires(const typename M::Params& p, const ContactProperties& props, const ContactGeometry& g,
             double* h, std::uint32_t a) {
  { M::mix(props, a, a) } -> std::same_as<typename M::Params>;
  { M::force(p, g, h) } -> std::same_as<NormalResult>;
  { M::collision_time(p, 1.0, 1.0, 1.0) } -> std::same_as<double>;
  { M::own_adhesion } -> std::convertible_to<bool>; ///< carries its adhesion: no cohesion term
};

template <class M>
concept CohesionSlot = SlotTraits<M> &&
    requires(const typename M::Params& p, const ContactProperties& props, const ContactGeometry& g,
             double* h, std::uint32_t a) {
  { M::mix(props, a, a) } -> std::same_as<typename M::Params>;
  { M::touching(p, g, h) } -> std::same_as<CohesionResult>;
  { M::separated(p, g, h) } -> std::same_as<CohesionResult>;
  { M::contact_distance_factor(props) } -> std::same_as<double>;
  { M::has_range } -> std::convertible_to<bool>;    ///< acts across a gap (separated())
  { M::moves_liquid } -> std::convertible_to<bool>; ///< transfers liquid: the run tracks it
};

template <class M>
concept RollingSlot = SlotTraits<M> &&
    requires(const typename M::Params& p, const ContactProperties& props, const ContactGeometry& g,
             const NormalResult& nr, double* h, std::uint32_t a) {
  { M::mix(props, a, a) } -> std::same_as<typename M::Params>;
  { M::torque(p, g, nr, 1.0, h) } -> std::same_as<Vec3>;
};

} // namespace chute::dem
