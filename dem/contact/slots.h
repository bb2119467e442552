#pragma once
// The four slots a contact law is composed of (docs/dem/contact-laws.md §1): normal, tangential
// (always Mindlin), cohesion and rolling. Each slot is a struct with static members only: a plain
// Params struct, mix() from the properties, history_size, name, and a static force function that
// reads its inputs and writes only its own history. What one slot hands to the next travels in the
// return values declared here.

#include "dem/contact/geometry.h"
#include "dem/contact/properties.h"

#include <concepts>
#include <cstddef>
#include <cstdint>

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

template <class M>
concept NormalSlot = requires(const typename M::Params& p, const ContactProperties& props,
                              const ContactGeometry& g, double* h, std::uint32_t a) {
  { M::mix(props, a, a) } -> std::same_as<typename M::Params>;
  { M::force(p, g, h) } -> std::same_as<NormalResult>;
  { M::collision_time(p, 1.0, 1.0, 1.0) } -> std::same_as<double>;
  { M::history_size } -> std::convertible_to<std::size_t>;
  { M::name } -> std::convertible_to<const char*>;
  { M::kind } -> std::convertible_to<NormalModel>;
};

template <class M>
concept CohesionSlot = requires(const typename M::Params& p, const ContactProperties& props,
                                const ContactGeometry& g, double* h, std::uint32_t a) {
  { M::mix(props, a, a) } -> std::same_as<typename M::Params>;
  { M::touching(p, g, h) } -> std::same_as<CohesionResult>;
  { M::separated(p, g, h) } -> std::same_as<CohesionResult>;
  { M::contact_distance_factor(props) } -> std::same_as<double>;
  { M::has_range } -> std::convertible_to<bool>;
  { M::history_size } -> std::convertible_to<std::size_t>;
  { M::name } -> std::convertible_to<const char*>;
  { M::kind } -> std::convertible_to<CohesionModel>;
};

template <class M>
concept RollingSlot = requires(const typename M::Params& p, const ContactProperties& props,
                               const ContactGeometry& g, const NormalResult& nr, double* h,
                               std::uint32_t a) {
  { M::mix(props, a, a) } -> std::same_as<typename M::Params>;
  { M::torque(p, g, nr, 1.0, h) } -> std::same_as<Vec3>;
  { M::history_size } -> std::convertible_to<std::size_t>;
  { M::name } -> std::convertible_to<const char*>;
  { M::kind } -> std::convertible_to<RollingModel>;
};

} // namespace chute::dem
